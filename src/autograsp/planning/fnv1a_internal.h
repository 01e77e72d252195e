#pragma once
// FNV-1a (64 bit), the reachability map's kinematics fingerprint and file
// checksum; not a public API.
#include <cstddef>
#include <cstdint>

namespace autograsp::planning::internal {

class Fnv1a64 {
 public:
  void Add(const void* data, size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) {
      h_ ^= p[i];
      h_ *= 1099511628211ull;
    }
  }
  uint64_t value() const { return h_; }

 private:
  uint64_t h_ = 1469598103934665603ull;
};

}  // namespace autograsp::planning::internal
