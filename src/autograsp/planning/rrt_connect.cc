#include "autograsp/planning/rrt_connect.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "autograsp/common/rng.h"

namespace autograsp::planning {

Status RrtConnectOptions::Check() const {
  if (!(range_rad > 0) || !std::isfinite(range_rad))
    return InvalidInput("RrtConnectOptions: range_rad must be finite and > 0 rad");
  if (!(time_budget_s > 0) || !std::isfinite(time_budget_s))
    return InvalidInput("RrtConnectOptions: time_budget_s must be finite and > 0 s");
  if (max_nodes < 2) return InvalidInput("RrtConnectOptions: max_nodes must be >= 2");
  if (shortcut_attempts < 0)
    return InvalidInput("RrtConnectOptions: shortcut_attempts must be >= 0");
  if (!(shortcut_min_gain >= 0 && shortcut_min_gain < 1))
    return InvalidInput("RrtConnectOptions: shortcut_min_gain must be in [0, 1)");
  return Status::Ok();
}

double PathLength(const std::vector<Eigen::VectorXd>& w) {
  double L = 0;
  for (size_t i = 1; i < w.size(); ++i) L += (w[i] - w[i - 1]).norm();
  return L;
}

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

/// One tree: nodes stored contiguously (dof doubles each) with parent links;
/// nearest neighbour by a linear scan, which for the few thousand nodes of a
/// typical plan is faster than maintaining a tree index.
struct Tree {
  int dof = 0;
  std::vector<double> q;
  std::vector<int> parent;
  int size() const { return static_cast<int>(parent.size()); }
  Eigen::Map<const Eigen::VectorXd> at(int i) const {
    return {&q[static_cast<size_t>(i) * dof], dof};
  }
  int Add(const Eigen::VectorXd& x, int p) {
    q.insert(q.end(), x.data(), x.data() + dof);
    parent.push_back(p);
    return size() - 1;
  }
  int Nearest(const Eigen::VectorXd& x) const {
    int best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (int i = 0; i < size(); ++i) {
      const double* p = &q[static_cast<size_t>(i) * dof];
      double d = 0;
      for (int j = 0; j < dof && d < best_d; ++j) d += (p[j] - x[j]) * (p[j] - x[j]);
      if (d < best_d) {
        best_d = d;
        best = i;
      }
    }
    return best;
  }
  /// Root to node i.
  std::vector<Eigen::VectorXd> PathTo(int i) const {
    std::vector<Eigen::VectorXd> out;
    for (; i >= 0; i = parent[i]) out.push_back(at(i));
    std::reverse(out.begin(), out.end());
    return out;
  }
};

enum class Extend { kTrapped, kAdvanced, kReached };

/// Steps the tree toward x by at most range; the new node's index in *added.
Extend ExtendToward(const ConfigurationChecker& checker, Tree* tree, const Eigen::VectorXd& x,
                    double range, int* added) {
  const int near = tree->Nearest(x);
  const Eigen::VectorXd from = tree->at(near);
  const Eigen::VectorXd d = x - from;
  const double dist = d.norm();
  const bool reach = dist <= range;
  const Eigen::VectorXd to = reach ? x : Eigen::VectorXd(from + d * (range / dist));
  // MotionValid checks a segment's inside only: the new node itself too.
  if (!checker.StateValid(to)) return Extend::kTrapped;
  if (!checker.MotionValid(from, to)) return Extend::kTrapped;
  *added = tree->Add(to, near);
  return reach ? Extend::kReached : Extend::kAdvanced;
}

}  // namespace

int ShortcutPath(const ConfigurationChecker& checker, std::vector<Eigen::VectorXd>* w, int attempts,
                 uint64_t seed, double min_gain) {
  int taken = 0;
  // Greedy: from each waypoint, jump to the farthest one it sees directly.
  for (size_t i = 0; i + 2 < w->size(); ++i) {
    for (size_t j = w->size() - 1; j >= i + 2; --j) {
      if (checker.MotionValid((*w)[i], (*w)[j])) {
        w->erase(w->begin() + i + 1, w->begin() + j);
        ++taken;
        break;
      }
    }
  }
  // Random partial shortcuts: a point inside one segment to a point inside a
  // later one, kept when the direct segment is valid and shorter.
  Rng rng(seed);
  for (int a = 0; a < attempts && w->size() > 2; ++a) {
    const int segments = static_cast<int>(w->size()) - 1;
    int s0 = rng.UniformInt(0, segments - 1), s1 = rng.UniformInt(0, segments - 1);
    if (s0 > s1) std::swap(s0, s1);
    if (s0 == s1) continue;
    const double t0 = rng.Uniform(), t1 = rng.Uniform();
    const Eigen::VectorXd p0 = (*w)[s0] + t0 * ((*w)[s0 + 1] - (*w)[s0]);
    const Eigen::VectorXd p1 = (*w)[s1] + t1 * ((*w)[s1 + 1] - (*w)[s1]);
    double along =
        (1 - t0) * ((*w)[s0 + 1] - (*w)[s0]).norm() + t1 * ((*w)[s1 + 1] - (*w)[s1]).norm();
    for (int k = s0 + 1; k < s1; ++k) along += ((*w)[k + 1] - (*w)[k]).norm();
    // Worth a check only if it saves min_gain of the path's length.
    if ((p1 - p0).norm() >= along - min_gain * PathLength(*w)) continue;
    // Points inside checked segments need not be valid themselves at the
    // checker's padding: check them as new waypoints.
    if (!checker.StateValid(p0) || !checker.StateValid(p1) || !checker.MotionValid(p0, p1))
      continue;
    std::vector<Eigen::VectorXd> out(w->begin(), w->begin() + s0 + 1);
    out.push_back(p0);
    out.push_back(p1);
    out.insert(out.end(), w->begin() + s1 + 1, w->end());
    *w = std::move(out);
    ++taken;
  }
  return taken;
}

Result<JointPlan> PlanRrtConnect(const ConfigurationChecker& checker,
                                 const Eigen::VectorXd& q_start, const Eigen::VectorXd& q_goal,
                                 const RrtConnectOptions& options) {
  AG_RETURN_IF_ERROR(options.Check());
  const int n = checker.dof();
  AG_RETURN_IF_ERROR(CheckStartAndGoal(checker, q_start, q_goal, "PlanRrtConnect"));
  const Clock::time_point t0 = Clock::now();
  JointPlan plan;
  Rng rng(options.seed);
  Tree trees[2];
  trees[0].dof = trees[1].dof = n;
  trees[0].Add(q_start, -1);
  trees[1].Add(q_goal, -1);
  std::vector<Eigen::VectorXd> path;
  if (checker.MotionValid(q_start, q_goal)) {
    path = {q_start, q_goal};
  } else {
    Eigen::VectorXd sample(n);
    int a = 0;  // the tree that extends toward the sample
    for (int step = 0;; ++step) {
      if (trees[0].size() + trees[1].size() >= options.max_nodes ||
          ((step & 15) == 0 && Seconds(t0, Clock::now()) > options.time_budget_s)) {
        std::ostringstream os;
        os << "PlanRrtConnect: no path within " << options.time_budget_s << " s and "
           << options.max_nodes << " nodes (" << trees[0].size() << " + " << trees[1].size()
           << " nodes grown, " << checker.states_checked() << " states checked)";
        return Status(StatusCode::kTimeout, os.str());
      }
      for (int j = 0; j < n; ++j) sample[j] = rng.Uniform(checker.lower()[j], checker.upper()[j]);
      int added = -1;
      if (ExtendToward(checker, &trees[a], sample, options.range_rad, &added) == Extend::kTrapped) {
        a = 1 - a;
        continue;
      }
      const Eigen::VectorXd target = trees[a].at(added);
      Tree& other = trees[1 - a];
      int last = -1;
      Extend e = Extend::kAdvanced;
      while (e == Extend::kAdvanced)
        e = ExtendToward(checker, &other, target, options.range_rad, &last);
      if (e == Extend::kReached) {
        std::vector<Eigen::VectorXd> from_a = trees[a].PathTo(added);
        std::vector<Eigen::VectorXd> from_other = other.PathTo(last);
        // from_other ends at `target` too: drop that duplicate.
        from_other.pop_back();
        std::reverse(from_other.begin(), from_other.end());
        path = from_a;
        path.insert(path.end(), from_other.begin(), from_other.end());
        if (a == 1) std::reverse(path.begin(), path.end());
        break;
      }
      a = 1 - a;
    }
  }
  const Clock::time_point t1 = Clock::now();
  plan.search_s = Seconds(t0, t1);
  plan.nodes = trees[0].size() + trees[1].size();
  plan.waypoints_before_shortcut = static_cast<int>(path.size());
  ShortcutPath(checker, &path, options.shortcut_attempts, options.seed + 1,
               options.shortcut_min_gain);
  plan.shortcut_s = Seconds(t1, Clock::now());
  plan.length_rad = PathLength(path);
  plan.waypoints = std::move(path);
  return plan;
}

}  // namespace autograsp::planning
