// A build check of the honesty rule (docs/design.md), never part of a normal
// build: cmake/HonestyCheck.cmake compiles this file against an autonomy
// target, where it must fail because the sim/ header is not found, and against
// autograsp::sim, where it must compile.
#include "autograsp/sim/sim_world.h"

int AutograspHonestyProbe() { return sizeof(autograsp::sim::SimOptions) > 0 ? 0 : 1; }
