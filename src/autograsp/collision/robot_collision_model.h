#pragma once
/// RobotCollisionModel: a manipulator chain's links as sphere sets, built from
/// the robot model's geoms (MJCF <geom> or URDF <collision>) by covering each
/// with spheres (sphere_cover.h) and checking the cover by sampling, with the
/// list of link pairs tested for self-collision. docs/collision.md describes it.
///
/// Links: link 0 is everything fixed to the chain's root (frame B), link k
/// everything fixed to chain joint k-1's moving frame J (ArmKinematics'
/// joint frames), k = 1..n. Geoms that take part in no contact (MJCF
/// contype = conaffinity = 0, e.g. a camera mast) are left out. Bodies behind
/// a joint outside the chain (a gripper's fingers) sit at that joint's ref,
/// except that a box on a body whose own slide joint is the one outside the
/// chain is covered over the joint's whole range (the finger anywhere from
/// closed to open), when sweep_finger_slides is set.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "autograsp/collision/shapes.h"
#include "autograsp/collision/sphere_cover.h"
#include "autograsp/common/status.h"
#include "autograsp/robot/arm_kinematics.h"
#include "autograsp/robot/robot_model.h"
#include "autograsp/robot/robot_package.h"

namespace autograsp::collision {

/// Options of RobotCollisionModel::Create.
struct CollisionModelOptions {
  CoverOptions cover;
  /// Added to every robot sphere's radius, m, >= 0: a safety margin.
  double padding_m = 0;
  /// Self-collision: link pairs at least this many chain joints apart are
  /// tested, >= 1 (2: a link is never tested against its neighbours).
  int min_link_separation = 2;
  /// Body-name pairs (either order) whose links are never tested against each
  /// other: links that touch by design. A link pair is skipped if any of its
  /// body pairs is listed.
  std::vector<std::pair<std::string, std::string>> allowed_body_pairs;
  /// Cover a finger box over its slide joint's range (see the file comment).
  bool sweep_finger_slides = true;
  /// Points sampled per geom to verify that its spheres cover it, > 0.
  int verify_samples = 4000;
  Status Check() const;
};

/// One geom of the model as placed on its link: what FCL is given as the
/// reference, and what the spheres cover.
struct LinkGeom {
  std::string name;              ///< the geom's name (may be empty)
  int link = 0;                  ///< link index
  Shape shape;                   ///< its shape (a swept finger's box is the swept box)
  Pose X_LG = Pose::Identity();  ///< geom frame in the link frame
  int source_line = 0;           ///< the model file's line
};

/// The spheres of one geom within its link: spheres [begin, end) of the
/// link, and a sphere containing them all (link frame). Checkers test a
/// group's bound before its spheres.
struct SphereGroup {
  int begin = 0, end = 0;
  Sphere bound;
};

/// One link: the spheres fixed to one frame.
struct CollisionLink {
  std::string name;                 ///< its first body's name (link 0: the root body)
  std::vector<std::string> bodies;  ///< every body whose geoms it carries
  std::vector<Sphere> spheres;      ///< in the link frame, padding included
  std::vector<SphereGroup> groups;  ///< one per geom, covering `spheres` in order
  Sphere bound;                     ///< a sphere containing all of them, link frame
};

/// The model (see the file comment). A value type; copies the chain.
class RobotCollisionModel {
 public:
  /// kInvalidInput for bad options, an unsupported geom (mesh, ellipsoid,
  /// plane) on a link that collides, or a cover that fails its check (names
  /// the file and line of the geom).
  static Result<RobotCollisionModel> Create(const robot::RobotModel& model,
                                            const robot::ArmKinematics& arm,
                                            const CollisionModelOptions& options = {});

  const robot::ArmKinematics& arm() const { return arm_; }
  int dof() const { return arm_.num_joints(); }
  /// Links, 0 = root, k = chain joint k-1.
  const std::vector<CollisionLink>& links() const { return links_; }
  const std::vector<LinkGeom>& geoms() const { return geoms_; }
  /// Link index pairs (a < b) tested against each other.
  const std::vector<std::pair<int, int>>& self_pairs() const { return self_pairs_; }
  int num_spheres() const;
  /// Largest distance a geom's spheres reach beyond it (padding excluded), m.
  double max_overshoot_m() const { return max_overshoot_m_; }
  const CollisionModelOptions& options() const { return options_; }

  /// A copy carrying `shape` (a grasped item) fixed to the tool frame G at
  /// X_G_O (the item's frame O in G): its spheres join the last link's, so
  /// they move with the hand and are tested against every obstacle and the
  /// links the last link is tested against (never the hand's own link or
  /// its neighbour). kInvalidInput for a bad shape or a non-rigid pose.
  Result<RobotCollisionModel> Attach(const std::string& name, const Shape& shape,
                                     const Pose& X_G_O) const;

  /// Pose of every link frame in B at q (link 0: identity). q of the wrong
  /// size throws UsageError.
  void LinkFrames(const Eigen::VectorXd& q, std::vector<Pose>* X_B_link) const;

 private:
  robot::ArmKinematics arm_;
  CollisionModelOptions options_;
  std::vector<CollisionLink> links_;
  std::vector<LinkGeom> geoms_;
  /// Covers a geom, checks the cover and adds it to its link; `what` names it in errors.
  Status AddGeom(const LinkGeom& geom, uint64_t seed, const std::string& what);

  /// self_pairs_ from the links and options_ (links at least
  /// min_link_separation apart, both with spheres, no allowed body pair).
  void ComputeSelfPairs();

  std::vector<std::pair<int, int>> self_pairs_;
  double max_overshoot_m_ = 0;
};

/// The model of a package's manipulator chain (its base to the tool frame),
/// with the package's collision.allowed_pairs added to `options`' own.
Result<RobotCollisionModel> ManipulatorCollisionModel(const robot::RobotPackage& package,
                                                      CollisionModelOptions options = {});

}  // namespace autograsp::collision
