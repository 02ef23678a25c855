// Routes between exact contacts along a simple polygon's finger locus Γ (docs/model.md §6, "On a
// simple polygon"), on this checker's own Γ (finger_locus.cpp): a finger follows the pieces from
// one contact to the other the shorter way round Γ, one leg per piece it passes. A leg ends at its
// contact's own λ or direction, at a smooth junction's exact one (λ 0 or 1, an edge's
// unnormalised outward normal), or at a notch, whose λ or unit direction is enclosed. Part of the
// independent re-checker (recheck.hpp).
#include <stdexcept>

#include "recheck_parts.hpp"

namespace recheck::detail {

namespace {

Vec outward_of(const std::vector<std::array<Q, 2>>& v, std::size_t i) {
  const auto &a = v[i], &b = v[(i + 1) % v.size()];
  return {b[1] - a[1], a[0] - b[0]};
}
bool same_way(const Vec& a, const Vec& b) { return cross(a, b) == 0 && dot(a, b) > 0; }

// Where an exact contact lies on a piece: its λ on an edge piece, its direction on an arc piece.
struct Spot {
  std::size_t piece = 0;
  Q lambda;
  Vec d;
};

// The sign of x − y, certainly; throws where the enclosures meet (a contact beside a notch).
int order(const Iv& x, const Iv& y) {
  const int s = (x - y).sign();
  if (s != 1 && s != -1) throw std::runtime_error("a contact lies at the enclosure of a notch");
  return s;
}

// The spot of contact f on piece k, if k holds it (its ends included where they are exact).
std::optional<Spot> spot_on(const Locus& g, std::size_t k, const Finger& f) {
  const LocusPiece& p = g.pieces()[k];
  const auto& v = g.vertices();
  const std::size_t n = v.size(), i = p.feature.index;
  auto within = [&](int at_from, int at_to) {
    // at_from: 1 past the start, 0 at it; at_to: −1 before the end, 0 at it.
    const bool from_ok = at_from == 1 || (at_from == 0 && p.from_end);
    const bool to_ok = at_to == -1 || (at_to == 0 && p.to_end);
    return from_ok && to_ok;
  };
  if (p.feature.edge) {
    Q lambda;
    if (f.kind == Finger::Kind::edge && f.index == i)
      lambda = f.lambda;
    else if (f.kind == Finger::Kind::vertex && same_way({f.dx, f.dy}, outward_of(v, i)) && f.index == i)
      lambda = 0;
    else if (f.kind == Finger::Kind::vertex && same_way({f.dx, f.dy}, outward_of(v, i)) && f.index == (i + 1) % n)
      lambda = 1;
    else
      return std::nullopt;
    const Iv x = Iv::of(lambda, p.from.prec());
    const int at_from = p.from_end ? sgn(lambda) : order(x, p.from);
    const int at_to = p.to_end ? sgn(lambda - 1) : order(x, p.to);
    if (!within(at_from, at_to)) return std::nullopt;
    return Spot{k, lambda, {}};
  }
  const Vec before = outward_of(v, (i + n - 1) % n), after = outward_of(v, i);
  Vec d;
  if (f.kind == Finger::Kind::vertex && f.index == i)
    d = {f.dx, f.dy};
  else if (f.kind == Finger::Kind::edge && f.index == (i + n - 1) % n && f.lambda == 1)
    d = before;
  else if (f.kind == Finger::Kind::edge && f.index == i && f.lambda == 0)
    d = after;
  else
    return std::nullopt;
  // The arc's own ends exactly (a piece that starts or ends at a cut, strictly inside the arc,
  // does not reach them).
  int at_from = 0, at_to = 0;
  if (same_way(d, before)) {
    at_from = p.from_end ? 0 : -1, at_to = -1;
  } else if (same_way(d, after)) {
    at_from = 1, at_to = p.to_end ? 0 : 1;
  } else {
    if (sgn(cross(before, d)) <= 0 || sgn(cross(d, after)) <= 0) return std::nullopt;  // outside the cone
    const Iv phi = g.angle(i, d[0], d[1]);
    at_from = p.from_end ? 1 : order(phi, p.from);
    at_to = p.to_end ? -1 : order(phi, p.to);
  }
  if (!within(at_from, at_to)) return std::nullopt;
  return Spot{k, 0, d};
}

// Every piece that holds contact f: one, or two meeting at a smooth junction (the earlier first).
std::vector<Spot> spots_of(const Locus& g, const Finger& f) {
  const std::size_t m = g.pieces().size();
  std::vector<Spot> out;
  for (std::size_t k = 0; k < m; ++k)
    if (auto s = spot_on(g, k, f)) out.push_back(*s);
  if (out.empty()) throw std::runtime_error("a contact lies on no piece of the finger locus");
  if (out.size() > 2) throw std::runtime_error("a contact lies on more than two pieces of the finger locus");
  if (out.size() == 2 && out[0].piece == 0 && out[1].piece == m - 1) std::swap(out[0], out[1]);
  if (out.size() == 2 && (out[0].piece + 1) % m != out[1].piece)
    throw std::runtime_error("a contact lies on two pieces that do not meet");
  return out;
}

// One end of a leg on piece k: a contact's spot, or the piece's start or end.
struct End {
  enum class Kind { spot, start, finish } kind = Kind::spot;
  Spot spot;
};

// A leg and its length (enclosed).
struct Passed {
  Leg leg;
  Iv length;
};

// The leg on piece k between two ends, in Γ's direction.
Passed leg_between(const Locus& g, std::size_t k, const End& a, const End& b) {
  const LocusPiece& p = g.pieces()[k];
  const auto& v = g.vertices();
  const std::size_t n = v.size(), m = g.pieces().size(), i = p.feature.index;
  Leg l;
  l.arc = !p.feature.edge, l.index = i;
  // Where an end is on the piece's feature: λ, or the angle from o_{j−1}.
  auto at = [&](const End& e) {
    if (e.kind == End::Kind::start) return p.from;
    if (e.kind == End::Kind::finish) return p.to;
    if (!l.arc) return Iv::of(e.spot.lambda, p.from.prec());
    if (same_way(e.spot.d, outward_of(v, (i + n - 1) % n))) return Iv::of(Q(0), p.from.prec());
    return same_way(e.spot.d, outward_of(v, i)) && p.to_end ? p.to : g.angle(i, e.spot.d[0], e.spot.d[1]);
  };
  auto set = [&](int which, const End& e) {
    const bool start = e.kind == End::Kind::start;
    const std::size_t before_notch = start ? (k + m - 1) % m : k;
    const bool notch = e.kind != End::Kind::spot && g.pieces()[before_notch].notch_after;
    Q& lambda = which == 0 ? l.l0 : l.l1;
    Vec& d = which == 0 ? l.d0 : l.d1;
    if (e.kind == End::Kind::spot) {
      lambda = e.spot.lambda, d = e.spot.d;
    } else if (notch) {
      l.notch[which] = static_cast<long>(before_notch);
      const Iv& x = start ? p.from : p.to;
      if (l.arc)
        l.notch_direction[which] = g.direction(i, x);
      else
        l.notch_lambda[which] = x;
    } else {
      // A smooth junction: the feature's own end.
      if (!(start ? p.from_end : p.to_end))
        throw std::runtime_error("a junction of the finger locus is neither a notch nor a feature's end");
      lambda = start ? 0 : 1;
      d = outward_of(v, start ? (i + n - 1) % n : i);
    }
  };
  set(0, a);
  set(1, b);
  Iv length = (at(b) - at(a)) * (l.arc ? g.radius() : g.edge_length(i));
  return {l, length};
}

// Whether a leg has length zero: both ends rational and one place.
bool empty_leg(const Leg& l) {
  if (!l.exact()) return false;
  return l.arc ? same_way(l.d0, l.d1) : l.l0 == l.l1;
}

// The counter-clockwise legs from a to b: a taken on the later piece holding it, b on the earlier.
std::vector<Passed> walk(const Locus& g, const Finger& a, const Finger& b) {
  const std::size_t m = g.pieces().size();
  std::size_t k = 0;
  End at;
  if (a.kind == Finger::Kind::notch) {
    k = (g.notch_between(a.notch[0], a.notch[1]) + 1) % m;
    at.kind = End::Kind::start;
  } else {
    at.spot = spots_of(g, a).back();
    k = at.spot.piece;
  }
  // b at a notch: reached at the end of the piece before it.
  const bool to_notch = b.kind == Finger::Kind::notch;
  const std::size_t b_notch = to_notch ? g.notch_between(b.notch[0], b.notch[1]) : m;
  const std::vector<Spot> b_spots = to_notch ? std::vector<Spot>{} : spots_of(g, b);
  std::vector<Passed> legs;
  auto add = [&](Passed l) {
    if (!empty_leg(l.leg)) legs.push_back(std::move(l));
  };
  for (std::size_t steps = 0; steps <= m; ++steps) {
    if (b_notch == k) {
      add(leg_between(g, k, at, {End::Kind::finish, {}}));
      return legs;
    }
    for (const Spot& s : b_spots) {
      if (s.piece != k) continue;
      const bool ahead =
          at.kind == End::Kind::start ||
          (g.pieces()[k].feature.edge
               ? s.lambda >= at.spot.lambda
               : sgn(cross(at.spot.d, s.d)) >= 0 && !(sgn(cross(at.spot.d, s.d)) == 0 && sgn(dot(at.spot.d, s.d)) < 0));
      if (!ahead) continue;
      add(leg_between(g, k, at, {End::Kind::spot, s}));
      return legs;
    }
    add(leg_between(g, k, at, {End::Kind::finish, {}}));
    k = (k + 1) % m, at = {End::Kind::start, {}};
  }
  throw std::runtime_error("route: the walk along the finger locus does not reach the target");
}

}  // namespace

std::vector<Leg> Locus::route(const Finger& a, const Finger& b) const {
  const std::vector<Passed> ccw = walk(*this, a, b);
  std::vector<Leg> out;
  if (ccw.empty()) return out;
  // The counter-clockwise way against half of Γ's length.
  Iv way = Iv::of(Q(0), length_.prec());
  for (const Passed& l : ccw) way = way + l.length;
  const int sign = (Iv::of(Q(2), length_.prec()) * way - length_).sign();
  if (sign != 1 && sign != -1) throw std::runtime_error("route: the two ways round the finger locus are not separated");
  if (sign == -1) {
    for (const Passed& l : ccw) out.push_back(l.leg);
  } else {
    for (const Passed& l : walk(*this, b, a)) out.insert(out.begin(), l.leg.reversed());
  }
  return out;
}

void Locus::place(const Finger& f) const {
  if (f.kind == Finger::Kind::notch) {
    notch_between(f.notch[0], f.notch[1]);
    return;
  }
  spots_of(*this, f);
}

}  // namespace recheck::detail
