#pragma once
/// The actions of the paper-002 pick-and-place (tasks/pick_place.xml):
/// LoadCalibration, Perceive, InspectObject, ComputeGrasp, Approach, Grasp,
/// Lift, CarryOver, Place, Release, Retreat. Ports and end conditions are
/// documented in docs/pick_place.md.
#include "autograsp/task/action.h"

namespace autograsp::task {

/// Registers every pick-and-place action in `registry`.
void RegisterPickPlaceActions(ActionRegistry& registry);

}  // namespace autograsp::task
