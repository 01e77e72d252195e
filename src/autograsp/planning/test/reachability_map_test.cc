// The reachability map against independent answers: configurations drawn
// at random (not on the sweep's grid) land in cells and directions the map
// has; (cell, direction) pairs the map has are reached by an inverse
// kinematics of our own (Gauss-Newton on position and direction from random
// starts); the file round-trips and refuses other robots and damaged bytes.
// The arm is panda_like's (joints 1-4 swept, elbow at joint 4, wrist at
// joint 6) on a coarse grid, so that the test builds it in about a second.
#include "autograsp/planning/reachability_map.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>

#include "autograsp/planning/shoulder_poses.h"
#include "autograsp/planning/sphere_directions.h"
#include "autograsp/planning/test/nao_arm_test_util.h"
#include "autograsp/robot/robot_package.h"

namespace autograsp::planning {
namespace {

namespace fs = std::filesystem;

struct Arm {
  robot::RobotPackage package;
  robot::ArmKinematics kinematics;
};

const Arm& Panda() {
  static const Arm* arm = [] {
    auto p =
        robot::LoadRobotPackage(std::string(AUTOGRASP_SOURCE_DIR) + "/models/robots/panda_like");
    if (!p.ok()) throw std::runtime_error(p.status().ToString());
    const auto& chain = p->description.manipulator_chain();
    auto k = robot::ArmKinematics::Create(p->model, chain.base, chain.tip);
    if (!k.ok()) throw std::runtime_error(k.status().ToString());
    return new Arm{std::move(p).value(), std::move(k).value()};
  }();
  return *arm;
}

ReachabilityMapOptions CoarseOptions() {
  ReachabilityMapOptions o;
  o.cell_m = 0.05;
  o.num_directions = 128;
  o.joint_step_deg = 5;
  o.sampled_joints = 4;
  o.elbow_joint = 3;
  o.wrist_joint = 5;
  o.well_min_directions = 8;
  o.less_well_min_directions = 3;
  return o;
}

const ReachabilityMap& CoarseMap() {
  static const ReachabilityMap map =
      BuildReachabilityMap(Panda().kinematics, "panda_like", "arm", CoarseOptions()).value();
  return map;
}

/// Hand position and lower-arm direction in S at q (the map's definitions).
void HandInS(const ReachabilityMap& map, const robot::ArmKinematics& arm, const Eigen::VectorXd& q,
             Vec3* p_S, Vec3* d_S) {
  std::vector<Pose> frames;
  arm.JointFrames(q, &frames);
  const Pose X_S_R = map.X_R_S.inverse();
  *p_S = X_S_R * arm.ForwardKinematics(q).translation();
  *d_S = (X_S_R.linear() * (frames[map.options.wrist_joint].translation() -
                            frames[map.options.elbow_joint].translation()))
             .normalized();
}

/// The held joints' values, as the sweep holds them.
Eigen::VectorXd Held(const robot::ArmKinematics& arm) {
  return arm.Clamp(Eigen::VectorXd::Zero(arm.num_joints()));
}

TEST(ReachabilityMap, OptionsAreChecked) {
  EXPECT_TRUE(ReachabilityMapOptions{}.Check().ok());
  auto bad = [](auto edit) {
    ReachabilityMapOptions o;
    edit(o);
    return o.Check();
  };
  EXPECT_FALSE(bad([](auto& o) { o.cell_m = 0; }).ok());
  EXPECT_FALSE(bad([](auto& o) { o.cell_m = NAN; }).ok());
  EXPECT_FALSE(bad([](auto& o) { o.num_directions = 513; }).ok());
  EXPECT_FALSE(bad([](auto& o) { o.joint_step_deg = 0.01; }).ok());
  EXPECT_FALSE(bad([](auto& o) { o.elbow_joint = 4; }).ok());
  EXPECT_FALSE(bad([](auto& o) { o.well_min_directions = 2; }).ok());
  ReachabilityMapOptions o = CoarseOptions();
  o.wrist_joint = 7;  // panda_like's arm has joints 0-6
  const auto r = BuildReachabilityMap(Panda().kinematics, "panda_like", "arm", o);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("wrist_joint (7)"), std::string::npos)
      << r.status().message();
}

TEST(ReachabilityMap, TheShoulderFrameIsAtTheFirstJoint) {
  const ReachabilityMap& map = CoarseMap();
  std::vector<Pose> frames;
  Panda().kinematics.JointFrames(Held(Panda().kinematics), &frames);
  EXPECT_LT((map.X_R_S.translation() - frames[0].translation()).norm(), 1e-12);
  EXPECT_TRUE(map.X_R_S.linear().isIdentity(1e-12));
  EXPECT_EQ(map.grid.directions_S.size(), 128u);
  EXPECT_GT(map.reachable_cells(), 1000);
  int64_t samples = 1;  // per joint: the range in 5-degree steps, both ends in
  for (int i = 0; i < 4; ++i) {
    const double span = Panda().kinematics.upper_limits()[i] - Panda().kinematics.lower_limits()[i];
    samples *= static_cast<int64_t>(std::ceil(span / (5 * M_PI / 180))) + 1;
  }
  EXPECT_EQ(map.samples, samples);
}

TEST(ReachabilityMap, RandomConfigurationsLandInTheMap) {
  const ReachabilityMap& map = CoarseMap();
  const robot::ArmKinematics& arm = Panda().kinematics;
  const SphereDirections dirs(map.options.num_directions);
  std::mt19937 rng(11);
  int found = 0;
  const int n = 2000;
  for (int t = 0; t < n; ++t) {
    Eigen::VectorXd q = Held(arm);
    for (int i = 0; i < 4; ++i)
      q[i] =
          std::uniform_real_distribution<double>(arm.lower_limits()[i], arm.upper_limits()[i])(rng);
    Vec3 p, d;
    HandInS(map, arm, q, &p, &d);
    std::array<int, 3> ijk;
    ASSERT_TRUE(map.grid.CellOf(p, &ijk)) << p.transpose();
    found += map.grid.cells[map.grid.Index(ijk[0], ijk[1], ijk[2])].test(dirs.Nearest(d));
  }
  // Misses are configurations whose hand lies in a cell (or direction) the
  // 5-degree sweep touched only with other directions (or not at all).
  EXPECT_GT(found, 0.93 * n) << found << " of " << n;
}

/// Gauss-Newton over the swept joints (the others held) toward hand position
/// p and direction d, from `q`; the residual is position / position_scale and
/// direction / direction_scale. The joints are q_i = c_i + r_i sin(u_i) over
/// their limits [c_i - r_i, c_i + r_i], so that the search in u has no bounds
/// (many of the map's marginal cells are reached only at a joint limit). True
/// as soon as an iterate satisfies `accept`.
template <typename Accept>
bool SolveHand(const ReachabilityMap& map, const robot::ArmKinematics& arm, Eigen::VectorXd q,
               const Vec3& p, const Vec3& d, double position_scale, double direction_scale,
               const Accept& accept) {
  const int m = map.options.sampled_joints;
  const Eigen::VectorXd c = (arm.upper_limits() + arm.lower_limits()).head(m) / 2;
  const Eigen::VectorXd r = (arm.upper_limits() - arm.lower_limits()).head(m) / 2;
  Eigen::VectorXd u = ((q.head(m) - c).cwiseQuotient(r)).cwiseMax(-1).cwiseMin(1).array().asin();
  auto joints = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXd out = q;
    out.head(m) = c + r.cwiseProduct(Eigen::VectorXd(x.array().sin()));
    return out;
  };
  auto residual = [&](const Eigen::VectorXd& x) {
    Vec3 px, dx;
    HandInS(map, arm, joints(x), &px, &dx);
    Eigen::Matrix<double, 6, 1> res;
    res << (px - p) / position_scale, (dx - d) / direction_scale;
    return res;
  };
  for (int it = 0; it < 60; ++it) {
    if (accept(joints(u))) return true;
    const Eigen::Matrix<double, 6, 1> res = residual(u);
    Eigen::MatrixXd J(6, m);
    for (int i = 0; i < m; ++i) {
      Eigen::VectorXd uh = u;
      uh[i] += 1e-6;
      J.col(i) = (residual(uh) - res) / 1e-6;
    }
    const Eigen::MatrixXd A = J.transpose() * J + 1e-4 * Eigen::MatrixXd::Identity(m, m);
    const Eigen::VectorXd step = A.ldlt().solve(-J.transpose() * res);
    u += step;
    if (step.norm() < 1e-9) break;
  }
  return accept(joints(u));
}

TEST(ReachabilityMap, ItsCellsAndDirectionsAreReachedByInverseKinematics) {
  const ReachabilityMap& map = CoarseMap();
  const robot::ArmKinematics& arm = Panda().kinematics;
  const SphereDirections dirs(map.options.num_directions);
  const ReachGrid& g = map.grid;
  std::vector<std::pair<int, int>> pairs;  // (cell, direction) the map has
  for (int c = 0; c < g.num_cells(); ++c)
    for (int k = 0; k < map.options.num_directions; ++k)
      if (g.cells[c].test(k)) pairs.emplace_back(c, k);
  std::mt19937 rng(5);
  std::shuffle(pairs.begin(), pairs.end(), rng);
  const int n = 150;
  int verified = 0;
  for (int t = 0; t < n; ++t) {
    const auto [c, k] = pairs[t];
    const int i = c % g.nx, j = (c / g.nx) % g.ny, l = c / (g.nx * g.ny);
    const Vec3 centre = g.Centre_S(i, j, l);
    bool ok = false;
    for (int start = 0; start < 100 && !ok; ++start) {
      Eigen::VectorXd q = Held(arm);
      for (int a = 0; a < 4; ++a)
        q[a] = std::uniform_real_distribution<double>(arm.lower_limits()[a],
                                                      arm.upper_limits()[a])(rng);
      // In the cell, and the direction rounds to k.
      auto in_pair = [&](const Eigen::VectorXd& x) {
        Vec3 p, d;
        HandInS(map, arm, x, &p, &d);
        return (p - centre).cwiseAbs().maxCoeff() <= g.cell_m / 2 && dirs.Nearest(d) == k;
      };
      // Alternately pulled harder toward the position and the direction.
      const double w = start % 2 ? 4 : 1;
      ok = SolveHand(map, arm, q, centre, dirs.point(k), g.cell_m / (2 * w),
                     w * dirs.covering_radius_rad() / 4, in_pair);
    }
    verified += ok;
  }
  // 139 of 150. The others are slivers: a brute-force search of the sweep
  // finds one to six of its 4.5 million configurations in them, most with a
  // joint at a limit, and this solver's random starts miss them.
  EXPECT_GE(verified, n * 90 / 100) << verified << " of " << n;
}

TEST(ReachabilityMap, TheFileRoundTripsAndIsCheckedAgainstItsRobot) {
  const ReachabilityMap& map = CoarseMap();
  const std::string dir =
      fs::temp_directory_path() / ("reach_map_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = dir + "/panda.reach";
  ASSERT_TRUE(SaveReachabilityMap(map, path).ok());
  auto back = LoadReachabilityMapFor(path, Panda().kinematics);
  ASSERT_TRUE(back.ok()) << back.status().ToString();
  EXPECT_EQ(back->robot, "panda_like");
  EXPECT_EQ(back->fingerprint, map.fingerprint);
  EXPECT_EQ(back->samples, map.samples);
  EXPECT_TRUE(back->X_R_S.isApprox(map.X_R_S, 0));
  ASSERT_EQ(back->grid.cells.size(), map.grid.cells.size());
  for (size_t c = 0; c < map.grid.cells.size(); ++c) {
    ASSERT_EQ(back->grid.cells[c].bits, map.grid.cells[c].bits) << c;
    ASSERT_EQ(back->quality[c], map.quality[c]) << c;
  }
  for (size_t k = 0; k < map.grid.directions_S.size(); ++k)
    EXPECT_EQ(back->grid.directions_S[k], map.grid.directions_S[k]);

  // Another arm: baxter_like's right arm.
  auto baxter =
      robot::LoadRobotPackage(std::string(AUTOGRASP_SOURCE_DIR) + "/models/robots/baxter_like");
  ASSERT_TRUE(baxter.ok());
  const auto& chain = baxter->description.manipulator_chain();
  const auto other = robot::ArmKinematics::Create(baxter->model, chain.base, chain.tip).value();
  auto refused = LoadReachabilityMapFor(path, other);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.status().message().find("built for robot panda_like"), std::string::npos)
      << refused.status().message();
  EXPECT_NE(refused.status().message().find("autograsp reach build"), std::string::npos);

  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  auto write = [&](const std::string& b) {
    std::ofstream(dir + "/bad.reach", std::ios::binary) << b;
    return LoadReachabilityMap(dir + "/bad.reach");
  };
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x10;
  auto r = write(flipped);
  EXPECT_NE(r.status().message().find("checksum"), std::string::npos) << r.status().message();
  r = write(bytes.substr(0, bytes.size() - 100));
  EXPECT_NE(r.status().message().find("checksum"), std::string::npos) << r.status().message();
  r = write("not a map at all, just some text that is long enough");
  EXPECT_NE(r.status().message().find("not a reachability map"), std::string::npos);
  std::string v2 = bytes;
  v2[8] = 2;
  r = write(v2);
  EXPECT_NE(r.status().message().find("version 2"), std::string::npos) << r.status().message();
  EXPECT_EQ(LoadReachabilityMap(dir + "/none.reach").status().code(), StatusCode::kNotFound);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace autograsp::planning

namespace autograsp::planning {
namespace {

using testing::Nao;

// The shipped map (data/reach/nao_like_arm.reach, `autograsp reach build
// --robot nao_like`) was built for today's nao_like arm: a change to the
// arm's kinematics fails here until the map is rebuilt.
TEST(ShippedReachabilityMap, FitsTheNaoLikeArm) {
  const robot::RobotPackage& nao = Nao();
  const auto& chain = nao.description.manipulator_chain();
  const auto arm = robot::ArmKinematics::Create(nao.model, chain.base, chain.tip).value();
  auto map = LoadReachabilityMapFor(
      std::string(AUTOGRASP_SOURCE_DIR) + "/data/reach/nao_like_arm.reach", arm);
  ASSERT_TRUE(map.ok()) << map.status().ToString();
  EXPECT_EQ(map->grid.directions_S.size(), 512u);
  EXPECT_DOUBLE_EQ(map->grid.cell_m, 0.02);
  // The palm at home is in a reachable cell, and its lower-arm direction is
  // one of that cell's.
  Vec3 p, d;
  HandInS(*map, arm, chain.home_q, &p, &d);
  std::array<int, 3> ijk;
  ASSERT_TRUE(map->grid.CellOf(p, &ijk));
  const SphereDirections dirs(512);
  EXPECT_TRUE(map->grid.cells[map->grid.Index(ijk[0], ijk[1], ijk[2])].test(dirs.Nearest(d)));
}

TEST(ShoulderPoses, AreTheTorsoChainsNamedPoses) {
  const robot::RobotPackage& nao = Nao();
  const auto& chain = nao.description.manipulator_chain();
  const auto arm = robot::ArmKinematics::Create(nao.model, chain.base, chain.tip).value();
  ReachabilityMap map;  // only its chain and shoulder frame matter here
  map.chain = "arm";
  std::vector<Pose> frames;
  arm.JointFrames(Eigen::VectorXd::Zero(5), &frames);
  map.X_R_S.translation() = frames[0].translation();
  auto poses = ShoulderPoses(nao, map);
  ASSERT_TRUE(poses.ok()) << poses.status().ToString();
  ASSERT_EQ(poses->size(), 4u);
  std::map<std::string, Pose> by_name;
  for (const auto& p : *poses) by_name[p.name] = p.X_B_S;
  ASSERT_EQ(by_name.count("stand") + by_name.count("sit") + by_name.count("lean_left") +
                by_name.count("lean_right"),
            4u);
  // Sitting lowers the shoulder by the torso lift (0.12 m), straight down.
  const Vec3 down = by_name["sit"].translation() - by_name["stand"].translation();
  EXPECT_NEAR(down.z(), -0.12, 1e-12);
  EXPECT_NEAR(down.head<2>().norm(), 0, 1e-12);
  // Leaning turns the right shoulder (y < 0) about the hips' x axis: to the
  // robot's left it rises, to its right it drops.
  EXPECT_GT(by_name["lean_left"].translation().z(), by_name["lean_right"].translation().z());
  EXPECT_NEAR(by_name["lean_left"].translation().x(), by_name["stand"].translation().x(), 1e-12);
  map.chain = "no_such_chain";
  EXPECT_FALSE(ShoulderPoses(nao, map).ok());
}

}  // namespace
}  // namespace autograsp::planning
