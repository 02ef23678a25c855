#include "regrasp/model/placement.hpp"

#include <cmath>

namespace regrasp {

const RationalPoint& vertex_mean(const Polygon& polygon) { return polygon.vertex_mean(); }

double placement_distance(const Placement& a, const Placement& b, Interpolation rotation) {
  return std::hypot(b.x - a.x, b.y - a.y) + 0.5 * std::abs(turn_value(a, b, rotation));
}

Placement interpolate(const Placement& a, const Placement& b, double t, Interpolation rotation) {
  if (t == 0) return a;
  if (t == 1 && rotation == Interpolation::direct) return b;
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.theta + t * turn_value(a, b, rotation)};
}

PlacedBody place_body(const Problem& problem, const std::array<double, 4>& fingers, const Placement& placement) {
  const RationalPoint& mean = vertex_mean(problem.polygon);
  const Vec2 c{to_double(mean.x), to_double(mean.y)};
  const double cs = std::cos(placement.theta), sn = std::sin(placement.theta);
  auto place = [&](Vec2 p) {
    const Vec2 d = p - c;
    return Vec2{placement.x + cs * d.x - sn * d.y, placement.y + sn * d.x + cs * d.y};
  };
  PlacedBody body;
  for (const Vec2& v : problem.polygon.vertices()) body.polygon.push_back(place(v));
  for (int i = 0; i < 4; ++i) body.centres[i] = place(problem.boundary.state(fingers[i]).centre);
  return body;
}

}  // namespace regrasp
