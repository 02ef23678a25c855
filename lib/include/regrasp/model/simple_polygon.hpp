// Whether a closed chain of exact vertices is a simple polygon, in O(n log n) (docs/model.md §10:
// obstacles are simple polygons): a repeated vertex found by one sort, and two edges that meet by
// a Shamos–Hoey sweep with exact orientation tests, where comparing all pairs took 93 s for one
// obstacle of 4,000 vertices.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "regrasp/model/polygon.hpp"

namespace regrasp {

/// Two indices i < j with v[i] == v[j] (the smallest such j, and its i), or nullopt.
std::optional<std::pair<std::size_t, std::size_t>> repeated_vertex(const std::vector<RationalPoint>& v);

/// Two edges i < j of the closed chain `v` (edge k from v[k] to v[k+1 mod n]) that are not
/// neighbours and have a point in common (crossing or touching), or nullopt when no two do.
/// The vertices must be distinct and none collinear with its two neighbours, so that neighbours
/// meet at their common vertex only: then nullopt means `v` is a simple polygon. Which pair is
/// named when several meet is the sweep's first find (a pair, not all of them).
std::optional<std::pair<std::size_t, std::size_t>> meeting_edges(const std::vector<RationalPoint>& v);

/// Validates `v` as a simple polygon listed counter-clockwise (the polygons the oracle is to take
/// beside convex ones, docs/model.md §3's note): at least 3 vertices, none repeated, none
/// collinear with its two neighbours, no two edges meeting but neighbours at their shared vertex,
/// and counter-clockwise (by its exact signed area, once it is known to be simple). InputError
/// naming `what` and the vertex or the two edges at fault, in that order of checks. O(n log n).
void validate_simple_polygon(const std::vector<RationalPoint>& v, std::string_view what);

/// Whether the closed segments ab and cd have a point in common (exact).
bool segments_meet(const RationalPoint& a, const RationalPoint& b, const RationalPoint& c, const RationalPoint& d);

}  // namespace regrasp
