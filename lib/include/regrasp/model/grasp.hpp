// Grasps: four finger parameters on the offset boundary (docs/model.md §2, §5).
#pragma once

#include <array>
#include <string_view>

#include "regrasp/model/rational.hpp"

namespace regrasp {

/// A finger parameter s ∈ [0,1): exact, with its nearest double for the double-precision parts.
struct FingerParameter {
  Rational exact;
  double value = 0;

  /// Throws InputError naming `what` unless 0 ≤ s < 1 (docs/model.md §2: no silent wrapping).
  static FingerParameter make(Rational s, std::string_view what);
  static FingerParameter make(double s, std::string_view what);
};

/// Four finger parameters; finger i is the i-th entry.
using Grasp = std::array<FingerParameter, 4>;

/// The four parameters' doubles (what the collision question and the samplers take).
inline std::array<double, 4> parameter_values(const Grasp& g) { return {g[0].value, g[1].value, g[2].value, g[3].value}; }

/// The order in which the fingers of a sequential regrasp move (a permutation of 0–3).
using Order = std::array<int, 4>;

/// A finger mapping π: finger i of the first grasp goes to finger π(i) of the second.
using Permutation = std::array<int, 4>;

/// The 24 permutations of 0–3 in lexicographic order.
const std::array<Permutation, 24>& all_permutations();

/// Throws InputError naming `what` unless `p` is a permutation of 0–3.
void check_permutation(const std::array<int, 4>& p, std::string_view what);

}  // namespace regrasp
