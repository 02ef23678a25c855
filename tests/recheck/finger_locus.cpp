// The finger locus Γ of a simple polygon (docs/model.md §2's note on simple polygons), built by
// this checker's own means and nothing of the library's: every offset segment S_i and every
// convex vertex's arc A_j is cut at each point where a disc centred on it comes within r of
// another edge (an outer offset line's or a vertex circle's crossing, a superset of the true
// cuts), each stretch between two cuts is kept when a disc at its middle point is clear of the
// polygon, and the kept stretches are linked end to start into cycles. Γ is the cycle through the
// point farthest in a generic direction (on the arc of the one vertex extreme in it), which lies
// on the unbounded component's boundary; the others bound closed pockets. Everything is in MPFI
// intervals, and whatever the intervals cannot order or classify is refused (std::runtime_error),
// never guessed. Part of the independent re-checker (recheck.hpp).
#include <algorithm>
#include <stdexcept>
#include <tuple>

#include "recheck_parts.hpp"

namespace recheck::detail {

namespace {

bool overlaps(const Iv& a, const Iv& b) {
  return mpfr_lessequal_p(&a.p()->left, &b.p()->right) && mpfr_lessequal_p(&b.p()->left, &a.p()->right);
}
bool overlaps(const Point& a, const Point& b) { return overlaps(a.x, b.x) && overlaps(a.y, b.y); }
// Whether a lies certainly below b.
bool below(const Iv& a, const Iv& b) { return mpfr_less_p(&a.p()->right, &b.p()->left); }
Q exact_of(mpfr_srcptr x) {
  mpq_t q;
  mpq_init(q);
  mpfr_get_q(q, x);
  Q out(q);
  mpq_clear(q);
  return out;
}
// A rational strictly between a and b (a certainly below b).
Q between(const Iv& a, const Iv& b) { return (exact_of(&a.p()->right) + exact_of(&b.p()->left)) / 2; }

// An outer offset line o·x = c (o the unit outward normal of edge `edge`).
struct Line {
  std::size_t edge = 0;
  Point o;
  Iv c;
};

}  // namespace

class Locus::Builder {
 public:
  Builder(const std::vector<std::array<Q, 2>>& v, const Q& r2, long prec)
      : q_(v), r2_(r2), prec_(prec), r_(root(Iv::of(r2, prec))) {
    const std::size_t n = v.size();
    for (const auto& p : v) v_.push_back({Iv::of(p[0], prec), Iv::of(p[1], prec)});
    for (std::size_t i = 0; i < n; ++i) {
      e_.push_back(minus(v_[(i + 1) % n], v_[i]));
      len_.push_back(root(dot(e_[i], e_[i])));
      out_.push_back({e_[i].y / len_[i], -e_[i].x / len_[i]});
    }
    for (std::size_t j = 0; j < n; ++j) beta_.push_back(arccos(dot(out_[(j + n - 1) % n], out_[j])));
    // Each edge's outer offset line (collinear edges' coincide: their bands, below, are apart).
    for (std::size_t k = 0; k < n; ++k) lines_.push_back({k, out_[k], dot(out_[k], v_[k]) + r_});
  }

  // Every stretch of every feature whose discs are clear of the polygon, not yet linked.
  std::vector<LocusPiece> stretches() const {
    std::vector<LocusPiece> out;
    for (std::size_t i = 0; i < n(); ++i) keep_clear({true, i}, segment_cuts(i), Iv::of(Q(1), prec_), out);
    for (std::size_t j = 0; j < n(); ++j)
      if (convex_vertex(q_, j)) keep_clear({false, j}, arc_cuts(j), beta_[j], out);
    return out;
  }

  // The point of feature f at parameter x (λ on an edge, the angle from o_{j−1} on an arc).
  Point centre(const Feature& f, const Iv& x) const {
    if (f.edge) return plus(plus(v_[f.index], scaled(r_, out_[f.index])), scaled(x, e_[f.index]));
    return plus(v_[f.index], scaled(r_, direction(f.index, x)));
  }
  // The outward direction on arc j at angle φ from o_{j−1}, turning counter-clockwise.
  Point direction(std::size_t j, const Iv& phi) const {
    Iv c(prec_), s(prec_);
    mpfi_cos(c.p(), phi.p());
    mpfi_sin(s.p(), phi.p());
    const Point& o = out_[(j + n() - 1) % n()];
    return {c * o.x - s * o.y, c * o.y + s * o.x};
  }

  // A direction w in which one vertex alone is farthest, that vertex, and w's angle on its arc:
  // w then lies strictly inside the vertex's normal cone, the point v_j + r·w/|w| is the farthest
  // of P ⊕ D_r in w, so it lies on Γ, and its disc touches v_j alone, so it lies inside a stretch.
  std::pair<std::size_t, Iv> extreme() const {
    for (long k = 7;; k += 2) {
      const Q wx(-1), wy(1, k);
      std::vector<Q> heights;
      for (const auto& p : q_) heights.push_back(wx * p[0] + wy * p[1]);
      const auto top = std::max_element(heights.begin(), heights.end());
      if (std::count(heights.begin(), heights.end(), *top) != 1) continue;
      const auto j = static_cast<std::size_t>(top - heights.begin());
      const Point w{Iv::of(wx, prec_), Iv::of(wy, prec_)};
      const Point u = scaled(Iv::of(Q(1), prec_) / root(dot(w, w)), w);
      return {j, arccos(dot(u, out_[(j + n() - 1) % n()]))};
    }
  }

  std::size_t n() const { return q_.size(); }
  const Iv& r() const { return r_; }
  const Iv& length(std::size_t i) const { return len_[i]; }
  const Point& vertex(std::size_t j) const { return v_[j]; }
  const Point& edge(std::size_t i) const { return e_[i]; }
  const Point& outward(std::size_t i) const { return out_[i]; }
  const std::vector<std::array<Q, 2>>& exact() const { return q_; }
  long prec() const { return prec_; }

 private:
  Q exact_cross(std::size_t i, const std::array<Q, 2>& p) const {
    const auto &a = q_[i], &b = q_[(i + 1) % n()];
    return (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
  }
  Q squared_length(std::size_t i) const {
    const auto &a = q_[i], &b = q_[(i + 1) % n()];
    return (b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]);
  }
  // Whether x's foot on edge k certainly falls outside the edge (its disc then meets the edge,
  // if at all, at an end: a vertex circle's cut, not this line's).
  bool off_band(const Point& x, std::size_t k) const {
    const Iv along = dot(minus(x, v_[k]), e_[k]);
    return along.sign() == -1 || (along - dot(e_[k], e_[k])).sign() == 1;
  }

  // The λ ∈ (0, 1) at which S_i's line meets another outer offset or a vertex circle (a circle
  // that only touches the line makes no cut: its open disc misses the line).
  std::vector<Iv> segment_cuts(std::size_t i) const {
    std::vector<Iv> cuts;
    const Point p0 = plus(v_[i], scaled(r_, out_[i]));
    auto add = [&](const Iv& lambda) {
      const Iv rest = Iv::of(Q(1), prec_) - lambda;
      if (lambda.sign() == -1 || rest.sign() == -1) return;
      if (lambda.sign() != 1 || rest.sign() != 1) throw std::runtime_error("a cut at an end of an offset segment");
      cuts.push_back(lambda);
    };
    for (const Line& l : lines_) {
      if (parallel(i, l.edge)) continue;  // its own line among them
      const Iv lambda = (l.c - dot(l.o, p0)) / dot(l.o, e_[i]);
      if (lambda.sign() == -1 || (Iv::of(Q(1), prec_) - lambda).sign() == -1) continue;
      if (!off_band(plus(p0, scaled(lambda, e_[i])), l.edge)) add(lambda);
    }
    for (std::size_t m = 0; m < n(); ++m) {
      if (m == i || m == (i + 1) % n() || tangent_to_segment_line(i, m)) continue;  // own ends touch at λ = 0, 1
      // |p0 + λe − v_m|² = r²: Aλ² + 2Bλ + C = 0.
      const Point w = minus(p0, v_[m]);
      const Iv a = dot(e_[i], e_[i]), b = dot(e_[i], w), c = dot(w, w) - Iv::of(r2_, prec_);
      const Iv disc = b * b - a * c;
      if (disc.sign() == -1) continue;
      if (disc.sign() != 1) throw std::runtime_error("a vertex circle grazes an offset segment's line");
      add((-b - root(disc)) / a);
      add((-b + root(disc)) / a);
    }
    return cuts;
  }
  bool parallel(std::size_t i, std::size_t k) const {
    const auto &a = q_[i], &b = q_[(i + 1) % n()], &c = q_[k], &d = q_[(k + 1) % n()];
    return (b[0] - a[0]) * (d[1] - c[1]) - (b[1] - a[1]) * (d[0] - c[0]) == 0;
  }
  // Whether v_m lies exactly r from S_i's line (on edge i's line, or 2r outside it): exactly,
  // from the rationals (o_i·(v_m − v_i) = −cross(e_i, v_m − v_i)/|e_i|).
  bool tangent_to_segment_line(std::size_t i, std::size_t m) const {
    const Q c = exact_cross(i, q_[m]);
    return c == 0 || (c < 0 && c * c == 4 * r2_ * squared_length(i));
  }

  // The angles in (0, β_j) at which A_j meets an outer offset or another vertex circle.
  std::vector<Iv> arc_cuts(std::size_t j) const {
    std::vector<Iv> cuts;
    const std::size_t before = (j + n() - 1) % n();
    auto add = [&](const Point& x, std::optional<std::size_t> band) {
      if (band && off_band(x, *band)) return;
      const Point u = scaled(Iv::of(Q(1), prec_) / r_, minus(x, v_[j]));
      const int after_start = cross(out_[before], u).sign(), before_end = cross(u, out_[j]).sign();
      if (after_start == -1 || before_end == -1) return;
      if (after_start != 1 || before_end != 1) throw std::runtime_error("a cut at an end of an arc");
      cuts.push_back(arccos(dot(u, out_[before])));
    };
    for (const Line& l : lines_) {
      // x = v_j + s·o + h·o⊥ with s = c − o·v_j; |x − v_j| = r.
      const Iv s = l.c - dot(l.o, v_[j]);
      const Point foot = plus(v_[j], scaled(s, l.o)), perp{-l.o.y, l.o.x};
      // |s| = r exactly (o·(v_k − v_j)·|e_k| = cross(e_k, v_j − v_k) is 0 or −2r|e_k|): the circle
      // only touches the line, and its open disc misses it; so A_j's own edges' lines.
      const Q c = exact_cross(l.edge, q_[j]);
      if (c == 0 || (c < 0 && c * c == 4 * r2_ * squared_length(l.edge))) continue;
      const Iv h2 = Iv::of(r2_, prec_) - s * s;
      if (h2.sign() == -1) continue;
      if (h2.sign() != 1) throw std::runtime_error("an offset line grazes a vertex circle");
      const Iv h = root(h2);
      add(plus(foot, scaled(h, perp)), l.edge);
      add(minus(foot, scaled(h, perp)), l.edge);
    }
    for (std::size_t m = 0; m < n(); ++m) {
      if (m == j) continue;
      const Q dx = q_[m][0] - q_[j][0], dy = q_[m][1] - q_[j][1], dd = dx * dx + dy * dy;
      if (dd >= 4 * r2_) continue;  // apart, or touching at one point only
      const Point d = minus(v_[m], v_[j]), mid = plus(v_[j], scaled(Iv::of(Q(1, 2), prec_), d));
      const Iv k = root(Iv::of(r2_ / dd - Q(1, 4), prec_));
      const Point perp{-(k * d.y), k * d.x};
      add(plus(mid, perp), std::nullopt);
      add(minus(mid, perp), std::nullopt);
    }
    return cuts;
  }

  // Whether the disc about feature f's point at the rational parameter x is clear of every edge
  // but its own (1), certainly overlaps one (−1); throws when not settled.
  bool clear_at(const Feature& f, const Q& x) const {
    const Point c = centre(f, Iv::of(x, prec_));
    const std::size_t before = (f.index + n() - 1) % n();
    for (std::size_t k = 0; k < n(); ++k) {
      if (f.edge ? k == f.index : (k == f.index || k == before)) continue;
      const int s = (squared_distance_to_segment(c, v_[k], e_[k]) - Iv::of(r2_, prec_)).sign();
      if (s == -1) return false;
      if (s != 1) throw std::runtime_error("a disc on the offset grazes an edge");
    }
    return true;
  }

  // The stretches of f between consecutive cuts whose middle discs are clear, merged where they
  // meet; `end` is f's parameter at its end (1, or β_j).
  void keep_clear(const Feature& f, std::vector<Iv> cuts, const Iv& end, std::vector<LocusPiece>& out) const {
    std::sort(cuts.begin(), cuts.end(), [](const Iv& a, const Iv& b) { return below(a, b); });
    std::vector<Iv> at{Iv::of(Q(0), prec_)};
    for (const Iv& c : cuts) {
      if (!below(at.back(), c)) throw std::runtime_error("two cuts of the offset are not separated");
      at.push_back(c);
    }
    if (!below(at.back(), end)) throw std::runtime_error("a cut of the offset is not separated from its end");
    at.push_back(end);
    constexpr std::size_t none = static_cast<std::size_t>(-1);
    std::size_t open = none;  // the cut where the current kept run starts
    for (std::size_t k = 0; k + 1 < at.size(); ++k) {
      const bool clear = clear_at(f, between(at[k], at[k + 1]));
      if (clear && open == none) open = k;
      if ((clear && k + 2 < at.size()) || open == none) continue;
      const std::size_t last = clear ? k + 1 : k;
      out.push_back({f, at[open], at[last], open == 0, last + 1 == at.size()});
      open = none;
    }
  }

  std::vector<std::array<Q, 2>> q_;
  Q r2_;
  long prec_;
  Iv r_;
  std::vector<Point> v_, e_, out_;
  std::vector<Iv> len_, beta_;
  std::vector<Line> lines_;
};

namespace {

// Whether b follows a smoothly: a's feature ends where b's adjacent one starts (S_i into
// A_{i+1}, A_j into S_j), both at their own ends.
bool smooth(const LocusPiece& a, const LocusPiece& b, std::size_t n) {
  if (!a.to_end || !b.from_end || a.feature.edge == b.feature.edge) return false;
  return a.feature.edge ? b.feature.index == (a.feature.index + 1) % n : b.feature.index == a.feature.index;
}

}  // namespace

Locus::Locus(const std::vector<std::array<Q, 2>>& vertices, const Q& r2, long prec)
    : builder_(std::make_shared<Builder>(vertices, r2, prec)), length_(prec) {
  const Builder& g = *builder_;
  std::vector<LocusPiece> all = g.stretches();
  std::vector<Point> from, to;
  for (const LocusPiece& p : all) from.push_back(g.centre(p.feature, p.from)), to.push_back(g.centre(p.feature, p.to));
  // The stretch holding the extreme point, then each stretch's successor: the one stretch
  // starting where it ends (the smooth one when there is one, which must then be alone).
  const auto [j, phi] = g.extreme();
  std::optional<std::size_t> first;
  for (std::size_t k = 0; k < all.size(); ++k)
    if (!all[k].feature.edge && all[k].feature.index == j && below(all[k].from, phi) && below(phi, all[k].to))
      first = k;
  if (!first) throw std::runtime_error("the extreme point of the offset is on no stretch");
  std::vector<std::size_t> cycle{*first};
  for (;;) {
    const std::size_t at = cycle.back();
    std::vector<std::size_t> next;
    for (std::size_t k = 0; k < all.size(); ++k)
      if (k != at && overlaps(to[at], from[k])) next.push_back(k);
    if (next.size() != 1) throw std::runtime_error("the finger locus's next piece is not settled");
    if (next.front() == *first) break;
    if (std::find(cycle.begin(), cycle.end(), next.front()) != cycle.end() || cycle.size() > all.size())
      throw std::runtime_error("the finger locus does not close");
    cycle.push_back(next.front());
  }
  // The origin (docs/model.md §2): the lowest-numbered edge's piece of least λ, else the
  // lowest-numbered vertex's arc piece of least angle.
  auto rank = [&](std::size_t k) {
    const LocusPiece& p = all[k];
    return std::make_tuple(!p.feature.edge, p.feature.index, exact_of(&p.from.p()->left));
  };
  const auto origin = std::min_element(cycle.begin(), cycle.end(), [&](auto a, auto b) { return rank(a) < rank(b); });
  std::rotate(cycle.begin(), origin, cycle.end());
  Iv at = Iv::of(Q(0), prec);
  for (std::size_t k = 0; k < cycle.size(); ++k) {
    LocusPiece p = all[cycle[k]];
    p.start = at;
    p.length = (p.to - p.from) * (p.feature.edge ? g.length(p.feature.index) : g.r());
    p.notch_after = !smooth(p, all[cycle[(k + 1) % cycle.size()]], g.n());
    at = at + p.length;
    pieces_.push_back(std::move(p));
  }
  length_ = at;
}

State Locus::on_piece(std::size_t k, const Iv& along) const {
  const Builder& g = *builder_;
  const LocusPiece& p = pieces_[k];
  const std::size_t i = p.feature.index;
  if (p.feature.edge) {
    const Iv lambda = p.from + along / g.length(i);
    const Point c = plus(g.vertex(i), scaled(lambda, g.edge(i)));
    const Point& o = g.outward(i);
    const auto &a = g.exact()[i], &b = g.exact()[(i + 1) % g.n()];
    return {c, {-o.x, -o.y}, plus(c, scaled(g.r(), o)), static_cast<int>(i), std::array<Q, 2>{a[1] - b[1], b[0] - a[0]},
            {}};
  }
  const Point u = g.direction(i, p.from + along / g.r());
  return {g.vertex(i), {-u.x, -u.y}, plus(g.vertex(i), scaled(g.r(), u)), -1, std::nullopt, {}};
}

std::vector<State> Locus::sides(const Q& lo, const Q& hi) const {
  const long prec = length_.prec();
  const Iv pos = Iv::range(lo, hi, prec) * length_;
  std::vector<State> out;
  bool joined = false;  // whether the last run may go on into the next piece
  for (std::size_t k = 0; k < pieces_.size(); ++k) {
    Iv local = pos - pieces_[k].start, window(prec);
    mpfr_set_zero(&window.p()->left, 1);
    mpfr_set(&window.p()->right, &pieces_[k].length.p()->right, MPFR_RNDU);
    mpfi_intersect(local.p(), local.p(), window.p());
    if (mpfi_is_empty(local.p())) {
      joined = false;
      continue;
    }
    State s = on_piece(k, local);
    if (joined) {
      State& last = out.back();
      last.contact = join(last.contact, s.contact), last.normal = join(last.normal, s.normal);
      last.centre = join(last.centre, s.centre), last.segment = -1, last.exact_normal.reset();
    } else {
      out.push_back(std::move(s));
    }
    joined = !pieces_[k].notch_after;
  }
  // At s = 0 exactly a finger at the origin's notch touches the last piece's feature too.
  if (lo == 0 && pieces_.back().notch_after) {
    if (hi == 0) {
      out.front() = at_notch(pieces_.size() - 1);
    } else {
      out.front().notch.in_range = true;
    }
  }
  if (out.empty()) throw std::runtime_error("a parameter is on no piece of the finger locus");
  return out;
}

namespace {

// Whether x lies within [from, to] of some piece on feature f, ends' enclosures included: 1, 0
// when certainly outside every one, 2 when only an enclosure's spread makes it so.
int holds_on(const std::vector<LocusPiece>& pieces, const Feature& f, const Iv& x) {
  int out = 0;
  for (const LocusPiece& p : pieces) {
    if (p.feature.edge != f.edge || p.feature.index != f.index) continue;
    if (mpfr_lessequal_p(&p.from.p()->left, &x.p()->left) && mpfr_lessequal_p(&x.p()->right, &p.to.p()->right))
      return 1;
    if (overlaps(x, Iv::range(exact_of(&p.from.p()->left), exact_of(&p.to.p()->right), x.prec()))) out = 2;
  }
  return out;
}

}  // namespace

int Locus::holds_edge(std::size_t i, const Q& lambda) const {
  return holds_on(pieces_, {true, i}, Iv::of(lambda, length_.prec()));
}

int Locus::holds_vertex(std::size_t j, const Q& dx, const Q& dy) const {
  return holds_on(pieces_, {false, j}, angle(j, dx, dy));
}

int Locus::holds(const Finger& f) const {
  if (f.kind == Finger::Kind::notch) return has_notch(f.notch[0], f.notch[1]) ? 1 : 0;
  return f.kind == Finger::Kind::edge ? holds_edge(f.index, f.lambda) : holds_vertex(f.index, f.dx, f.dy);
}

Iv Locus::angle(std::size_t j, const Q& dx, const Q& dy) const {
  const Builder& g = *builder_;
  const long prec = length_.prec();
  const Point d{Iv::of(dx, prec), Iv::of(dy, prec)};
  const Point u = scaled(Iv::of(Q(1), prec) / root(dot(d, d)), d);
  return arccos(dot(u, g.outward((j + g.n() - 1) % g.n())));
}

Point Locus::direction(std::size_t j, const Iv& phi) const { return builder_->direction(j, phi); }
const Iv& Locus::edge_length(std::size_t i) const { return builder_->length(i); }
const Iv& Locus::radius() const { return builder_->r(); }
const std::vector<std::array<Q, 2>>& Locus::vertices() const { return builder_->exact(); }

State Locus::at_notch(std::size_t p) const {
  const std::size_t next = (p + 1) % pieces_.size();
  const State end = on_piece(p, pieces_[p].length);
  State out = on_piece(next, Iv::of(Q(0), length_.prec()));
  out.notch.before.push_back({end.contact, end.normal});
  out.centre = join(out.centre, end.centre), out.segment = -1, out.exact_normal.reset();
  return out;
}

namespace {

// The pieces after which Γ turns at a notch between features a and b (either order).
std::vector<std::size_t> notches_between(const std::vector<LocusPiece>& pieces, const Feature& a, const Feature& b) {
  auto same = [](const Feature& x, const Feature& y) { return x.edge == y.edge && x.index == y.index; };
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const Feature &x = pieces[k].feature, &y = pieces[(k + 1) % pieces.size()].feature;
    if (pieces[k].notch_after && ((same(x, a) && same(y, b)) || (same(x, b) && same(y, a)))) out.push_back(k);
  }
  return out;
}

}  // namespace

bool Locus::has_notch(const Feature& a, const Feature& b) const { return !notches_between(pieces_, a, b).empty(); }

std::size_t Locus::notch_between(const Feature& a, const Feature& b) const {
  const std::vector<std::size_t> found = notches_between(pieces_, a, b);
  if (found.size() != 1)
    throw std::runtime_error("the finger locus has not exactly one notch between the two features");
  return found.front();
}

std::size_t Locus::notches() const {
  return static_cast<std::size_t>(
      std::count_if(pieces_.begin(), pieces_.end(), [](const LocusPiece& p) { return p.notch_after; }));
}

}  // namespace recheck::detail

namespace recheck {

LocusSummary finger_locus_summary(const std::vector<std::array<Q, 2>>& vertices, const Q& r2, long precision) {
  const detail::Locus g(vertices, r2, precision);
  LocusSummary out;
  for (const detail::LocusPiece& p : g.pieces()) out.pieces.push_back({p.feature, p.notch_after});
  out.length = {mpfr_get_d(&g.length().p()->left, MPFR_RNDD), mpfr_get_d(&g.length().p()->right, MPFR_RNDU)};
  return out;
}

}  // namespace recheck
