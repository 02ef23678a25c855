// Feasibility: fingers must not overlap (docs/model.md §4, thesis §2.2.2).
#pragma once

#include <array>

#include "regrasp/model/vec2.hpp"

namespace regrasp {

/// The six finger pairs in the fixed order used to name a failing pair:
/// (0,1), (0,2), (0,3), (1,2), (1,3), (2,3).
inline constexpr std::array<std::array<int, 2>, 6> kFingerPairs{
    {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}};

/// −1 when every pair of centres is more than 2r apart (strictly); otherwise the index into
/// kFingerPairs of the first pair that is not.
inline int overlapping_pair(const std::array<Vec2, 4>& centres, double radius) {
  const double min_squared = 4 * radius * radius;
  for (int p = 0; p < 6; ++p)
    if (!(squared_norm(centres[kFingerPairs[p][0]] - centres[kFingerPairs[p][1]]) > min_squared)) return p;
  return -1;
}

}  // namespace regrasp
