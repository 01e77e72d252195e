#include "autograsp/eval/shard.h"

#include <charconv>

namespace autograsp::eval {

Status Shard::Check(const std::string& what) const {
  if (count < 1 || count > 100000) {
    return InvalidInput(what + ": the shard count " + std::to_string(count) +
                        " is not in [1, 100000]");
  }
  if (index < 0 || index >= count) {
    return InvalidInput(what + ": the shard index " + std::to_string(index) + " is not in [0, " +
                        std::to_string(count) + ")");
  }
  return Status::Ok();
}

Result<Shard> ParseShard(const std::string& text, const std::string& what) {
  const auto bad = [&](const std::string& why) {
    return InvalidInput(what + " \"" + text + "\": " + why +
                        " (expected I/N with 0 <= I < N, e.g. 0/4)");
  };
  const size_t slash = text.find('/');
  if (slash == std::string::npos) return bad("no '/'");
  const auto number = [](const std::string& s, int* out) {
    if (s.empty()) return false;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), *out);
    return ec == std::errc() && end == s.data() + s.size();
  };
  Shard shard;
  if (!number(text.substr(0, slash), &shard.index)) return bad("the index is not an integer");
  if (!number(text.substr(slash + 1), &shard.count)) return bad("the count is not an integer");
  if (Status s = shard.Check(what); !s.ok()) return s;
  return shard;
}

}  // namespace autograsp::eval
