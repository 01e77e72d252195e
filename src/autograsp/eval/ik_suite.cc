#include "autograsp/eval/ik_suite.h"

#include <chrono>

#include "autograsp/common/rng.h"
#include "autograsp/robot/arm_kinematics.h"

namespace autograsp::eval {

Status IkEvalOptions::Check() const {
  if (samples < 1) return InvalidInput("eval ik: samples must be >= 1");
  AG_RETURN_IF_ERROR(redundancy_options.Check());
  return ik.Check();
}

Result<SuiteReport> RunIkEval(const robot::RobotPackage& package, const IkEvalOptions& options,
                              const std::function<void(int, int)>& progress) {
  AG_RETURN_IF_ERROR(options.Check());
  const robot::RobotDescription& d = package.description;
  const robot::ChainDescription& chain = d.manipulator_chain();
  Result<robot::ArmKinematics> arm =
      robot::ArmKinematics::Create(package.model, chain.base, d.tool_frame);
  if (!arm.ok()) return arm.status();
  SuiteReport report;
  report.suite = options.redundancy ? "ik-redundancy" : "ik";
  report.seed = options.seed;
  report.metric_units = {{"position_error_mm", "mm"}, {"rotation_error_mrad", "mrad"},
                         {"iterations", "count"},     {"restarts", "count"},
                         {"sqp", "fraction"},         {"samples_solved", "count"},
                         {"limit_term", "fraction"},  {"manipulability", "m^3"}};
  for (int i = 0; i < options.samples; ++i) {
    TrialRecord t;
    t.trial = i;
    t.seed = options.seed * 1000003ULL + static_cast<uint64_t>(i);
    Rng rng(t.seed);
    const Pose target = arm->ForwardKinematics(robot::RandomConfiguration(*arm, &rng));
    robot::IkOptions ik = options.ik;
    ik.seed = rng.NextSeed();
    robot::RedundancyOptions ro = options.redundancy_options;
    ro.ik.seed = ik.seed;
    const auto t0 = std::chrono::steady_clock::now();
    int samples_solved = -1;  // with `redundancy`
    const Result<robot::IkSolution> s = [&]() -> Result<robot::IkSolution> {
      if (!options.redundancy) return robot::SolveIk(*arm, target, chain.home_q, ik);
      Result<robot::RedundantIkSolution> r =
          robot::SolveIkRedundant(*arm, target, chain.home_q, ro);
      if (!r.ok()) return r.status();
      samples_solved = r->solved;
      return r->solution;
    }();
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    t.timings_ms["solve"] = {ms};
    t.wall_time_s = 1e-3 * ms;
    if (s.ok()) {
      t.success = true;
      t.metrics["position_error_mm"] = {1e3 * s->position_error_m};
      t.metrics["rotation_error_mrad"] = {1e3 * s->rotation_error_rad};
      t.metrics["iterations"] = {static_cast<double>(s->iterations)};
      t.metrics["restarts"] = {static_cast<double>(s->restarts_used)};
      t.metrics["sqp"] = {s->solver == robot::IkSolverKind::kSqp ? 1.0 : 0.0};
      t.metrics["limit_term"] = {robot::JointLimitTerm(*arm, s->q)};
      t.metrics["manipulability"] = {robot::PositionManipulability(*arm, s->q)};
      if (samples_solved >= 0) t.metrics["samples_solved"] = {static_cast<double>(samples_solved)};
    } else {
      t.failure_reason =
          std::string("ik: ") + StatusCodeName(s.status().code()) + ": " + s.status().message();
    }
    report.trials.push_back(std::move(t));
    if (progress && ((i + 1) % 100 == 0 || i + 1 == options.samples))
      progress(i + 1, options.samples);
  }
  return report;
}

}  // namespace autograsp::eval
