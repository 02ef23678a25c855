#include "certified_boundary.hpp"

namespace regrasp::exact {
namespace {

BallPoint minus(const BallPoint& a, const BallPoint& b, slong p) { return {sub(a.x, b.x, p), sub(a.y, b.y, p)}; }
BallPoint plus_scaled(const BallPoint& a, const Ball& k, const BallPoint& v, slong p) {
  return {add(a.x, mul(k, v.x, p), p), add(a.y, mul(k, v.y, p), p)};
}
void hull_into(BallPoint& acc, const BallPoint& v, slong p) {
  acc.x = hull(acc.x, v.x, p);
  acc.y = hull(acc.y, v.y, p);
}

}  // namespace

CertifiedBoundary::CertifiedBoundary(const Problem& problem, slong prec) : prec_(prec) {
  const auto& poly = problem.polygon;
  const std::size_t n = poly.size();
  // Coordinates relative to v_0 (an exact shift): every condition is invariant under the move
  // of the moment centre (proofs/cofactor_test.md, "Moment centre"), and torques about a point
  // of the polygon keep enclosures tight for a small polygon far from the origin, where the
  // lever arm would multiply every error in a normal.
  origin_ = poly.exact_vertex(0);
  vertices_.reserve(n);
  features_.reserve(2 * n);
  for (std::size_t i = 0; i < n; ++i)
    vertices_.push_back(
        {Ball::of(poly.exact_vertex(i).x - origin_.x, prec), Ball::of(poly.exact_vertex(i).y - origin_.y, prec)});
  const FingerRadius& spec = problem.radius_spec;
  r_ = spec.is_relative() ? sqrt(Ball::of(poly.squared_diameter() / (spec.value() * spec.value()), prec), prec)
                          : Ball::of(spec.value(), prec);
  std::vector<BallPoint> edge(n), outward(n);
  std::vector<Ball> edge_length(n);
  for (std::size_t i = 0; i < n; ++i) {
    edge[i] = minus(vertices_[(i + 1) % n], vertices_[i], prec);
    edge_length[i] = sqrt(add(mul(edge[i].x, edge[i].x, prec), mul(edge[i].y, edge[i].y, prec), prec), prec);
    outward[i] = {div(edge[i].y, edge_length[i], prec), div(neg(edge[i].x), edge_length[i], prec)};
  }
  Ball at(0);
  Ball edges_total(0);
  for (std::size_t i = 0; i < n; ++i) {
    features_.push_back({true, i, at, edge_length[i], edge[i], outward[i], 0, 0});
    at = add(at, edge_length[i], prec);
    edges_total = add(edges_total, edge_length[i], prec);
    const std::size_t j = (i + 1) % n;
    const BallPoint& before = outward[i];
    const BallPoint& after = outward[j];
    // β_j ∈ (0, π): the turn from o_{j−1} to o_j (strict convexity makes the cross positive).
    const Ball beta = atan2(sub(mul(before.x, after.y, prec), mul(before.y, after.x, prec), prec),
                            add(mul(before.x, after.x, prec), mul(before.y, after.y, prec), prec), prec);
    const Ball arc = mul(r_, beta, prec);
    features_.push_back({false, j, at, arc, before, {}, 0, 0});
    at = add(at, arc, prec);
  }
  // L = Σ|e_i| + 2πr: the arcs' angles sum to exactly 2π.
  length_ = add(edges_total, mul(mul(Ball(2), pi(prec), prec), r_, prec), prec);
  std::vector<std::pair<double, double>> extents;
  extents.reserve(features_.size());
  for (Feature& f : features_) {
    f.start_lower = f.start.lower();
    f.end_upper = add(f.start, f.length, prec).upper();
    extents.emplace_back(f.start_lower, f.end_upper);
  }
  extents_ = SpanIndex(extents);
}

FingerEnclosure CertifiedBoundary::enclose(const Rational& lo, const Rational& hi, int* segment) const {
  const slong p = prec_;
  const Ball s = lo == hi ? Ball::of(lo, p) : hull(Ball::of(lo, p), Ball::of(hi, p), p);
  const Ball position = mul(s, length_, p);
  FingerEnclosure out;
  bool any = false;
  int candidates = 0, last_segment = -1;
  const Ball zero(0);
  // Outward double bounds of the positions rule most features out before any ball arithmetic
  // (and, through the index, without looking at them: a polygon may have 10^5 vertices).
  const double position_lower = position.lower(), position_upper = position.upper();
  const auto [first, last] = extents_.candidates(position_lower, position_upper);
  for (std::size_t m = first; m < last; ++m) {
    const Feature& f = features_[m];
    if (position_lower > f.end_upper || position_upper < f.start_lower) continue;
    Ball local;
    if (!intersect(local, sub(position, f.start, p), zero, f.length, p)) continue;
    ++candidates;
    last_segment = f.segment ? static_cast<int>(f.vertex) : -1;
    FingerEnclosure here;
    const BallPoint& v = vertices_[f.vertex];
    if (f.segment) {
      const Ball lambda = div(local, f.length, p);
      here.contact = plus_scaled(v, lambda, f.direction, p);
      here.normal = {neg(f.outward.x), neg(f.outward.y)};
      here.centre = plus_scaled(here.contact, r_, f.outward, p);
    } else {
      Ball sn, c;
      sin_cos(sn, c, div(local, r_, p), p);
      const BallPoint& o = f.direction;
      const BallPoint u{sub(mul(c, o.x, p), mul(sn, o.y, p), p), add(mul(sn, o.x, p), mul(c, o.y, p), p)};
      here.contact = v;
      here.normal = {neg(u.x), neg(u.y)};
      here.centre = plus_scaled(v, r_, u, p);
    }
    if (!any) {
      out = here;
      any = true;
    } else {
      hull_into(out.contact, here.contact, p);
      hull_into(out.normal, here.normal, p);
      hull_into(out.centre, here.centre, p);
    }
  }
  if (segment) *segment = candidates == 1 ? last_segment : -1;
  if (!any) {
    // Rounding cannot leave a parameter of [0, 1] off every feature unless the enclosures are
    // too wide to say anything: return a state that decides nothing.
    Ball everything;
    arb_indeterminate(everything.get());
    out.contact = out.normal = out.centre = {everything, everything};
  }
  return out;
}

}  // namespace regrasp::exact
