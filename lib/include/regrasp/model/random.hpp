// A portable seeded generator (docs/model.md §5): same seed, same numbers on every compiler.
#pragma once

#include <cstdint>

namespace regrasp {

/// xoshiro256** (Blackman & Vigna, 2018), seeded through SplitMix64. The standard library's
/// engines are portable but its distributions are not, so uniform doubles are made here:
/// the top 53 bits of a draw times 2^-53, a dyadic rational in [0,1).
class Rng {
 public:
  explicit Rng(std::uint64_t seed);
  std::uint64_t next();
  /// Uniform in [0,1) with 53 random bits.
  double uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// A generator for an independent stream: stream k of seed s (used per run, per shard).
  static Rng stream(std::uint64_t seed, std::uint64_t k);

 private:
  std::uint64_t s_[4];
};

}  // namespace regrasp
