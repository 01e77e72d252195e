#pragma once
/// What a joint-space planner asks of the world: the joint limits, whether a
/// configuration is valid, and whether the straight joint-space segment
/// between two valid configurations is. ArmConfigurationChecker answers for an
/// arm among obstacles through the collision module's batch checker; tests
/// answer for simple worlds with known passages.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "autograsp/collision/collision_checker.h"
#include "autograsp/collision/fcl_reference.h"
#include "autograsp/common/status.h"

namespace autograsp::planning {

/// The planner's view of the world (see the file comment).
class ConfigurationChecker {
 public:
  virtual ~ConfigurationChecker() = default;
  virtual int dof() const = 0;
  /// Joint limits, rad (finite).
  virtual const Eigen::VectorXd& lower() const = 0;
  virtual const Eigen::VectorXd& upper() const = 0;
  /// Within the limits and free of collision.
  virtual bool StateValid(const Eigen::VectorXd& q) const = 0;
  /// Every state inside the segment a -> b is valid, at the checker's
  /// resolution. The ends are not checked: callers check them with StateValid.
  virtual bool MotionValid(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const = 0;
  /// Why q is invalid ("joint 3 at 3.1 rad is beyond its limit 2.9", a
  /// collision's pair), or empty when it is valid.
  virtual std::string DescribeInvalid(const Eigen::VectorXd& q) const = 0;
  /// Interior states the segment a -> b is checked at (endpoints excluded).
  virtual int SegmentStates(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const = 0;
  /// Configurations checked so far (every state of every segment counts).
  int64_t states_checked() const { return states_checked_; }

 protected:
  mutable int64_t states_checked_ = 0;
};

/// Options of ArmConfigurationChecker.
struct ArmCheckOptions {
  /// Segment resolution: no point of the robot's spheres moves more than this
  /// between two checked states, m, > 0 (a bound from each joint's reach).
  double max_step_m = 0.005;
  /// And no joint moves more than this, rad, > 0.
  double max_step_rad = 0.05;
  Status Check() const;
};

/// Joint limits and the collision checker's sphere model (docs/collision.md).
/// Segments are checked at states in bisection order (midpoint first), in
/// batches, so that a blocked segment is usually found within the first batch.
class ArmConfigurationChecker : public ConfigurationChecker {
 public:
  /// The checker must outlive this object. Unlimited joints are an error
  /// (kInvalidInput): the sampler needs finite bounds.
  static Result<ArmConfigurationChecker> Create(const collision::CollisionChecker& checker,
                                                const ArmCheckOptions& options = {});
  int dof() const override { return static_cast<int>(lower_.size()); }
  const Eigen::VectorXd& lower() const override { return lower_; }
  const Eigen::VectorXd& upper() const override { return upper_; }
  bool StateValid(const Eigen::VectorXd& q) const override;
  bool MotionValid(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const override;
  std::string DescribeInvalid(const Eigen::VectorXd& q) const override;
  int SegmentStates(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const override;
  /// q has dof() finite entries within the joint limits.
  bool WithinLimits(const Eigen::VectorXd& q) const;
  /// Why q fails WithinLimits (naming the joint), or empty.
  std::string LimitProblem(const Eigen::VectorXd& q) const;
  /// Reach bound of joint j: no robot sphere point is farther than this from
  /// its axis, m (1 for a slide joint: its motion moves points 1 m per m).
  const Eigen::VectorXd& reach_m() const { return reach_m_; }

 private:
  const collision::CollisionChecker* checker_ = nullptr;
  ArmCheckOptions options_;
  Eigen::VectorXd lower_, upper_, reach_m_;
};

/// The same limits, resolution and order as an ArmConfigurationChecker, each
/// state checked by FCL on the exact primitives (collision/fcl_reference.h),
/// one at a time: the baseline the sphere model's checker is measured against.
class FclConfigurationChecker : public ConfigurationChecker {
 public:
  /// `checker` (its model, obstacles and root contacts) must outlive this
  /// object; `padding_m` grows the robot's primitives (FclReference).
  static Result<FclConfigurationChecker> Create(const collision::CollisionChecker& checker,
                                                const ArmCheckOptions& options = {},
                                                double padding_m = 0);
  int dof() const override { return arm_.dof(); }
  const Eigen::VectorXd& lower() const override { return arm_.lower(); }
  const Eigen::VectorXd& upper() const override { return arm_.upper(); }
  bool StateValid(const Eigen::VectorXd& q) const override;
  bool MotionValid(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const override;
  std::string DescribeInvalid(const Eigen::VectorXd& q) const override;
  int SegmentStates(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const override {
    return arm_.SegmentStates(a, b);
  }

 private:
  FclConfigurationChecker(ArmConfigurationChecker arm, const collision::CollisionChecker& checker,
                          double padding_m);
  ArmConfigurationChecker arm_;  // limits and segment resolution
  std::shared_ptr<collision::FclReference> fcl_;
};

/// A planner's first step: the start and goal have checker.dof() joints and
/// are valid. kInvalidInput "<planner>: the start is invalid: <why>" otherwise.
Status CheckStartAndGoal(const ConfigurationChecker& checker, const Eigen::VectorXd& q_start,
                         const Eigen::VectorXd& q_goal, const std::string& planner);

/// The order in which MotionValid checks a segment's interior states:
/// `intervals` - 1 indices, coarse to fine (odd multiples of the largest
/// power-of-two stride first, then of half of it, down to 1). Calls
/// visit(i) for each until it returns false; returns whether all passed.
template <typename Visit>
bool ForEachSegmentState(int intervals, Visit visit) {
  int top = 1;
  while (top * 2 < intervals) top *= 2;
  for (int stride = top; stride >= 1; stride /= 2) {
    for (int i = stride; i < intervals; i += 2 * stride) {
      if (!visit(i)) return false;
    }
  }
  return true;
}

}  // namespace autograsp::planning
