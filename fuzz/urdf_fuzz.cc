// The URDF reader, and an arm chain built from whatever it accepts.
#include <cstdint>
#include <string>

#include "autograsp/robot/arm_kinematics.h"
#include "autograsp/robot/robot_model.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  auto model = autograsp::robot::RobotModel::ParseUrdfString(xml, "fuzz.urdf");
  if (model.ok()) (void)autograsp::robot::ArmKinematics::Create(*model, "base_link", "tcp");
  return 0;
}
