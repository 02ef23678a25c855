// Placements of the grasped body in the workspace (docs/model.md §10): the polygon and its fingers turned
// by θ about the mean of the polygon's vertices, that point then moved to (x, y).
#pragma once

#include <array>
#include <vector>

#include "regrasp/model/interpolation.hpp"
#include "regrasp/model/problem.hpp"

namespace regrasp {

/// A placement (x, y, θ). The doubles are taken as the exact binary values they are.
struct Placement {
  double x = 0, y = 0, theta = 0;
  friend bool operator==(const Placement&, const Placement&) = default;
};

/// The mean of the polygon's vertices, exactly: the point placements turn about.
const RationalPoint& vertex_mean(const Polygon& polygon);

/// How placements turn (docs/model.md §10): θ directly (Interpolation::direct, the thesis), or the
/// shorter way round (an option; the distance then uses the wrapped difference too).
/// The turn Δθ of a motion from a to b: θ_b − θ_a, or under Interpolation::shortest θ_b − θ_a − 2πk
/// for the whole k that brings it into [−π, π]. k is decided exactly: θ_b − θ_a is rational and
/// π is not, so the difference is never an odd multiple of π (no tie) and k is unique.
struct Turn {
  double value = 0;                   ///< Δθ in double (turn_value): what the samples turn by
  std::array<double, 2> enclosure{};  ///< Δθ ∈ [enclosure[0], enclosure[1]], rigorously
};
Turn turn_between(const Placement& a, const Placement& b, Interpolation rotation);
/// Δθ in double, fast: the double reduction where it takes the exact k, else Δθ rounded from
/// its enclosure (within an ulp).
double turn_value(const Placement& a, const Placement& b, Interpolation rotation);

/// |(x1,y1) − (x2,y2)| + 0.5 |Δθ| (Δθ the turn above, in double).
double placement_distance(const Placement& a, const Placement& b, Interpolation rotation = Interpolation::direct);
/// a + t (b − a) in x and y, θ_a + tΔθ (Δθ the turn above, in double).
Placement interpolate(const Placement& a, const Placement& b, double t, Interpolation rotation = Interpolation::direct);

/// The body at a placement, in double: the polygon's vertices and the four finger centres.
struct PlacedBody {
  std::vector<Vec2> polygon;
  std::array<Vec2, 4> centres;
};
/// Fingers at the offset-boundary parameters `fingers` (each in [0,1)).
PlacedBody place_body(const Problem& problem, const std::array<double, 4>& fingers, const Placement& placement);

}  // namespace regrasp
