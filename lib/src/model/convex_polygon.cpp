#include "regrasp/model/convex_polygon.hpp"

#include <cmath>
#include <utility>
#include <string>

#include "regrasp/model/input_error.hpp"

namespace regrasp {
namespace {

std::string describe(const std::vector<RationalPoint>& v, std::size_t i) {
  return "vertex " + std::to_string(i) + " (" + to_message_string(v[i].x) + ", " + to_message_string(v[i].y) + ")";
}

}  // namespace

int orientation(const RationalPoint& a, const RationalPoint& b, const RationalPoint& c) {
  Rational det = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  return sgn(det);
}

ConvexPolygon::ConvexPolygon(std::vector<RationalPoint> vertices) : exact_(std::move(vertices)) {
  const std::size_t n = exact_.size();
  if (n < 3)
    throw InputError("polygon: needs at least 3 vertices, got " + std::to_string(n));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (exact_[i] == exact_[j])
        throw InputError("polygon: " + describe(exact_, j) + " repeats vertex " + std::to_string(i));
  int left = 0, right = 0;
  for (std::size_t i = 0; i < n; ++i) {
    int o = orientation(exact_[(i + n - 1) % n], exact_[i], exact_[(i + 1) % n]);
    if (o == 0)
      throw InputError("polygon: " + describe(exact_, i) + " is collinear with its neighbours, vertices " +
                       std::to_string((i + n - 1) % n) + " and " + std::to_string((i + 1) % n) +
                       "; remove it");
    (o > 0 ? left : right) += 1;
  }
  if (right == static_cast<int>(n))
    throw InputError("polygon: the vertices are listed clockwise; list them counter-clockwise (reverse the order)");
  // Strict convexity with one turn (docs/model.md §1): every vertex strictly left of every edge it is
  // not on. This also rejects a pentagram, whose consecutive turns are all left.
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t i1 = (i + 1) % n;
    for (std::size_t k = 0; k < n; ++k) {
      if (k == i || k == i1) continue;
      if (orientation(exact_[i], exact_[i1], exact_[k]) <= 0)
        throw InputError("polygon: not convex: " + describe(exact_, k) + " is not strictly left of edge " +
                         std::to_string(i) + " (vertex " + std::to_string(i) + " to vertex " +
                         std::to_string(i1) + ")");
    }
  }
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
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      Rational dx = exact_[i].x - exact_[j].x, dy = exact_[i].y - exact_[j].y;
      Rational d2 = dx * dx + dy * dy;
      if (d2 > squared_diameter_) squared_diameter_ = d2;
    }
  diameter_ = sqrt_to_double(squared_diameter_);
  for (const auto& v : exact_) vertex_mean_.x += v.x, vertex_mean_.y += v.y;
  vertex_mean_.x /= static_cast<long>(n);
  vertex_mean_.y /= static_cast<long>(n);
}

}  // namespace regrasp
