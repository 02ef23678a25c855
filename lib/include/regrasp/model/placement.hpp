// Placements of the grasped body in the workspace (docs/model.md §10): the polygon and its fingers turned
// by θ about the mean of the polygon's vertices, that point then moved to (x, y).
#pragma once

#include <array>
#include <vector>

#include "regrasp/model/problem.hpp"

namespace regrasp {

/// A placement (x, y, θ). The doubles are taken as the exact binary values they are.
struct Placement {
  double x = 0, y = 0, theta = 0;
  friend bool operator==(const Placement&, const Placement&) = default;
};

/// The mean of the polygon's vertices, exactly: the point placements turn about.
const RationalPoint& vertex_mean(const ConvexPolygon& polygon);

/// How placements are interpolated (docs/model.md §10): θ directly (the thesis), or the shorter way
/// round (an option; the distance then uses the wrapped difference too).
enum class Rotation { direct, shortest };

/// |(x1,y1) − (x2,y2)| + 0.5 |θ1 − θ2| (θ wrapped into [−π, π] under Rotation::shortest).
double placement_distance(const Placement& a, const Placement& b, Rotation rotation = Rotation::direct);
/// a + t (b − a) in x, y, θ (θ the shorter way under Rotation::shortest).
Placement interpolate(const Placement& a, const Placement& b, double t, Rotation rotation = Rotation::direct);

/// The body at a placement, in double: the polygon's vertices and the four finger centres.
struct PlacedBody {
  std::vector<Vec2> polygon;
  std::array<Vec2, 4> centres;
};
/// Fingers at the offset-boundary parameters `fingers` (each in [0,1)).
PlacedBody place_body(const Problem& problem, const std::array<double, 4>& fingers, const Placement& placement);

}  // namespace regrasp
