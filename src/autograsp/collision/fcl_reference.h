#pragma once
/// FclReference: the same collision question as CollisionChecker, answered
/// by FCL (the Flexible Collision Library) on the robot's exact primitives
/// (its capsules, boxes, cylinders and spheres, not their sphere covers).
/// It is the reference the sphere model is tested against and the baseline
/// it is benchmarked against; the stack does not use it to plan. The same
/// pairs are tested: every link's geoms against every obstacle (the root link
/// not against the checker's root_contacts()), and the geoms of the model's
/// self pairs against each other. FCL's headers stay in fcl_reference.cc.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "autograsp/collision/collision_checker.h"

namespace autograsp::collision {

class FclReference {
 public:
  /// Built from a checker's model, obstacles and root contacts. `padding_m`
  /// (>= 0) grows every robot primitive: radii by it, box sides by twice it
  /// (a box grown so contains the primitive's Minkowski sum with a ball).
  explicit FclReference(const CollisionChecker& checker, double padding_m = 0);
  FclReference(FclReference&&) noexcept;
  ~FclReference();

  /// True when FCL finds any tested pair in contact (each pair's bounding
  /// boxes compared first). q of the wrong size throws UsageError.
  bool InCollision(const Eigen::VectorXd& q) const;
  /// Smallest distance FCL finds over the tested pairs, m (0 when in contact).
  double Distance(const Eigen::VectorXd& q) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace autograsp::collision
