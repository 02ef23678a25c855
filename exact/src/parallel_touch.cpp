#include "parallel_touch.hpp"

#include "regrasp/model/placement.hpp"

namespace regrasp::exact {

std::optional<FingerOnEdge> finger_on_edge(const Problem& problem, const CertifiedBoundary& boundary,
                                           const RationalPoint& at, double lo, double hi) {
  int segment = -1;
  const FingerEnclosure f = boundary.enclose(exact_rational(lo), exact_rational(hi), &segment);
  if (segment < 0) return std::nullopt;
  const auto& v = problem.polygon.exact_vertices();
  const std::size_t n = v.size(), i = static_cast<std::size_t>(segment);
  const RationalPoint& mean = vertex_mean(problem.polygon);
  // The boundary's positions are relative to its origin.
  const Rational ox = boundary.origin().x - mean.x + at.x, oy = boundary.origin().y - mean.y + at.y;
  return FingerOnEdge{v[i].x - mean.x + at.x,
                      v[i].y - mean.y + at.y,
                      v[(i + 1) % n].x - v[i].x,
                      v[(i + 1) % n].y - v[i].y,
                      {ox + exact_rational(f.centre.x.lower()), ox + exact_rational(f.centre.x.upper())},
                      {oy + exact_rational(f.centre.y.lower()), oy + exact_rational(f.centre.y.upper())},
                      4 * problem.squared_radius()};
}

namespace {

// For a line through q along u parallel to the finger's edge, with normal m = (−u_y, u_x): the
// centre's m-coordinate relative to q is k + σ r|m|, σ the sign of m·(d_y, −d_x) (the edge's
// outward normal: the polygon is counter-clockwise). Returns k and σ (0 when not parallel).
std::pair<Rational, int> across(const FingerOnEdge& f, const Rational& qx, const Rational& qy, const Rational& ux,
                                const Rational& uy) {
  if (sgn(Rational(ux * f.dy - uy * f.dx)) != 0) return {Rational(0), 0};
  const Rational mx = -uy, my = ux;
  return {Rational(mx * (f.ax - qx) + my * (f.ay - qy)), sgn(Rational(mx * f.dy - my * f.dx))};
}

}  // namespace

bool disc_meets_parallel_edge(const FingerOnEdge& f, const Obstacle& obstacle) {
  const auto& o = obstacle.exact_vertices();
  for (std::size_t j = 0; j < o.size(); ++j) {
    const RationalPoint& q = o[j];
    const Rational ux = o[(j + 1) % o.size()].x - q.x, uy = o[(j + 1) % o.size()].y - q.y;
    const auto [k, sigma] = across(f, q.x, q.y, ux, uy);
    // |k + σ r√M| ≤ r√M (M = |m|² = |u|²): k on the side of −σ (or 0) and k² ≤ 4r²M.
    const Rational M = ux * ux + uy * uy;
    if (sigma == 0 || sgn(k) == sigma || k * k > f.four_r2 * M) continue;
    // The foot of the centre on the line within the edge: u·(c − q) in [0, |u|²] at every corner
    // of the centre's enclosure (it is affine in c).
    bool on_edge = true;
    for (const Rational& x : f.cx)
      for (const Rational& y : f.cy) {
        const Rational along = ux * (x - q.x) + uy * (y - q.y);
        on_edge = on_edge && sgn(along) >= 0 && along <= M;
      }
    if (on_edge) return true;
  }
  return false;
}

bool disc_leaves_by_parallel_side(const FingerOnEdge& f, const BoundingRectangle& b) {
  // Each side as a line through a corner along u, counter-clockwise round the rectangle, so that
  // m = (−u_y, u_x) is a unit vector into it: the centre's inward distance is k + σr, and the
  // disc reaches the side or beyond iff k + σr ≤ r.
  const std::array<std::array<Rational, 4>, 4> sides{{{b.xmin, b.ymin, Rational(1), Rational(0)},
                                                      {b.xmax, b.ymin, Rational(0), Rational(1)},
                                                      {b.xmax, b.ymax, Rational(-1), Rational(0)},
                                                      {b.xmin, b.ymax, Rational(0), Rational(-1)}}};
  for (const auto& side : sides) {
    const auto [k, sigma] = across(f, side[0], side[1], side[2], side[3]);
    // σ = +1: k ≤ 0; σ = −1: k ≤ 2r, i.e. k ≤ 0 or k² ≤ 4r².
    if (sigma != 0 && (sgn(k) <= 0 || (sigma < 0 && k * k <= f.four_r2))) return true;
  }
  return false;
}

}  // namespace regrasp::exact
