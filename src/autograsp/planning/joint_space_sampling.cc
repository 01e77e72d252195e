#include "autograsp/planning/joint_space_sampling.h"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "autograsp/common/timer.h"

namespace autograsp::planning {
namespace {

std::string JointName(const robot::ArmKinematics& arm, int i) {
  const auto& names = arm.joint_names();
  if (i < static_cast<int>(names.size()) && !names[i].empty()) return names[i];
  return "#" + std::to_string(i);
}

/// "segment 'carry_over' at t = 2.340 s (segment time 0.840 s)".
std::string Where(const PathSegment& seg, double t) {
  std::ostringstream os;
  os.precision(4);
  os << std::fixed << "segment '" << seg.name << "' at t = " << t << " s (segment time "
     << t - seg.t_start_s << " s)";
  return os.str();
}

/// One sample time of the path and the segment it belongs to.
struct SampleTime {
  double t;
  int segment;
};

/// Each segment cut into ceil(duration / dt) equal steps; joins appear once.
std::vector<SampleTime> SampleTimes(const CartesianPath& path, double dt) {
  std::vector<SampleTime> out;
  const auto& segs = path.segments();
  out.push_back({0.0, 0});
  for (size_t k = 0; k < segs.size(); ++k) {
    const double T = segs[k].duration_s();
    const int steps = std::max(1, static_cast<int>(std::ceil(T / dt - 1e-9)));
    for (int i = 1; i <= steps; ++i) {
      // The end of segment k is the start of k + 1: label it with the segment
      // that moves into it (k), so errors name the motion that got there.
      out.push_back({segs[k].t_start_s + T * i / steps, static_cast<int>(k)});
    }
  }
  return out;
}

/// Twist of the tip frame P (origin velocity and angular velocity, frame R)
/// from the tool twist V_TG (frame T).
Twist TipTwist(const Twist& V_T, const Pose& X_RT, const Pose& X_RG, const Pose& X_PG) {
  const Mat3& R_RT = X_RT.linear();
  const Vec3 v_G = R_RT * V_T.head<3>();
  const Vec3 w = R_RT * V_T.tail<3>();
  // p_P - p_G in R: R_RG * p_GP, with X_GP = X_PG^-1.
  const Vec3 r_GP = X_RG.linear() * X_PG.inverse().translation();
  Twist V;
  V.head<3>() = v_G + w.cross(r_GP);
  V.tail<3>() = w;
  return V;
}

}  // namespace

Status SampleOptions::Check() const {
  auto bad = [](const std::string& m) { return InvalidInput("SampleOptions: " + m); };
  if (!(dt_s > 0) || !std::isfinite(dt_s)) return bad("dt_s must be finite and > 0 s");
  if (!IsFinite(X_RT) || !IsFinite(X_PG)) return bad("X_RT and X_PG must be finite");
  if (!(joint_limit_margin_rad >= 0)) return bad("joint_limit_margin_rad must be >= 0");
  if (!(max_joint_step_rad > 0)) return bad("max_joint_step_rad must be > 0");
  if (!(max_joint_velocity_radps > 0)) return bad("max_joint_velocity_radps must be > 0");
  if (max_joint_velocities_radps.size() > 0 && !(max_joint_velocities_radps.array() > 0).all()) {
    return bad("max_joint_velocities_radps entries must be > 0");
  }
  if (!(max_start_gap_m >= 0)) return bad("max_start_gap_m must be >= 0 (+inf disables it)");
  if (!(max_interpolation_error_m > 0)) return bad("max_interpolation_error_m must be > 0");
  const Status ik_status = ik.Check();
  if (!ik_status.ok()) return bad("ik: " + ik_status.message());
  return Status::Ok();
}

Result<JointTrajectory> SampleIntoJointSpace(const CartesianPath& path,
                                             const robot::ArmKinematics& arm,
                                             const Eigen::VectorXd& q_start,
                                             const SampleOptions& options,
                                             SampleDiagnostics* diagnostics) {
  const WallTimer timer;
  SampleDiagnostics diag_local;
  SampleDiagnostics& diag = diagnostics ? *diagnostics : diag_local;
  diag = SampleDiagnostics();
  struct Finish {  // records the elapsed time on every return
    SampleDiagnostics& d;
    const WallTimer& timer;
    ~Finish() { d.elapsed_ms = timer.ElapsedMs(); }
  } finish{diag, timer};

  AG_RETURN_IF_ERROR(options.Check());
  const int n = arm.num_joints();
  if (path.empty()) return InvalidInput("SampleIntoJointSpace: the path has no segments");
  if (q_start.size() != n) {
    return InvalidInput("SampleIntoJointSpace: q_start has " + std::to_string(q_start.size()) +
                        " entries, the arm " + std::to_string(n) + " joints");
  }
  if (!q_start.allFinite() || !arm.WithinLimits(q_start, 1e-9)) {
    return InvalidInput("SampleIntoJointSpace: q_start is not finite or outside the joint limits");
  }
  Eigen::VectorXd v_max;
  if (options.max_joint_velocities_radps.size() > 0) {
    if (options.max_joint_velocities_radps.size() != n) {
      return InvalidInput("SampleOptions: max_joint_velocities_radps has " +
                          std::to_string(options.max_joint_velocities_radps.size()) +
                          " entries, the arm " + std::to_string(n) + " joints");
    }
    v_max = options.max_joint_velocities_radps;
  } else {
    v_max = Eigen::VectorXd::Constant(n, options.max_joint_velocity_radps);
  }
  const Pose X_GP = options.X_PG.inverse();
  auto target_of = [&](const Pose& X_TG) { return Pose(options.X_RT * X_TG * X_GP); };

  const auto& segs = path.segments();
  {
    const Pose X_RG_now = arm.ForwardKinematics(q_start) * options.X_PG;
    const Pose X_RG_path = options.X_RT * path.start_pose();
    const double gap = (X_RG_now.translation() - X_RG_path.translation()).norm();
    if (gap > options.max_start_gap_m) {
      std::ostringstream os;
      os << "SampleIntoJointSpace: segment '" << segs.front().name << "' starts " << gap
         << " m from the tool at q_start (limit " << options.max_start_gap_m << " m)";
      return InvalidInput(os.str());
    }
  }

  const std::vector<SampleTime> times = SampleTimes(path, options.dt_s);
  std::vector<double> t_out;
  std::vector<Eigen::VectorXd> q_out, qd_out;
  t_out.reserve(times.size());
  q_out.reserve(times.size());
  qd_out.reserve(times.size());
  const Eigen::VectorXd& lo = arm.lower_limits();
  const Eigen::VectorXd& hi = arm.upper_limits();

  Eigen::VectorXd q_prev = q_start;
  double t_prev = 0;
  for (size_t k = 0; k < times.size(); ++k) {
    const double t = times[k].t;
    const PathSegment& seg = segs[times[k].segment];
    const Pose X_TG = path.PoseAt(t);
    const Pose X_RP_target = target_of(X_TG);

    Result<robot::IkSolution> ik = robot::SolveIk(arm, X_RP_target, q_prev, options.ik);
    if (!ik.ok()) {
      return Status(
          ik.status().code() == StatusCode::kInvalidInput ? StatusCode::kInvalidInput
                                                          : StatusCode::kNoSolution,
          "SampleIntoJointSpace: " + Where(seg, t) + ": IK failed: " + ik.status().message());
    }
    const Eigen::VectorXd q = ik->q;
    diag.ik_iterations += ik->iterations;

    // Check the solution against FK ourselves.
    Pose X_RP;
    robot::Jacobian6X J;
    arm.ForwardKinematicsAndJacobian(q, &X_RP, &J);
    diag.max_position_error_m = std::max(diag.max_position_error_m,
                                         (X_RP.translation() - X_RP_target.translation()).norm());
    diag.max_rotation_error_rad =
        std::max(diag.max_rotation_error_rad, RotationAngle(X_RP.linear(), X_RP_target.linear()));

    // Joint limits with margin.
    for (int i = 0; i < n; ++i) {
      const double margin = std::min(q[i] - lo[i], hi[i] - q[i]);
      diag.min_limit_margin_rad = std::min(diag.min_limit_margin_rad, margin);
      if (margin < options.joint_limit_margin_rad) {
        std::ostringstream os;
        os << "SampleIntoJointSpace: " << Where(seg, t) << ": joint " << JointName(arm, i) << " = "
           << q[i] << " is " << margin << " from its limit [" << lo[i] << ", " << hi[i]
           << "] (margin " << options.joint_limit_margin_rad << ")";
        return LimitExceeded(os.str());
      }
    }
    // Joint step from the previous sample (or from q_start): branch flips.
    const double dt_prev = t - t_prev;
    for (int i = 0; i < n; ++i) {
      const double step = std::abs(q[i] - q_prev[i]);
      diag.max_joint_step_rad = std::max(diag.max_joint_step_rad, step);
      const bool too_fast = k > 0 && step / dt_prev > v_max[i];
      if (step > options.max_joint_step_rad || too_fast) {
        std::ostringstream os;
        os << "SampleIntoJointSpace: " << Where(seg, t) << ": joint " << JointName(arm, i)
           << " steps " << step << " from " << (k == 0 ? "q_start" : "the previous sample");
        if (too_fast) {
          os << " in " << dt_prev << " s (" << step / dt_prev << " /s, limit " << v_max[i]
             << " /s)";
        } else {
          os << " (limit " << options.max_joint_step_rad << "): an IK branch flip";
        }
        return LimitExceeded(os.str());
      }
    }
    // Joint velocity: minimum-norm solution of J qd = V_tip.
    const Pose X_RG = X_RP * options.X_PG;
    const Twist V_tip = TipTwist(path.TwistAt(t), options.X_RT, X_RG, options.X_PG);
    const Eigen::VectorXd qd =
        V_tip.isZero(0) ? Eigen::VectorXd::Zero(n)
                        : Eigen::VectorXd(J.completeOrthogonalDecomposition().solve(V_tip));
    for (int i = 0; i < n; ++i) {
      if (!std::isfinite(qd[i]) || std::abs(qd[i]) > v_max[i]) {
        std::ostringstream os;
        os << "SampleIntoJointSpace: " << Where(seg, t) << ": joint " << JointName(arm, i)
           << " velocity " << qd[i] << " /s exceeds its limit " << v_max[i]
           << " /s (slow the segment down or avoid the singularity)";
        return LimitExceeded(os.str());
      }
    }
    t_out.push_back(t);
    q_out.push_back(q);
    qd_out.push_back(qd);
    diag.num_samples = static_cast<int>(t_out.size());
    q_prev = q;
    t_prev = t;
  }

  std::vector<NamedSpan> spans;
  spans.reserve(segs.size());
  for (const PathSegment& s : segs) spans.push_back({s.name, s.t_start_s, s.t_end_s()});
  Result<JointTrajectory> traj = JointTrajectory::Create(t_out, q_out, qd_out, std::move(spans));
  if (!traj.ok()) {
    return Internal("SampleIntoJointSpace: could not build the trajectory: " +
                    traj.status().message());
  }

  // The Hermite interpolation between samples must stay on the path.
  for (size_t k = 0; k + 1 < t_out.size(); ++k) {
    const double t_mid = 0.5 * (t_out[k] + t_out[k + 1]);
    const Pose X_RG_interp = arm.ForwardKinematics(traj->Sample(t_mid).q) * options.X_PG;
    const Pose X_RG_path = options.X_RT * path.PoseAt(t_mid);
    const double err = (X_RG_interp.translation() - X_RG_path.translation()).norm();
    diag.max_interpolation_error_m = std::max(diag.max_interpolation_error_m, err);
    if (err > options.max_interpolation_error_m) {
      std::ostringstream os;
      os << "SampleIntoJointSpace: " << Where(segs[path.SegmentIndexAt(t_mid)], t_mid)
         << ": the interpolated tool is " << err << " m off the path (limit "
         << options.max_interpolation_error_m << " m); reduce dt_s";
      return LimitExceeded(os.str());
    }
  }
  return traj;
}

}  // namespace autograsp::planning
