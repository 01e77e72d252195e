#include "autograsp/planning/cartesian_path.h"

#include <gtest/gtest.h>

#include <cmath>

#include "autograsp/common/check.h"
#include "autograsp/planning/test/pick_place_segment_names.h"

namespace autograsp::planning {
namespace {

// Angular velocity (frame T) from a central difference of rotations.
Vec3 AngularVelocityFd(const Pose& X_minus, const Pose& X_plus, double two_dt) {
  const Eigen::AngleAxisd aa(Mat3(X_plus.linear() * X_minus.linear().transpose()));
  return aa.axis() * aa.angle() / two_dt;
}

// Position gap (m) plus rotation gap (Frobenius norm of the difference, ~ rad
// for small angles; acos-based angles lose precision near zero).
double PoseGap(const Pose& a, const Pose& b) {
  return (a.translation() - b.translation()).norm() + (a.linear() - b.linear()).norm();
}

// Gripper pointing down (z_G = -z_T), like a top grasp.
Mat3 DownRotation(double yaw) { return RotZ(yaw) * RotX(M_PI); }


TEST(StraightSegmentTest, EndpointsRestAndMonotoneProgress) {
  const Pose A = MakePose(DownRotation(0.1), Vec3(0.5, -0.2, 0.3));
  const Pose B = MakePose(DownRotation(1.2) * RotY(0.2), Vec3(0.6, 0.1, 0.15));
  auto r = StraightSegment::Create(A, B, 2.0);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  const StraightSegment& seg = r.value();
  EXPECT_LT(PoseGap(seg.PoseAt(0), A), 1e-12);
  EXPECT_LT(PoseGap(seg.PoseAt(2.0), B), 1e-12);
  EXPECT_LT(seg.TwistAt(0).norm(), 1e-15);
  EXPECT_LT(seg.TwistAt(2.0).norm(), 1e-15);
  EXPECT_LT(seg.TwistAt(1e-9).norm(), 1e-9);
  EXPECT_LT(seg.TwistAt(2.0 - 1e-9).norm(), 1e-9);

  double last_s = -1, last_d = -1, last_a = -1;
  for (int i = 0; i <= 200; ++i) {
    const double t = 2.0 * i / 200;
    const double s = seg.Progress(t);
    const Pose X = seg.PoseAt(t);
    const double d = (X.translation() - A.translation()).norm();
    const double a = RotationAngle(A.linear(), X.linear());
    EXPECT_GE(s, last_s);
    EXPECT_GE(d, last_d - 1e-15);
    EXPECT_GE(a, last_a - 1e-12);
    // Origin stays on the line, rotation at s of the way along the geodesic.
    EXPECT_NEAR(d, s * seg.length_m(), 1e-12);
    EXPECT_NEAR(a, s * seg.rotation_angle_rad(), 1e-9);
    last_s = s, last_d = d, last_a = a;
  }
  EXPECT_DOUBLE_EQ(last_s, 1.0);
}

TEST(StraightSegmentTest, TwistMatchesFiniteDifferenceAndPeakSpeed) {
  const Pose A = MakePose(DownRotation(-0.4), Vec3(0.4, 0.0, 0.25));
  const Pose B = MakePose(DownRotation(0.9), Vec3(0.7, 0.2, 0.05));
  const StraightSegment seg = StraightSegment::Create(A, B, 1.5).value();
  const double dt = 1e-6;
  for (double t : {0.1, 0.5, 0.75, 1.2}) {
    const Twist V = seg.TwistAt(t);
    const Pose Xm = seg.PoseAt(t - dt), Xp = seg.PoseAt(t + dt);
    const Vec3 v_fd = (Xp.translation() - Xm.translation()) / (2 * dt);
    EXPECT_LT((V.head<3>() - v_fd).norm(), 1e-7) << "t=" << t;
    EXPECT_LT((V.tail<3>() - AngularVelocityFd(Xm, Xp, 2 * dt)).norm(), 1e-6) << "t=" << t;
  }
  // Minimum-jerk peak speed 15/8 L/T at mid-time.
  EXPECT_NEAR(seg.TwistAt(0.75).head<3>().norm(), 15.0 / 8.0 * seg.length_m() / 1.5, 1e-12);
  const double T = MinJerkDuration(A, B, 0.1, 0.5);
  const StraightSegment limited = StraightSegment::Create(A, B, T).value();
  for (int i = 0; i <= 100; ++i) {
    const Twist V = limited.TwistAt(T * i / 100);
    EXPECT_LE(V.head<3>().norm(), 0.1 + 1e-12);
    EXPECT_LE(V.tail<3>().norm(), 0.5 + 1e-12);
  }
}

TEST(StraightSegmentTest, RejectsBadDuration) {
  auto r = StraightSegment::Create(Pose::Identity(), Pose::Identity(), 0.0);
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(r.status().message().find("duration_s"), std::string::npos);
}

LiftOverSpline PaperSpline() {
  LiftOverSplineOptions o;
  o.duration_s = 3.0;
  return LiftOverSpline::Create(Vec3(0.55, -0.15, 0.05), 0.1, Vec3(0.6, 0.0, 0.075), 0.15,
                                Vec3(0.65, 0.2, 0.005), 0.01, o)
      .value();
}

TEST(LiftOverSegmentTest, ToolFollowsObjectWithGraspOffsetAndYaw) {
  const LiftOverSpline spline = PaperSpline();
  // Tool 4 cm above the object's centre, pointing down, offset 1 cm in x_O so
  // that the yaw moves the tool origin off the spline.
  const Pose X_OG = MakePose(RotX(M_PI), Vec3(0.01, 0.0, 0.04));
  const LiftOverSegment seg = LiftOverSegment::Create(spline, RotZ(0.2), 0.8, X_OG).value();
  const double T = seg.duration_s();
  EXPECT_LT((seg.ObjectPoseAt(0).translation() - spline.Position(0)).norm(), 1e-12);
  EXPECT_LT((seg.ObjectPoseAt(T).linear() - RotZ(1.0)).norm(), 1e-12);
  for (double t : {0.0, 0.7, 1.5, 2.2, T}) {
    const Pose X_TO = MakePose(seg.ObjectPoseAt(t).linear(), spline.Position(t));
    EXPECT_LT(PoseGap(seg.PoseAt(t), X_TO * X_OG), 1e-12);
  }
  EXPECT_LT(seg.TwistAt(0).norm(), 1e-15);
  EXPECT_LT(seg.TwistAt(T).norm(), 1e-15);
  const double dt = 1e-6;
  for (double t : {0.4, 1.2, 1.7, 2.6}) {  // away from the t_opr/2 velocity jump
    const Pose Xm = seg.PoseAt(t - dt), Xp = seg.PoseAt(t + dt);
    const Twist V = seg.TwistAt(t);
    EXPECT_LT((V.head<3>() - (Xp.translation() - Xm.translation()) / (2 * dt)).norm(), 1e-7);
    EXPECT_LT((V.tail<3>() - AngularVelocityFd(Xm, Xp, 2 * dt)).norm(), 1e-6);
  }
  // Fixed orientation: the tool keeps R_TO * R_OG throughout.
  const LiftOverSegment fixed = LiftOverSegment::Create(spline, RotZ(0.2), 0.0, X_OG).value();
  EXPECT_LT((fixed.PoseAt(1.3).linear() - RotZ(0.2) * RotX(M_PI)).norm(), 1e-12);
  EXPECT_LT(fixed.TwistAt(1.3).tail<3>().norm(), 1e-15);
}

TEST(CartesianPathTest, PickAndPlaceSequenceJoinsAndTimes) {
  const LiftOverSpline spline = PaperSpline();
  const Pose X_OG = Translation(Vec3(0, 0, 0.03)) * MakePose(RotX(M_PI), Vec3::Zero());
  const Mat3 R_TO = RotZ(0.3);
  const Pose X_TO_rest = MakePose(R_TO, spline.Position(0) - Vec3(0, 0, 0.0));
  const Pose X_TG_grasp = X_TO_rest * X_OG;
  const Pose X_TG_pre = Translation(Vec3(0, 0, 0.10)) * X_TG_grasp;

  CartesianPath path(X_TG_pre);
  ASSERT_TRUE(path.AppendLine(sn::kApproach, X_TG_grasp, 1.0).ok());
  ASSERT_TRUE(path.AppendDwell(sn::kGrasp, 0.5).ok());
  // The spline itself lifts from the resting pose (as in the paper).
  const LiftOverSegment carry = LiftOverSegment::Create(spline, R_TO, 0.5, X_OG).value();
  ASSERT_TRUE(path.Append(sn::kCarryOver, carry).ok());
  const Pose X_TG_place = carry.PoseAt(carry.duration_s());
  ASSERT_TRUE(path.AppendLine(sn::kPlace, Translation(Vec3(0, 0, -0.005)) * X_TG_place, 0.5).ok());
  ASSERT_TRUE(path.AppendDwell(sn::kRelease, 0.5).ok());
  ASSERT_TRUE(
      path.AppendLine(sn::kRetreat, Translation(Vec3(0, 0, 0.1)) * path.end_pose(), 1.0).ok());

  ASSERT_EQ(path.segments().size(), 6u);
  EXPECT_NEAR(path.duration_s(), 1.0 + 0.5 + 3.0 + 0.5 + 0.5 + 1.0, 1e-12);
  EXPECT_LT(PoseGap(path.PoseAt(0), X_TG_pre), 1e-12);
  EXPECT_LT(PoseGap(path.PoseAt(path.duration_s()), path.end_pose()), 1e-12);
  for (size_t k = 1; k < path.segments().size(); ++k) {
    const PathSegment& s = path.segments()[k];
    const PathSegment& prev = path.segments()[k - 1];
    EXPECT_NEAR(s.t_start_s, prev.t_end_s(), 1e-12);
    // Continuous pose and zero twist at the join.
    EXPECT_LT(PoseGap(path.PoseAt(s.t_start_s - 1e-9), path.PoseAt(s.t_start_s)), 1e-8);
    EXPECT_LT(path.TwistAt(s.t_start_s).norm(), 1e-12);
    EXPECT_EQ(path.SegmentIndexAt(s.t_start_s), static_cast<int>(k));
    EXPECT_EQ(path.SegmentIndexAt(s.t_start_s - 1e-6), static_cast<int>(k) - 1);
  }
  EXPECT_EQ(path.segments()[path.SegmentIndexAt(2.5)].name, sn::kCarryOver);
  // In the carry segment the path reproduces the segment.
  EXPECT_LT(PoseGap(path.PoseAt(1.5 + 1.0), carry.PoseAt(1.0)), 1e-12);
}

TEST(CartesianPathTest, RejectsGapAndEmptyName) {
  CartesianPath path(Pose::Identity());
  ASSERT_TRUE(path.AppendLine("approach", Translation(Vec3(0.1, 0, 0)), 1.0).ok());
  const StraightSegment far =
      StraightSegment::Create(Translation(Vec3(0.2, 0, 0)), Translation(Vec3(0.3, 0, 0)), 1.0)
          .value();
  const Status st = path.Append("lift", far);
  EXPECT_EQ(st.code(), StatusCode::kInvalidInput);
  EXPECT_NE(st.message().find("'lift'"), std::string::npos) << st.message();
  EXPECT_NE(st.message().find("'approach'"), std::string::npos) << st.message();
  EXPECT_EQ(path.AppendDwell("", 1.0).code(), StatusCode::kInvalidInput);
  EXPECT_EQ(path.segments().size(), 1u);
  CartesianPath no_start;
  EXPECT_THROW(no_start.AppendDwell("grasp", 1.0), UsageError);
}

}  // namespace
}  // namespace autograsp::planning
