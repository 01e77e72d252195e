#include "autograsp/eval/replay_page.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "autograsp/common/files.h"

namespace autograsp::eval {
namespace internal {
// replay_page_template.cc, generated at build time (eval/CMakeLists.txt).
extern const char kReplayPageTemplate[];
extern const unsigned long kReplayPageTemplate_size;
}  // namespace internal

namespace {

constexpr const char* kDataMarker = "<!--AUTOGRASP_TRIAL_DATA-->";

Result<std::string> ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return NotFound(path + ": cannot open");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// JSON text safe inside a <script> element.
std::string ScriptSafe(std::string text) {
  for (size_t at = text.find("</"); at != std::string::npos; at = text.find("</", at + 3)) {
    text.replace(at, 2, "<\\/");
  }
  return text;
}

}  // namespace

std::string_view ReplayPageTemplate() {
  return {internal::kReplayPageTemplate, internal::kReplayPageTemplate_size};
}

std::string Base64(std::string_view bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 |
                       static_cast<unsigned char>(bytes[i + 1]) << 8 |
                       static_cast<unsigned char>(bytes[i + 2]);
    for (int k = 18; k >= 0; k -= 6) out.push_back(kAlphabet[(v >> k) & 63]);
  }
  if (i < bytes.size()) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out.push_back(kAlphabet[(v >> 18) & 63]);
    out.push_back(kAlphabet[(v >> 12) & 63]);
    out.push_back(i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=');
    out.push_back('=');
  }
  return out;
}

Status WriteReplayPage(const std::string& dir, const std::string& trial_json,
                       const std::vector<std::string>& images) {
  const nlohmann::json trial = nlohmann::json::parse(trial_json, nullptr, false);
  if (trial.is_discarded() || !trial.is_object()) {
    return InvalidInput(dir + "/replay.html: the trial's data is not a JSON object");
  }
  Result<std::string> glb = ReadBytes(dir + "/trial.glb");
  if (!glb.ok()) return glb.status();
  nlohmann::json pictures = nlohmann::json::object();
  for (const std::string& name : images) {
    Result<std::string> png = ReadBytes(dir + "/" + name);
    if (png.ok()) pictures[name] = "data:image/png;base64," + Base64(*png);
  }
  std::string data = "<script>\nwindow.AUTOGRASP_TRIAL = " + ScriptSafe(trial.dump()) +
                     ";\nwindow.AUTOGRASP_IMAGES = " + ScriptSafe(pictures.dump()) +
                     ";\nwindow.AUTOGRASP_GLB = \"" + Base64(*glb) + "\";\n</script>";
  std::string page(ReplayPageTemplate());
  const size_t at = page.find(kDataMarker);
  if (at == std::string::npos) return Internal("the replay page template has no data marker");
  page.replace(at, std::string_view(kDataMarker).size(), data);
  return WriteFileAtomic(dir + "/replay.html", page);
}

}  // namespace autograsp::eval
