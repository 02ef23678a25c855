// Seeded random convex polygons, for studies beyond the thesis's four (`study --random N`).
#pragma once

#include "regrasp/model/polygon.hpp"
#include "regrasp/model/random.hpp"

#include <vector>

namespace regrasp {

/// A random strictly convex polygon: 4–10 vertices at sorted uniform angles on an ellipse with
/// axes 1 and b ∈ [1/4, 1], turned by a uniform angle, coordinates rounded to multiples of
/// 2^-10 (so the vertices are exact and short to print). Draws are repeated until the rounded
/// polygon is strictly convex and no edge is shorter than 1/20, so the result depends only on
/// the generator's state.
Polygon random_convex_polygon(Rng& rng);

/// A random simple polygon that is not convex: 5–12 vertices at sorted uniform angles about the
/// origin at uniform distances in [2/5, 1] (a star-shaped polygon, so simple), coordinates rounded
/// to multiples of 2^-10, counter-clockwise. Draws are repeated until the rounded polygon passes
/// validate_simple_polygon, has a reflex vertex and no edge shorter than 1/20, so the result
/// depends only on the generator's state. (For the simple polygons the oracle is to take.)
std::vector<RationalPoint> random_simple_polygon(Rng& rng);

}  // namespace regrasp
