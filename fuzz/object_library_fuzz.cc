#include "autograsp/world/object_library.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)autograsp::world::LoadObjectLibrary(WriteFuzzInput(data, size, ".json"));
  return 0;
}
