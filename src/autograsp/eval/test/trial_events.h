#pragma once
// Shared by the pick-and-place trial tests.
#include <string>

#include "autograsp/eval/pick_place_trial.h"

namespace autograsp::eval::testing {

/// True when one of the trial's diagnostics events contains `part`.
inline bool HasEvent(const PickPlaceTrialResult& r, const std::string& part) {
  for (const std::string& e : r.diagnostics.events) {
    if (e.find(part) != std::string::npos) return true;
  }
  return false;
}

}  // namespace autograsp::eval::testing
