// Feasibility: fingers must not overlap (docs/model.md §4, thesis §2.2.2).
#pragma once

#include <array>

#include "regrasp/model/vec2.hpp"

namespace regrasp {

/// The six finger pairs in the fixed order used to name a failing pair:
/// (0,1), (0,2), (0,3), (1,2), (1,3), (2,3).
inline constexpr std::array<std::array<int, 2>, 6> kFingerPairs{{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}};

/// Whether two finger centres are more than 2r apart (strictly), given 1/(2r). The difference
/// is taken in units of the diameter before squaring: docs/model.md §1 bounds r against the
/// polygon's size, so the square stays far from overflow and underflow at any scale a polygon
/// may have (squared in its own units, coordinates above 1.3·10^154 overflowed and every pair
/// read as overlapping).
inline bool centres_apart(Vec2 a, Vec2 b, double per_diameter) {
  const Vec2 d = per_diameter * (a - b);
  return d.x * d.x + d.y * d.y > 1;
}

/// −1 when every pair of centres is more than 2r apart (strictly); otherwise the index into
/// kFingerPairs of the first pair that is not.
inline int overlapping_pair(const std::array<Vec2, 4>& centres, double radius) {
  const double per_diameter = 0.5 / radius;
  for (int p = 0; p < 6; ++p)
    if (!centres_apart(centres[kFingerPairs[p][0]], centres[kFingerPairs[p][1]], per_diameter)) return p;
  return -1;
}

}  // namespace regrasp
