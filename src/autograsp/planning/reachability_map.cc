#include "autograsp/planning/reachability_map.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "autograsp/planning/fnv1a_internal.h"
#include "autograsp/planning/sphere_directions.h"

namespace autograsp::planning {
namespace {

constexpr double kDeg = M_PI / 180;

/// The fingerprint's hash: FNV-1a over integers, rounded doubles and strings.
class Fnv64 {
 public:
  void Add(int64_t v) { h_.Add(&v, sizeof v); }
  /// A double rounded to 1e-9 (infinite limits as +-2^62).
  void Add(double v) {
    const double scaled = v * 1e9;
    Add(static_cast<int64_t>(std::isfinite(scaled) && std::abs(scaled) < 4e18
                                 ? std::llround(scaled)
                                 : (v > 0 ? (int64_t{1} << 62) : -(int64_t{1} << 62))));
  }
  void Add(const std::string& s) {
    Add(static_cast<int64_t>(s.size()));
    h_.Add(s.data(), s.size());
  }
  uint64_t value() const { return h_.value(); }

 private:
  internal::Fnv1a64 h_;
};

ReachQuality Classify(int directions, const ReachabilityMapOptions& o) {
  if (directions >= o.well_min_directions) return ReachQuality::kWell;
  if (directions >= o.less_well_min_directions) return ReachQuality::kLessWell;
  if (directions >= 1) return ReachQuality::kBadly;
  return ReachQuality::kUnreachable;
}

/// Rotation by `angle` about the unit `axis`.
Mat3 AxisRotation(const Vec3& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

}  // namespace

const char* ReachQualityName(ReachQuality q) {
  switch (q) {
    case ReachQuality::kUnreachable:
      return "unreachable";
    case ReachQuality::kBadly:
      return "badly";
    case ReachQuality::kLessWell:
      return "less_well";
    case ReachQuality::kWell:
      return "well";
  }
  return "?";
}

Status ReachabilityMapOptions::Check() const {
  std::ostringstream e;
  if (!(cell_m >= 0.002 && cell_m <= 0.2))
    e << "cell_m must be in [0.002, 0.2] m, got " << cell_m;
  else if (num_directions < 16 || num_directions > DirectionSet::kMaxDirections)
    e << "num_directions must be in [16, " << DirectionSet::kMaxDirections << "], got "
      << num_directions;
  else if (!(joint_step_deg >= 0.1 && joint_step_deg <= 10))
    e << "joint_step_deg must be in [0.1, 10] deg, got " << joint_step_deg;
  else if (sampled_joints < 2)
    e << "sampled_joints must be >= 2, got " << sampled_joints;
  else if (elbow_joint < 0 || elbow_joint >= wrist_joint)
    e << "elbow_joint (" << elbow_joint << ") must be >= 0 and below wrist_joint (" << wrist_joint
      << ")";
  else if (!(half_extent_m >= 0 && half_extent_m <= 5))
    e << "half_extent_m must be in [0, 5] m (0: from the arm's reach), got " << half_extent_m;
  else if (less_well_min_directions < 1 || well_min_directions < less_well_min_directions)
    e << "need 1 <= less_well_min_directions (" << less_well_min_directions
      << ") <= well_min_directions (" << well_min_directions << ")";
  if (e.str().empty()) return Status::Ok();
  return InvalidInput("reachability map options: " + e.str());
}

void ReachabilityMap::ClassifyCells() {
  quality.resize(grid.cells.size());
  for (size_t c = 0; c < grid.cells.size(); ++c)
    quality[c] = Classify(grid.cells[c].count(), options);
}

int ReachabilityMap::reachable_cells() const {
  int n = 0;
  for (const DirectionSet& c : grid.cells) n += !c.empty();
  return n;
}

ReachQuality ReachabilityMap::QualityAt(const Vec3& p_S) const {
  std::array<int, 3> ijk;
  if (!grid.CellOf(p_S, &ijk)) return ReachQuality::kUnreachable;
  return quality[grid.Index(ijk[0], ijk[1], ijk[2])];
}

uint64_t KinematicsFingerprint(const robot::ArmKinematics& arm) {
  Fnv64 h;
  h.Add(static_cast<int64_t>(arm.num_joints()));
  for (int i = 0; i < arm.num_joints(); ++i) {
    const auto& j = arm.chain_joint(i);
    h.Add(static_cast<int64_t>(j.type));
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) h.Add(j.X_prev_J.matrix()(r, c));
      h.Add(j.axis[r]);
    }
    h.Add(j.ref);
    h.Add(arm.lower_limits()[i]);
    h.Add(arm.upper_limits()[i]);
  }
  h.Add(arm.tip_name());
  // The tip frame's placement on the last link: FK at q = 0 relative to the
  // last joint's frame.
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(arm.num_joints());
  std::vector<Pose> frames;
  arm.JointFrames(q0, &frames);
  const Pose X_J_tip = frames.back().inverse() * arm.ForwardKinematics(q0);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) h.Add(X_J_tip.matrix()(r, c));
  return h.value();
}

Result<ReachabilityMap> BuildReachabilityMap(const robot::ArmKinematics& arm,
                                             const std::string& robot, const std::string& chain,
                                             const ReachabilityMapOptions& o,
                                             const ReachBuildProgress& progress) {
  if (Status s = o.Check(); !s.ok()) return s;
  const int n = arm.num_joints();
  const std::string where = "reachability map of " + robot + " chain '" + chain + "': ";
  if (o.sampled_joints > n || o.wrist_joint >= n)
    return InvalidInput(where + "the chain has " + std::to_string(n) + " joints; sampled_joints (" +
                        std::to_string(o.sampled_joints) + ") and wrist_joint (" +
                        std::to_string(o.wrist_joint) + ") must fit in it");
  for (int i = 0; i < o.sampled_joints; ++i) {
    if (arm.chain_joint(i).type != robot::JointType::kHinge ||
        !std::isfinite(arm.lower_limits()[i]) || !std::isfinite(arm.upper_limits()[i]))
      return InvalidInput(where + "sampled joint '" + arm.joint_names()[i] +
                          "' must be a hinge with limits");
  }

  ReachabilityMap map;
  map.robot = robot;
  map.chain = chain;
  map.joint_names = arm.joint_names();
  map.tip_frame = arm.tip_name();
  map.options = o;
  map.fingerprint = KinematicsFingerprint(arm);

  // The held joints: 0 clamped into their limits.
  Eigen::VectorXd q = arm.Clamp(Eigen::VectorXd::Zero(n));
  for (int i = 0; i < o.sampled_joints; ++i) q[i] = 0;
  std::vector<Pose> frames;
  {
    Eigen::VectorXd qz = q;
    qz[0] = 0;
    arm.JointFrames(qz, &frames);
  }
  const Pose X_R_J0 = frames[0];
  map.X_R_S = Pose::Identity();
  map.X_R_S.translation() = X_R_J0.translation();
  const Mat3 R_R_J0 = X_R_J0.rotation();
  // Joint 0 turns everything after it about its axis through S's origin: the
  // sweep computes the rest of the arm at q0 = 0 once and turns it.
  const Vec3 axis0_S = (R_R_J0 * arm.chain_joint(0).axis).normalized();

  // The cube.
  double half = o.half_extent_m;
  if (half == 0) {
    // The reach: the farthest the tip gets from S over a coarse sweep is at
    // most the sum of the chain's segment lengths.
    double reach = 0;
    for (int i = 1; i < n; ++i)
      reach += (frames[i].translation() - frames[i - 1].translation()).norm();
    reach += (arm.ForwardKinematics(q).translation() - frames.back().translation()).norm();
    half = reach + o.cell_m;
  }
  ReachGrid& g = map.grid;
  g.cell_m = o.cell_m;
  const int cells_per_side = static_cast<int>(std::ceil(2 * half / o.cell_m));
  g.nx = g.ny = g.nz = cells_per_side;
  g.origin_S = Vec3::Constant(-0.5 * cells_per_side * o.cell_m);
  g.cells.assign(static_cast<size_t>(g.num_cells()), DirectionSet{});
  const SphereDirections dirs(o.num_directions);
  g.directions_S = dirs.points();

  // Sample counts per joint: the limits in steps of joint_step_deg, both ends included.
  const double step = o.joint_step_deg * kDeg;
  std::vector<int> counts(o.sampled_joints);
  std::vector<double> lo(o.sampled_joints), inc(o.sampled_joints);
  for (int i = 0; i < o.sampled_joints; ++i) {
    lo[i] = arm.lower_limits()[i];
    const double span = arm.upper_limits()[i] - lo[i];
    counts[i] = std::max(1, static_cast<int>(std::ceil(span / step)) + 1);
    inc[i] = counts[i] > 1 ? span / (counts[i] - 1) : 0;
  }
  std::vector<Mat3> turn0(counts[0]);
  for (int k = 0; k < counts[0]; ++k)
    turn0[k] = AxisRotation(axis0_S, lo[0] + k * inc[0]);  // q0 from 0
  int64_t outer_total = 1;
  for (int i = 1; i < o.sampled_joints; ++i) outer_total *= counts[i];
  map.samples = outer_total * counts[0];

  const Pose X_S_R = map.X_R_S.inverse();
  std::vector<int> idx(o.sampled_joints, 0);
  const int64_t report_every = std::max<int64_t>(1, outer_total / 200);
  for (int64_t outer = 0; outer < outer_total; ++outer) {
    // Odometer over joints 1 .. sampled-1.
    int64_t rem = outer;
    for (int i = o.sampled_joints - 1; i >= 1; --i) {
      idx[i] = static_cast<int>(rem % counts[i]);
      rem /= counts[i];
      q[i] = lo[i] + idx[i] * inc[i];
    }
    q[0] = 0;
    arm.JointFrames(q, &frames);
    const Vec3 elbow_S = X_S_R * frames[o.elbow_joint].translation();
    const Vec3 wrist_S = X_S_R * frames[o.wrist_joint].translation();
    const Vec3 tip_S = X_S_R * arm.ForwardKinematics(q).translation();
    const Vec3 d = wrist_S - elbow_S;
    if (!(d.norm() > 1e-9)) continue;
    const Vec3 dir_S = d.normalized();
    for (int k = 0; k < counts[0]; ++k) {
      const Vec3 p = turn0[k] * tip_S;
      std::array<int, 3> ijk;
      if (!g.CellOf(p, &ijk)) continue;
      g.cells[g.Index(ijk[0], ijk[1], ijk[2])].set(dirs.Nearest(turn0[k] * dir_S));
    }
    if (progress && (outer % report_every == 0 || outer + 1 == outer_total))
      progress((outer + 1) * counts[0], map.samples);
  }
  map.ClassifyCells();
  return map;
}

}  // namespace autograsp::planning
