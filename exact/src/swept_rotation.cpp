// The regions a turn in place sweeps, in balls (proofs/swept_rotation.md).
#include "swept_rotation.hpp"

namespace regrasp::exact {
namespace {

using collision_detail::fold;

Ball cross(const BallXY& u, const BallXY& v) { return u[0] * v[1] - u[1] * v[0]; }
Ball dot(const BallXY& u, const BallXY& v) { return u[0] * v[0] + u[1] * v[1]; }
BallXY minus(const BallXY& u, const BallXY& v) { return {u[0] - v[0], u[1] - v[1]}; }
BallXY rotated(const BallXY& u, const TurnBalls& turn) {
  return {turn.cos * u[0] - turn.sin * u[1], turn.sin * u[0] + turn.cos * u[1]};
}
Truth not_(Truth t) { return t == Truth::yes ? Truth::no : t == Truth::no ? Truth::yes : t; }
Truth at_least_zero(const Ball& b) {
  return b.positive() || b.exactly_zero() ? Truth::yes : b.negative() ? Truth::no : Truth::undecided;
}
Truth either(Truth a, Truth b) {
  if (a == Truth::yes || b == Truth::yes) return Truth::yes;
  return a == Truth::no && b == Truth::no ? Truth::no : Truth::undecided;
}
Truth both(Truth a, Truth b) { return not_(either(not_(a), not_(b))); }

// Whether w (on the circle through w0) lies on the arc w0 sweeps: between w0 and its end w1 the
// way the turn goes, i.e. on the turn's side of both (within a half turn), or of either (beyond).
Truth on_arc(const BallXY& w0, const TurnBalls& turn, const BallXY& w) {
  if (turn.whole == Truth::yes) return Truth::yes;
  const Ball s(turn.sign);
  const Truth after_start = at_least_zero(s * cross(w0, w)),
              before_end = at_least_zero(s * cross(w, rotated(w0, turn)));
  const Truth within = both(after_start, before_end), beyond = either(after_start, before_end);
  Truth out = turn.within_half == Truth::yes  ? within
              : turn.within_half == Truth::no ? beyond
              : within == beyond              ? within
                                              : Truth::undecided;
  if (turn.whole == Truth::undecided && out != Truth::yes) out = Truth::undecided;
  return out;
}

// Whether a point of the circle among `points` (each certainly on it, or undecided) is on the arc.
Truth some_on_arc(const BallXY& w0, const TurnBalls& turn, const std::vector<std::pair<BallXY, Truth>>& points) {
  Truth out = Truth::no;
  for (const auto& [w, exists] : points) fold(out, both(exists, on_arc(w0, turn, w)));
  return out;
}

}  // namespace

TurnBalls::TurnBalls(const Ball& d, slong prec) : delta(d) {
  sin_cos(sin, cos, d, prec);
  sign = d.positive() ? 1 : d.negative() ? -1 : 0;
  Ball size = d;
  if (sign < 0) size = neg(d);
  const Ball half = pi(prec), whole_turn = mul(Ball(2), pi(prec), prec);
  whole = sub(size, whole_turn, prec).negative() ? Truth::no : at_least_zero(sub(size, whole_turn, prec));
  within_half = sub(size, half, prec).positive() ? Truth::no : at_least_zero(sub(half, size, prec));
}

Truth arc_meets_segment(const BallXY& w0, const TurnBalls& turn, const BallXY& a, const BallXY& b, slong prec) {
  // a + s(b − a) on the circle |w| = |w0|: A s² + 2B s + C = 0.
  const BallXY e = minus(b, a);
  const Ball A = dot(e, e), B = dot(a, e), C = dot(a, a) - dot(w0, w0);
  const Ball disc = B * B - A * C;
  if (disc.negative()) return Truth::no;
  if (!disc.positive() && !disc.exactly_zero()) return Truth::undecided;
  const Ball root = sqrt(disc, prec);
  std::vector<std::pair<BallXY, Truth>> points;
  for (const Ball& s : {div(neg(B) - root, A, prec), div(neg(B) + root, A, prec)}) {
    const Truth inside = both(at_least_zero(s), at_least_zero(Ball(1) - s));
    points.push_back({{a[0] + s * e[0], a[1] + s * e[1]}, inside});
  }
  return some_on_arc(w0, turn, points);
}

Truth arc_meets_circle(const BallXY& w0, const TurnBalls& turn, const BallXY& c, const Ball& r2, slong prec) {
  // |w|² = R², |w − c|² = r²: w·c = k|c|, k = (R² − r² + |c|²) / (2|c|), w = kĉ ± h ĉ⊥, h² = R² − k².
  const Ball cc = dot(c, c), R2 = dot(w0, w0);
  if (!cc.positive()) return Truth::undecided;
  const Ball length = sqrt(cc, prec);
  const Ball k = div(R2 - r2 + cc, mul(Ball(2), length, prec), prec);
  const Ball h2 = R2 - k * k;
  if (h2.negative()) return Truth::no;
  if (!h2.positive() && !h2.exactly_zero()) return Truth::undecided;
  const Ball h = sqrt(h2, prec);
  const BallXY unit{div(c[0], length, prec), div(c[1], length, prec)};
  std::vector<std::pair<BallXY, Truth>> points;
  for (const Ball& side : {h, neg(h)})
    points.push_back({{k * unit[0] - side * unit[1], k * unit[1] + side * unit[0]}, Truth::yes});
  return some_on_arc(w0, turn, points);
}

Truth turned_polygon_meets(const std::vector<BallXY>& poly, const TurnBalls& turn, const std::vector<BallXY>& o,
                           slong prec) {
  using namespace collision_detail;
  const BallArith a{prec};
  std::vector<BallXY> end;
  for (const BallXY& v : poly) end.push_back(rotated(v, turn));
  const TurnBalls back(neg(turn.delta), prec);
  Truth out = Truth::no;
  const std::size_t n = poly.size(), m = o.size();
  // The first contact (proofs/swept_rotation.md, claim 2): a vertex's arc meets an edge of `o`,
  // or a vertex of `o` lies in the region; the edges at the end are a certain meeting too. The
  // start is apart from `o` (the caller's certified static question), which settles its edges, a
  // vertex of `o` in it and it in `o` — exactly, where balls could not tell a collinear pair apart.
  for (std::size_t j = 0; j < m && out != Truth::yes; ++j) {
    const BallXY& p = o[j];
    const BallXY& q = o[(j + 1) % m];
    for (std::size_t i = 0; i < n && out != Truth::yes; ++i) {
      fold(out, segments_meet(end[i], end[(i + 1) % n], p, q, a));
      fold(out, arc_meets_segment(poly[i], turn, p, q, prec));
    }
  }
  // A vertex of `o` in the region: turned back over the turn, it meets the polygon at the start.
  for (std::size_t j = 0; j < m && out != Truth::yes; ++j) {
    fold(out, inside(o[j], end, a));
    for (std::size_t i = 0; i < n && out != Truth::yes; ++i)
      fold(out, arc_meets_segment(o[j], back, poly[i], poly[(i + 1) % n], prec));
  }
  return out;
}

Truth turned_disc_meets(const BallXY& centre, const Ball& r, const TurnBalls& turn, const std::vector<BallXY>& o,
                        slong prec) {
  using namespace collision_detail;
  const BallArith a{prec};
  const Ball r2 = r * r;
  const BallXY end = rotated(centre, turn);
  Truth out = Truth::no;  // the start is apart (the caller's static question)
  const std::size_t m = o.size();
  for (std::size_t j = 0; j < m && out != Truth::yes; ++j) {
    const BallXY& p = o[j];
    const BallXY& q = o[(j + 1) % m];
    // The arc within r of the edge: an end of it within r, or it crosses the edge, the edge's
    // sides moved out by r, or the circles of radius r about the edge's ends.
    fold(out, disc_meets_segment(end, r2, p, q, a));
    fold(out, arc_meets_segment(centre, turn, p, q, prec));
    fold(out, arc_meets_circle(centre, turn, p, r2, prec));
    const BallXY e = minus(q, p);
    const Ball length = sqrt(dot(e, e), prec);
    const BallXY shift{div(neg(e[1]) * r, length, prec), div(e[0] * r, length, prec)};
    for (const Ball& side : {Ball(1), Ball(-1)}) {
      const BallXY d{side * shift[0], side * shift[1]};
      fold(out, arc_meets_segment(centre, turn, {p[0] + d[0], p[1] + d[1]}, {q[0] + d[0], q[1] + d[1]}, prec));
    }
  }
  return out;
}

Truth turned_points_leave(const std::vector<BallXY>& points, const Ball& margin, const TurnBalls& turn,
                          const std::array<Ball, 4>& box, slong prec) {
  // Each point's arc reaches along each axis direction its radius when the arc holds that
  // direction, else as far as an end.
  Truth out = Truth::no;
  const std::array<BallXY, 4> axes{{{Ball(-1), Ball(0)}, {Ball(0), Ball(-1)}, {Ball(1), Ball(0)}, {Ball(0), Ball(1)}}};
  for (const BallXY& w : points) {
    const Ball radius = sqrt(dot(w, w), prec);
    const BallXY end = rotated(w, turn);
    for (int k = 0; k < 4; ++k) {
      // How far beyond the side (positive: out) the arc reaches along this axis.
      const Ball side = k < 2 ? neg(box[k]) : box[k];
      const BallXY along{axes[k][0] * radius, axes[k][1] * radius};
      const Truth start_out = at_least_zero(dot(axes[k], w) + margin - side);
      const Truth end_out = at_least_zero(dot(axes[k], end) + margin - side);
      const Truth top_out = both(on_arc(w, turn, along), at_least_zero(radius + margin - side));
      fold(out, either(either(start_out, end_out), top_out));
    }
  }
  return out;
}

}  // namespace regrasp::exact
