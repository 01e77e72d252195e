#include "autograsp/planning/arm5_ik.h"

#include <Eigen/SVD>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <utility>
#include <vector>

#include "autograsp/common/check.h"
#include "autograsp/common/rng.h"

namespace autograsp::planning {
namespace {

bool Finite(const Vec3& v) { return v.allFinite(); }

std::string Fmt(const Vec3& v) {
  char b[96];
  std::snprintf(b, sizeof b, "(%.4f, %.4f, %.4f)", v.x(), v.y(), v.z());
  return b;
}

double AngleBetween(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

/// Angle x - y wrapped into (-pi, pi].
double WrapAngle(double x) {
  x = std::remainder(x, 2 * M_PI);
  return x <= -M_PI ? x + 2 * M_PI : x;
}

/// Damped pseudo-inverse step of J (rows x m) on e: J^T (J J^T + lambda I)^-1 e
/// by the SVD, and, if `null` is given, the projector onto J's null space,
/// I - sum v_i v_i^T over the right singular vectors whose singular value
/// exceeds sqrt(lambda) (an exact projector: a damped one leaks the row space
/// into the secondary task, whose step then undoes the primary's).
Eigen::VectorXd DampedStep(const Eigen::MatrixXd& J, const Eigen::VectorXd& e, double lambda,
                           Eigen::MatrixXd* null) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();
  const Eigen::VectorXd ut_e = svd.matrixU().transpose() * e;
  Eigen::VectorXd scaled(s.size());
  Eigen::VectorXd keep(s.size());
  for (int i = 0; i < s.size(); ++i) {
    scaled[i] = s[i] / (s[i] * s[i] + lambda) * ut_e[i];
    keep[i] = s[i] * s[i] > lambda ? 1.0 : 0.0;
  }
  if (null) {
    *null = Eigen::MatrixXd::Identity(J.cols(), J.cols()) -
            svd.matrixV() * keep.asDiagonal() * svd.matrixV().transpose();
  }
  return svd.matrixV() * scaled;
}

}  // namespace

Status WristRule::Check() const {
  if (kind == WristRuleKind::kFixedAngle) {
    if (!std::isfinite(angle_rad)) return InvalidInput("wrist rule: angle_rad must be finite");
    return Status::Ok();
  }
  if (!Finite(hand_axis_T) || !(hand_axis_T.norm() > 1e-12))
    return InvalidInput("wrist rule: hand_axis_T must be a finite non-zero vector, got " +
                        Fmt(hand_axis_T));
  if (!Finite(toward_S) || !(toward_S.norm() > 1e-12))
    return InvalidInput("wrist rule: toward_S must be a finite non-zero vector, got " +
                        Fmt(toward_S));
  return Status::Ok();
}

Status Arm5IkOptions::Check() const {
  std::ostringstream e;
  if (max_iterations < 1)
    e << "max_iterations must be >= 1, got " << max_iterations;
  else if (!(position_tolerance_m > 0) || !std::isfinite(position_tolerance_m))
    e << "position_tolerance_m must be > 0 (m), got " << position_tolerance_m;
  else if (!(step_tolerance_rad > 0) || !std::isfinite(step_tolerance_rad))
    e << "step_tolerance_rad must be > 0 (rad), got " << step_tolerance_rad;
  else if (!(max_position_error_m > 0) || !std::isfinite(max_position_error_m))
    e << "max_position_error_m must be > 0 (m), got " << max_position_error_m;
  else if (!(max_direction_error_rad > 0) || !(max_direction_error_rad <= M_PI))
    e << "max_direction_error_rad must be in (0, pi] (rad), got " << max_direction_error_rad;
  else if (!(position_damping > 0) || !std::isfinite(position_damping))
    e << "position_damping must be > 0 (m^2), got " << position_damping;
  else if (!(direction_damping > 0) || !std::isfinite(direction_damping))
    e << "direction_damping must be > 0, got " << direction_damping;
  else if (!(max_step_rad > 0) || !std::isfinite(max_step_rad))
    e << "max_step_rad must be > 0 (rad), got " << max_step_rad;
  else if (restarts < 0)
    e << "restarts must be >= 0, got " << restarts;
  else if (!(max_direction_motion_rad > 0))
    e << "max_direction_motion_rad must be > 0 (rad), got " << max_direction_motion_rad;
  if (e.str().empty()) return Status::Ok();
  return InvalidInput("Arm5IkOptions: " + e.str());
}

struct Arm5Ik::Attempt {
  Eigen::VectorXd q;
  double position_error_m = std::numeric_limits<double>::infinity();
  double direction_error_rad = std::numeric_limits<double>::infinity();
  double wrist_error_rad = 0;
  int iterations = 0;
};

Arm5Ik::Arm5Ik(robot::ArmKinematics arm, const Pose& X_R_S, int elbow, int wrist)
    : arm_(std::move(arm)), X_R_S_(X_R_S), X_S_R_(X_R_S.inverse()), elbow_(elbow), wrist_(wrist) {}

Result<Arm5Ik> Arm5Ik::Create(const robot::ArmKinematics& arm, const Pose& X_R_S, int elbow_joint,
                              int wrist_joint) {
  const int n = arm.num_joints();
  std::ostringstream e;
  if (!IsFinite(X_R_S))
    e << "X_R_S is not finite";
  else if (wrist_joint != n - 1)
    e << "the wrist joint (" << wrist_joint << ") must be the chain's last joint (" << n - 1 << ")";
  else if (wrist_joint < 3)
    e << "at least three joints must come before the wrist joint, got " << wrist_joint;
  else if (elbow_joint < 0 || elbow_joint >= wrist_joint)
    e << "elbow_joint must be in [0, " << wrist_joint << "), got " << elbow_joint;
  if (!e.str().empty()) return InvalidInput("Arm5Ik: chain '" + arm.tip_name() + "': " + e.str());
  for (int j = 0; j < n; ++j) {
    if (arm.chain_joint(j).type != robot::JointType::kHinge)
      return InvalidInput("Arm5Ik: joint '" + arm.joint_names()[j] + "' is not a hinge");
    if (!std::isfinite(arm.lower_limits()[j]) || !std::isfinite(arm.upper_limits()[j]))
      return InvalidInput("Arm5Ik: joint '" + arm.joint_names()[j] + "' has no limits");
  }
  Arm5Ik ik(arm, X_R_S, elbow_joint, wrist_joint);
  // The wrist's axis must lie along the lower arm wherever the arm is.
  Rng rng(7);
  std::vector<Eigen::VectorXd> probes = {arm.Clamp(Eigen::VectorXd::Zero(n)), arm.MidRange(),
                                         arm.lower_limits(), arm.upper_limits()};
  for (int k = 0; k < 8; ++k) {
    Eigen::VectorXd q(n);
    for (int j = 0; j < n; ++j) q[j] = rng.Uniform(arm.lower_limits()[j], arm.upper_limits()[j]);
    probes.push_back(q);
  }
  for (const Eigen::VectorXd& q : probes) {
    std::vector<Pose> frames;
    arm.JointFrames(q, &frames);
    const Vec3 lower_arm = frames[wrist_joint].translation() - frames[elbow_joint].translation();
    if (lower_arm.norm() < 1e-6)
      return InvalidInput("Arm5Ik: the anchors of joints '" + arm.joint_names()[elbow_joint] +
                          "' and '" + arm.joint_names()[wrist_joint] +
                          "' coincide: no lower-arm direction");
    const Vec3 axis = frames[wrist_joint].linear() * arm.chain_joint(wrist_joint).axis;
    if (axis.cross(lower_arm.normalized()).norm() > 1e-6)
      return InvalidInput("Arm5Ik: the axis of the wrist joint '" + arm.joint_names()[wrist_joint] +
                          "' is not along the lower arm (elbow '" + arm.joint_names()[elbow_joint] +
                          "' to wrist anchor)");
  }
  // Reach: the anchors and the tip are rigidly spaced along the chain.
  std::vector<Pose> frames;
  const Eigen::VectorXd q0 = arm.Clamp(Eigen::VectorXd::Zero(n));
  arm.JointFrames(q0, &frames);
  const Pose X_R_T = arm.ForwardKinematics(q0);
  double reach = (X_R_T.translation() - frames[n - 1].translation()).norm();
  for (int j = 1; j < n; ++j)
    reach += (frames[j].translation() - frames[j - 1].translation()).norm();
  ik.reach_m_ = reach;
  ik.wrist_axis_T_ = (X_R_T.linear().transpose() * frames[wrist_joint].linear() *
                      arm.chain_joint(wrist_joint).axis)
                         .normalized();
  return ik;
}

Result<Arm5Ik> Arm5Ik::ForMap(const robot::ArmKinematics& arm, const ReachabilityMap& map) {
  if (Status s = CheckReachabilityMapFor(map, arm, "Arm5Ik: the reachability map"); !s.ok())
    return s;
  return Create(arm, map.X_R_S, map.options.elbow_joint, map.options.wrist_joint);
}

Arm5HandState Arm5Ik::Forward(const Eigen::VectorXd& q) const {
  std::vector<Pose> frames;
  arm_.JointFrames(q, &frames);
  const Pose X_S_T = X_S_R_ * arm_.ForwardKinematics(q);
  Arm5HandState h;
  h.p_S = X_S_T.translation();
  h.R_S_T = X_S_T.linear();
  h.elbow_S = X_S_R_ * frames[elbow_].translation();
  h.wrist_S = X_S_R_ * frames[wrist_].translation();
  h.d_S = (h.wrist_S - h.elbow_S).normalized();
  h.wrist_axis_S =
      (X_S_R_.linear() * frames[wrist_].linear() * arm_.chain_joint(wrist_).axis).normalized();
  return h;
}

Result<double> Arm5Ik::WristAngle(const Eigen::VectorXd& q, const WristRule& rule,
                                  double* error_rad) const {
  if (Status s = rule.Check(); !s.ok()) return s;
  const double lo = arm_.lower_limits()[wrist_], hi = arm_.upper_limits()[wrist_];
  if (error_rad) *error_rad = 0;
  if (rule.kind == WristRuleKind::kFixedAngle) {
    if (rule.angle_rad < lo - 1e-12 || rule.angle_rad > hi + 1e-12) {
      char b[160];
      std::snprintf(b, sizeof b,
                    "wrist rule: angle %.4f rad is outside joint '%s''s limits [%.4f, %.4f]",
                    rule.angle_rad, arm_.joint_names()[wrist_].c_str(), lo, hi);
      return InvalidInput(b);
    }
    return std::clamp(rule.angle_rad, lo, hi);
  }
  const Vec3 h_T = rule.hand_axis_T.normalized();
  if (h_T.cross(wrist_axis_T_).norm() < 1e-6)
    return InvalidInput("wrist rule: hand_axis_T " + Fmt(rule.hand_axis_T) +
                        " lies along the wrist joint's axis: turning the wrist does not move it");
  const Arm5HandState s = Forward(q);
  const Vec3& u = s.wrist_axis_S;
  const Vec3 h = s.R_S_T * h_T;
  const Vec3 t = rule.toward_S.normalized();
  const Vec3 h_perp = h - u.dot(h) * u;
  const Vec3 t_perp = t - u.dot(t) * u;
  const double qw = std::clamp(q[wrist_], lo, hi);
  if (t_perp.norm() < 1e-9) return qw;  // along the lower arm: every angle is as good
  const double theta = std::atan2(u.dot(h_perp.cross(t_perp)), h_perp.dot(t_perp));
  const double best = qw + theta;
  // The in-limit equivalent of `best` nearest the current angle, else the
  // limit nearest to it around the circle.
  double chosen = std::numeric_limits<double>::quiet_NaN();
  for (int k = -2; k <= 2; ++k) {
    const double c = best + 2 * M_PI * k;
    if (c >= lo && c <= hi && (std::isnan(chosen) || std::fabs(c - qw) < std::fabs(chosen - qw)))
      chosen = c;
  }
  if (std::isnan(chosen)) {
    const double d_lo = std::fabs(WrapAngle(lo - best)), d_hi = std::fabs(WrapAngle(hi - best));
    chosen = d_lo <= d_hi ? lo : hi;
    if (error_rad) *error_rad = std::min(d_lo, d_hi);
  }
  return chosen;
}

Arm5Ik::Attempt Arm5Ik::Run(const Arm5Target& target, Eigen::VectorXd q,
                            const Arm5IkOptions& o) const {
  const int m = wrist_;
  const bool bounded = std::isfinite(o.max_direction_motion_rad);
  const Eigen::VectorXd q_seed = q.head(m);
  const Vec3 d_target = target.d_S.normalized();
  const Mat3 R_S_R = X_S_R_.linear();
  Attempt a;
  std::vector<Pose> frames;
  Pose X_R_T;
  robot::Jacobian6X J;
  Eigen::MatrixXd J1(3, m), J2(3, m), N1;
  double last_step = std::numeric_limits<double>::infinity();
  for (int it = 0;; ++it) {
    // The wrist from the rule at the current first joints (validated by Solve).
    q[wrist_] = WristAngle(q, target.wrist, &a.wrist_error_rad).value();
    arm_.JointFrames(q, &frames);
    arm_.ForwardKinematicsAndJacobian(q, &X_R_T, &J);
    const Vec3 p_S = X_S_R_ * X_R_T.translation();
    const Vec3 lower_arm_R = frames[wrist_].translation() - frames[elbow_].translation();
    const double len = lower_arm_R.norm();
    const Vec3 d_S = R_S_R * lower_arm_R / len;
    const Vec3 e1 = target.p_S - p_S;
    const Vec3 e2 = d_target - d_S;
    a.q = q;
    a.position_error_m = e1.norm();
    a.direction_error_rad = AngleBetween(d_target, d_S);
    a.iterations = it;
    if (it >= o.max_iterations) break;
    if (a.position_error_m <= o.position_tolerance_m && last_step <= o.step_tolerance_rad) break;
    // Path mode: a palm held off its target by the limits settles too.
    if (bounded && last_step <= o.step_tolerance_rad) break;
    // Jacobians of the palm and of the unit lower-arm direction over the
    // first m joints, in S. An anchor moves with the joints before it only.
    const Mat3 P = (Mat3::Identity() - d_S * d_S.transpose()) / len;
    for (int k = 0; k < m; ++k) {
      J1.col(k) = R_S_R * J.block<3, 1>(0, k);
      const Vec3 a_k = frames[k].linear() * arm_.chain_joint(k).axis;
      const Vec3 o_k = frames[k].translation();
      const Vec3 dw = a_k.cross(frames[wrist_].translation() - o_k);
      const Vec3 de =
          k < elbow_ ? Vec3(a_k.cross(frames[elbow_].translation() - o_k)) : Vec3::Zero();
      J2.col(k) = P * (R_S_R * (dw - de));
    }
    // Prioritized damped step; joints at a limit the step pushes further are frozen.
    std::vector<bool> frozen(m, false);
    Eigen::VectorXd dq(m);
    for (int pass = 0; pass <= m; ++pass) {
      Eigen::MatrixXd A1 = J1, A2 = J2;
      for (int k = 0; k < m; ++k)
        if (frozen[k]) A1.col(k).setZero(), A2.col(k).setZero();
      const Eigen::VectorXd d1 = DampedStep(A1, e1, o.position_damping, &N1);
      const Eigen::VectorXd r2 = e2 - A2 * d1;
      Eigen::VectorXd dq2 = N1 * DampedStep(A2 * N1, r2, o.direction_damping, nullptr);
      if (bounded) {
        // Path mode: the null-space displacement from the seed after this
        // step, projected into the ball of max_direction_motion_rad (both
        // parts lie in the current null space, so the palm task is untouched).
        const Eigen::VectorXd v = N1 * (q.head(m) + d1 - q_seed);
        const double r = (v + dq2).norm();
        if (r > o.max_direction_motion_rad) dq2 = (v + dq2) * (o.max_direction_motion_rad / r) - v;
      }
      dq = d1 + dq2;
      bool changed = false;
      for (int k = 0; k < m; ++k) {
        if (frozen[k]) {
          dq[k] = 0;
          continue;
        }
        const double lo = arm_.lower_limits()[k], hi = arm_.upper_limits()[k];
        if ((q[k] <= lo + 1e-12 && dq[k] < 0) || (q[k] >= hi - 1e-12 && dq[k] > 0)) {
          frozen[k] = true;
          changed = true;
        }
      }
      if (!changed) break;
    }
    const double biggest = dq.cwiseAbs().maxCoeff();
    if (biggest > o.max_step_rad) dq *= o.max_step_rad / biggest;
    Eigen::VectorXd q_new = q;
    q_new.head(m) += dq;
    q_new = arm_.Clamp(q_new);
    last_step = (q_new - q).head(m).cwiseAbs().maxCoeff();
    q = q_new;
  }
  return a;
}

Result<Arm5IkSolution> Arm5Ik::Solve(const Arm5Target& target, const Eigen::VectorXd& q_seed,
                                     const Arm5IkOptions& options) const {
  const int n = arm_.num_joints();
  if (q_seed.size() != n)
    throw UsageError("Arm5Ik::Solve: q_seed has " + std::to_string(q_seed.size()) +
                     " entries, the chain has " + std::to_string(n) + " joints");
  if (Status s = options.Check(); !s.ok()) return s;
  if (!Finite(target.p_S))
    return InvalidInput("Arm5Ik: the palm target is not finite: " + Fmt(target.p_S));
  if (!Finite(target.d_S) || !(target.d_S.norm() > 1e-12))
    return InvalidInput("Arm5Ik: the lower-arm direction must be finite and non-zero, got " +
                        Fmt(target.d_S));
  if (!q_seed.allFinite()) return InvalidInput("Arm5Ik: the seed is not finite");
  const Eigen::VectorXd seed = arm_.Clamp(q_seed);
  if (Result<double> w = WristAngle(seed, target.wrist); !w.ok())
    return InvalidInput("Arm5Ik: " + w.status().message());

  const double dist = target.p_S.norm();
  char where[200];
  std::snprintf(where, sizeof where,
                "palm target %s m in S (%.4f m from the shoulder; the arm reaches at most %.4f m)",
                Fmt(target.p_S).c_str(), dist, reach_m_);
  if (dist > reach_m_ + options.max_position_error_m)
    return NoSolution(std::string("Arm5Ik: ") + where + ": beyond the arm's reach");

  auto accepted = [&](const Attempt& a) {
    return a.position_error_m <= options.max_position_error_m &&
           a.direction_error_rad <= options.max_direction_error_rad;
  };
  auto to_solution = [&](const Attempt& a, int iterations, int restarts) {
    Arm5IkSolution s;
    s.q = a.q;
    s.position_error_m = a.position_error_m;
    s.direction_error_rad = a.direction_error_rad;
    s.wrist_error_rad = a.wrist_error_rad;
    s.iterations = iterations;
    s.restarts_used = restarts;
    return s;
  };
  Attempt first = Run(target, seed, options);
  int iterations = first.iterations;
  if (accepted(first)) return to_solution(first, iterations, 0);

  // Restarts: mid-range, then seeded random configurations; the accepted
  // answer nearest the seed wins.
  Attempt best = first;  // by position residual, then direction
  auto better = [](const Attempt& a, const Attempt& b) {
    if (std::fabs(a.position_error_m - b.position_error_m) > 1e-9)
      return a.position_error_m < b.position_error_m;
    return a.direction_error_rad < b.direction_error_rad;
  };
  Rng rng(options.seed);
  bool found = false;
  Attempt chosen;
  double chosen_dist = std::numeric_limits<double>::infinity();
  for (int r = 0; r < options.restarts; ++r) {
    Eigen::VectorXd start = arm_.MidRange();
    if (r > 0)
      for (int j = 0; j < n; ++j)
        start[j] = rng.Uniform(arm_.lower_limits()[j], arm_.upper_limits()[j]);
    start[wrist_] = seed[wrist_];
    Attempt a = Run(target, start, options);
    iterations += a.iterations;
    if (better(a, best)) best = a;
    if (accepted(a)) {
      const double d = (a.q - seed).norm();
      if (d < chosen_dist) {
        chosen = a;
        chosen_dist = d;
        found = true;
      }
    }
  }
  if (found) return to_solution(chosen, iterations, options.restarts);

  char b[400];
  if (best.position_error_m > options.max_position_error_m) {
    std::snprintf(b, sizeof b,
                  "Arm5Ik: %s not reached: best palm residual %.4g mm (allowed %.3g mm), direction "
                  "%.2f deg off, after %d attempts",
                  where, best.position_error_m * 1e3, options.max_position_error_m * 1e3,
                  best.direction_error_rad * 180 / M_PI, options.restarts + 1);
  } else {
    std::snprintf(
        b, sizeof b,
        "Arm5Ik: lower-arm direction %s not reached at the %s: best %.2f deg off (allowed "
        "%.2f deg), after %d attempts",
        Fmt(target.d_S.normalized()).c_str(), where, best.direction_error_rad * 180 / M_PI,
        options.max_direction_error_rad * 180 / M_PI, options.restarts + 1);
  }
  return NoSolution(b);
}

}  // namespace autograsp::planning
