#include "autograsp/planning/configuration_checker.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace autograsp::planning {

Status ArmCheckOptions::Check() const {
  if (!(max_step_m > 0) || !std::isfinite(max_step_m))
    return InvalidInput("ArmCheckOptions: max_step_m must be finite and > 0 m");
  if (!(max_step_rad > 0) || !std::isfinite(max_step_rad))
    return InvalidInput("ArmCheckOptions: max_step_rad must be finite and > 0 rad");
  return Status::Ok();
}

Result<ArmConfigurationChecker> ArmConfigurationChecker::Create(
    const collision::CollisionChecker& checker, const ArmCheckOptions& options) {
  AG_RETURN_IF_ERROR(options.Check());
  const collision::RobotCollisionModel& model = checker.model();
  const robot::ArmKinematics& arm = model.arm();
  ArmConfigurationChecker c;
  c.checker_ = &checker;
  c.options_ = options;
  c.lower_ = arm.lower_limits();
  c.upper_ = arm.upper_limits();
  const int n = arm.num_joints();
  for (int j = 0; j < n; ++j) {
    if (!std::isfinite(c.lower_[j]) || !std::isfinite(c.upper_[j])) {
      return InvalidInput("ArmConfigurationChecker: joint '" + arm.joint_names()[j] +
                          "' has no limits; the planner samples within finite limits");
    }
  }
  // Reach of joint j: the distance from its origin to link l's origin is at
  // most the sum of the offsets between, plus the farthest sphere of link l.
  c.reach_m_.resize(n);
  for (int j = 0; j < n; ++j) {
    if (arm.chain_joint(j).type == robot::JointType::kSlide) {
      c.reach_m_[j] = 1;
      continue;
    }
    double best = 0, offsets = 0;
    for (int l = j + 1; l <= n; ++l) {  // link l rides on joint l - 1
      if (l - 1 > j) offsets += arm.chain_joint(l - 1).X_prev_J.translation().norm();
      for (const collision::Sphere& s : model.links()[l].spheres)
        best = std::max(best, offsets + s.center.norm() + s.radius_m);
    }
    c.reach_m_[j] = best;
  }
  return c;
}

bool ArmConfigurationChecker::WithinLimits(const Eigen::VectorXd& q) const {
  if (q.size() != dof() || !q.allFinite()) return false;
  for (int j = 0; j < dof(); ++j) {
    if (q[j] < lower_[j] || q[j] > upper_[j]) return false;
  }
  return true;
}

std::string ArmConfigurationChecker::LimitProblem(const Eigen::VectorXd& q) const {
  if (q.size() != dof()) return "the configuration has the wrong size";
  if (!q.allFinite()) return "the configuration is not finite";
  const auto& names = checker_->model().arm().joint_names();
  for (int j = 0; j < dof(); ++j) {
    if (q[j] < lower_[j] || q[j] > upper_[j]) {
      std::ostringstream os;
      os << "joint '" << names[j] << "' at " << q[j] << " rad is outside its limits [" << lower_[j]
         << ", " << upper_[j] << "]";
      return os.str();
    }
  }
  return "";
}

bool ArmConfigurationChecker::StateValid(const Eigen::VectorXd& q) const {
  ++states_checked_;
  if (!WithinLimits(q)) return false;
  uint8_t hit = 0;
  checker_->InCollisionBatch(q.data(), 1, &hit);
  return hit == 0;
}

int ArmConfigurationChecker::SegmentStates(const Eigen::VectorXd& a,
                                           const Eigen::VectorXd& b) const {
  const Eigen::VectorXd d = (b - a).cwiseAbs();
  const double by_m = d.dot(reach_m_) / options_.max_step_m;
  const double by_rad = d.maxCoeff() / options_.max_step_rad;
  const int intervals = std::max(1, static_cast<int>(std::ceil(std::max(by_m, by_rad))));
  return intervals - 1;
}

bool ArmConfigurationChecker::MotionValid(const Eigen::VectorXd& a,
                                          const Eigen::VectorXd& b) const {
  const int inner = SegmentStates(a, b);
  if (inner <= 0) return true;
  const int intervals = inner + 1;
  const int n = dof();
  constexpr int kBatch = 32;
  thread_local std::vector<double> q;
  uint8_t hit[kBatch];
  q.resize(static_cast<size_t>(kBatch) * n);
  int m = 0;
  auto flush = [&]() {
    states_checked_ += m;
    checker_->InCollisionBatch(q.data(), m, hit);
    for (int k = 0; k < m; ++k) {
      if (hit[k]) return false;
    }
    m = 0;
    return true;
  };
  const bool clear = ForEachSegmentState(intervals, [&](int i) {
    const double t = static_cast<double>(i) / intervals;
    for (int j = 0; j < n; ++j) q[m * n + j] = a[j] + t * (b[j] - a[j]);
    return ++m < kBatch || flush();
  });
  if (!clear) return false;
  if (m > 0 && !flush()) return false;
  return true;
}

std::string ArmConfigurationChecker::DescribeInvalid(const Eigen::VectorXd& q) const {
  const std::string limits = LimitProblem(q);
  if (!limits.empty()) return limits;
  uint8_t hit = 0;
  checker_->InCollisionBatch(q.data(), 1, &hit);
  if (!hit) return "";
  const std::string what = checker_->DescribeCollision(q);
  return what.empty() ? "in collision within float rounding of contact" : what;
}

FclConfigurationChecker::FclConfigurationChecker(ArmConfigurationChecker arm,
                                                 const collision::CollisionChecker& checker,
                                                 double padding_m)
    : arm_(std::move(arm)), fcl_(std::make_shared<collision::FclReference>(checker, padding_m)) {}

Result<FclConfigurationChecker> FclConfigurationChecker::Create(
    const collision::CollisionChecker& checker, const ArmCheckOptions& options, double padding_m) {
  Result<ArmConfigurationChecker> arm = ArmConfigurationChecker::Create(checker, options);
  if (!arm.ok()) return arm.status();
  if (!(padding_m >= 0) || !std::isfinite(padding_m))
    return InvalidInput("FclConfigurationChecker: padding_m must be finite and >= 0 m");
  return FclConfigurationChecker(std::move(*arm), checker, padding_m);
}

bool FclConfigurationChecker::StateValid(const Eigen::VectorXd& q) const {
  ++states_checked_;
  return arm_.WithinLimits(q) && !fcl_->InCollision(q);
}

bool FclConfigurationChecker::MotionValid(const Eigen::VectorXd& a,
                                          const Eigen::VectorXd& b) const {
  const int intervals = SegmentStates(a, b) + 1;
  Eigen::VectorXd q(a.size());
  return ForEachSegmentState(intervals, [&](int i) {
    q = a + (b - a) * (static_cast<double>(i) / intervals);
    ++states_checked_;
    return !fcl_->InCollision(q);
  });
}

std::string FclConfigurationChecker::DescribeInvalid(const Eigen::VectorXd& q) const {
  const std::string limits = arm_.LimitProblem(q);
  if (!limits.empty()) return limits;
  return fcl_->InCollision(q) ? "in collision (FCL)" : "";
}

Status CheckStartAndGoal(const ConfigurationChecker& checker, const Eigen::VectorXd& q_start,
                         const Eigen::VectorXd& q_goal, const std::string& planner) {
  for (const auto& [name, q] : {std::pair{"start", &q_start}, std::pair{"goal", &q_goal}}) {
    if (q->size() != checker.dof()) {
      return InvalidInput(planner + ": the " + name + " has " + std::to_string(q->size()) +
                          " joints, the checker " + std::to_string(checker.dof()));
    }
    if (!checker.StateValid(*q))
      return InvalidInput(planner + ": the " + name +
                          " is invalid: " + checker.DescribeInvalid(*q));
  }
  return Status::Ok();
}

}  // namespace autograsp::planning
