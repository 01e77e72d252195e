#include "autograsp/collision/fcl_reference.h"

#include <fcl/fcl.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "autograsp/common/check.h"

namespace autograsp::collision {

namespace {

std::shared_ptr<fcl::CollisionGeometryd> FclShape(const Shape& s) {
  switch (s.kind) {
    case ShapeKind::kBox:
      return std::make_shared<fcl::Boxd>(s.box_size_m.x(), s.box_size_m.y(), s.box_size_m.z());
    case ShapeKind::kCylinder:
      return std::make_shared<fcl::Cylinderd>(s.radius_m, s.length_m);
    case ShapeKind::kSphere:
      return std::make_shared<fcl::Sphered>(s.radius_m);
    case ShapeKind::kCapsule:
      return std::make_shared<fcl::Capsuled>(s.radius_m, s.length_m);
  }
  return nullptr;
}

fcl::Transform3d ToFcl(const Pose& X) {
  fcl::Transform3d T = fcl::Transform3d::Identity();
  T.linear() = X.linear();
  T.translation() = X.translation();
  return T;
}

}  // namespace

struct FclReference::Impl {
  const RobotCollisionModel* model = nullptr;
  struct RobotGeom {
    int link = 0;
    Pose X_LG;
    std::unique_ptr<fcl::CollisionObjectd> object;
  };
  // mutable: FCL objects carry their pose; a query moves them.
  mutable std::vector<RobotGeom> robot;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> obstacles;
  std::vector<uint8_t> root_ignores;
  std::vector<std::pair<int, int>> self_pairs;

  void Place(const Eigen::VectorXd& q) const {
    std::vector<Pose> X;
    model->LinkFrames(q, &X);
    for (RobotGeom& g : robot) {
      g.object->setTransform(ToFcl(X[g.link] * g.X_LG));
      g.object->computeAABB();
    }
  }

  /// Calls f(a, b) for every tested pair of FCL objects until it returns true.
  template <typename F>
  void ForEachPair(F f) const {
    for (const RobotGeom& g : robot) {
      for (size_t i = 0; i < obstacles.size(); ++i) {
        if (g.link == 0 && root_ignores[i]) continue;
        if (f(g.object.get(), obstacles[i].get())) return;
      }
    }
    for (const RobotGeom& g : robot) {
      for (const RobotGeom& h : robot) {
        if (std::find(self_pairs.begin(), self_pairs.end(), std::make_pair(g.link, h.link)) ==
            self_pairs.end())
          continue;
        if (f(g.object.get(), h.object.get())) return;
      }
    }
  }
};

FclReference::FclReference(const CollisionChecker& checker, double padding_m)
    : impl_(std::make_unique<Impl>()) {
  if (!(padding_m >= 0) || !std::isfinite(padding_m))
    throw UsageError("FclReference: padding_m must be finite and >= 0");
  impl_->model = &checker.model();
  for (const LinkGeom& g : checker.model().geoms()) {
    Impl::RobotGeom rg;
    rg.link = g.link;
    rg.X_LG = g.X_LG;
    Shape shape = g.shape;
    shape.radius_m += padding_m;
    shape.box_size_m += Vec3::Constant(2 * padding_m);
    if (shape.kind == ShapeKind::kCylinder) shape.length_m += 2 * padding_m;
    rg.object = std::make_unique<fcl::CollisionObjectd>(FclShape(shape));
    impl_->robot.push_back(std::move(rg));
  }
  const auto& names = checker.root_contacts();
  for (const Obstacle& o : checker.obstacles()) {
    auto obj = std::make_unique<fcl::CollisionObjectd>(FclShape(o.shape), ToFcl(o.X_BO));
    obj->computeAABB();
    impl_->obstacles.push_back(std::move(obj));
    impl_->root_ignores.push_back(std::find(names.begin(), names.end(), o.name) != names.end());
  }
  impl_->self_pairs = checker.model().self_pairs();
}

FclReference::FclReference(FclReference&&) noexcept = default;
FclReference::~FclReference() = default;

bool FclReference::InCollision(const Eigen::VectorXd& q) const {
  if (q.size() != impl_->model->dof())
    throw UsageError("FclReference::InCollision: q has the wrong size");
  impl_->Place(q);
  bool hit = false;
  const fcl::CollisionRequestd request;
  impl_->ForEachPair([&](const fcl::CollisionObjectd* a, const fcl::CollisionObjectd* b) {
    if (!a->getAABB().overlap(b->getAABB())) return false;
    fcl::CollisionResultd result;
    hit = fcl::collide(a, b, request, result) > 0;
    return hit;
  });
  return hit;
}

double FclReference::Distance(const Eigen::VectorXd& q) const {
  if (q.size() != impl_->model->dof())
    throw UsageError("FclReference::Distance: q has the wrong size");
  impl_->Place(q);
  double best = std::numeric_limits<double>::infinity();
  const fcl::CollisionRequestd crequest;
  fcl::DistanceRequestd request;
  impl_->ForEachPair([&](const fcl::CollisionObjectd* a, const fcl::CollisionObjectd* b) {
    fcl::CollisionResultd cresult;
    if (fcl::collide(a, b, crequest, cresult) > 0) {
      best = 0;
      return true;
    }
    fcl::DistanceResultd result;
    best = std::min(best, fcl::distance(a, b, request, result));
    return false;
  });
  return best;
}

}  // namespace autograsp::collision
