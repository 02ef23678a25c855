#include "locus_junction.hpp"

namespace regrasp::exact {

namespace {

struct Line {
  BallPoint normal;  // the edge's unnormalised outward normal m = (e_y, −e_x), exact
  Ball offset;       // m · x = offset on the offset line: m · v + r |m|
};

Line offset_line(const std::vector<RationalPoint>& v, std::size_t i, const Ball& r, slong prec) {
  const RationalPoint& a = v[i];
  const RationalPoint& b = v[(i + 1) % v.size()];
  const Rational mx = b.y - a.y, my = a.x - b.x;
  const Ball m2 = Ball::of(Rational(mx * mx + my * my), prec);
  return {{Ball::of(mx, prec), Ball::of(my, prec)},
          add(Ball::of(Rational(mx * a.x + my * a.y), prec), mul(r, sqrt(m2, prec), prec), prec)};
}

BallPoint vertex(const std::vector<RationalPoint>& v, std::size_t j, slong prec) {
  return {Ball::of(v[j].x, prec), Ball::of(v[j].y, prec)};
}

// Two lines m_a · x = c_a, m_b · x = c_b, by Cramer; nothing if parallel.
std::optional<BallPoint> lines_meet(const Line& a, const Line& b, slong prec) {
  const Ball det = sub(mul(a.normal.x, b.normal.y, prec), mul(a.normal.y, b.normal.x, prec), prec);
  if (det.sign() == Sign::zero || det.sign() == Sign::undecided) return std::nullopt;
  return BallPoint{div(sub(mul(a.offset, b.normal.y, prec), mul(b.offset, a.normal.y, prec), prec), det, prec),
                   div(sub(mul(a.normal.x, b.offset, prec), mul(b.normal.x, a.offset, prec), prec), det, prec)};
}

// The two points of line `l` at distance r from c: the line through p0 = c_l m / |m|² with
// direction d = (−m_y, m_x), λ from |p0 + λ d − c|² = r².
std::optional<std::array<BallPoint, 2>> line_meets_circle(const Line& l, const BallPoint& c, const Ball& r2,
                                                          slong prec) {
  const Ball m2 = add(mul(l.normal.x, l.normal.x, prec), mul(l.normal.y, l.normal.y, prec), prec);
  const Ball k = div(l.offset, m2, prec);
  const BallPoint f{sub(mul(k, l.normal.x, prec), c.x, prec), sub(mul(k, l.normal.y, prec), c.y, prec)};
  const BallPoint d{neg(l.normal.y), l.normal.x};
  // |d|² λ² + 2 (f·d) λ + |f|² − r² = 0, |d|² = m2.
  const Ball half_b = add(mul(f.x, d.x, prec), mul(f.y, d.y, prec), prec);
  const Ball c0 = sub(add(mul(f.x, f.x, prec), mul(f.y, f.y, prec), prec), r2, prec);
  const Ball disc = sub(mul(half_b, half_b, prec), mul(m2, c0, prec), prec);
  if (!disc.positive()) return std::nullopt;
  const Ball root = sqrt(disc, prec);
  std::array<BallPoint, 2> out;
  for (int s = 0; s < 2; ++s) {
    const Ball lambda = div(s == 0 ? sub(neg(half_b), root, prec) : add(neg(half_b), root, prec), m2, prec);
    out[static_cast<std::size_t>(s)] = {add(add(c.x, f.x, prec), mul(lambda, d.x, prec), prec),
                                        add(add(c.y, f.y, prec), mul(lambda, d.y, prec), prec)};
  }
  return out;
}

// The two points at distance r from both a and b: the midpoint ± h·perp(b − a), h² = r²/|b − a|² − 1/4.
std::optional<std::array<BallPoint, 2>> circles_meet(const BallPoint& a, const BallPoint& b, const Ball& r2,
                                                     slong prec) {
  const BallPoint d{sub(b.x, a.x, prec), sub(b.y, a.y, prec)};
  const Ball d2 = add(mul(d.x, d.x, prec), mul(d.y, d.y, prec), prec);
  const Ball h2 = sub(div(r2, d2, prec), div(Ball(1), Ball(4), prec), prec);
  if (!h2.positive()) return std::nullopt;
  const Ball h = sqrt(h2, prec);
  const BallPoint mid{div(add(a.x, b.x, prec), Ball(2), prec), div(add(a.y, b.y, prec), Ball(2), prec)};
  return std::array<BallPoint, 2>{BallPoint{sub(mid.x, mul(h, d.y, prec), prec), add(mid.y, mul(h, d.x, prec), prec)},
                                  BallPoint{add(mid.x, mul(h, d.y, prec), prec), sub(mid.y, mul(h, d.x, prec), prec)}};
}

// Of two candidates, the one nearer `near`, if their enclosures are apart (else a tangency).
std::optional<BallPoint> nearer(const std::array<BallPoint, 2>& c, Vec2 near) {
  auto apart = [](const Ball& p, const Ball& q) { return p.upper() < q.lower() || q.upper() < p.lower(); };
  if (!apart(c[0].x, c[1].x) && !apart(c[0].y, c[1].y)) return std::nullopt;
  auto distance = [&](const BallPoint& p) { return std::hypot(p.x.mid() - near.x, p.y.mid() - near.y); };
  return distance(c[0]) <= distance(c[1]) ? c[0] : c[1];
}

}  // namespace

std::optional<BallPoint> junction_centre(const std::vector<RationalPoint>& vertices, const Rational& squared_radius,
                                         TouchedFeature a, TouchedFeature b, Vec2 near, slong prec) {
  const Ball r2 = Ball::of(squared_radius, prec);
  const Ball r = sqrt(r2, prec);
  if (!a.edge && b.edge) std::swap(a, b);
  if (a.edge && b.edge)
    return lines_meet(offset_line(vertices, a.index, r, prec), offset_line(vertices, b.index, r, prec), prec);
  const auto candidates =
      a.edge ? line_meets_circle(offset_line(vertices, a.index, r, prec), vertex(vertices, b.index, prec), r2, prec)
             : circles_meet(vertex(vertices, a.index, prec), vertex(vertices, b.index, prec), r2, prec);
  if (!candidates) return std::nullopt;
  return nearer(*candidates, near);
}

Ball squared_distance_below(const BallPoint& q, const BallPoint& a, const BallPoint& b, slong prec) {
  const BallPoint d{sub(b.x, a.x, prec), sub(b.y, a.y, prec)}, f{sub(q.x, a.x, prec), sub(q.y, a.y, prec)};
  const Ball d2 = add(mul(d.x, d.x, prec), mul(d.y, d.y, prec), prec);
  const Ball along = add(mul(f.x, d.x, prec), mul(f.y, d.y, prec), prec);  // t·|d|²
  const bool before = along.negative(), after = sub(along, d2, prec).positive();
  if (before || after) {
    const BallPoint& end = before ? a : b;
    const Ball ex = sub(q.x, end.x, prec), ey = sub(q.y, end.y, prec);
    return add(mul(ex, ex, prec), mul(ey, ey, prec), prec);
  }
  const Ball c = sub(mul(f.x, d.y, prec), mul(f.y, d.x, prec), prec);  // |f × d|
  return div(mul(c, c, prec), d2, prec);
}

bool notch_is_isolated(const std::vector<RationalPoint>& vertices, const Rational& squared_radius,
                       const BallPoint& centre, const std::array<TouchedFeature, 2>& touched, slong prec,
                       const std::vector<int>* candidates) {
  const std::size_t n = vertices.size();
  auto touches = [&](std::size_t edge) {
    for (const TouchedFeature& f : touched)
      if (f.edge ? f.index == edge : f.index == edge || f.index == (edge + 1) % n) return true;
    return false;
  };
  const Ball r2 = Ball::of(squared_radius, prec);
  std::vector<int> every;
  if (!candidates) {
    for (std::size_t i = 0; i < n; ++i) every.push_back(static_cast<int>(i));
    candidates = &every;
  }
  for (const int e : *candidates) {
    const auto i = static_cast<std::size_t>(e);
    if (touches(i)) continue;
    const Ball d2 =
        squared_distance_below(centre, vertex(vertices, i, prec), vertex(vertices, (i + 1) % n, prec), prec);
    if (!sub(d2, r2, prec).positive()) return false;
  }
  return true;
}

std::array<TouchedFeature, 2> notch_features(const FingerLocus& locus, std::size_t k) {
  const std::size_t at = locus.notches.at(k);
  const LocusPiece& before = locus.pieces[(at + locus.pieces.size() - 1) % locus.pieces.size()];
  const LocusPiece& after = locus.pieces[at];
  return {TouchedFeature{before.kind == LocusPiece::Kind::segment, before.feature},
          TouchedFeature{after.kind == LocusPiece::Kind::segment, after.feature}};
}

}  // namespace regrasp::exact
