#pragma once
/// Seeded random numbers. Every random choice in autograsp draws from an Rng
/// built from a seed in its options (docs/design.md convention 8).
#include <cstdint>
#include <random>

namespace autograsp {

/// A small deterministic generator (std::mt19937_64) with the draws we use.
/// The same seed gives the same sequence on every platform we build for,
/// because the distributions below are implemented here, not by the standard
/// library (whose distributions are implementation-defined).
class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}
  /// Uniform in [0, 1).
  double Uniform();
  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  /// Integer uniform in [lo, hi].
  int UniformInt(int lo, int hi);
  /// Standard normal (Box-Muller), times sigma.
  double Normal(double sigma = 1.0);
  /// A derived seed, for handing a sub-component its own stream.
  uint64_t NextSeed() { return engine_(); }

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace autograsp
