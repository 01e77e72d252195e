#pragma once
/// The actions of the paper-002 pick-and-place (tasks/pick_place.xml):
/// LoadCalibration, Perceive, InspectObject, ComputeGrasp, Approach, Grasp,
/// Lift, CarryOver (the paper's spline) or CarryPlanned (a collision-free
/// joint path among every perceived object, tasks/pick_place_planner.xml),
/// Place, Release, Retreat. Ports and end conditions are documented in
/// docs/pick_place.md.
#include "autograsp/task/action.h"

namespace autograsp::task {

/// Registers every pick-and-place action in `registry`.
void RegisterPickPlaceActions(ActionRegistry& registry);

}  // namespace autograsp::task
