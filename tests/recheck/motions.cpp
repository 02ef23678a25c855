// The motions of docs/model.md §6: travels, the mapping, the roles of a stage's fingers, and the
// routes between exact contacts past vertices. Part of the independent re-checker (recheck.hpp).
#include "recheck_parts.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>
#include <utility>

namespace recheck {
namespace detail {

namespace {

// ---- Motions (docs/model.md §6) ----

Q travel(const Q& a, const Q& b, bool direct) {
  Q d = b - a;
  if (!direct) {
    const Q half(1, 2);
    if (d > half) d -= 1;
    if (d <= -half) d += 1;
  }
  return d;
}

}  // namespace

bool is_contact(const Finger& f) { return f.kind != Finger::Kind::parameter; }

namespace {

bool same_feature(const Feature& a, const Feature& b) { return a.edge == b.edge && a.index == b.index; }

bool same_contact(const Finger& a, const Finger& b) {
  if (a.kind == Finger::Kind::notch && b.kind == Finger::Kind::notch)
    return (same_feature(a.notch[0], b.notch[0]) && same_feature(a.notch[1], b.notch[1])) ||
           (same_feature(a.notch[0], b.notch[1]) && same_feature(a.notch[1], b.notch[0]));
  if (a.kind != b.kind || a.index != b.index) return false;
  if (a.kind == Finger::Kind::edge) return a.lambda == b.lambda;
  return a.dx * b.dy == a.dy * b.dx && sgn(a.dx * b.dx + a.dy * b.dy) > 0;
}

// Ranks of four parameters around the boundary, equal values by index (docs/model.md §7).
std::array<int, 4> ranks(const std::array<Q, 4>& s) {
  std::array<int, 4> r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r[i] += s[j] < s[i] || (s[j] == s[i] && j < i);
  return r;
}

// The finger indices in the order they stand around the boundary.
std::array<int, 4> around(const std::array<int, 4>& rank) {
  std::array<int, 4> out{};
  for (int i = 0; i < 4; ++i) out[rank[i]] = i;
  return out;
}

bool rotation_of(const std::array<int, 4>& a, const std::array<int, 4>& b) {
  for (int shift = 0; shift < 4; ++shift) {
    bool same = true;
    for (int k = 0; k < 4; ++k) same = same && a[k] == b[(k + shift) % 4];
    if (same) return true;
  }
  return false;
}

}  // namespace

std::array<Travel, 4> travels(const Query& q, const Locus* locus) {
  const Order pi = mapping_of(q);
  std::array<Travel, 4> out;
  for (int i = 0; i < 4; ++i) {
    Travel& t = out[i];
    t.start = q.from[i], t.end = q.to[pi[i]];
    if (!is_contact(t.start)) {
      t.a = t.start.s;
      t.delta = travel(t.start.s, t.end.s, q.direct);
    } else if (same_contact(t.start, t.end)) {
      t.stands = true;
      if (locus) locus->place(t.start);  // on Γ, away from every notch but its own
    } else if (!locus && t.start.kind == Finger::Kind::edge && t.end.kind == Finger::Kind::edge &&
               t.start.index == t.end.index) {
      t.a = t.start.lambda;
      t.delta = t.end.lambda - t.start.lambda;
    } else {
      // On a simple polygon every move follows Γ's pieces (an edge may be cut into several).
      t.legs = locus ? locus->route(t.start, t.end) : route(q, t.start, t.end);
      if (t.legs.empty()) t.stands = true;  // two descriptions of one junction
      t.delta = 1;
    }
    t.stands = t.stands || t.delta == 0;
  }
  return out;
}

std::array<Role, 4> roles(const Query& q, const std::optional<Order>& order, int stage) {
  std::array<Role, 4> r{Role::moving, Role::moving, Role::moving, Role::moving};
  if (!q.sequential) return r;
  if (!order) throw std::runtime_error("a sequential stage needs an order");
  r.fill(Role::at_start);
  for (int k = 0; k < stage; ++k) r[(*order)[k]] = Role::at_end;
  r[(*order)[stage]] = Role::moving;
  return r;
}

namespace {

Q squared_diameter(const std::vector<std::array<Q, 2>>& v) {
  Q best = 0;
  for (const auto& a : v)
    for (const auto& b : v) {
      const Q dx = a[0] - b[0], dy = a[1] - b[1];
      best = std::max(best, Q(dx * dx + dy * dy));
    }
  return best;
}

}  // namespace

// r² exactly: r, or d_P / K with d_P² rational.
Q squared_radius(const Query& q) {
  return q.relative ? Q(squared_diameter(q.vertices) / (q.radius * q.radius)) : Q(q.radius * q.radius);
}

namespace {

Vec edge_of(const Query& q, std::size_t i) {
  const auto& a = q.vertices[i];
  const auto& b = q.vertices[(i + 1) % q.vertices.size()];
  return {b[0] - a[0], b[1] - a[1]};
}
Vec outward_of(const Query& q, std::size_t i) {
  const Vec e = edge_of(q, i);
  return {e[1], -e[0]};
}

// Where a finger at contact f is, on the first piece a counter-clockwise walk from it meets.
Place place_of(const Query& q, const Finger& f) {
  const std::size_t n = q.vertices.size();
  if (f.kind == Finger::Kind::edge) {
    if (f.lambda == 1) return {2 * f.index + 1, 0, outward_of(q, f.index)};
    return {2 * f.index, f.lambda, {}};
  }
  const Vec d{f.dx, f.dy};
  const std::size_t before = (f.index + n - 1) % n;
  const Vec o = outward_of(q, f.index);
  // The end of its cone is the next edge's start.
  if (cross(o, d) == 0 && dot(o, d) > 0) return {2 * f.index, 0, {}};
  return {2 * before + 1, 0, d};
}

// Whether the walk, standing at `at`, reaches b on the same piece.
bool reaches(const Query& q, const Place& at, const Finger& b) {
  const std::size_t n = q.vertices.size();
  if (at.piece % 2 == 0) return b.kind == Finger::Kind::edge && 2 * b.index == at.piece && b.lambda >= at.lambda;
  const std::size_t vertex = (at.piece / 2 + 1) % n;
  Vec d;
  if (b.kind == Finger::Kind::vertex && b.index == vertex)
    d = {b.dx, b.dy};
  else if (b.kind == Finger::Kind::edge && b.index == vertex && b.lambda == 0)
    d = outward_of(q, vertex);
  else if (b.kind == Finger::Kind::edge && (b.index + 1) % n == vertex && b.lambda == 1)
    d = outward_of(q, b.index);
  else
    return false;
  return cross(at.d, d) >= 0 && !(cross(at.d, d) == 0 && dot(at.d, d) < 0);
}

// The counter-clockwise legs from a to b, zero-length ones left out.
std::vector<Leg> walk(const Query& q, const Finger& a, const Finger& b) {
  const std::size_t n = q.vertices.size();
  std::vector<Leg> legs;
  Place at = place_of(q, a);
  auto add = [&](Leg l) {
    const bool empty = l.arc ? cross(l.d0, l.d1) == 0 && dot(l.d0, l.d1) > 0 : l.l0 == l.l1;
    if (!empty) legs.push_back(std::move(l));
  };
  for (std::size_t steps = 0; steps < 2 * n + 2; ++steps) {
    const bool arc = at.piece % 2 == 1;
    const std::size_t index = arc ? (at.piece / 2 + 1) % n : at.piece / 2;
    if (reaches(q, at, b)) {
      Leg l = Leg::of(arc, index, at.lambda, at.lambda, at.d, at.d);
      if (arc) {
        // A vertex contact's direction, or the junction's (λ = 0 on the next edge, λ = 1 on
        // the one before: that edge's normal either way).
        l.d1 = b.kind == Finger::Kind::vertex ? Vec{b.dx, b.dy} : outward_of(q, b.index);
      } else {
        l.l1 = b.lambda;
      }
      add(l);
      return legs;
    }
    if (arc) {
      add(Leg::of(true, index, 0, 0, at.d, outward_of(q, index)));
      at = {2 * index, 0, {}};
    } else {
      add(Leg::of(false, index, at.lambda, 1, {}, {}));
      at = {(2 * index + 1) % (2 * n), 0, outward_of(q, index)};
    }
  }
  throw std::runtime_error("route: the walk does not reach the target");
}

}  // namespace

// Whether Σ c_k √q_k = 0 for positive q_k: roots whose radicands' product is not a rational square
// are independent over the rationals, so the sum vanishes iff it does within each class.
bool roots_sum_to_zero(const std::vector<std::pair<Q, Q>>& terms) {
  std::vector<std::pair<Q, Q>> classes;  // (radicand, coefficient of its root)
  for (const auto& [c, r] : terms) {
    bool found = false;
    for (auto& [r0, sum] : classes) {
      const Q product = r * r0;
      mpz_class num = product.get_num(), den = product.get_den();
      if (!mpz_perfect_square_p(num.get_mpz_t()) || !mpz_perfect_square_p(den.get_mpz_t())) continue;
      mpz_sqrt(num.get_mpz_t(), num.get_mpz_t());
      mpz_sqrt(den.get_mpz_t(), den.get_mpz_t());
      sum += c * Q(num, den) / r0;  // √r = √(r·r0) / √r0 = (√(r·r0) / r0) √r0
      found = true;
      break;
    }
    if (!found) classes.emplace_back(r, c);
  }
  for (const auto& k : classes)
    if (k.second != 0) return false;
  return true;
}

std::vector<Leg> route(const Query& q, const Finger& a, const Finger& b) {
  std::vector<Leg> ccw = walk(q, a, b);
  if (ccw.empty() || (ccw.size() == 1 && ccw[0].arc)) return ccw;  // within one arc: always shorter
  const std::size_t n = q.vertices.size();
  // The counter-clockwise way's length against half the boundary's: 2(S + rB) − (P + 2πr).
  std::vector<std::pair<Q, Q>> terms;  // 2S − P as Σ c_k |e_k|
  std::vector<Q> share(n, Q(0));
  for (const Leg& l : ccw)
    if (!l.arc) share[l.index] += l.l1 - l.l0;
  for (std::size_t i = 0; i < n; ++i) terms.emplace_back(2 * share[i] - 1, dot(edge_of(q, i), edge_of(q, i)));
  const Vec na = ccw.front().arc ? ccw.front().d0 : outward_of(q, ccw.front().index);
  const Vec nb = ccw.back().arc ? ccw.back().d1 : outward_of(q, ccw.back().index);
  const bool half_turn = cross(na, nb) == 0 && dot(na, nb) < 0;
  if (half_turn && roots_sum_to_zero(terms)) return ccw;  // a tie: counter-clockwise
  for (long prec = 128; prec <= 8192; prec *= 2) {
    Iv d = Iv::of(Q(0), prec);
    for (const auto& [c, r] : terms) d = d + Iv::of(c, prec) * root(Iv::of(r, prec));
    Iv turned = Iv::of(Q(0), prec);
    for (const Leg& l : ccw)
      if (l.arc) {
        turned = turned + arccos(Iv::of(dot(l.d0, l.d1), prec) / root(Iv::of(dot(l.d0, l.d0) * dot(l.d1, l.d1), prec)));
      }
    Iv pi(prec);
    mpfi_const_pi(pi.p());
    const Iv r = root(Iv::of(squared_radius(q), prec));
    d = d + Iv::of(Q(2), prec) * r * (turned - pi);
    const int sign = d.sign();
    if (sign == -1) return ccw;
    if (sign == 1) {
      std::vector<Leg> cw = walk(q, b, a);
      std::reverse(cw.begin(), cw.end());
      for (Leg& l : cw) std::swap(l.l0, l.l1), std::swap(l.d0, l.d1);
      return cw;
    }
  }
  throw std::runtime_error("route: the two ways round are not separated at 8192 bits");
}

// The contact and unnormalised outward direction on a leg at local time τ.
std::pair<Vec, Vec> on_leg(const Query& q, const Leg& l, const Q& tau) {
  if (l.arc) return {q.vertices[l.index], {(1 - tau) * l.d0[0] + tau * l.d1[0], (1 - tau) * l.d0[1] + tau * l.d1[1]}};
  const Q lambda = l.l0 + tau * (l.l1 - l.l0);
  const Vec e = edge_of(q, l.index);
  const auto& v = q.vertices[l.index];
  return {{v[0] + lambda * e[0], v[1] + lambda * e[1]}, outward_of(q, l.index)};
}

// The leg of m that holds t (the earlier at a junction) and t's local time there.
std::size_t leg_at(std::size_t m, const Q& t, Q& tau) {
  std::size_t k = 0;
  while (k + 1 < m && Q(t * static_cast<long>(m)) > static_cast<long>(k + 1)) ++k;
  tau = t * static_cast<long>(m) - static_cast<long>(k);
  return k;
}

}  // namespace detail

using namespace detail;

Order mapping_of(const Query& q) {
  Order identity{0, 1, 2, 3};
  if (!q.thesis_mapping || is_contact(q.from[0])) return identity;
  std::array<Q, 4> a, b;
  for (int i = 0; i < 4; ++i) a[i] = q.from[i].s, b[i] = q.to[i].s;
  const std::array<int, 4> before = around(ranks(a)), to_rank = ranks(b);
  std::optional<Order> best;
  Q best_first, best_second;
  bool best_keeps = false;
  Order pi = identity;
  do {
    Q sum = 0, largest = 0;
    for (int i = 0; i < 4; ++i) {
      const Q d = abs(travel(a[i], b[pi[i]], q.direct));
      sum += d, largest = std::max(largest, d);
    }
    const Q first = q.sequential ? sum : largest, second = q.sequential ? largest : sum;
    const bool keeps = rotation_of(before, around({to_rank[pi[0]], to_rank[pi[1]], to_rank[pi[2]], to_rank[pi[3]]}));
    // Permutations come in lexicographic order, so a later one wins only by a strictly better key.
    const bool better = !best || first < best_first || (first == best_first && second < best_second) ||
                        (first == best_first && second == best_second && keeps && !best_keeps);
    if (better) best = pi, best_first = first, best_second = second, best_keeps = keeps;
  } while (std::next_permutation(pi.begin(), pi.end()));
  return *best;
}

}  // namespace recheck
