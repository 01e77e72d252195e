// The robot package description parser (robot.json), and the check of
// whatever it accepts against the Baxter-like model.
#include <cstdint>
#include <stdexcept>

#include "autograsp/robot/robot_description.h"
#include "autograsp/robot/robot_model.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const autograsp::robot::RobotModel model = [] {
    auto m = autograsp::robot::RobotModel::LoadMjcf(std::string(AUTOGRASP_SOURCE_DIR) +
                                                    "/models/robots/baxter_like/model.xml");
    if (!m.ok()) throw std::runtime_error(m.status().ToString());
    return std::move(m).value();
  }();
  auto d = autograsp::robot::LoadRobotDescription(WriteFuzzInput(data, size, ".json"));
  if (d.ok()) (void)autograsp::robot::CheckAgainstModel(*d, model);
  return 0;
}
