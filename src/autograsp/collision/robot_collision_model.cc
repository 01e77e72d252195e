#include "autograsp/collision/robot_collision_model.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

namespace autograsp::collision {

using robot::ArmKinematics;
using robot::GeomType;
using robot::RobotModel;

Status CollisionModelOptions::Check() const {
  AG_RETURN_IF_ERROR(cover.Check());
  if (!(padding_m >= 0) || !std::isfinite(padding_m))
    return InvalidInput("CollisionModelOptions: padding_m must be finite and >= 0 m");
  if (min_link_separation < 1)
    return InvalidInput("CollisionModelOptions: min_link_separation must be >= 1");
  if (verify_samples < 1) return InvalidInput("CollisionModelOptions: verify_samples must be >= 1");
  return Status::Ok();
}

namespace {

Shape ShapeOf(const robot::Geom& g) {
  Shape s;
  switch (g.type) {
    case GeomType::kBox:
      s.kind = ShapeKind::kBox;
      s.box_size_m = g.box_size_m;
      break;
    case GeomType::kCylinder:
      s.kind = ShapeKind::kCylinder;
      break;
    case GeomType::kSphere:
      s.kind = ShapeKind::kSphere;
      break;
    case GeomType::kCapsule:
      s.kind = ShapeKind::kCapsule;
      break;
  }
  s.radius_m = g.radius_m;
  s.length_m = g.length_m;
  return s;
}

/// The smallest-ish sphere containing `spheres`: centred on the middle of
/// their centres' bounding box.
Sphere Bound(const std::vector<Sphere>& spheres) {
  if (spheres.empty()) return Sphere{};
  Vec3 lo = spheres[0].center, hi = lo;
  for (const Sphere& s : spheres) {
    lo = lo.cwiseMin(s.center);
    hi = hi.cwiseMax(s.center);
  }
  Sphere b{0.5 * (lo + hi), 0};
  for (const Sphere& s : spheres)
    b.radius_m = std::max(b.radius_m, (s.center - b.center).norm() + s.radius_m);
  return b;
}

}  // namespace

Result<RobotCollisionModel> RobotCollisionModel::Create(const RobotModel& model,
                                                        const ArmKinematics& arm,
                                                        const CollisionModelOptions& options) {
  AG_RETURN_IF_ERROR(options.Check());
  RobotCollisionModel m;
  m.arm_ = arm;
  m.options_ = options;
  const int n = arm.num_joints();
  m.links_.resize(n + 1);
  const auto& placements = arm.body_placements();
  if (static_cast<int>(placements.size()) != model.num_bodies()) {
    return InvalidInput("RobotCollisionModel(" + model.source_path() +
                        "): the chain was built from another model");
  }
  std::vector<int> link_of_body(model.num_bodies(), -1);
  for (int b = 0; b < model.num_bodies(); ++b) {
    if (!placements[b].below_root) continue;
    link_of_body[b] = placements[b].joint + 1;
    CollisionLink& L = m.links_[link_of_body[b]];
    if (L.name.empty()) L.name = model.body(b).name;
    L.bodies.push_back(model.body(b).name);
  }
  for (const robot::UnsupportedGeom& u : model.unsupported_geoms()) {
    if (u.collides && u.body >= 0 && link_of_body[u.body] >= 0) {
      return InvalidInput(u.description +
                          ": the collision model covers boxes, cylinders, spheres and capsules "
                          "only (give the link primitive collision geometry)");
    }
  }
  for (int gi = 0; gi < model.num_geoms(); ++gi) {
    const robot::Geom& g = model.geom(gi);
    if (!g.collides || g.body < 0 || link_of_body[g.body] < 0) continue;
    const ArmKinematics::BodyPlacement& p = placements[g.body];
    LinkGeom lg;
    lg.name = g.name;
    lg.link = link_of_body[g.body];
    lg.shape = ShapeOf(g);
    lg.source_line = g.source_line;
    lg.X_LG = p.X_JF * g.X_BG;
    // A finger box on its own slide joint: the box swept over the joint's range.
    const robot::Body& body = model.body(g.body);
    const bool own_slide = !p.locked_by.empty() && !body.joints.empty() &&
                           placements[body.parent].locked_by.empty() &&
                           model.joint(body.joints[0]).type == robot::JointType::kSlide &&
                           model.joint(body.joints[0]).limited;
    if (own_slide && options.sweep_finger_slides && g.type == GeomType::kBox) {
      const robot::Joint& j = model.joint(body.joints[0]);
      const Vec3 axis_G = g.X_BG.linear().transpose() * j.axis_B;
      int aligned = -1;
      for (int i = 0; i < 3; ++i) {
        if (std::abs(std::abs(axis_G[i]) - 1) < 1e-9) aligned = i;
      }
      if (aligned < 0) {
        return InvalidInput(model.source_path() + ":" + std::to_string(g.source_line) + ": geom '" +
                            g.name +
                            "': a finger box must have its slide axis along one of its own axes "
                            "to be swept (or set sweep_finger_slides = false)");
      }
      const double lo = j.lower - j.ref, hi = j.upper - j.ref;
      lg.shape.box_size_m[aligned] += hi - lo;
      lg.X_LG = p.X_JF * Translation(j.axis_B * 0.5 * (lo + hi)) * g.X_BG;
    }
    AG_RETURN_IF_ERROR(m.AddGeom(
        lg, 17 + gi,
        model.source_path() + ":" + std::to_string(g.source_line) + ": geom '" + g.name + "'"));
  }

  for (const auto& [a, b] : options.allowed_body_pairs) {
    for (const std::string& name : {a, b}) {
      if (model.FindBody(name) < 0)
        return InvalidInput("CollisionModelOptions: allowed_body_pairs names an unknown body '" +
                            name + "'");
    }
  }
  m.ComputeSelfPairs();
  return m;
}

void RobotCollisionModel::ComputeSelfPairs() {
  std::set<std::pair<std::string, std::string>> allowed;
  for (const auto& [a, b] : options_.allowed_body_pairs) {
    allowed.insert({a, b});
    allowed.insert({b, a});
  }
  self_pairs_.clear();
  const int n = dof();
  for (int a = 0; a <= n; ++a) {
    for (int b = a + options_.min_link_separation; b <= n; ++b) {
      if (links_[a].spheres.empty() || links_[b].spheres.empty()) continue;
      bool skip = false;
      for (const std::string& x : links_[a].bodies) {
        for (const std::string& y : links_[b].bodies) skip = skip || allowed.count({x, y}) > 0;
      }
      if (!skip) self_pairs_.push_back({a, b});
    }
  }
}

Status RobotCollisionModel::AddGeom(const LinkGeom& lg, uint64_t seed, const std::string& what) {
  std::vector<Sphere> cover = CoverShape(lg.shape, options_.cover);
  const double uncovered = UncoveredDistance(lg.shape, cover, options_.verify_samples, seed);
  if (uncovered > 1e-9) {
    std::ostringstream os;
    os << what << ": its sphere cover leaves a point " << uncovered << " m outside";
    return InvalidInput(os.str());
  }
  max_overshoot_m_ = std::max(max_overshoot_m_, CoverOvershoot(lg.shape, cover, 64, seed + 12));
  CollisionLink& L = links_[lg.link];
  SphereGroup group;
  group.begin = static_cast<int>(L.spheres.size());
  for (Sphere s : cover) {
    s.center = lg.X_LG * s.center;
    s.radius_m += options_.padding_m;
    L.spheres.push_back(s);
  }
  group.end = static_cast<int>(L.spheres.size());
  group.bound = Bound(std::vector<Sphere>(L.spheres.begin() + group.begin, L.spheres.end()));
  L.groups.push_back(group);
  L.bound = Bound(L.spheres);
  geoms_.push_back(lg);
  return Status::Ok();
}

Result<RobotCollisionModel> RobotCollisionModel::Attach(const std::string& name, const Shape& shape,
                                                        const Pose& X_G_O) const {
  // The item's checks are an obstacle's: a valid shape at a finite rigid pose.
  const Status s = Obstacle{name, shape, X_G_O}.Check();
  if (!s.ok()) return InvalidInput("RobotCollisionModel::Attach: " + s.message());
  RobotCollisionModel m = *this;
  // The tool frame on the last link: X_J_G = X_B_J(q)^-1 X_B_G(q) at any q.
  const Eigen::VectorXd q = arm_.MidRange();
  std::vector<Pose> frames;
  arm_.JointFrames(q, &frames);
  const Pose X_J_G = frames.back().inverse() * arm_.ForwardKinematics(q);
  LinkGeom lg;
  lg.name = name;
  lg.link = dof();
  lg.shape = shape;
  lg.X_LG = X_J_G * X_G_O;
  AG_RETURN_IF_ERROR(m.AddGeom(lg, 91, "attached '" + name + "'"));
  m.ComputeSelfPairs();  // the last link may have had no spheres (and no pairs) before
  return m;
}

int RobotCollisionModel::num_spheres() const {
  int count = 0;
  for (const CollisionLink& L : links_) count += static_cast<int>(L.spheres.size());
  return count;
}

void RobotCollisionModel::LinkFrames(const Eigen::VectorXd& q, std::vector<Pose>* X) const {
  std::vector<Pose> joints;
  arm_.JointFrames(q, &joints);
  X->resize(joints.size() + 1);
  (*X)[0] = Pose::Identity();
  for (size_t k = 0; k < joints.size(); ++k) (*X)[k + 1] = joints[k];
}

Result<RobotCollisionModel> ManipulatorCollisionModel(const robot::RobotPackage& package,
                                                      CollisionModelOptions options) {
  const robot::RobotDescription& d = package.description;
  const robot::ChainDescription& chain = d.manipulator_chain();
  Result<ArmKinematics> arm = ArmKinematics::Create(package.model, chain.base, d.tool_frame);
  if (!arm.ok()) return arm.status();
  for (const auto& pair : d.collision_allowed_pairs) options.allowed_body_pairs.push_back(pair);
  return RobotCollisionModel::Create(package.model, *arm, options);
}

}  // namespace autograsp::collision
