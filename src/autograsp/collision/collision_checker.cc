#include "autograsp/collision/collision_checker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "autograsp/collision/packed_scene_internal.h"
#include "autograsp/common/check.h"

namespace autograsp::collision {

CollisionChecker::CollisionChecker(const RobotCollisionModel& model,
                                   std::vector<Obstacle> obstacles)
    : model_(model), obstacles_(std::move(obstacles)) {}
CollisionChecker::CollisionChecker(CollisionChecker&&) noexcept = default;
CollisionChecker& CollisionChecker::operator=(CollisionChecker&&) noexcept = default;
CollisionChecker::~CollisionChecker() = default;

Result<CollisionChecker> CollisionChecker::Create(const RobotCollisionModel& model,
                                                  std::vector<Obstacle> obstacles) {
  for (const Obstacle& o : obstacles) AG_RETURN_IF_ERROR(o.Check());
  CollisionChecker c(model, std::move(obstacles));
  const CollisionLink& root = model.links()[0];
  c.root_ignores_.assign(c.obstacles_.size(), 0);
  for (size_t i = 0; i < c.obstacles_.size(); ++i) {
    for (const Sphere& s : root.spheres) {
      if (SignedDistance(c.obstacles_[i], s.center) < s.radius_m) c.root_ignores_[i] = 1;
    }
    if (c.root_ignores_[i]) c.root_contacts_.push_back(c.obstacles_[i].name);
  }

  auto P = std::make_unique<PackedScene>();
  const robot::ArmKinematics& arm = model.arm();
  P->dof = arm.num_joints();
  for (int j = 0; j < P->dof; ++j) {
    const robot::ArmKinematics::ChainJoint& cj = arm.chain_joint(j);
    const Mat3 R = cj.X_prev_J.linear();
    for (int r = 0; r < 3; ++r) {
      for (int k = 0; k < 3; ++k) P->X_prev.push_back(static_cast<float>(R(r, k)));
    }
    for (int r = 0; r < 3; ++r)
      P->X_prev.push_back(static_cast<float>(cj.X_prev_J.translation()[r]));
    for (int r = 0; r < 3; ++r) P->axis.push_back(static_cast<float>(cj.axis[r]));
    P->ref.push_back(static_cast<float>(cj.ref));
    P->slide.push_back(cj.type == robot::JointType::kSlide ? 1 : 0);
  }
  const auto& links = model.links();
  P->sphere_begin.push_back(0);
  P->group_begin.push_back(0);
  for (const CollisionLink& L : links) {
    const int first = static_cast<int>(P->sx.size());
    for (const SphereGroup& g : L.groups) {
      P->group_sphere.push_back(first + g.begin);
      P->gx.push_back(static_cast<float>(g.bound.center.x()));
      P->gy.push_back(static_cast<float>(g.bound.center.y()));
      P->gz.push_back(static_cast<float>(g.bound.center.z()));
      P->gr.push_back(static_cast<float>(g.bound.radius_m + 1e-4));
    }
    P->group_begin.push_back(static_cast<int>(P->gx.size()));
    for (const Sphere& s : L.spheres) {
      P->sx.push_back(static_cast<float>(s.center.x()));
      P->sy.push_back(static_cast<float>(s.center.y()));
      P->sz.push_back(static_cast<float>(s.center.z()));
      P->sr.push_back(static_cast<float>(s.radius_m));
    }
    P->sphere_begin.push_back(static_cast<int>(P->sx.size()));
    P->bx.push_back(static_cast<float>(L.bound.center.x()));
    P->by.push_back(static_cast<float>(L.bound.center.y()));
    P->bz.push_back(static_cast<float>(L.bound.center.z()));
    // Rounded up so that float rounding never skips a link the reference tests.
    P->br.push_back(static_cast<float>(L.bound.radius_m + 1e-4));
  }
  P->group_sphere.push_back(static_cast<int>(P->sx.size()));
  static_assert(static_cast<int>(ShapeKind::kBox) == kPackedBox &&
                static_cast<int>(ShapeKind::kCylinder) == kPackedCylinder &&
                static_cast<int>(ShapeKind::kSphere) == kPackedSphere &&
                static_cast<int>(ShapeKind::kCapsule) == kPackedCapsule);
  for (const Obstacle& o : c.obstacles_) {
    PackedObstacle po;
    po.kind = static_cast<int>(o.shape.kind);
    const Mat3 R_OB = o.X_BO.linear().transpose();
    for (int r = 0; r < 3; ++r) {
      for (int k = 0; k < 3; ++k) po.R_OB[r * 3 + k] = static_cast<float>(R_OB(r, k));
      po.c_B[r] = static_cast<float>(o.X_BO.translation()[r]);
    }
    switch (o.shape.kind) {
      case ShapeKind::kBox:
        for (int r = 0; r < 3; ++r) po.half[r] = static_cast<float>(0.5 * o.shape.box_size_m[r]);
        break;
      case ShapeKind::kCylinder:
      case ShapeKind::kCapsule:
        po.half[0] = static_cast<float>(o.shape.radius_m);
        po.half[1] = static_cast<float>(0.5 * o.shape.length_m);
        break;
      case ShapeKind::kSphere:
        po.half[0] = static_cast<float>(o.shape.radius_m);
        break;
    }
    po.bound_m = static_cast<float>(o.shape.BoundingRadius() + 1e-4);
    P->obstacles.push_back(po);
  }
  P->partners.assign(links.size(), {});
  for (const auto& [a, b] : model.self_pairs()) P->partners[b].push_back(a);
  c.packed_ = std::move(P);
  c.avx2_ = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return c;
}

template <typename Visit>
void CollisionChecker::ForEachGap(const Eigen::VectorXd& q, Visit visit) const {
  std::vector<Pose> X;
  model_.LinkFrames(q, &X);
  const auto& links = model_.links();
  std::vector<std::vector<Sphere>> world(links.size());
  for (size_t k = 0; k < links.size(); ++k) {
    for (const Sphere& s : links[k].spheres)
      world[k].push_back(Sphere{X[k] * s.center, s.radius_m});
  }
  for (size_t k = 0; k < links.size(); ++k) {
    for (size_t i = 0; i < obstacles_.size(); ++i) {
      if (k == 0 && root_ignores_[i]) continue;
      for (const Sphere& s : world[k]) {
        const double gap = SignedDistance(obstacles_[i], s.center) - s.radius_m;
        if (visit(gap, [&] {
              return "link '" + links[k].name + "' meets obstacle '" + obstacles_[i].name + "'";
            }))
          return;
      }
    }
  }
  for (const auto& [a, b] : model_.self_pairs()) {
    for (const Sphere& s : world[a]) {
      for (const Sphere& u : world[b]) {
        const double gap = (s.center - u.center).norm() - s.radius_m - u.radius_m;
        if (visit(gap, [&] {
              return "link '" + links[a].name + "' meets link '" + links[b].name + "'";
            }))
          return;
      }
    }
  }
}

bool CollisionChecker::InCollision(const Eigen::VectorXd& q) const {
  if (q.size() != model_.dof()) {
    throw UsageError("CollisionChecker::InCollision: q has " + std::to_string(q.size()) +
                     " entries, the chain " + std::to_string(model_.dof()) + " joints");
  }
  if (!q.allFinite()) return true;
  bool hit = false;
  ForEachGap(q, [&](double gap, auto) { return hit = gap < 0; });
  return hit;
}

double CollisionChecker::Clearance(const Eigen::VectorXd& q) const {
  if (!q.allFinite()) return -std::numeric_limits<double>::infinity();
  double best = std::numeric_limits<double>::infinity();
  ForEachGap(q, [&](double gap, auto) {
    best = std::min(best, gap);
    return false;
  });
  return best;
}

std::string CollisionChecker::DescribeCollision(const Eigen::VectorXd& q) const {
  if (!q.allFinite()) return "the configuration is not finite";
  std::string what;
  ForEachGap(q, [&](double gap, auto describe) {
    if (gap >= 0) return false;
    what = describe();
    return true;
  });
  return what;
}

void CollisionChecker::InCollisionBatch(const double* q, int n, uint8_t* out, Kernel kernel) const {
  if (n <= 0) return;
  if (kernel == Kernel::kAvx2 && !avx2_)
    throw UsageError("CollisionChecker::InCollisionBatch: this CPU has no AVX2 and FMA");
  if (kernel == Kernel::kAvx2 || (kernel == Kernel::kAuto && avx2_)) {
    BatchKernelAvx2(*packed_, q, n, out);
  } else {
    BatchKernelBaseline(*packed_, q, n, out);
  }
}

const char* CollisionChecker::batch_kernel() const { return avx2_ ? "avx2" : "baseline"; }

}  // namespace autograsp::collision
