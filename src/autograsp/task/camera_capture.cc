#include "autograsp/task/camera_capture.h"

#include "autograsp/task/motion.h"
#include "autograsp/task/task_context.h"

namespace autograsp::task {

Result<robot::CameraImage> CaptureWithRetries(TaskContext& ctx, const std::string& camera,
                                              std::vector<std::string>* events, int attempts) {
  Result<robot::CameraImage> img = ctx.robot().Capture(camera, false);
  for (int k = 1; k < attempts && !img.ok(); ++k) {
    if (img.status().code() != StatusCode::kSensorFailure) return img;  // not a lost frame
    if (events) events->push_back("lost frame of " + camera + ": " + img.status().ToString());
    AG_RETURN_IF_ERROR(HoldFor(ctx, kFramePeriod_s, "waiting for a frame of " + camera));
    img = ctx.robot().Capture(camera, false);
  }
  return img;
}

}  // namespace autograsp::task
