// How tall a held body is, at every orientation, for the proofs that a grasp cannot cross a wall
// through a gap (narrow_passage_test.cpp, slot_test.cpp). The body (polygon and finger discs)
// turns by θ about its vertex mean, placed at the origin; its extent in y is measured either
// whole or only within a vertical strip |x| <= w/2 about the mean.
//
// Why a strip: a wall w thick at x = c - w/2 .. c + w/2, solid in the strip but for an open gap
// of height g, is crossed only if the vertex mean passes x = c, and at that instant the part of
// the body inside the strip lies in the gap: its extent there is below g. A grasp whose strip
// extent is at least g at every orientation therefore cannot cross, whatever it does on the
// way (tilt, slide, turn). The whole height only bounds a crossing made level (at one θ and
// one height: then every part of the body passes the gap at the same height).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "regrasp/model/placement.hpp"

namespace regrasp::test {

struct Span {
  double lo, hi;
};

// The whole body's extent in y at orientation θ, with its vertex mean at the origin.
inline Span vertical_span(const Problem& problem, const std::array<double, 4>& fingers, double theta) {
  const PlacedBody b = place_body(problem, fingers, {0, 0, theta});
  Span s{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const Vec2& v : b.polygon) s.lo = std::min(s.lo, v.y), s.hi = std::max(s.hi, v.y);
  for (const Vec2& c : b.centres)
    s.lo = std::min(s.lo, c.y - problem.radius), s.hi = std::max(s.hi, c.y + problem.radius);
  return s;
}

struct LeastExtent {
  double extent;  ///< the least extent on the grid of orientations
  double theta;   ///< where
  double bound;   ///< a lower bound of the extent over all orientations
};

namespace detail {

// Points of the body from which its extent is measured from inside: the polygon's boundary
// sampled `per_edge` times an edge (its vertices among them), each finger's circle sampled as
// often, and each finger's centre with its radius (the disc's top and bottom lie above and below
// its centre, in the strip when the centre is).
struct BodyPoint {
  Vec2 at;
  double radius;
};

inline std::vector<BodyPoint> body_points(const PlacedBody& b, double r, int per_edge) {
  std::vector<BodyPoint> points;
  for (std::size_t i = 0; i < b.polygon.size(); ++i) {
    const Vec2 a = b.polygon[i], c = b.polygon[(i + 1) % b.polygon.size()];
    for (int k = 0; k < per_edge; ++k) {
      const double s = double(k) / per_edge;
      points.push_back({{a.x + s * (c.x - a.x), a.y + s * (c.y - a.y)}, 0});
    }
  }
  for (const Vec2& c : b.centres) {
    points.push_back({c, r});
    for (int k = 0; k < per_edge; ++k) {
      const double phi = 2 * std::numbers::pi * k / per_edge;
      points.push_back({{c.x + r * std::cos(phi), c.y + r * std::sin(phi)}, 0});
    }
  }
  return points;
}

inline Vec2 turned(Vec2 p, double c, double s) { return {c * p.x - s * p.y, s * p.x + c * p.y}; }

}  // namespace detail

// The least extent in y, over all orientations, of the part of the body within |x| <= half_width
// (infinity: the whole body). Every orientation is within h/2 of one on a grid of step h, and
// turning by h/2 moves a point at distance ρ from the mean by at most ρh/2, in x and in y: so
// the points within half_width - ρh/2 at a grid orientation stay in the strip for every
// orientation that is nearest to it, and their extent falls by at most ρh. The bound is that
// extent less ρh, the least over the grid (its rounding, some 1e-15, is far below the margins the
// tests ask for).
inline LeastExtent least_extent(const Problem& problem, const std::array<double, 4>& fingers, double half_width) {
  // The whole polygon's extremes are at its vertices; a strip's may lie on an edge's inside.
  const int per_edge = std::isinf(half_width) ? 1 : 400;
  const std::vector<detail::BodyPoint> points =
      detail::body_points(place_body(problem, fingers, {0, 0, 0}), problem.radius, per_edge);
  double rho = 0;
  for (const auto& p : points) rho = std::max(rho, norm(p.at));
  constexpr int steps = 7200;
  const double h = 2 * std::numbers::pi / steps;
  const double inner = half_width - rho * h / 2;
  LeastExtent least{std::numeric_limits<double>::infinity(), 0, std::numeric_limits<double>::infinity()};
  for (int k = 0; k < steps; ++k) {
    const double c = std::cos(k * h), s = std::sin(k * h);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo, inner_lo = lo, inner_hi = -lo;
    for (const auto& p : points) {
      const Vec2 q = detail::turned(p.at, c, s);
      if (std::abs(q.x) <= half_width) lo = std::min(lo, q.y - p.radius), hi = std::max(hi, q.y + p.radius);
      if (std::abs(q.x) <= inner)
        inner_lo = std::min(inner_lo, q.y - p.radius), inner_hi = std::max(inner_hi, q.y + p.radius);
    }
    if (hi - lo < least.extent) least.extent = hi - lo, least.theta = k * h;
    least.bound = std::min(least.bound, inner_hi - inner_lo - rho * h);
  }
  return least;
}

}  // namespace regrasp::test
