#include <gtest/gtest.h>

#include "autograsp/common/check.h"
#include "autograsp/robot/robot_model.h"
#include "autograsp/robot/test/robot_test_util.h"

namespace autograsp::robot {
namespace {

using testing::Baxter;
using testing::ScopedTempDir;
using testing::WriteFile;

bool Contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(MjcfParserTest, LoadsBaxterBodiesJointsSitesActuators) {
  const RobotModel& m = Baxter();
  EXPECT_EQ(m.model_name(), "baxter_like");
  ASSERT_GE(m.FindBody("r_link7"), 0);
  EXPECT_EQ(m.body(0).name, "world");

  const Joint& s0 = m.joint("r_s0");
  EXPECT_EQ(s0.type, JointType::kHinge);
  EXPECT_TRUE(s0.limited);
  EXPECT_DOUBLE_EQ(s0.lower, -1.7016);
  EXPECT_DOUBLE_EQ(s0.upper, 1.7016);
  EXPECT_DOUBLE_EQ(s0.damping, 1.0);    // from <default>
  EXPECT_DOUBLE_EQ(s0.armature, 0.05);  // from <default>
  EXPECT_TRUE(s0.axis_B.isApprox(Vec3::UnitZ()));

  const Joint& finger = m.joint("r_finger_right_joint");
  EXPECT_EQ(finger.type, JointType::kSlide);
  EXPECT_TRUE(finger.axis_B.isApprox(Vec3(0, -1, 0)));
  EXPECT_DOUBLE_EQ(finger.damping, 2.0);
  EXPECT_DOUBLE_EQ(finger.armature, 0.01);
  EXPECT_DOUBLE_EQ(finger.upper, 0.045);

  const Body& l1 = m.body("r_link1");
  EXPECT_TRUE(l1.inertial.specified);
  EXPECT_DOUBLE_EQ(l1.inertial.mass_kg, 3.0);
  EXPECT_TRUE(l1.inertial.p_BCm.isApprox(Vec3(0.0345, 0, 0.135175)));
  EXPECT_DOUBLE_EQ(l1.inertial.I_BCm_B(2, 2), 0.00375);

  const Body& l2 = m.body("r_link2");
  EXPECT_TRUE(l2.X_PB.translation().isApprox(Vec3(0.069, 0, 0.27035)));
  EXPECT_TRUE(l2.X_PB.linear().isApprox(RotX(-M_PI / 2), 1e-8));

  const Site& grip = m.site("r_grip");
  EXPECT_EQ(m.body(grip.body).name, "r_flange");
  EXPECT_TRUE(grip.X_BS.translation().isApprox(Vec3(0, 0, 0.09)));

  const Actuator& motor = m.actuator(m.FindActuator("r_w1_motor"));
  EXPECT_EQ(motor.type, "motor");
  EXPECT_EQ(m.joint(motor.joint).name, "r_w1");
  EXPECT_DOUBLE_EQ(motor.SymmetricEffortLimit(), 15.0);
  const Actuator& servo = m.actuator(m.FindActuator("l_e0_servo"));
  EXPECT_EQ(servo.type, "position");
  EXPECT_DOUBLE_EQ(servo.kp, 600);
  EXPECT_DOUBLE_EQ(servo.SymmetricEffortLimit(), 50.0);  // forcerange, not the rad ctrlrange

  EXPECT_THROW(m.joint("no_such_joint"), UsageError);
  EXPECT_EQ(m.FindSite("no_such_site"), -1);
}

TEST(MjcfParserTest, HeadCameraSiteIsARightHandedOpticalFrame) {
  const Site& cam = Baxter().site("head_camera_optical");
  const Mat3 R = cam.X_BS.linear();
  EXPECT_NEAR((R.transpose() * R - Mat3::Identity()).norm(), 0, 1e-9);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-9);
  EXPECT_TRUE(R.col(0).isApprox(Vec3(-0.37139, -0.92847, 0), 1e-4));
}

TEST(MjcfParserTest, LoadsTheSceneThroughItsInclude) {
  Result<RobotModel> scene =
      RobotModel::LoadMjcf(std::string(AUTOGRASP_SOURCE_DIR) + "/models/scenes/pick_place.xml");
  ASSERT_TRUE(scene.ok()) << scene.status().ToString();
  EXPECT_GE(scene->FindSite("r_grip"), 0);
  const int obj = scene->FindBody("object");
  ASSERT_GE(obj, 0);
  ASSERT_EQ(scene->body(obj).joints.size(), 1u);
  EXPECT_EQ(scene->joint(scene->body(obj).joints[0]).type, JointType::kFree);
  EXPECT_GE(scene->FindActuator("r_s0_motor"), 0);
}

TEST(MjcfParserTest, IncludeIsRelativeToTheIncludingFileAndSectionsMerge) {
  const ScopedTempDir dir("include");
  WriteFile(dir.path(), "robots/parts/arm.xml", R"(<mujoco>
  <default><joint damping="0.7"/></default>
  <worldbody>
    <body name="link" pos="0 0 1">
      <inertial pos="0 0 0.1" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="j" range="-1 1"/>
    </body>
  </worldbody>
  <actuator><motor joint="j" ctrlrange="-7 7"/></actuator>
</mujoco>)");
  const std::string main = WriteFile(dir.path(), "robots/main.xml", R"(<mujoco model="m">
  <compiler angle="radian" autolimits="true"/>
  <include file="parts/arm.xml"/>
  <worldbody><site name="world_site" pos="1 2 3"/></worldbody>
</mujoco>)");
  Result<RobotModel> m = RobotModel::LoadMjcf(main);
  ASSERT_TRUE(m.ok()) << m.status().ToString();
  EXPECT_DOUBLE_EQ(m->joint("j").damping, 0.7);
  EXPECT_TRUE(m->joint("j").limited);
  EXPECT_DOUBLE_EQ(m->actuator(0).SymmetricEffortLimit(), 7.0);
  EXPECT_EQ(m->site("world_site").body, 0);
}

TEST(MjcfParserTest, NestedDefaultClassesAndChildclass) {
  const ScopedTempDir dir("classes");
  const std::string path = WriteFile(dir.path(), "m.xml", R"(<mujoco>
  <compiler angle="radian"/>
  <default>
    <joint damping="1" armature="0.1"/>
    <default class="outer">
      <joint damping="3" limited="true" range="-0.5 0.5"/>
      <default class="inner"><joint armature="0.2" type="slide" axis="1 0 0"/></default>
    </default>
  </default>
  <worldbody>
    <body name="a">
      <joint name="plain"/>
      <body name="b" childclass="inner">
        <joint name="from_childclass"/>
        <joint name="explicit_class" class="outer"/>
        <joint name="override" class="inner" damping="9"/>
      </body>
    </body>
  </worldbody>
</mujoco>)");
  Result<RobotModel> m = RobotModel::LoadMjcf(path);
  ASSERT_TRUE(m.ok()) << m.status().ToString();
  EXPECT_DOUBLE_EQ(m->joint("plain").damping, 1);
  EXPECT_FALSE(m->joint("plain").limited);  // autolimits is false in MuJoCo 2.2
  const Joint& c = m->joint("from_childclass");
  EXPECT_EQ(c.type, JointType::kSlide);
  EXPECT_DOUBLE_EQ(c.damping, 3);
  EXPECT_DOUBLE_EQ(c.armature, 0.2);
  EXPECT_TRUE(c.limited);
  EXPECT_DOUBLE_EQ(c.upper, 0.5);
  EXPECT_TRUE(c.axis_B.isApprox(Vec3::UnitX()));
  EXPECT_EQ(m->joint("explicit_class").type, JointType::kHinge);
  EXPECT_DOUBLE_EQ(m->joint("explicit_class").armature, 0.1);
  EXPECT_DOUBLE_EQ(m->joint("override").damping, 9);
}

TEST(MjcfParserTest, OrientationForms) {
  const ScopedTempDir dir("orient");
  const std::string path = WriteFile(dir.path(), "m.xml", R"(<mujoco>
  <compiler angle="radian"/>
  <worldbody>
    <body name="aa" axisangle="0 0 2 1.5707963267948966"/>
    <body name="xy" xyaxes="0 1 0 -1 0 0"/>
    <body name="z" zaxis="1 0 0"/>
    <body name="q" quat="2 0 0 0"/>
    <body name="full">
      <inertial pos="0 0 0" mass="2" fullinertia="0.3 0.2 0.1 0.01 0 0"/>
    </body>
  </worldbody>
</mujoco>)");
  Result<RobotModel> m = RobotModel::LoadMjcf(path);
  ASSERT_TRUE(m.ok()) << m.status().ToString();
  EXPECT_TRUE(m->body("aa").X_PB.linear().isApprox(RotZ(M_PI / 2), 1e-12));
  EXPECT_TRUE(m->body("xy").X_PB.linear().isApprox(RotZ(M_PI / 2), 1e-12));
  EXPECT_TRUE((m->body("z").X_PB.linear() * Vec3::UnitZ()).isApprox(Vec3::UnitX(), 1e-12));
  EXPECT_TRUE(m->body("q").X_PB.linear().isApprox(Mat3::Identity(), 1e-12));
  EXPECT_DOUBLE_EQ(m->body("full").inertial.I_BCm_B(0, 1), 0.01);
  EXPECT_DOUBLE_EQ(m->body("full").inertial.I_BCm_B(1, 0), 0.01);
}

/// Loads `xml` from a temp file and returns the failure Status (the test fails if it loads).
Status LoadError(const std::string& test, const std::string& xml, std::string* path) {
  const ScopedTempDir dir(test);
  *path = WriteFile(dir.path(), "bad.xml", xml);
  Result<RobotModel> m = RobotModel::LoadMjcf(*path);
  EXPECT_FALSE(m.ok()) << "loaded but should not have: " << test;
  return m.ok() ? Status::Ok() : m.status();
}

TEST(MjcfParserErrorTest, DegreesCompilerIsRejected) {
  std::string path;
  const Status s = LoadError("deg", "<mujoco>\n  <compiler angle=\"degree\"/>\n</mujoco>", &path);
  EXPECT_EQ(s.code(), StatusCode::kInvalidInput);
  EXPECT_TRUE(Contains(s.message(), path + ":2:")) << s.message();
  EXPECT_TRUE(Contains(s.message(), "<compiler>")) << s.message();
  EXPECT_TRUE(Contains(s.message(), "degree")) << s.message();
}

TEST(MjcfParserErrorTest, MissingCompilerMeansDegreesAndIsRejected) {
  std::string path;
  const Status s = LoadError("nocomp", "<mujoco><worldbody/></mujoco>", &path);
  EXPECT_EQ(s.code(), StatusCode::kInvalidInput);
  EXPECT_TRUE(Contains(s.message(), path)) << s.message();
  EXPECT_TRUE(Contains(s.message(), "radian")) << s.message();
}

TEST(MjcfParserErrorTest, EulerOrientationIsRejectedWithElementAndLine) {
  std::string path;
  const Status s = LoadError("euler", R"(<mujoco>
  <compiler angle="radian"/>
  <worldbody>
    <body name="tilted" euler="0 0 1"/>
  </worldbody>
</mujoco>)",
                             &path);
  EXPECT_EQ(s.code(), StatusCode::kInvalidInput);
  EXPECT_TRUE(Contains(s.message(), path + ":4:")) << s.message();
  EXPECT_TRUE(Contains(s.message(), "<body name=\"tilted\">")) << s.message();
  EXPECT_TRUE(Contains(s.message(), "euler")) << s.message();
}

TEST(MjcfParserErrorTest, TwoOrientationsAreRejected) {
  std::string path;
  const Status s = LoadError("two", R"(<mujoco><compiler angle="radian"/><worldbody>
    <site name="s" quat="1 0 0 0" zaxis="0 0 1"/></worldbody></mujoco>)",
                             &path);
  EXPECT_TRUE(Contains(s.message(), "more than one orientation")) << s.message();
}

TEST(MjcfParserErrorTest, MissingFileIsNotFound) {
  const ScopedTempDir dir("missing");
  const std::string path = (dir / "nope.xml").string();
  Result<RobotModel> m = RobotModel::LoadMjcf(path);
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.status().code(), StatusCode::kNotFound);
  EXPECT_TRUE(Contains(m.status().message(), path)) << m.status().message();
}

TEST(MjcfParserErrorTest, MissingIncludeNamesTheIncludingFile) {
  std::string path;
  const Status s = LoadError("missinc", R"(<mujoco><compiler angle="radian"/>
  <include file="gone.xml"/></mujoco>)",
                             &path);
  EXPECT_EQ(s.code(), StatusCode::kNotFound);
  EXPECT_TRUE(Contains(s.message(), path + ":2:")) << s.message();
  EXPECT_TRUE(Contains(s.message(), "gone.xml")) << s.message();
}

TEST(MjcfParserErrorTest, NanInPosIsRejected) {
  std::string path;
  const Status s = LoadError("nan", R"(<mujoco><compiler angle="radian"/>
  <worldbody>
    <body name="b" pos="0 nan 1"/>
  </worldbody></mujoco>)",
                             &path);
  EXPECT_EQ(s.code(), StatusCode::kInvalidInput);
  EXPECT_TRUE(Contains(s.message(), path + ":3:")) << s.message();
  EXPECT_TRUE(Contains(s.message(), "'pos'")) << s.message();
  EXPECT_TRUE(Contains(s.message(), "non-finite")) << s.message();
}

TEST(MjcfParserErrorTest, MalformedNumbersAndCountsAreRejected) {
  std::string path;
  Status s = LoadError("count", R"(<mujoco><compiler angle="radian"/><worldbody>
    <body name="b" pos="0 1"/></worldbody></mujoco>)",
                       &path);
  EXPECT_TRUE(Contains(s.message(), "must have 3 numbers")) << s.message();
  s = LoadError("word", R"(<mujoco><compiler angle="radian"/><worldbody>
    <body name="b"><joint name="j" damping="lots"/></body></worldbody></mujoco>)",
                &path);
  EXPECT_TRUE(Contains(s.message(), "'damping'")) << s.message();
}

TEST(MjcfParserErrorTest, XmlSyntaxErrorNamesFileAndLine) {
  std::string path;
  const Status s = LoadError("syntax", "<mujoco>\n<compiler angle=\"radian\">\n</mujoco>", &path);
  EXPECT_EQ(s.code(), StatusCode::kInvalidInput);
  EXPECT_TRUE(Contains(s.message(), path)) << s.message();
  EXPECT_TRUE(Contains(s.message(), "XML error")) << s.message();
}

TEST(MjcfParserErrorTest, IncludeCycleIsRejected) {
  const ScopedTempDir dir("cycle");
  WriteFile(dir.path(), "b.xml", R"(<mujoco><include file="a.xml"/></mujoco>)");
  const std::string a = WriteFile(
      dir.path(), "a.xml", R"(<mujoco><compiler angle="radian"/><include file="b.xml"/></mujoco>)");
  Result<RobotModel> m = RobotModel::LoadMjcf(a);
  ASSERT_FALSE(m.ok());
  EXPECT_TRUE(Contains(m.status().message(), "include cycle")) << m.status().message();
}

TEST(MjcfParserErrorTest, UnknownClassAndJointAreRejected) {
  std::string path;
  Status s = LoadError("cls", R"(<mujoco><compiler angle="radian"/><worldbody>
    <body name="b"><joint name="j" class="ghost"/></body></worldbody></mujoco>)",
                       &path);
  EXPECT_TRUE(Contains(s.message(), "unknown default class 'ghost'")) << s.message();
  s = LoadError("act", R"(<mujoco><compiler angle="radian"/>
    <actuator><motor joint="ghost"/></actuator></mujoco>)",
                &path);
  EXPECT_TRUE(Contains(s.message(), "unknown joint 'ghost'")) << s.message();
}

/// Index of the geom named `name`, or -1.
int FindGeom(const RobotModel& m, const std::string& name) {
  for (int g = 0; g < m.num_geoms(); ++g) {
    if (m.geom(g).name == name) return g;
  }
  return -1;
}

TEST(MjcfParserTest, GeomsWithSizesPosesFromtoAndClasses) {
  Result<RobotModel> m = RobotModel::ParseMjcfString(R"(<mujoco><compiler angle="radian"/>
  <default>
    <geom contype="2" conaffinity="1"/>
    <default class="visual"><geom contype="0" conaffinity="0" type="box" size="0.1 0.2 0.3"/></default>
  </default>
  <worldbody>
    <body name="b" pos="1 0 0">
      <geom name="ball" size="0.05" pos="0 0 0.1"/>
      <geom name="cap" type="capsule" size="0.04" fromto="0 0 0 0 0.3 0"/>
      <geom name="cyl" type="cylinder" size="0.02 0.15" zaxis="1 0 0"/>
      <geom name="vis" class="visual"/>
      <geom name="m" type="mesh" mesh="foo"/>
    </body>
  </worldbody></mujoco>)");
  ASSERT_TRUE(m.ok()) << m.status().ToString();
  ASSERT_EQ(m->num_geoms(), 4);
  const Geom& ball = m->geom(FindGeom(*m, "ball"));
  EXPECT_EQ(ball.type, GeomType::kSphere);  // MuJoCo's default type
  EXPECT_EQ(ball.body, m->FindBody("b"));
  EXPECT_DOUBLE_EQ(ball.radius_m, 0.05);
  EXPECT_TRUE(ball.X_BG.translation().isApprox(Vec3(0, 0, 0.1)));
  EXPECT_TRUE(ball.collides);
  // fromto: the geom's z runs from the first point to the second; centre halfway.
  const Geom& cap = m->geom(FindGeom(*m, "cap"));
  EXPECT_EQ(cap.type, GeomType::kCapsule);
  EXPECT_DOUBLE_EQ(cap.radius_m, 0.04);
  EXPECT_NEAR(cap.length_m, 0.3, 1e-12);
  EXPECT_TRUE(cap.X_BG.translation().isApprox(Vec3(0, 0.15, 0)));
  EXPECT_TRUE((cap.X_BG.linear() * Vec3::UnitZ()).isApprox(Vec3::UnitY(), 1e-12));
  // size is radius and half-length: length_m is the full length.
  const Geom& cyl = m->geom(FindGeom(*m, "cyl"));
  EXPECT_DOUBLE_EQ(cyl.length_m, 0.3);
  EXPECT_TRUE((cyl.X_BG.linear() * Vec3::UnitZ()).isApprox(Vec3::UnitX(), 1e-12));
  // Type, size and contype from the class; box sizes are half-extents in MJCF.
  const Geom& vis = m->geom(FindGeom(*m, "vis"));
  EXPECT_EQ(vis.type, GeomType::kBox);
  EXPECT_TRUE(vis.box_size_m.isApprox(Vec3(0.2, 0.4, 0.6)));
  EXPECT_FALSE(vis.collides);
  ASSERT_EQ(m->unsupported_geoms().size(), 1u);
  EXPECT_TRUE(Contains(m->unsupported_geoms()[0].description, "type mesh"))
      << m->unsupported_geoms()[0].description;
}

TEST(MjcfParserTest, PandaLikeLinksHaveTheirCapsules) {
  Result<RobotModel> m = RobotModel::LoadMjcf(std::string(AUTOGRASP_SOURCE_DIR) +
                                              "/models/robots/panda_like/model.xml");
  ASSERT_TRUE(m.ok()) << m.status().ToString();
  const int g = FindGeom(*m, "link1_geom");
  ASSERT_GE(g, 0);
  EXPECT_EQ(m->geom(g).type, GeomType::kCapsule);
  EXPECT_DOUBLE_EQ(m->geom(g).radius_m, 0.06);
  EXPECT_NEAR(m->geom(g).length_m, 0.208, 1e-12);
  EXPECT_FALSE(m->geom(FindGeom(*m, "rig_mast")).collides);  // class "rig": visual only
  EXPECT_TRUE(m->unsupported_geoms().empty());
}

TEST(MjcfParserErrorTest, BadGeomsAreRejectedWithElementAndLine) {
  std::string path;
  Status s = LoadError("geomsize", R"(<mujoco><compiler angle="radian"/><worldbody>
    <body name="b"><geom name="g" type="box" size="0.1 0.1"/></body></worldbody></mujoco>)",
                       &path);
  EXPECT_TRUE(Contains(s.message(), ":2: <geom name=\"g\">: a box needs 3 size")) << s.message();
  s = LoadError("geomneg", R"(<mujoco><compiler angle="radian"/><worldbody>
    <geom name="g" size="-1"/></worldbody></mujoco>)",
                &path);
  EXPECT_TRUE(Contains(s.message(), "'size' must be > 0")) << s.message();
  s = LoadError("geomtype", R"(<mujoco><compiler angle="radian"/><worldbody>
    <geom name="g" type="blob" size="1"/></worldbody></mujoco>)",
                &path);
  EXPECT_TRUE(Contains(s.message(), "unknown geom type 'blob'")) << s.message();
  s = LoadError("geomft", R"(<mujoco><compiler angle="radian"/><worldbody>
    <geom name="g" type="capsule" size="0.1" fromto="0 0 0 0 0 0"/></worldbody></mujoco>)",
                &path);
  EXPECT_TRUE(Contains(s.message(), "two equal points")) << s.message();
  s = LoadError("geomdup", R"(<mujoco><compiler angle="radian"/><worldbody>
    <geom name="g" size="1"/><geom name="g" size="1"/></worldbody></mujoco>)",
                &path);
  EXPECT_TRUE(Contains(s.message(), "duplicate geom name 'g'")) << s.message();
}

TEST(MjcfParserTest, ParsesFromAString) {
  Result<RobotModel> m = RobotModel::ParseMjcfString(
      R"(<mujoco><compiler angle="radian"/><worldbody><body name="b"/></worldbody></mujoco>)");
  ASSERT_TRUE(m.ok()) << m.status().ToString();
  EXPECT_EQ(m->num_bodies(), 2);
  Result<RobotModel> bad = RobotModel::ParseMjcfString("<mujoco>", ".", "inline.xml");
  ASSERT_FALSE(bad.ok());
  EXPECT_TRUE(Contains(bad.status().message(), "inline.xml")) << bad.status().message();
}

}  // namespace
}  // namespace autograsp::robot
