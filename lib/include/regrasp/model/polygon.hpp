// The validated counter-clockwise polygon: strictly convex (docs/model.md §1) or simple (§11).
#pragma once

#include <cstddef>
#include <vector>

#include "regrasp/model/rational.hpp"
#include "regrasp/model/vec2.hpp"

namespace regrasp {

/// A vertex with exact rational coordinates.
struct RationalPoint {
  Rational x, y;
  friend bool operator==(const RationalPoint&, const RationalPoint&) = default;
};

/// A simple polygon listed counter-clockwise, validated with exact orientation tests: strictly
/// convex (docs/model.md §1), or any simple polygon (§11). Keeps the exact vertices (for exact
/// predicates) and their nearest doubles (for sampling).
class Polygon {
 public:
  /// Validates `vertices` against docs/model.md §1 and §11; throws InputError naming the vertex
  /// (0-based) or edges at fault: fewer than 3 vertices, a repeated vertex, collinear consecutive
  /// vertices, clockwise order, or two edges that cross or touch. Linear for a convex polygon,
  /// O(n log n) for another (simple_polygon.hpp).
  explicit Polygon(std::vector<RationalPoint> vertices);
  std::size_t size() const { return exact_.size(); }
  /// Strictly convex: every turn left, the edges going round once. Everything of §1–§10 is
  /// defined on these; the finger locus of §11 reduces to the offset boundary on them.
  bool is_convex() const { return convex_; }
  const RationalPoint& exact_vertex(std::size_t i) const { return exact_[i]; }
  const std::vector<RationalPoint>& exact_vertices() const { return exact_; }
  Vec2 vertex(std::size_t i) const { return approx_[i]; }
  const std::vector<Vec2>& vertices() const { return approx_; }

  /// The squared diameter (largest squared vertex–vertex distance), exactly.
  const Rational& squared_diameter() const { return squared_diameter_; }
  /// The diameter d_P, the double nearest to it.
  double diameter() const { return diameter_; }
  /// The mean of the vertices, exactly (the point placements turn about, docs/model.md §10).
  const RationalPoint& vertex_mean() const { return vertex_mean_; }

 private:
  std::vector<RationalPoint> exact_;
  std::vector<Vec2> approx_;
  Rational squared_diameter_;
  double diameter_ = 0;
  bool convex_ = true;
  RationalPoint vertex_mean_;
};

/// Exact orientation of the triple (a, b, c): +1 left turn, -1 right turn, 0 collinear.
int orientation(const RationalPoint& a, const RationalPoint& b, const RationalPoint& c);

}  // namespace regrasp
