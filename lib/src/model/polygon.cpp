#include "regrasp/model/polygon.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <string>

#include "regrasp/model/input_error.hpp"
#include "regrasp/model/simple_polygon.hpp"

namespace regrasp {
namespace {

std::string describe(const std::vector<RationalPoint>& v, std::size_t i) {
  return "vertex " + std::to_string(i) + " (" + to_message_string(v[i].x) + ", " + to_message_string(v[i].y) + ")";
}

// Twice the signed area of triangle (a, b, c), exactly.
Rational cross(const RationalPoint& a, const RationalPoint& b, const RationalPoint& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

Rational squared_distance(const RationalPoint& a, const RationalPoint& b) {
  const Rational dx = a.x - b.x, dy = a.y - b.y;
  return dx * dx + dy * dy;
}

// The largest squared distance between two vertices of a strictly convex polygon, by rotating
// calipers (Shamos): for each edge the vertex farthest from its line advances monotonically
// around the polygon, and every diametral pair is such an edge end and farthest vertex. Linear
// in n, exact.
Rational calipers_squared_diameter(const std::vector<RationalPoint>& v) {
  const std::size_t n = v.size();
  Rational best(0);
  std::size_t j = 1;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t i1 = (i + 1) % n;
    while (cross(v[i], v[i1], v[(j + 1) % n]) > cross(v[i], v[i1], v[j])) j = (j + 1) % n;
    for (const std::size_t e : {i, i1}) {
      const Rational d = squared_distance(v[e], v[j]);
      if (d > best) best = d;
    }
  }
  return best;
}

// The vertices of the convex hull of `v`, counter-clockwise, by Andrew's monotone chain with
// exact orientation tests (collinear points dropped): the diameter of a polygon is its hull's.
std::vector<RationalPoint> convex_hull(std::vector<RationalPoint> v) {
  std::sort(v.begin(), v.end(),
            [](const RationalPoint& a, const RationalPoint& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  std::vector<RationalPoint> hull(2 * v.size());
  std::size_t k = 0;
  const auto add = [&](const RationalPoint& p, std::size_t floor) {
    while (k >= floor + 2 && sgn(cross(hull[k - 2], hull[k - 1], p)) <= 0) --k;
    hull[k++] = p;
  };
  for (const auto& p : v) add(p, 0);
  const std::size_t lower = k - 1;
  for (std::size_t i = v.size() - 1; i-- > 0;) add(v[i], lower);
  hull.resize(k - 1);
  return hull;
}

}  // namespace

int orientation(const RationalPoint& a, const RationalPoint& b, const RationalPoint& c) {
  Rational det = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  return sgn(det);
}

Polygon::Polygon(std::vector<RationalPoint> vertices) : exact_(std::move(vertices)) {
  const std::size_t n = exact_.size();
  if (n < 3) throw InputError("polygon: needs at least 3 vertices, got " + std::to_string(n));
  // Linear in n (docs/model.md §1): every turn strictly left, and the edge directions going round
  // exactly once — which together are strict convexity (so the vertices are distinct), and also
  // reject a pentagram, whose consecutive turns are all left but go round twice.
  // A polygon that fails is first searched for a repeated vertex (one sort), the clearer message.
  auto refuse = [&](const std::string& message) {
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    auto before = [&](std::size_t a, std::size_t b) {
      return exact_[a].x < exact_[b].x || (exact_[a].x == exact_[b].x && exact_[a].y < exact_[b].y);
    };
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return before(a, b) || (!before(b, a) && a < b); });
    for (std::size_t k = 0; k + 1 < n; ++k)
      if (exact_[order[k]] == exact_[order[k + 1]])
        throw InputError("polygon: " + describe(exact_, order[k + 1]) + " repeats vertex " + std::to_string(order[k]));
    throw InputError(message);
  };
  std::vector<signed char> turn(n);
  std::size_t right = 0;
  for (std::size_t i = 0; i < n; ++i) {
    turn[i] = static_cast<signed char>(orientation(exact_[(i + n - 1) % n], exact_[i], exact_[(i + 1) % n]));
    if (turn[i] == 0)
      refuse("polygon: " + describe(exact_, i) + " is collinear with its neighbours, vertices " +
             std::to_string((i + n - 1) % n) + " and " + std::to_string((i + 1) % n) + "; remove it");
    right += turn[i] < 0;
  }
  if (right == n) refuse("polygon: the vertices are listed clockwise; list them counter-clockwise (reverse the order)");
  // Each left turn is less than a half-turn, so the direction angle passes 0 (from the lower half
  // of the circle of directions, [π, 2π), to the upper, [0, π)) once per revolution. The half of
  // edge a → b by comparisons alone: upper iff b is above a, or level with it and to its right.
  auto upper = [&](std::size_t i) {
    const RationalPoint& a = exact_[i];
    const RationalPoint& b = exact_[(i + 1) % n];
    return b.y > a.y || (b.y == a.y && b.x > a.x);
  };
  std::size_t revolutions = 0;
  bool previous = upper(n - 1);
  for (std::size_t i = 0; i < n; ++i) {
    const bool now = upper(i);
    revolutions += !previous && now;
    previous = now;
  }
  // Not convex: a simple polygon is taken too (docs/model.md §11), validated in O(n log n); a
  // chain whose turns are all left but go round more than once (a pentagram) crosses itself.
  convex_ = right == 0 && revolutions == 1;
  if (!convex_) validate_simple_polygon(exact_, "polygon");
  approx_.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 v{to_double(exact_[i].x), to_double(exact_[i].y)};
    if (!std::isfinite(v.x) || !std::isfinite(v.y))
      throw InputError("polygon: " + describe(exact_, i) + " is too large for double precision");
    approx_.push_back(v);
  }
  // The double-precision parts (offset boundary, sampling) need every edge to survive rounding.
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e = approx_[(i + 1) % n] - approx_[i];
    const double length = std::hypot(e.x, e.y);
    if (!(length > 0) || !std::isfinite(length))
      throw InputError("polygon: edge " + std::to_string(i) + " (vertex " + std::to_string(i) + " to vertex " +
                       std::to_string((i + 1) % n) + ") is too short or too long for double precision");
  }
  squared_diameter_ = calipers_squared_diameter(convex_ ? exact_ : convex_hull(exact_));
  diameter_ = sqrt_to_double(squared_diameter_);
  for (const auto& v : exact_) vertex_mean_.x += v.x, vertex_mean_.y += v.y;
  vertex_mean_.x /= static_cast<long>(n);
  vertex_mean_.y /= static_cast<long>(n);
}

}  // namespace regrasp
