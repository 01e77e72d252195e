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
  if (!(max_time_scale >= 1) || !std::isfinite(max_time_scale)) {
    return bad("max_time_scale must be finite and >= 1 (1: no time scaling)");
  }
  if (!(posture_travel_m >= 0) || !std::isfinite(posture_travel_m)) {
    return bad("posture_travel_m must be finite and >= 0 m (0 disables the posture drift)");
  }
  if (!(posture_rotation_weight_m_per_rad >= 0) ||
      !std::isfinite(posture_rotation_weight_m_per_rad)) {
    return bad("posture_rotation_weight_m_per_rad must be finite and >= 0 m/rad");
  }
  if (!q_posture.allFinite()) return bad("q_posture must be finite");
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

  Eigen::VectorXd q_posture = options.q_posture;
  if (q_posture.size() == 0) {
    q_posture = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < n; ++i) {
      const double lo_i = arm.lower_limits()[i], hi_i = arm.upper_limits()[i];
      if (std::isfinite(lo_i) && std::isfinite(hi_i)) q_posture[i] = 0.5 * (lo_i + hi_i);
    }
  } else if (q_posture.size() != n) {
    return InvalidInput("SampleOptions: q_posture has " + std::to_string(q_posture.size()) +
                        " entries, the arm " + std::to_string(n) + " joints");
  }
  const bool posture = options.posture_travel_m > 0;

  const std::vector<SampleTime> times = SampleTimes(path, options.dt_s);
  const size_t m = times.size();
  std::vector<Eigen::VectorXd> q_out, qd_out;
  std::vector<Eigen::MatrixXd> null_out;  // null-space projectors, with the posture drift only
  q_out.reserve(m);
  qd_out.reserve(m);
  const Eigen::VectorXd& lo = arm.lower_limits();
  const Eigen::VectorXd& hi = arm.upper_limits();
  const Eigen::MatrixXd I_n = Eigen::MatrixXd::Identity(n, n);

  Eigen::VectorXd q_prev = q_start;
  Eigen::MatrixXd N_prev;  // null-space projector at q_prev
  if (posture) {
    const robot::Jacobian6X J0 = arm.Jacobian(q_start);
    N_prev = I_n - J0.completeOrthogonalDecomposition().pseudoInverse() * J0;
  }
  Pose X_TG_prev = path.PoseAt(0.0);
  for (size_t k = 0; k < m; ++k) {
    const double t = times[k].t;
    const PathSegment& seg = segs[times[k].segment];
    const Pose X_TG = path.PoseAt(t);
    const Pose X_RP_target = target_of(X_TG);

    // The seed: the previous solution, moved toward the preferred posture in
    // proportion to the tool's travel since it (none while the tool rests).
    Eigen::VectorXd seed = q_prev;
    if (posture) {
      const double travel = (X_TG.translation() - X_TG_prev.translation()).norm() +
                            options.posture_rotation_weight_m_per_rad *
                                RotationAngle(X_TG_prev.linear(), X_TG.linear());
      const double alpha = 1.0 - std::exp(-travel / options.posture_travel_m);
      if (alpha > 0) seed = arm.Clamp(q_prev + alpha * (N_prev * (q_posture - q_prev)));
    }
    X_TG_prev = X_TG;

    Result<robot::IkSolution> ik = robot::SolveIk(arm, X_RP_target, seed, options.ik);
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
    for (int i = 0; i < n; ++i) {
      const double step = std::abs(q[i] - q_prev[i]);
      diag.max_joint_step_rad = std::max(diag.max_joint_step_rad, step);
      if (step > options.max_joint_step_rad) {
        std::ostringstream os;
        os << "SampleIntoJointSpace: " << Where(seg, t) << ": joint " << JointName(arm, i)
           << " steps " << step << " from " << (k == 0 ? "q_start" : "the previous sample")
           << " (limit " << options.max_joint_step_rad << "): an IK branch flip";
        return LimitExceeded(os.str());
      }
    }
    // Joint velocity of the path's twist: minimum-norm solution of J qd = V_tip.
    const Pose X_RG = X_RP * options.X_PG;
    const Twist V_tip = TipTwist(path.TwistAt(t), options.X_RT, X_RG, options.X_PG);
    const auto cod = J.completeOrthogonalDecomposition();
    const Eigen::VectorXd qd =
        V_tip.isZero(0) ? Eigen::VectorXd::Zero(n) : Eigen::VectorXd(cod.solve(V_tip));
    for (int i = 0; i < n; ++i) {
      if (!std::isfinite(qd[i])) {
        return LimitExceeded("SampleIntoJointSpace: " + Where(seg, t) + ": joint " +
                             JointName(arm, i) + " velocity is not finite (a singularity)");
      }
    }
    q_out.push_back(q);
    qd_out.push_back(qd);
    if (posture) {
      N_prev = I_n - cod.pseudoInverse() * J;
      null_out.push_back(N_prev);
    }
    diag.num_samples = static_cast<int>(q_out.size());
    q_prev = q;
  }

  // The posture drift's velocity: the null-space part of the samples' central
  // differences, inside each segment (segment ends are at rest, and so is the
  // drift there: it follows the tool's travel).
  if (posture) {
    for (size_t k = 1; k + 1 < m; ++k) {
      if (times[k + 1].segment != times[k].segment) continue;
      const double dt = times[k + 1].t - times[k - 1].t;
      qd_out[k] += null_out[k] * ((q_out[k + 1] - q_out[k - 1]) / dt);
    }
  }

  // Time scaling: per segment, the factor that brings its peak joint velocity
  // (stored qd, and finite differences between samples) to the limit.
  std::vector<double> ratio(segs.size(), 0.0);
  struct Worst {
    int joint = 0;
    double t = 0, value = 0;
    bool step = false;
  };
  std::vector<Worst> worst(segs.size());
  for (size_t k = 0; k < m; ++k) {
    const int s_k = times[k].segment;
    for (int i = 0; i < n; ++i) {
      const double r_qd = std::abs(qd_out[k][i]) / v_max[i];
      if (r_qd > ratio[s_k]) {
        ratio[s_k] = r_qd;
        worst[s_k] = Worst{i, times[k].t, qd_out[k][i], false};
      }
      if (k == 0) continue;
      const double fd = (q_out[k][i] - q_out[k - 1][i]) / (times[k].t - times[k - 1].t);
      if (std::abs(fd) / v_max[i] > ratio[s_k]) {
        ratio[s_k] = std::abs(fd) / v_max[i];
        worst[s_k] = Worst{i, times[k].t, fd, true};
      }
    }
  }
  std::vector<double> scale(segs.size(), 1.0), t_start_new(segs.size(), 0.0);
  for (size_t s_i = 0; s_i < segs.size(); ++s_i) {
    if (ratio[s_i] > options.max_time_scale) {
      const Worst& w = worst[s_i];
      std::ostringstream os;
      os << "SampleIntoJointSpace: " << Where(segs[s_i], w.t) << ": joint "
         << JointName(arm, w.joint) << (w.step ? " steps at " : " velocity ") << w.value << " /s, "
         << ratio[s_i] << " times its limit " << v_max[w.joint]
         << " /s: more than the largest slow-down " << options.max_time_scale
         << " (avoid the singularity)";
      return LimitExceeded(os.str());
    }
    scale[s_i] = std::max(1.0, ratio[s_i]);
    if (s_i > 0) {
      t_start_new[s_i] = t_start_new[s_i - 1] + scale[s_i - 1] * segs[s_i - 1].duration_s();
    }
  }
  diag.segment_time_scales = scale;
  std::vector<double> t_out(m);
  for (size_t k = 0; k < m; ++k) {
    const int s_k = times[k].segment;
    t_out[k] = k == 0 ? 0.0 : t_start_new[s_k] + scale[s_k] * (times[k].t - segs[s_k].t_start_s);
    qd_out[k] /= scale[s_k];
    for (int i = 0; i < n; ++i) {
      diag.max_velocity_ratio =
          std::max(diag.max_velocity_ratio, std::abs(qd_out[k][i]) / v_max[i]);
    }
  }

  std::vector<NamedSpan> spans;
  spans.reserve(segs.size());
  for (size_t s_i = 0; s_i < segs.size(); ++s_i) {
    spans.push_back(
        {segs[s_i].name, t_start_new[s_i], t_start_new[s_i] + scale[s_i] * segs[s_i].duration_s()});
  }
  Result<JointTrajectory> traj = JointTrajectory::Create(t_out, q_out, qd_out, std::move(spans));
  if (!traj.ok()) {
    return Internal("SampleIntoJointSpace: could not build the trajectory: " +
                    traj.status().message());
  }

  // The Hermite interpolation between samples must stay on the path (time
  // scaling maps each interval's midpoint to the path's midpoint).
  for (size_t k = 0; k + 1 < m; ++k) {
    const double t_mid = 0.5 * (t_out[k] + t_out[k + 1]);
    const double t_mid_path = 0.5 * (times[k].t + times[k + 1].t);
    const Pose X_RG_interp = arm.ForwardKinematics(traj->Sample(t_mid).q) * options.X_PG;
    const Pose X_RG_path = options.X_RT * path.PoseAt(t_mid_path);
    const double err = (X_RG_interp.translation() - X_RG_path.translation()).norm();
    diag.max_interpolation_error_m = std::max(diag.max_interpolation_error_m, err);
    if (err > options.max_interpolation_error_m) {
      std::ostringstream os;
      os << "SampleIntoJointSpace: " << Where(segs[path.SegmentIndexAt(t_mid_path)], t_mid_path)
         << ": the interpolated tool is " << err << " m off the path (limit "
         << options.max_interpolation_error_m << " m); reduce dt_s";
      return LimitExceeded(os.str());
    }
  }
  return traj;
}

}  // namespace autograsp::planning
