#include "autograsp/planning/problem_file.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace autograsp::planning {

namespace {

Status Error(const std::string& source, int line, const std::string& what) {
  return InvalidInput(source + ":" + std::to_string(line) + ": " + what);
}

/// Parses every remaining token of `in` as a finite number.
Status Numbers(std::istringstream& in, const std::string& source, int line,
               std::vector<double>* out) {
  out->clear();
  std::string tok;
  while (in >> tok) {
    char* end = nullptr;
    const double v = std::strtod(tok.c_str(), &end);
    if (end == tok.c_str() || *end != '\0')
      return Error(source, line, "'" + tok + "' is not a number");
    if (!std::isfinite(v)) return Error(source, line, "'" + tok + "' is not finite");
    out->push_back(v);
  }
  return Status::Ok();
}

Status FinishProblem(const PlanningProblem& p, int declared, const std::string& source) {
  if (p.start.size() == 0) return Error(source, p.line, "problem has no S (start) line");
  if (p.goal.size() == 0) return Error(source, p.line, "problem has no G (goal) line");
  if (static_cast<int>(p.obstacles.size()) != declared) {
    return Error(source, p.line,
                 "P declares " + std::to_string(declared) + " obstacles, " +
                     std::to_string(p.obstacles.size()) + " O lines follow");
  }
  return Status::Ok();
}

}  // namespace

Result<std::vector<PlanningProblem>> ParsePlanningProblems(const std::string& text,
                                                           const std::string& source, int dof) {
  std::vector<PlanningProblem> out;
  std::istringstream lines(text);
  std::string raw;
  int line = 0, declared = 0;
  bool open = false;
  while (std::getline(lines, raw)) {
    ++line;
    std::istringstream in(raw);
    std::string record;
    if (!(in >> record) || record[0] == '#') continue;
    if (record == "P") {
      if (open) AG_RETURN_IF_ERROR(FinishProblem(out.back(), declared, source));
      PlanningProblem p;
      p.line = line;
      std::string index, count, extra;
      if (!(in >> p.family >> index >> count) || (in >> extra))
        return Error(source, line, "P needs <family> <index> <n_obstacles>");
      char* end = nullptr;
      const long i = std::strtol(index.c_str(), &end, 10);
      if (*end != '\0' || i < 0)
        return Error(source, line, "P index '" + index + "' is not an integer >= 0");
      const long c = std::strtol(count.c_str(), &end, 10);
      if (*end != '\0' || c < 0 || c > 100000)
        return Error(source, line, "P obstacle count '" + count + "' is not an integer >= 0");
      p.index = static_cast<int>(i);
      declared = static_cast<int>(c);
      out.push_back(p);
      open = true;
      continue;
    }
    if (!open) return Error(source, line, "'" + record + "' record before any P line");
    PlanningProblem& p = out.back();
    if (record == "S" || record == "G") {
      std::vector<double> v;
      AG_RETURN_IF_ERROR(Numbers(in, source, line, &v));
      if (static_cast<int>(v.size()) != dof) {
        return Error(source, line,
                     record + " has " + std::to_string(v.size()) + " joint values, the arm " +
                         std::to_string(dof));
      }
      Eigen::VectorXd& q = record == "S" ? p.start : p.goal;
      if (q.size() != 0) return Error(source, line, "a second " + record + " line in one problem");
      q = Eigen::Map<Eigen::VectorXd>(v.data(), dof);
      continue;
    }
    if (record == "O") {
      std::string shape;
      if (!(in >> shape)) return Error(source, line, "O needs a shape (box, cylinder, sphere)");
      std::vector<double> v;
      AG_RETURN_IF_ERROR(Numbers(in, source, line, &v));
      const size_t want = shape == "box" ? 9 : shape == "cylinder" ? 8 : shape == "sphere" ? 7 : 0;
      if (want == 0)
        return Error(source, line, "unknown shape '" + shape + "' (box, cylinder, sphere)");
      if (v.size() != want) {
        return Error(source, line,
                     "O " + shape + " needs " + std::to_string(want) + " numbers, got " +
                         std::to_string(v.size()));
      }
      const Pose X = MakePose(RotZ(v[5]) * RotY(v[4]) * RotX(v[3]), Vec3(v[0], v[1], v[2]));
      const std::string name =
          p.family + "_" + std::to_string(p.index) + "_o" + std::to_string(p.obstacles.size());
      collision::Obstacle o = shape == "box" ? collision::MakeBox(name, X, Vec3(v[6], v[7], v[8]))
                              : shape == "cylinder"
                                  ? collision::MakeCylinder(name, X, v[6], v[7])
                                  : collision::MakeSphere(name, X.translation(), v[6]);
      if (shape == "sphere") o.X_BO = X;
      const Status s = o.Check();
      if (!s.ok()) return Error(source, line, s.message());
      p.obstacles.push_back(o);
      continue;
    }
    return Error(source, line, "unknown record '" + record + "' (P, S, G or O)");
  }
  if (open) AG_RETURN_IF_ERROR(FinishProblem(out.back(), declared, source));
  return out;
}

Result<std::vector<PlanningProblem>> LoadPlanningProblems(const std::string& path, int dof) {
  std::ifstream f(path);
  if (!f) return NotFound("planning problems '" + path + "' cannot be read");
  std::stringstream ss;
  ss << f.rdbuf();
  return ParsePlanningProblems(ss.str(), path, dof);
}

Result<std::string> FormatPlanningProblems(const std::vector<PlanningProblem>& problems) {
  std::ostringstream os;
  os << std::setprecision(17);
  for (const PlanningProblem& p : problems) {
    os << "P " << p.family << " " << p.index << " " << p.obstacles.size() << "\n";
    os << "S";
    for (int j = 0; j < p.start.size(); ++j) os << " " << p.start[j];
    os << "\nG";
    for (int j = 0; j < p.goal.size(); ++j) os << " " << p.goal[j];
    os << "\n";
    for (const collision::Obstacle& o : p.obstacles) {
      if (o.shape.kind == collision::ShapeKind::kCapsule) {
        return InvalidInput("FormatPlanningProblems: obstacle '" + o.name +
                            "' is a capsule; the problem format has boxes, cylinders and spheres");
      }
      const Vec3 t = o.X_BO.translation();
      // URDF rpy of R = Rz(yaw) Ry(pitch) Rx(roll).
      const Mat3 R = o.X_BO.linear();
      const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
      double roll, yaw;
      if (std::abs(std::cos(pitch)) > 1e-9) {
        roll = std::atan2(R(2, 1), R(2, 2));
        yaw = std::atan2(R(1, 0), R(0, 0));
      } else {  // gimbal lock: put it all in yaw
        roll = 0;
        yaw = std::atan2(-R(0, 1), R(1, 1));
      }
      switch (o.shape.kind) {
        case collision::ShapeKind::kBox:
          os << "O box";
          break;
        case collision::ShapeKind::kCylinder:
          os << "O cylinder";
          break;
        default:
          os << "O sphere";
      }
      os << " " << t.x() << " " << t.y() << " " << t.z() << " " << roll << " " << pitch << " "
         << yaw;
      switch (o.shape.kind) {
        case collision::ShapeKind::kBox:
          os << " " << o.shape.box_size_m.x() << " " << o.shape.box_size_m.y() << " "
             << o.shape.box_size_m.z();
          break;
        case collision::ShapeKind::kCylinder:
          os << " " << o.shape.length_m << " " << o.shape.radius_m;
          break;
        default:
          os << " " << o.shape.radius_m;
      }
      os << "\n";
    }
  }
  return os.str();
}

}  // namespace autograsp::planning
