// Task XML: parse, then build with the pick-and-place actions (port checks).
#include <cstdint>
#include <string>

#include "autograsp/task/executor.h"
#include "autograsp/task/pick_place_actions.h"
#include "autograsp/task/task_tree.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const autograsp::task::ActionRegistry registry = [] {
    autograsp::task::ActionRegistry r;
    autograsp::task::RegisterPickPlaceActions(r);
    return r;
  }();
  const std::string xml(reinterpret_cast<const char*>(data), size);
  auto tree = autograsp::task::ParseTaskString(xml, "fuzz.xml");
  if (tree.ok()) (void)autograsp::task::ExecutableTree::Build(*tree, registry);
  return 0;
}
