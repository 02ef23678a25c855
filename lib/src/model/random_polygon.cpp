#include "regrasp/model/random_polygon.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "regrasp/model/input_error.hpp"
#include "regrasp/model/simple_polygon.hpp"

namespace regrasp {
namespace {

constexpr double kGrid = 1024.0;  // coordinates are multiples of 1/kGrid
constexpr double kShortestEdge = 0.05;

Rational on_grid(double v) { return ratio(std::lround(v * kGrid), static_cast<long>(kGrid)); }

bool has_short_edge(const std::vector<Vec2>& v) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (norm(v[(i + 1) % v.size()] - v[i]) < kShortestEdge) return true;
  return false;
}

}  // namespace

std::vector<RationalPoint> random_simple_polygon(Rng& rng) {
  for (;;) {
    const int n = 5 + static_cast<int>(rng.next() % 8);
    std::vector<double> angles(static_cast<std::size_t>(n));
    for (auto& a : angles) a = 2 * std::numbers::pi * rng.uniform01();
    std::sort(angles.begin(), angles.end());
    std::vector<RationalPoint> vertices;
    std::vector<Vec2> approx;
    for (const double a : angles) {
      const double d = 0.4 + 0.6 * rng.uniform01();
      vertices.push_back({on_grid(d * std::cos(a)), on_grid(d * std::sin(a))});
      approx.push_back({to_double(vertices.back().x), to_double(vertices.back().y)});
    }
    if (has_short_edge(approx)) continue;
    bool reflex = false;
    for (int i = 0; i < n; ++i)
      reflex |= orientation(vertices[(i + n - 1) % n], vertices[i], vertices[(i + 1) % n]) < 0;
    if (!reflex) continue;
    try {
      validate_simple_polygon(vertices, "random polygon");
      return vertices;
    } catch (const InputError&) {
      // Rounding made three vertices collinear or two edges meet: draw again.
    }
  }
}

Polygon random_convex_polygon(Rng& rng) {
  for (;;) {
    const int n = 4 + static_cast<int>(rng.next() % 7);
    const double b = 0.25 + 0.75 * rng.uniform01();
    const double turn = 2 * std::numbers::pi * rng.uniform01();
    std::vector<double> angles(static_cast<std::size_t>(n));
    for (auto& a : angles) a = 2 * std::numbers::pi * rng.uniform01();
    std::sort(angles.begin(), angles.end());
    std::vector<RationalPoint> vertices;
    std::vector<Vec2> approx;
    for (double a : angles) {
      const double x = std::cos(a), y = b * std::sin(a);
      const double xr = std::cos(turn) * x - std::sin(turn) * y, yr = std::sin(turn) * x + std::cos(turn) * y;
      vertices.push_back({on_grid(xr), on_grid(yr)});
      approx.push_back({to_double(vertices.back().x), to_double(vertices.back().y)});
    }
    if (has_short_edge(approx)) continue;
    try {
      return Polygon(std::move(vertices));
    } catch (const InputError&) {
      // Rounding made three vertices collinear or the polygon non-convex: draw again.
    }
  }
}

}  // namespace regrasp
