#pragma once
/// replay.html: a recorded trial in a self-contained page (web/replay: the
/// viewer and three.js bundled at build time), which plays trial.glb with
/// what the robot believed over it and the behavior tree on a timeline, from
/// a file:// URL with no network.
#include <string>
#include <string_view>
#include <vector>

#include "autograsp/common/status.h"

namespace autograsp::eval {

/// The page template compiled into the library, with its data marker.
std::string_view ReplayPageTemplate();

/// Standard base64 (RFC 4648, with padding).
std::string Base64(std::string_view bytes);

/// Writes `dir`/replay.html from the template: `trial_json` (trial.json's
/// object, with replay_start_s added by the caller), `dir`/trial.glb and the
/// pictures `images` (file names in `dir`, PNG; missing ones are skipped)
/// inlined. Written atomically. kNotFound without trial.glb; kInvalidInput
/// for JSON that is not an object.
Status WriteReplayPage(const std::string& dir, const std::string& trial_json,
                       const std::vector<std::string>& images);

}  // namespace autograsp::eval
