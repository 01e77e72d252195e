#include "autograsp/control/gripper_controller.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "autograsp/common/check.h"

namespace autograsp::control {

namespace {
bool Positive(double x) { return x > 0 && std::isfinite(x); }
}  // namespace

const char* GraspStateName(GraspState s) {
  switch (s) {
    case GraspState::kMoving:
      return "moving";
    case GraspState::kOpen:
      return "open";
    case GraspState::kHolding:
      return "holding";
    case GraspState::kEmpty:
      return "empty";
  }
  return "unknown";
}

Status GripperControllerOptions::Check() const {
  auto bad = [](const std::string& m) { return InvalidInput("GripperControllerOptions: " + m); };
  if (!(closed_width_m >= 0) || !std::isfinite(closed_width_m))
    return bad("closed_width_m must be finite and >= 0");
  if (!(open_width_m > closed_width_m) || !std::isfinite(open_width_m)) {
    return bad("open_width_m must be finite and > closed_width_m");
  }
  if (!Positive(width_tolerance_m) || 2 * width_tolerance_m >= open_width_m - closed_width_m) {
    return bad("width_tolerance_m must be > 0 and less than half the stroke");
  }
  if (!Positive(open_force_N)) return bad("open_force_N must be finite and > 0");
  if (!(open_hold_force_N >= 0) || !std::isfinite(open_hold_force_N)) {
    return bad("open_hold_force_N must be finite and >= 0");
  }
  if (!Positive(max_force_N)) return bad("max_force_N must be finite and > 0");
  if (!Positive(force_ramp_Nps)) return bad("force_ramp_Nps must be finite and > 0");
  if (!Positive(stopped_speed_mps)) return bad("stopped_speed_mps must be finite and > 0");
  if (stopped_cycles < 1) return bad("stopped_cycles must be >= 1");
  if (!(holding_force_fraction > 0 && holding_force_fraction <= 1)) {
    return bad("holding_force_fraction must be in (0, 1]");
  }
  return Status::Ok();
}

Result<GripperController> GripperController::Create(const GripperControllerOptions& options) {
  AG_RETURN_IF_ERROR(options.Check());
  return GripperController(options);
}

void GripperController::Open() {
  if (mode_ != GripperMode::kOpening) {
    has_update_stamp_ = false;
    stopped_count_ = 0;
  }
  mode_ = GripperMode::kOpening;
  ramp_force_N_ = 0;
}

void GripperController::Close(double force_N) {
  if (!Positive(force_N)) {
    std::ostringstream os;
    os << "GripperController::Close: expected a finite closing force > 0 N, got " << force_N
       << " (use Open() to open)";
    throw UsageError(os.str());
  }
  if (mode_ != GripperMode::kClosing) {
    ramp_force_N_ = 0;
    stopped_count_ = 0;
    has_update_stamp_ = false;  // the ramp starts at the next Update, not at the last one
  }
  mode_ = GripperMode::kClosing;
  target_force_N_ = std::min(force_N, options_.max_force_N);
  ramp_force_N_ = std::min(ramp_force_N_, target_force_N_);
}

GraspState GripperController::Classify(const robot::GripperState& s) const {
  const GripperControllerOptions& o = options_;
  const bool stopped = stopped_count_ >= o.stopped_cycles;
  const bool near_open = s.width_m >= o.open_width_m - o.width_tolerance_m;
  const bool near_closed = s.width_m <= o.closed_width_m + o.width_tolerance_m;
  switch (mode_) {
    case GripperMode::kOpening:
      return near_open ? GraspState::kOpen : GraspState::kMoving;
    case GripperMode::kClosing:
      if (!stopped) return GraspState::kMoving;
      if (near_closed) return GraspState::kEmpty;
      return s.force_N >= o.holding_force_fraction * target_force_N_ ? GraspState::kHolding
                                                                     : GraspState::kMoving;
    case GripperMode::kIdle:
      if (!stopped) return GraspState::kMoving;
      if (near_open) return GraspState::kOpen;
      if (near_closed) return GraspState::kEmpty;
      return GraspState::kMoving;
  }
  return GraspState::kMoving;
}

GraspState GripperController::Detect(const robot::GripperState& s) {
  if (!has_stamp_ || s.stamp_s > last_detect_stamp_s_) {
    const bool still =
        std::isfinite(s.width_rate_mps) && std::fabs(s.width_rate_mps) < options_.stopped_speed_mps;
    stopped_count_ = still ? stopped_count_ + 1 : 0;
    last_detect_stamp_s_ = s.stamp_s;
    has_stamp_ = true;
  }
  state_ = std::isfinite(s.width_m) && std::isfinite(s.force_N) ? Classify(s) : GraspState::kMoving;
  return state_;
}

double GripperController::Update(const robot::GripperState& s) {
  const double dt = has_update_stamp_ ? std::max(0.0, s.stamp_s - last_update_stamp_s_) : 0.0;
  has_update_stamp_ = true;
  last_update_stamp_s_ = s.stamp_s;
  Detect(s);
  switch (mode_) {
    case GripperMode::kIdle:
      command_N_ = 0;
      break;
    case GripperMode::kOpening: {
      const bool open = s.width_m >= options_.open_width_m - options_.width_tolerance_m;
      command_N_ = -(open ? options_.open_hold_force_N : options_.open_force_N);
      break;
    }
    case GripperMode::kClosing:
      ramp_force_N_ = std::min(target_force_N_, ramp_force_N_ + options_.force_ramp_Nps * dt);
      command_N_ = ramp_force_N_;
      break;
  }
  return command_N_;
}

}  // namespace autograsp::control
