#include "certified_boundary.hpp"

#include <algorithm>

#include "certified_locus.hpp"
#include "regrasp/model/input_error.hpp"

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
  for (std::size_t i = 0; i < n; ++i)
    vertices_.push_back(
        {Ball::of(poly.exact_vertex(i).x - origin_.x, prec), Ball::of(poly.exact_vertex(i).y - origin_.y, prec)});
  const FingerRadius& spec = problem.radius_spec;
  r_ = spec.is_relative() ? sqrt(Ball::of(poly.squared_diameter() / (spec.value() * spec.value()), prec), prec)
                          : Ball::of(spec.value(), prec);
  if (poly.is_convex())
    convex_features(poly);
  else
    locus_features(problem);
  index_extents();
}

namespace {

// The edge vectors e_i and unit outward normals o_i of the vertices, in balls.
void edges_of(const std::vector<BallPoint>& vertices, std::vector<BallPoint>& edge, std::vector<Ball>& edge_length,
              std::vector<BallPoint>& outward, slong prec) {
  const std::size_t n = vertices.size();
  edge.resize(n);
  edge_length.resize(n);
  outward.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    edge[i] = minus(vertices[(i + 1) % n], vertices[i], prec);
    edge_length[i] = sqrt(add(mul(edge[i].x, edge[i].x, prec), mul(edge[i].y, edge[i].y, prec), prec), prec);
    outward[i] = {div(edge[i].y, edge_length[i], prec), div(neg(edge[i].x), edge_length[i], prec)};
  }
}

}  // namespace

void CertifiedBoundary::convex_features(const Polygon& poly) {
  const slong prec = prec_;
  const std::size_t n = poly.size();
  features_.reserve(2 * n);
  std::vector<BallPoint> edge, outward;
  std::vector<Ball> edge_length;
  edges_of(vertices_, edge, edge_length, outward, prec);
  Ball at(0);
  Ball edges_total(0);
  for (std::size_t i = 0; i < n; ++i) {
    features_.push_back({true, i, at, edge_length[i], edge[i], outward[i], 0, 0, vertices_[i]});
    at = add(at, edge_length[i], prec);
    edges_total = add(edges_total, edge_length[i], prec);
    const std::size_t j = (i + 1) % n;
    const BallPoint& before = outward[i];
    const BallPoint& after = outward[j];
    // β_j ∈ (0, π): the turn from o_{j−1} to o_j (strict convexity makes the cross positive).
    const Ball beta = atan2(sub(mul(before.x, after.y, prec), mul(before.y, after.x, prec), prec),
                            add(mul(before.x, after.x, prec), mul(before.y, after.y, prec), prec), prec);
    const Ball arc = mul(r_, beta, prec);
    features_.push_back({false, j, at, arc, before, {}, 0, 0, vertices_[j]});
    at = add(at, arc, prec);
  }
  // L = Σ|e_i| + 2πr: the arcs' angles sum to exactly 2π.
  length_ = add(edges_total, mul(mul(Ball(2), pi(prec), prec), r_, prec), prec);
}

void CertifiedBoundary::locus_features(const Problem& problem) {
  convex_ = false;
  const slong prec = prec_;
  // The certificate's enclosures of the pieces' ends are proved at 128 bits at least (its
  // clearance bounds need them); at a lower working precision they are enclosures all the same.
  const slong proof_prec = std::max<slong>(prec, 128);
  LocusCertification proved =
      certify_locus(problem.polygon, problem.squared_radius(), problem.boundary.locus(), proof_prec);
  if (!proved.locus)
    throw InputError("polygon: its finger locus could not be certified (" + proved.failure +
                     "); the exact backend cannot decide on it: use the sampled one");
  std::vector<BallPoint> edge, outward;
  std::vector<Ball> edge_length;
  edges_of(vertices_, edge, edge_length, outward, prec);
  const std::size_t n = vertices_.size();
  Ball at(0);
  for (const CertifiedPiece& p : proved.locus->pieces) {
    const std::size_t i = p.feature.index;
    Ball from = p.from, to = p.to;
    from.at_precision(prec);
    to.at_precision(prec);
    Feature f{
        p.feature.edge, i,      at, mul(sub(to, from, prec), p.feature.edge ? edge_length[i] : r_, prec), {}, {}, 0, 0,
        vertices_[i],   p.notch};
    if (f.segment) {
      // The piece from λ = from to λ = to: its first contact, and the vector to its last.
      f.base = plus_scaled(vertices_[i], from, edge[i], prec);
      f.direction = {mul(sub(to, from, prec), edge[i].x, prec), mul(sub(to, from, prec), edge[i].y, prec)};
      f.outward = outward[i];
    } else {
      // The arc's first direction: o_{j−1} turned by `from`.
      Ball sn, c;
      sin_cos(sn, c, from, prec);
      const BallPoint& o = outward[(i + n - 1) % n];
      f.direction = {sub(mul(c, o.x, prec), mul(sn, o.y, prec), prec),
                     add(mul(sn, o.x, prec), mul(c, o.y, prec), prec)};
    }
    f.from = from, f.to = to;
    if (f.notch) notches_.push_back(features_.size());
    at = add(at, f.length, prec);
    features_.push_back(std::move(f));
  }
  length_ = at;
}

void CertifiedBoundary::index_extents() {
  std::vector<std::pair<double, double>> extents;
  extents.reserve(features_.size());
  for (Feature& f : features_) {
    f.start_lower = f.start.lower();
    f.end_upper = add(f.start, f.length, prec_).upper();
    extents.emplace_back(f.start_lower, f.end_upper);
  }
  extents_ = SpanIndex(extents);
}

FingerEnclosure CertifiedBoundary::at_local(const Feature& f, const Ball& local) const {
  const slong p = prec_;
  FingerEnclosure here;
  const BallPoint& v = f.base;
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
  return here;
}

std::array<FingerEnclosure, 2> CertifiedBoundary::notch_contacts(std::size_t m) const {
  const Feature& before = features_[(m + features_.size() - 1) % features_.size()];
  return {at_local(before, before.length), at_local(features_[m], Ball(0))};
}

FingerEnclosure CertifiedBoundary::enclose(const Rational& lo, const Rational& hi, int* segment) const {
  Sides out;
  enclose_into(lo, hi, false, out, segment);
  return std::move(out.front());
}

CertifiedBoundary::Sides CertifiedBoundary::enclose_sides(const Rational& lo, const Rational& hi) const {
  Sides out;
  enclose_into(lo, hi, true, out, nullptr);
  return out;
}

void CertifiedBoundary::enclose_into(const Rational& lo, const Rational& hi, bool split_at_notches, Sides& out,
                                     int* segment) const {
  const slong p = prec_;
  const Ball s = lo == hi ? Ball::of(lo, p) : hull(Ball::of(lo, p), Ball::of(hi, p), p);
  const Ball position = mul(s, length_, p);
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
    FingerEnclosure here = at_local(f, local);
    if (!convex_) {
      // A position that may reach a notch (this feature's start, or its end where the next
      // starts at one) may be the notch itself, with more contacts than the one enclosed.
      const Feature& next = features_[(m + 1) % features_.size()];
      here.at_notch = (f.notch && !sub(position, f.start, p).positive()) ||
                      (next.notch && !sub(add(f.start, f.length, p), position, p).positive());
    }
    if (out.empty() || (split_at_notches && f.notch)) {
      out.push_back(std::move(here));
      continue;
    }
    FingerEnclosure& acc = out.back();
    hull_into(acc.contact, here.contact, p);
    hull_into(acc.normal, here.normal, p);
    hull_into(acc.centre, here.centre, p);
    acc.at_notch = acc.at_notch || here.at_notch;
  }
  if (segment) *segment = candidates == 1 ? last_segment : -1;
  if (out.empty()) {
    // Rounding cannot leave a parameter of [0, 1] off every feature unless the enclosures are
    // too wide to say anything: return a state that decides nothing.
    Ball everything;
    arb_indeterminate(everything.get());
    out.push_back({{everything, everything}, {everything, everything}, {everything, everything}, false});
  }
}

}  // namespace regrasp::exact
