#pragma once
/// CollisionChecker: is the arm at configuration q in collision with the
/// environment's obstacles or with itself? Two implementations of one test:
/// - InCollision / Clearance: the scalar reference, in double, one q at a time;
/// - InCollisionBatch: many q at once, in float, one configuration per SIMD
///   lane (eight with AVX2 + FMA when the CPU has them, else four with the
///   x86-64 baseline), forward kinematics included, each link's bounding sphere
///   tested before its spheres, stopping once every lane is in collision.
/// Both answer from the same sphere model (RobotCollisionModel); they agree
/// except for configurations within float rounding (about 1e-5 m) of contact.
///
/// A robot sphere collides with an obstacle when its centre is closer than its
/// radius to the obstacle (the obstacle's exact signed distance, shapes.h); two
/// robot spheres of a self pair when their centres are closer than the sum of
/// their radii. Obstacles that already meet the root link (the robot's own
/// stand or table, frame B fixed) are left out of the root link's test and
/// listed by root_contacts(); they are still tested against every moving link.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "autograsp/collision/robot_collision_model.h"
#include "autograsp/collision/shapes.h"

namespace autograsp::collision {

struct PackedScene;

/// The checker (see the file comment). Movable, not copyable.
class CollisionChecker {
 public:
  /// kInvalidInput naming the obstacle for a bad one (Obstacle::Check).
  static Result<CollisionChecker> Create(const RobotCollisionModel& model,
                                         std::vector<Obstacle> obstacles);
  CollisionChecker(CollisionChecker&&) noexcept;
  CollisionChecker& operator=(CollisionChecker&&) noexcept;
  ~CollisionChecker();

  const RobotCollisionModel& model() const { return model_; }
  const std::vector<Obstacle>& obstacles() const { return obstacles_; }
  /// Names of the obstacles that meet the root link (left out of its test).
  const std::vector<std::string>& root_contacts() const { return root_contacts_; }

  /// The reference: true when a sphere meets an obstacle or a self pair meets.
  /// q of the wrong size throws UsageError; a non-finite q is in collision.
  bool InCollision(const Eigen::VectorXd& q) const;
  /// Smallest gap over every tested sphere pair (sphere-obstacle and self), m;
  /// negative when in collision (the deepest overlap).
  double Clearance(const Eigen::VectorXd& q) const;
  /// What the reference finds first, e.g. "link 'link5' meets obstacle
  /// 'shelf'" or "link 'link2' meets link 'hand'"; empty when free.
  std::string DescribeCollision(const Eigen::VectorXd& q) const;

  /// Which compilation of the batch kernel runs.
  enum class Kernel { kAuto, kAvx2, kBaseline };
  /// out[i] = 1 when configuration i is in collision, else 0. `q` holds n
  /// configurations of dof() joints one after another (row-major n x dof), rad.
  /// Non-finite entries count as in collision. kAuto picks AVX2 when the CPU
  /// has it; asking for kAvx2 on a CPU without it throws UsageError.
  void InCollisionBatch(const double* q, int n, uint8_t* out, Kernel kernel = Kernel::kAuto) const;
  /// "avx2" or "baseline": the kernel kAuto runs.
  const char* batch_kernel() const;

 private:
  CollisionChecker(const RobotCollisionModel& model, std::vector<Obstacle> obstacles);
  /// Visits every tested pair at q; `visit(gap, what)` returns true to stop.
  template <typename Visit>
  void ForEachGap(const Eigen::VectorXd& q, Visit visit) const;

  RobotCollisionModel model_;
  std::vector<Obstacle> obstacles_;
  std::vector<uint8_t> root_ignores_;  ///< per obstacle: left out of link 0's test
  std::vector<std::string> root_contacts_;
  std::unique_ptr<PackedScene> packed_;
  bool avx2_ = false;
};

}  // namespace autograsp::collision
