// The workspace of the roadmap (docs/model.md §10, thesis chapter 4): a bounding rectangle and polygonal
// obstacles, convex or not, validated with exact orientation tests.
#pragma once

#include <array>
#include <string_view>
#include <vector>

#include "regrasp/model/polygon.hpp"
#include "regrasp/model/obstacle_index.hpp"

namespace regrasp {

/// An axis-parallel rectangle with exact corners, xmin < xmax and ymin < ymax.
struct BoundingRectangle {
  Rational xmin, ymin, xmax, ymax;
};

/// A simple polygon (convex or not), stored counter-clockwise with exact and double vertices.
class Obstacle {
 public:
  /// Validates `vertices` as a simple polygon: at least 3 vertices, none repeated, no vertex
  /// collinear with its two neighbours, no two edges meeting except neighbours at their shared
  /// vertex. Either orientation is accepted (a clockwise list is reversed). InputError names
  /// `what`, the vertex or the edges at fault.
  Obstacle(std::vector<RationalPoint> vertices, std::string_view what);

  std::size_t size() const { return exact_.size(); }
  const std::vector<RationalPoint>& exact_vertices() const { return exact_; }
  const std::vector<Vec2>& vertices() const { return approx_; }
  bool convex() const { return convex_; }
  /// Bounds of the exact vertices, rounded outward to double: xmin, ymin, xmax, ymax.
  const std::array<double, 4>& box() const { return box_; }
  /// Each exact vertex enclosed in doubles: {x rounded down, y down, x up, y up} (equal ends
  /// where the coordinate is a double), for interval arithmetic.
  const std::vector<std::array<double, 4>>& vertex_enclosures() const { return enclosures_; }
  /// True when the list given was clockwise and has been reversed.
  bool reversed() const { return reversed_; }

 private:
  std::vector<RationalPoint> exact_;
  std::vector<Vec2> approx_;
  std::vector<std::array<double, 4>> enclosures_;
  bool convex_ = false, reversed_ = false;
  std::array<double, 4> box_{};
};

/// A bounding rectangle and obstacles inside it.
class Environment {
 public:
  /// Validates the rectangle and that every obstacle vertex lies in the closed rectangle.
  Environment(BoundingRectangle bounds, std::vector<Obstacle> obstacles, std::string_view what);

  const BoundingRectangle& bounds() const { return bounds_; }
  const std::vector<Obstacle>& obstacles() const { return obstacles_; }
  /// The rectangle's corners in double (xmin, ymin, xmax, ymax).
  std::array<double, 4> bounds_double() const;
  /// The rectangle's xmin, ymin, xmax, ymax each enclosed in doubles: {down, up}.
  const std::array<std::array<double, 2>, 4>& bounds_enclosures() const { return bounds_enclosures_; }
  /// The obstacles by their boxes (Obstacle::box).
  const ObstacleIndex& index() const { return index_; }

 private:
  BoundingRectangle bounds_;
  std::vector<Obstacle> obstacles_;
  std::array<std::array<double, 2>, 4> bounds_enclosures_{};
  ObstacleIndex index_;
};

}  // namespace regrasp
