#include "regrasp/decide/body_collision.hpp"

namespace regrasp {
namespace {

// Doubles as the number type: signs as computed, bounds the values themselves.
struct DoubleArith {
  double of(const Rational& q) const { return to_double(q); }
  Sign sign(double v) const { return sign_of(v); }
  std::array<double, 2> bounds(double v) const { return {v, v}; }
};

}  // namespace

CollisionAnswer double_body_collision(const Problem& problem, const Environment& environment,
                                      const Placement& placement, const std::array<double, 4>& fingers) {
  const PlacedBody placed = place_body(problem, fingers, placement);
  BodyGeometry<double> body;
  for (const Vec2& v : placed.polygon) body.polygon.push_back({v.x, v.y});
  for (int i = 0; i < 4; ++i) body.centres[i] = {placed.centres[i].x, placed.centres[i].y};
  body.radius = problem.radius;
  body.squared_radius = problem.radius * problem.radius;
  return body_collision(body, environment, DoubleArith{});
}

}  // namespace regrasp
