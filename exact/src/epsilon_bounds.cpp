#include "epsilon_bounds.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <CGAL/mpq_class.h>

namespace regrasp::exact {
namespace {

using Vec = std::array<Ball, 3>;

Vec vec(const WrenchT<Ball>& w) { return {w.fx, w.fy, w.torque}; }

Vec minus(const Vec& a, const Vec& b, slong prec) {
  return {sub(a[0], b[0], prec), sub(a[1], b[1], prec), sub(a[2], b[2], prec)};
}

Vec cross(const Vec& a, const Vec& b, slong prec) {
  return {sub(mul(a[1], b[2], prec), mul(a[2], b[1], prec), prec),
          sub(mul(a[2], b[0], prec), mul(a[0], b[2], prec), prec),
          sub(mul(a[0], b[1], prec), mul(a[1], b[0], prec), prec)};
}

Ball dot(const Vec& a, const Vec& b, slong prec) {
  return add(add(mul(a[0], b[0], prec), mul(a[1], b[1], prec), prec), mul(a[2], b[2], prec), prec);
}

// What one triple's plane bounds: `lower` the origin's signed distance to it (positive on the side
// away from the other wrenches), if the triple may span a facet; `upper` the support value
// max_k y·w_k at its unit normal y.
struct PlaneBounds {
  double lower = std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  bool unbounded_below = false;  // the plane may be undefined (three wrenches nearly on a line)
};

// The normal of the plane through w_a, w_b, w_c: with w_a and w_b of one force the plane holds the
// torque axis e_3 and its normal is e_3 × (w_c − w_a), from the forces alone.
Vec plane_normal(const std::vector<Vec>& w, std::size_t a, std::size_t b, std::size_t c, bool shared, slong prec) {
  if (!shared) return cross(minus(w[b], w[a], prec), minus(w[c], w[a], prec), prec);
  return {neg(sub(w[c][1], w[a][1], prec)), sub(w[c][0], w[a][0], prec), Ball(0)};
}

PlaneBounds plane_bounds(const std::vector<Vec>& w, std::size_t a, std::size_t b, std::size_t c, bool shared,
                         slong prec) {
  PlaneBounds out;
  const Vec normal = plane_normal(w, a, b, c, shared, prec);
  // Which side of the plane the other wrenches are on: certainly both means no facet.
  bool above = false, below = false;
  for (std::size_t k = 0; k < w.size(); ++k) {
    if (k == a || k == b || k == c) continue;
    const Ball side = dot(normal, minus(w[k], w[a], prec), prec);
    above = above || side.positive();
    below = below || side.negative();
  }
  if (above && below) return out;
  const Ball squared = dot(normal, normal, prec);
  if (!squared.positive()) {
    // Three wrenches exactly on a line span no plane; nearly on one, the plane may be any.
    out.unbounded_below = !squared.exactly_zero();
    return out;
  }
  const Ball length = sqrt(squared, prec);
  // The outward orientation puts the others on the negative side; unknown, both are tried (each
  // unit y bounds ε from above, and the smaller signed distance bounds it from below).
  for (const int orientation : {1, -1}) {
    if ((orientation == 1 && above) || (orientation == -1 && below)) continue;
    const auto along = [&](const Vec& v) {
      const Ball d = div(dot(normal, v, prec), length, prec);
      return orientation == 1 ? d : neg(d);
    };
    out.lower = std::min(out.lower, along(w[a]).lower());
    double support = -std::numeric_limits<double>::infinity();
    for (const Vec& v : w) support = std::max(support, along(v).upper());
    out.upper = std::min(out.upper, support);
  }
  return out;
}

}  // namespace

QualityFrame quality_frame(const Problem& problem, const CertifiedBoundary& b) {
  const slong prec = b.precision();
  const Polygon& p = problem.polygon;
  const RationalPoint& m = p.vertex_mean();
  Rational farthest(0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Rational dx = p.exact_vertex(i).x - m.x, dy = p.exact_vertex(i).y - m.y;
    farthest = std::max(farthest, Rational(dx * dx + dy * dy));
  }
  return {{Ball::of(m.x - b.origin().x, prec), Ball::of(m.y - b.origin().y, prec)},
          div(Ball(1), sqrt(Ball::of(farthest, prec), prec), prec)};
}

WrenchT<Ball> scaled_wrench(const FingerEnclosure& f, const QualityFrame& frame, slong prec) {
  const Ball px = sub(f.contact.x, frame.centre.x, prec), py = sub(f.contact.y, frame.centre.y, prec);
  const Ball torque = sub(mul(px, f.normal.y, prec), mul(py, f.normal.x, prec), prec);
  return {f.normal.x, f.normal.y, mul(torque, frame.inverse_scale, prec)};
}

EpsilonBounds epsilon_bounds(const std::vector<WrenchT<Ball>>& wrenches, slong prec, const std::vector<int>* force) {
  const auto same = [&](std::size_t i, std::size_t j) {
    return force && (*force)[i] >= 0 && (*force)[i] == (*force)[j];
  };
  std::vector<Vec> w;
  w.reserve(wrenches.size());
  for (const auto& x : wrenches) w.push_back(vec(x));
  double lower = std::numeric_limits<double>::infinity(), upper = lower, largest = 0;
  bool unbounded_below = false;
  for (std::size_t a = 0; a < w.size(); ++a) {
    largest = std::max(largest, sqrt(dot(w[a], w[a], prec), prec).upper());
    for (std::size_t b = a + 1; b < w.size(); ++b)
      for (std::size_t c = b + 1; c < w.size(); ++c) {
        // The pair of one force first, if there is one.
        const PlaneBounds p = same(a, b)   ? plane_bounds(w, a, b, c, true, prec)
                              : same(a, c) ? plane_bounds(w, a, c, b, true, prec)
                              : same(b, c) ? plane_bounds(w, b, c, a, true, prec)
                                           : plane_bounds(w, a, b, c, false, prec);
        lower = std::min(lower, p.lower);
        upper = std::min(upper, p.upper);
        unbounded_below = unbounded_below || p.unbounded_below;
      }
  }
  // ε ≥ 0 by definition (0 without form closure), and the ball lies within the wrenches' reach.
  EpsilonBounds out;
  out.lower = unbounded_below || !(lower > 0) || std::isinf(lower) ? 0.0 : lower;
  out.upper = std::max(0.0, std::min(upper, largest));
  return out;
}

}  // namespace regrasp::exact
