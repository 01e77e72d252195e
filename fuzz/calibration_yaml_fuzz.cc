#include "autograsp/perception/camera/calibration.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)autograsp::perception::LoadStereoCalibration(WriteFuzzInput(data, size, ".yml"));
  return 0;
}
