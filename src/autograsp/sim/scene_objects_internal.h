#pragma once
/// Private to sim/: the MJCF of the scene objects the sim builds from object
/// library entries (SceneObject::entry).
#include <string>

#include "autograsp/common/status.h"
#include "autograsp/sim/scene_config.h"

namespace autograsp::sim::internal {

/// <body> elements for every object of `scene` built from an entry of
/// scene.object_library, parked below the floor until placed: a body named as
/// the object with a free joint (or mocap when fixed) and one geom
/// `name`_geom of the entry's shape, extents, mass, friction (torsional and
/// rolling as the scene's hand-made items: 0.005, 0.0001), rgba and condim 4.
/// Empty when no object names an entry. Errors name the scene file and the
/// object: an unknown entry, an entry without a mass, a library that does not load.
Result<std::string> BuiltObjectsMjcf(const SceneConfig& scene);

}  // namespace autograsp::sim::internal
