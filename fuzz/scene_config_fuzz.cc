#include "autograsp/sim/scene_config.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)autograsp::sim::LoadSceneConfig(WriteFuzzInput(data, size, ".json"));
  return 0;
}
