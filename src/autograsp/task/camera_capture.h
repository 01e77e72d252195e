#pragma once
/// Grabbing a camera frame the way a robot has to: a lost frame (a dropped
/// packet, a timeout) is grabbed again one frame period later, the arm held
/// meanwhile; only a camera that loses many frames in a row is a failed sensor.
#include <string>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/robot/sensor_types.h"

namespace autograsp::task {

class TaskContext;

/// Grabs per camera before giving up: at a loss rate of 0.4 a camera still
/// delivers with probability 1 - 0.4^8 > 0.999.
inline constexpr int kFrameAttempts = 8;
/// Wait between grabs, s: one frame at 30 Hz.
inline constexpr double kFramePeriod_s = 1.0 / 30;

/// One frame of `camera` (no depth), re-grabbed after each lost frame up to
/// `attempts` grabs in all, holding the arm kFramePeriod_s between them; each
/// loss is logged to `events` (if not null). The last loss's status after
/// `attempts` losses in a row; a failed hold's status.
Result<robot::CameraImage> CaptureWithRetries(TaskContext& ctx, const std::string& camera,
                                              std::vector<std::string>* events,
                                              int attempts = kFrameAttempts);

}  // namespace autograsp::task
