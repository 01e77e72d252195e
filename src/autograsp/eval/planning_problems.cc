#include "autograsp/eval/planning_problems.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "autograsp/collision/collision_checker.h"
#include "autograsp/common/rng.h"
#include "autograsp/planning/configuration_checker.h"
#include "autograsp/robot/inverse_kinematics.h"

namespace autograsp::eval {

using collision::MakeBox;
using collision::MakeCylinder;
using collision::Obstacle;

const std::vector<std::string>& PlanningProblemFamilies() {
  static const std::vector<std::string> f = {"table_pick",
                                             "table_under_pick",
                                             "bookshelf_small",
                                             "bookshelf_tall",
                                             "bookshelf_thin",
                                             "box",
                                             "cage"};
  return f;
}

Status PlanningProblemOptions::Check() const {
  if (per_family < 1) return InvalidInput("plan-problems: per_family must be >= 1");
  if (max_draws < 1) return InvalidInput("plan-problems: max_draws must be >= 1");
  if (!(standoff_m >= 0) || !std::isfinite(standoff_m))
    return InvalidInput("plan-problems: standoff_m must be finite and >= 0 m");
  if (!(clearance_m >= 0) || !std::isfinite(clearance_m))
    return InvalidInput("plan-problems: clearance_m must be finite and >= 0 m");
  for (const std::string& f : families) {
    const auto& all = PlanningProblemFamilies();
    if (std::find(all.begin(), all.end(), f) == all.end()) {
      std::string list;
      for (const std::string& a : all) list += (list.empty() ? "" : ", ") + a;
      return InvalidInput("plan-problems: unknown family '" + f + "' (families: " + list + ")");
    }
  }
  return Status::Ok();
}

namespace {

/// One drawn scene: its obstacles and the tool poses to reach (pre-grasps of
/// its target object), best first.
struct Scene {
  std::vector<Obstacle> obstacles;
  std::vector<Pose> targets;
};

/// A tool pose approaching along unit `a` (G z), fingers closing horizontally (G y).
Pose Approach(const Vec3& p, const Vec3& a) {
  const Vec3 z = a.normalized();
  Vec3 y = Vec3::UnitZ().cross(z);
  if (y.norm() < 1e-6) y = Vec3::UnitY();  // from above: any horizontal closing axis
  y.normalize();
  Mat3 R;
  R.col(0) = y.cross(z);
  R.col(1) = y;
  R.col(2) = z;
  return MakePose(R, p);
}

Pose TopApproach(const Vec3& p, double yaw) {
  Mat3 R;
  R.col(2) = Vec3(0, 0, -1);
  R.col(1) = Vec3(-std::sin(yaw), std::cos(yaw), 0);
  R.col(0) = R.col(1).cross(R.col(2));
  return MakePose(R, p);
}

Obstacle Board(const std::string& name, const Vec3& c, const Vec3& size, double yaw) {
  return MakeBox(name, MakePose(RotZ(yaw), c), size);
}

std::string Name(const char* what, int i) { return std::string(what) + std::to_string(i); }

/// Objects on a surface at height z0 within a rectangle (frame F at yaw about
/// `origin`): cylinders and boxes not closer than `gap` to each other.
/// Returns the objects' centres and half heights.
struct Item {
  Vec3 center;
  double radius, half_height;
};

std::vector<Item> DrawItems(Rng* rng, int count, const Vec3& origin, double yaw, double x_lo,
                            double x_hi, double y_lo, double y_hi, double z0, double max_height,
                            std::vector<Obstacle>* out) {
  std::vector<Item> items;
  for (int tries = 0; static_cast<int>(items.size()) < count && tries < 200; ++tries) {
    const double r = rng->Uniform(0.02, 0.04);
    const double h = rng->Uniform(0.08, std::max(0.09, max_height));
    const Vec3 local(rng->Uniform(x_lo + r, x_hi - r), rng->Uniform(y_lo + r, y_hi - r), 0);
    const Vec3 c = origin + RotZ(yaw) * local + Vec3(0, 0, z0 + 0.5 * h);
    bool clear = true;
    for (const Item& it : items) {
      clear =
          clear && std::hypot(c.x() - it.center.x(), c.y() - it.center.y()) > r + it.radius + 0.05;
    }
    if (!clear) continue;
    items.push_back({c, r, 0.5 * h});
    const std::string name = Name("item", static_cast<int>(out->size()));
    if (rng->Uniform() < 0.5) {
      out->push_back(MakeCylinder(name, Translation(c), h, r));
    } else {
      out->push_back(
          MakeBox(name, MakePose(RotZ(rng->Uniform(0, M_PI)), c), Vec3(1.6 * r, 1.6 * r, h)));
    }
  }
  return items;
}

/// Horizontal pre-grasps of `it` from directions around `toward` (unit,
/// horizontal, pointing from the robot to the item).
void SideTargets(const Item& it, const Vec3& toward, double standoff, Rng* rng,
                 std::vector<Pose>* targets) {
  for (int k = 0; k < 4; ++k) {
    const double turn = k == 0 ? 0 : rng->Uniform(-0.6, 0.6);
    const Vec3 a = RotZ(turn) * toward;
    targets->push_back(Approach(it.center - a * (it.radius + standoff), a));
  }
}

Vec3 Toward(const Vec3& p) { return Vec3(p.x(), p.y(), 0).normalized(); }

void Table(std::vector<Obstacle>* out) {
  out->push_back(MakeBox("table", Translation(Vec3(0.55, 0, -0.02)), Vec3(1.1, 1.6, 0.04)));
}

Scene DrawScene(const std::string& family, double standoff, Rng* rng) {
  Scene s;
  if (family == "table_pick" || family == "table_under_pick") {
    Table(&s.obstacles);
    const bool under = family == "table_under_pick";
    const double ceiling = under ? rng->Uniform(0.30, 0.40) : 1e9;
    const std::vector<Item> items =
        DrawItems(rng, rng->UniformInt(4, 8), Vec3::Zero(), 0, 0.35, 0.75, -0.45, 0.45, 0.0,
                  under ? ceiling - 0.12 : 0.2, &s.obstacles);
    if (under) {
      // A board over the items on two legs at its far corners.
      s.obstacles.push_back(
          MakeBox("board", Translation(Vec3(0.6, 0, ceiling + 0.01)), Vec3(0.5, 1.0, 0.02)));
      for (int side : {-1, 1})
        s.obstacles.push_back(MakeBox(Name("leg", side + 1),
                                      Translation(Vec3(0.83, side * 0.48, 0.5 * ceiling)),
                                      Vec3(0.04, 0.04, ceiling)));
    }
    if (items.empty()) return s;
    const Item& target = items[rng->UniformInt(0, static_cast<int>(items.size()) - 1)];
    SideTargets(target, Toward(target.center), standoff, rng, &s.targets);
    return s;
  }
  if (family.rfind("bookshelf", 0) == 0) {
    const bool tall = family == "bookshelf_tall", thin = family == "bookshelf_thin";
    const double yaw = rng->Uniform(-0.4, 0.4);
    const Vec3 front =
        RotZ(yaw) * Vec3(rng->Uniform(0.55, 0.7), 0, 0) + Vec3(0, rng->Uniform(-0.15, 0.15), 0);
    const double depth = thin ? 0.2 : 0.3, width = rng->Uniform(0.6, 0.9);
    const int levels = tall ? 4 : 2;
    const double spacing = thin ? rng->Uniform(0.2, 0.24) : rng->Uniform(0.26, 0.32);
    const double board = thin ? 0.01 : 0.02;
    const double height = levels * spacing + 0.1;
    Table(&s.obstacles);
    const Mat3 R = RotZ(yaw);
    auto at = [&](double x, double y, double z) -> Vec3 {
      return front + R * Vec3(x, y, 0) + Vec3(0, 0, z);
    };
    s.obstacles.push_back(
        Board("back", at(depth, 0, 0.5 * height), Vec3(0.02, width, height), yaw));
    for (int side : {-1, 1})
      s.obstacles.push_back(Board(Name("side", side + 1),
                                  at(0.5 * depth, side * 0.5 * width, 0.5 * height),
                                  Vec3(depth, 0.02, height), yaw));
    std::vector<Item> items;
    for (int l = 0; l < levels; ++l) {
      const double z = 0.1 + l * spacing;
      s.obstacles.push_back(Board(Name("shelf", l), at(0.5 * depth, 0, z - 0.5 * board),
                                  Vec3(depth, width, board), yaw));
      std::vector<Item> on =
          DrawItems(rng, rng->UniformInt(1, 3), front, yaw, 0.04, depth - 0.03, -0.5 * width + 0.03,
                    0.5 * width - 0.03, z, spacing - 0.1, &s.obstacles);
      items.insert(items.end(), on.begin(), on.end());
    }
    s.obstacles.push_back(Board("top", at(0.5 * depth, 0, height), Vec3(depth, width, board), yaw));
    if (items.empty()) return s;
    const Item& target = items[rng->UniformInt(0, static_cast<int>(items.size()) - 1)];
    SideTargets(target, R * Vec3::UnitX(), standoff, rng, &s.targets);
    return s;
  }
  if (family == "box") {
    Table(&s.obstacles);
    const Vec3 c(rng->Uniform(0.4, 0.6), rng->Uniform(-0.3, 0.3), 0);
    const double yaw = rng->Uniform(0, M_PI / 2), side = rng->Uniform(0.28, 0.36),
                 wall = rng->Uniform(0.12, 0.2);
    const Mat3 R = RotZ(yaw);
    for (int k = 0; k < 4; ++k) {
      const Vec3 n = R * (RotZ(k * M_PI / 2) * Vec3::UnitX());
      const Vec3 size = k % 2 == 0 ? Vec3(0.015, side, wall) : Vec3(side, 0.015, wall);
      s.obstacles.push_back(MakeBox(
          Name("wall", k), MakePose(R, c + n * (0.5 * side) + Vec3(0, 0, 0.5 * wall)), size));
    }
    std::vector<Item> items =
        DrawItems(rng, rng->UniformInt(1, 3), c - R * Vec3(0.5 * side, 0.5 * side, 0), yaw, 0.03,
                  side - 0.03, 0.03, side - 0.03, 0.0, wall - 0.02, &s.obstacles);
    if (items.empty()) return s;
    const Item& t = items[rng->UniformInt(0, static_cast<int>(items.size()) - 1)];
    for (int k = 0; k < 4; ++k)
      s.targets.push_back(
          TopApproach(t.center + Vec3(0, 0, t.half_height + standoff), rng->Uniform(-M_PI, M_PI)));
    return s;
  }
  // cage: vertical bars around the target with an opening toward the robot, a lid above.
  Table(&s.obstacles);
  std::vector<Item> items =
      DrawItems(rng, 1, Vec3::Zero(), 0, 0.4, 0.65, -0.3, 0.3, 0.0, 0.18, &s.obstacles);
  if (items.empty()) return s;
  const Item& t = items[0];
  const double ring = rng->Uniform(0.15, 0.2), height = rng->Uniform(0.3, 0.4);
  const Vec3 base(t.center.x(), t.center.y(), 0);
  const double facing = std::atan2(-t.center.y(), -t.center.x());  // toward the robot
  const int bars = rng->UniformInt(7, 10);
  for (int k = 0; k < bars; ++k) {
    const double a = facing + 2 * M_PI * (k + 0.5) / bars;
    if (std::abs(WrapAngle(a - facing)) < 0.45) continue;  // the opening
    s.obstacles.push_back(
        MakeCylinder(Name("bar", k),
                     Translation(base + Vec3(ring * std::cos(a), ring * std::sin(a), 0.5 * height)),
                     height, 0.01));
  }
  s.obstacles.push_back(
      MakeCylinder("lid", Translation(base + Vec3(0, 0, height + 0.01)), 0.02, ring + 0.02));
  SideTargets(t, Toward(t.center), standoff, rng, &s.targets);
  return s;
}

}  // namespace

Result<std::vector<planning::PlanningProblem>> GeneratePlanningProblems(
    const robot::RobotPackage& package, const PlanningProblemOptions& options,
    const std::function<void(int, int)>& progress) {
  AG_RETURN_IF_ERROR(options.Check());
  collision::CollisionModelOptions padded;
  padded.padding_m = options.clearance_m;
  Result<collision::RobotCollisionModel> model =
      collision::ManipulatorCollisionModel(package, padded);
  if (!model.ok()) return model.status();
  const robot::ArmKinematics& arm = model->arm();
  const int dof = arm.num_joints();
  Eigen::VectorXd start(dof);
  if (!options.start.empty()) {
    if (static_cast<int>(options.start.size()) != dof)
      return InvalidInput("plan-problems: the start has " + std::to_string(options.start.size()) +
                          " joints, the arm " + std::to_string(dof));
    for (int j = 0; j < dof; ++j) start[j] = options.start[j];
  } else if (dof == 7) {
    start << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4;
  } else {
    return InvalidInput("plan-problems: give a start for a " + std::to_string(dof) + "-joint arm");
  }
  const std::vector<std::string> families =
      options.families.empty() ? PlanningProblemFamilies() : options.families;
  std::vector<planning::PlanningProblem> out;
  const int total = static_cast<int>(families.size()) * options.per_family;
  for (size_t f = 0; f < families.size(); ++f) {
    for (int i = 0; i < options.per_family; ++i) {
      Rng rng(options.seed * 1000003ULL + f * 10007ULL + static_cast<uint64_t>(i));
      bool done = false;
      for (int draw = 0; draw < options.max_draws && !done; ++draw) {
        Scene scene = DrawScene(families[f], options.standoff_m, &rng);
        if (scene.targets.empty()) continue;
        auto checker = collision::CollisionChecker::Create(*model, scene.obstacles);
        if (!checker.ok()) return checker.status();
        auto valid = planning::ArmConfigurationChecker::Create(*checker);
        if (!valid.ok()) return valid.status();
        if (!valid->StateValid(start)) continue;
        for (const Pose& target : scene.targets) {
          robot::IkOptions ik;
          ik.seed = rng.NextSeed();
          ik.restarts = 10;
          auto q = robot::SolveIk(arm, target, robot::RandomConfiguration(arm, &rng), ik);
          if (!q.ok() || !valid->StateValid(q->q)) continue;
          planning::PlanningProblem p;
          p.family = families[f];
          p.index = i;
          p.start = start;
          p.goal = q->q;
          p.obstacles = scene.obstacles;
          out.push_back(std::move(p));
          done = true;
          break;
        }
      }
      if (!done) {
        return Status(StatusCode::kNoSolution,
                      "plan-problems: " + families[f] + " problem " + std::to_string(i) + ": " +
                          std::to_string(options.max_draws) + " scenes gave no valid goal");
      }
      if (progress) progress(static_cast<int>(out.size()), total);
    }
  }
  return out;
}

}  // namespace autograsp::eval
