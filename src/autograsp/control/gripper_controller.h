#pragma once
/// GripperController: force commands and grasp detection for a parallel-jaw
/// gripper from robot::GripperState alone (pad gap, its rate, measured finger
/// force). Pure logic: feed it one GripperState per control cycle.
///
/// Open(): opening force until the gap is near open_width_m, then a small
/// holding force. Close(F): closing force ramped up to F (clipped to
/// max_force_N). Detect(): kHolding when the fingers have stopped (|gap rate|
/// small for stopped_cycles samples) at a gap clearly above the closed gap
/// (something is between them) with the measured force near the target;
/// kEmpty when they stopped at the closed gap; kOpen when opening and open;
/// kMoving otherwise.
#include <string>

#include "autograsp/common/status.h"
#include "autograsp/robot/sensor_types.h"

namespace autograsp::control {

/// What the gripper is doing, as far as its sensors tell.
enum class GraspState {
  kMoving,   ///< fingers moving or force not yet established
  kOpen,     ///< commanded open and the gap is near open_width_m
  kHolding,  ///< stopped on an object with the commanded force
  kEmpty,    ///< stopped at the closed gap: nothing between the fingers
};

/// Stable lowercase name: "moving", "open", "holding", "empty".
const char* GraspStateName(GraspState s);

/// What was last commanded.
enum class GripperMode { kIdle, kOpening, kClosing };

/// Options of GripperController. The task sets the widths and the force limit
/// from the robot package's hand; the defaults are those of the Baxter-like
/// gripper (pad gap 0.01 m closed, 0.10 m open, 40 N finger actuators).
struct GripperControllerOptions {
  double open_width_m = 0.10;           ///< pad gap when fully open, m
  double closed_width_m = 0.01;         ///< pad gap when fully closed on nothing, m
  double width_tolerance_m = 0.004;     ///< "near" open or closed, m, > 0
  double open_force_N = 10;             ///< opening force per finger while opening, N, > 0
  double open_hold_force_N = 2;         ///< opening force once open, N, >= 0
  double max_force_N = 40;              ///< largest closing force per finger, N, > 0
  double force_ramp_Nps = 200;          ///< closing-force ramp rate, N/s, > 0
  double stopped_speed_mps = 0.002;     ///< |gap rate| below this counts as stopped, m/s, > 0
  int stopped_cycles = 5;               ///< consecutive stopped samples before a decision, >= 1
  double holding_force_fraction = 0.8;  ///< holding needs measured force >= this x target, (0, 1]
  /// InvalidInput naming the first bad field.
  Status Check() const;
};

/// Open/close commands and grasp detection for one parallel-jaw gripper. Holds
/// only its command and detector state; copyable.
class GripperController {
 public:
  /// kInvalidInput for bad options.
  static Result<GripperController> Create(const GripperControllerOptions& options = {});

  /// Commands opening (the closing-force ramp restarts at the next Close).
  void Open();
  /// Commands closing with `force_N` per finger (clipped to max_force_N),
  /// ramped from the current command. A non-finite or non-positive force throws UsageError.
  void Close(double force_N);

  /// One control cycle: updates the detector with `s` and returns the finger
  /// force to command, N (positive closes, negative opens; see
  /// MeteredRobot::CommandGripperForce).
  double Update(const robot::GripperState& s);
  /// Updates the detector with `s` and returns the state. A sample whose stamp
  /// is not newer than the previous one does not count again.
  GraspState Detect(const robot::GripperState& s);

  /// Last detected state.
  GraspState state() const { return state_; }
  /// What was last commanded.
  GripperMode mode() const { return mode_; }
  /// Closing-force target after clipping, N (0 unless closing).
  double target_force_N() const { return mode_ == GripperMode::kClosing ? target_force_N_ : 0.0; }
  /// Last force returned by Update, N (positive closes).
  double commanded_force_N() const { return command_N_; }
  /// The options it was created with.
  const GripperControllerOptions& options() const { return options_; }

 private:
  explicit GripperController(const GripperControllerOptions& o) : options_(o) {}
  GraspState Classify(const robot::GripperState& s) const;

  GripperControllerOptions options_;
  GripperMode mode_ = GripperMode::kIdle;
  GraspState state_ = GraspState::kMoving;
  double target_force_N_ = 0;
  double ramp_force_N_ = 0;  ///< current point of the closing ramp, N
  double command_N_ = 0;
  int stopped_count_ = 0;
  bool has_stamp_ = false;
  double last_detect_stamp_s_ = 0;
  double last_update_stamp_s_ = 0;
  bool has_update_stamp_ = false;
};

}  // namespace autograsp::control
