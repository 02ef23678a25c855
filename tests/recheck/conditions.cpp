// A stage's ten conditions over [t0, t1] (docs/model.md §3, §4): exact contacts in rationals,
// finger states in MPFI intervals, and what they certify. Part of the independent re-checker
// (recheck.hpp).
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

// ---- Exact contacts in rationals (docs/model.md §3: unnormalised normals) ----

// √q when it is rational.
std::optional<Q> rational_root(const Q& q) {
  mpz_class n = q.get_num(), d = q.get_den();
  if (sgn(q) < 0 || !mpz_perfect_square_p(n.get_mpz_t()) || !mpz_perfect_square_p(d.get_mpz_t())) return std::nullopt;
  mpz_sqrt(n.get_mpz_t(), n.get_mpz_t());
  mpz_sqrt(d.get_mpz_t(), d.get_mpz_t());
  return Q(n, d);
}

}  // namespace

namespace {

// Whether a finger's contacts through a stage are rational: not at a notch, on no leg that ends
// at one.
bool exact_in_stage(const Travel& tr, Role role) {
  const Finger& f = role == Role::at_end ? tr.end : tr.start;
  if (role == Role::moving && !tr.stands)
    return tr.start.kind != Finger::Kind::notch && tr.end.kind != Finger::Kind::notch && tr.exact_legs();
  return f.kind != Finger::Kind::notch;
}

}  // namespace

std::array<ContactRow, 4> contact_rows(const Query& q, const std::array<Travel, 4>& tr,
                                       const std::optional<Order>& order, int stage, const Q& t) {
  const std::array<Role, 4> role = roles(q, order, stage);
  const std::size_t n = q.vertices.size();
  std::array<ContactRow, 4> w;
  for (int i = 0; i < 4; ++i) {
    const Finger& f = role[i] == Role::at_end ? tr[i].end : tr[i].start;
    if (!is_contact(f)) throw std::runtime_error("not an exact contact");
    if (!exact_in_stage(tr[i], role[i])) throw std::runtime_error("a contact at a notch is algebraic");
    const auto& v = q.vertices[f.index];
    std::array<Q, 2> c = v, u;
    if (role[i] == Role::moving && !tr[i].stands && !tr[i].legs.empty()) {
      Q tau;
      const Leg& leg = tr[i].legs[leg_at(tr[i].legs.size(), t, tau)];
      std::tie(c, u) = on_leg(q, leg, tau);
    } else if (f.kind == Finger::Kind::edge) {
      const Q lambda = role[i] == Role::moving && !tr[i].stands ? Q(tr[i].a + t * tr[i].delta) : f.lambda;
      const auto& v1 = q.vertices[(f.index + 1) % n];
      c = {v[0] + lambda * (v1[0] - v[0]), v[1] + lambda * (v1[1] - v[1])};
      u = {v1[1] - v[1], v[0] - v1[0]};
    } else {
      u = {f.dx, f.dy};
    }
    w[i] = {-u[0], -u[1], c[0] * -u[1] - c[1] * -u[0], c, u};
  }
  return w;
}

namespace {

// The cofactors of four exact wrenches, each determinant expanded along the torque column.
std::array<Q, 4> contact_cofactors(const std::array<ContactRow, 4>& w) {
  auto det3 = [&](int a, int b, int c) -> Q {
    auto minor = [&](int i, int j) { return Q(w[i].fx * w[j].fy - w[j].fx * w[i].fy); };
    return w[a].torque * minor(b, c) - w[b].torque * minor(a, c) + w[c].torque * minor(a, b);
  };
  return {det3(1, 2, 3), -det3(0, 2, 3), det3(0, 1, 3), -det3(0, 1, 2)};
}

// Adds the states s encloses to those `out` encloses (the first one taken as it is).
void absorb(std::optional<State>& out, State s) {
  if (!out) {
    out = std::move(s);
    return;
  }
  out->contact = join(out->contact, s.contact), out->normal = join(out->normal, s.normal);
  out->centre = join(out->centre, s.centre), out->segment = -1, out->exact_normal.reset();
}

// A finger on a leg over its local times [a, z] ⊂ [0, 1].
State leg_state(const Boundary& b, const Leg& l, const Q& a, const Q& z) {
  const long prec = b.prec();
  if (l.exact() && l.arc) return b.turning(l.index, l.d0, l.d1, a, z);
  if (l.exact()) {
    const Q x = l.l0 + a * (l.l1 - l.l0), y = l.l0 + z * (l.l1 - l.l0);
    return b.on_edge(l.index, Iv::range(std::min(x, y), std::max(x, y), prec));
  }
  const Iv tau = Iv::range(a, z, prec);
  if (l.arc) {
    auto end = [&](int k, const Vec& d) {
      return l.notch_direction[k] ? *l.notch_direction[k] : Point{Iv::of(d[0], prec), Iv::of(d[1], prec)};
    };
    return b.turning(l.index, end(0, l.d0), end(1, l.d1), tau);
  }
  const Iv l0 = l.notch_lambda[0] ? *l.notch_lambda[0] : Iv::of(l.l0, prec);
  const Iv l1 = l.notch_lambda[1] ? *l.notch_lambda[1] : Iv::of(l.l1, prec);
  return b.on_edge(l.index, l0 + tau * (l1 - l0));
}

// A finger on its route over [t0, t1]: its state on each leg [k/m, (k+1)/m] that the range meets
// in more than an instant, over their common part; at one instant, on each leg holding it (two at
// a junction).
std::vector<State> route_states(const Boundary& b, const Travel& tr, const Q& t0, const Q& t1) {
  const long m = static_cast<long>(tr.legs.size());
  std::vector<State> out;
  for (long k = 0; k < m; ++k) {
    const Q lo = std::max(t0, Q(Q(k) / m)), hi = std::min(t1, Q(Q(k + 1) / m));
    if (lo > hi || (lo == hi && t0 != t1)) continue;
    out.push_back(leg_state(b, tr.legs[static_cast<std::size_t>(k)], lo * m - k, hi * m - k));
  }
  return out;
}

// The positions a finger takes over [t0, t1] (at most two parameter ranges when it passes the
// origin; the legs of a route it passes).
State finger_state(const Boundary& b, const Travel& tr, Role role, const Q& t0, const Q& t1) {
  const long prec = b.prec();
  const Finger& f = role == Role::at_end ? tr.end : tr.start;
  const bool moves = role == Role::moving && !tr.stands;
  if (!is_contact(f) && !moves) return b.at_parameters(f.s, f.s);
  if (!is_contact(f)) {
    Q lo = tr.a + t0 * tr.delta, hi = tr.a + t1 * tr.delta;
    if (hi < lo) std::swap(lo, hi);
    std::optional<State> out;
    for (int shift = -1; shift <= 1; ++shift) {
      const Q a = std::max(Q(lo + shift), Q(0)), z = std::min(Q(hi + shift), Q(1));
      if (a > z || a == 1) continue;  // s = 1 alone: the point s = 0, in the range through 0
      State s = b.at_parameters(a, z);
      absorb(out, std::move(s));
    }
    return *out;
  }
  if (moves && !tr.legs.empty()) {
    std::optional<State> out;
    for (State& s : route_states(b, tr, t0, t1)) absorb(out, std::move(s));
    return *out;
  }
  // A finger standing at a notch through the stage (docs/model.md §6) touches both features.
  if (f.kind == Finger::Kind::notch) {
    if (!b.locus()) throw std::runtime_error("a notch contact on a convex polygon");
    return b.locus()->at_notch(b.locus()->notch_between(f.notch[0], f.notch[1]));
  }
  if (f.kind == Finger::Kind::vertex) return b.at_vertex(f.index, f.dx, f.dy);
  if (!moves) return b.on_edge(f.index, Iv::of(f.lambda, prec));
  return b.on_edge(f.index, Iv::range(std::min(Q(tr.a + t0 * tr.delta), Q(tr.a + t1 * tr.delta)),
                                      std::max(Q(tr.a + t0 * tr.delta), Q(tr.a + t1 * tr.delta)), prec));
}

// Whether two exact contacts' centres c + r·u/|u| are exactly 2r apart. With a = r²/|u_i|² and
// b = r²/|u_j|² (rationals), Δ = X + √a·u_i − √b·u_j for the rational X = c_i − c_j, so
// |Δ|² − 4r² = (|X|² + a|u_i|² + b|u_j|² − 4r²) + 2X·u_i √a − 2X·u_j √b − 2u_i·u_j √(ab): a sum of
// square roots of rationals, zero exactly when roots_sum_to_zero says so.
bool touch_is_exact(const ContactRow& i, const ContactRow& j, const Q& r2) {
  const Vec x{i.contact[0] - j.contact[0], i.contact[1] - j.contact[1]};
  const Q a = r2 / dot(i.outward, i.outward), b = r2 / dot(j.outward, j.outward);
  const Q constant = dot(x, x) + a * dot(i.outward, i.outward) + b * dot(j.outward, j.outward) - 4 * r2;
  return roots_sum_to_zero({{constant, Q(1)},
                            {2 * dot(x, i.outward), a},
                            {-2 * dot(x, j.outward), b},
                            {-2 * dot(i.outward, j.outward), Q(a * b)}});
}

// The ten conditions of an exact contact state in rationals, when its centres are rational.
std::optional<std::array<Q, 10>> rational_contact_conditions(const Query& q, const std::array<Travel, 4>& tr,
                                                             const std::optional<Order>& order, int stage, const Q& t) {
  const std::array<ContactRow, 4> w = contact_rows(q, tr, order, stage, t);
  const std::array<Q, 4> mu = contact_cofactors(w);
  std::array<Q, 10> out{mu[0], mu[1], mu[2], mu[3]};
  const Q r2 = squared_radius(q);
  const std::optional<Q> r = rational_root(r2);
  if (!r) return std::nullopt;
  std::array<std::array<Q, 2>, 4> centre;
  for (int i = 0; i < 4; ++i) {
    const std::optional<Q> length =
        rational_root(w[i].outward[0] * w[i].outward[0] + w[i].outward[1] * w[i].outward[1]);
    if (!length) return std::nullopt;
    const Q k = *r / *length;
    centre[i] = {w[i].contact[0] + k * w[i].outward[0], w[i].contact[1] + k * w[i].outward[1]};
  }
  for (int p = 0; p < 6; ++p) {
    const auto& a = centre[kPairs[p][0]];
    const auto& b = centre[kPairs[p][1]];
    const Q dx = a[0] - b[0], dy = a[1] - b[1];
    out[4 + p] = dx * dx + dy * dy - 4 * r2;
  }
  return out;
}

// det of the three wrenches (n_x, n_y, τ) of fingers a, b, c, expanded along the torque column.
Iv det(const std::array<State, 4>& f, const std::array<Iv, 4>& torque, int a, int b, int c) {
  auto minor = [&](int i, int j) { return f[i].normal.x * f[j].normal.y - f[j].normal.x * f[i].normal.y; };
  return torque[a] * minor(b, c) - torque[b] * minor(a, c) + torque[c] * minor(a, b);
}

// Whether the normals of three fingers are exactly parallel (their 2×2 minors exactly zero):
// then the cofactor without the fourth is exactly zero, whatever the contact points.
bool parallel_normals(const std::array<State, 4>& f, int a, int b, int c) {
  for (int i : {a, b, c})
    if (!f[i].exact_normal) return false;
  auto minor = [&](int i, int j) {
    const auto& u = *f[i].exact_normal;
    const auto& v = *f[j].exact_normal;
    return Q(u[0] * v[1] - u[1] * v[0]);
  };
  return minor(a, b) == 0 && minor(a, c) == 0 && minor(b, c) == 0;
}

}  // namespace

namespace {

// A finger on a route over [t0, t1]: a side per leg the range meets in more than an instant (each
// leg's closure holds the notch at its end: a finger there touching that leg's feature among
// others is in form closure when it is with that one contact alone); at one instant, the notch
// state with both contacts when a leg ends at a notch there (docs/model.md §8: the instant k/m a
// part of its own), else the state on the leg holding it (the earlier at a smooth junction,
// where both legs' states are one).
std::vector<State> route_sides(const Boundary& b, const Travel& tr, const Q& t0, const Q& t1) {
  if (t0 != t1) return route_states(b, tr, t0, t1);
  const std::size_t m = tr.legs.size();
  const Q at = t0 * static_cast<long>(m);
  if (at.get_den() == 1 && at >= 0 && at <= static_cast<long>(m)) {
    const std::size_t k = static_cast<std::size_t>(at.get_num().get_ui());
    const long notch = k < m ? tr.legs[k].notch[0] : tr.legs[m - 1].notch[1];
    if (notch >= 0) return {b.locus()->at_notch(static_cast<std::size_t>(notch))};
  }
  return {route_states(b, tr, t0, t1).front()};
}

// A finger given by a parameter on a simple polygon: its states over [t0, t1], one per run of
// Γ's pieces between notches it meets (Boundary::sides); any other finger: its one state.
std::vector<State> finger_sides(const Boundary& b, const Travel& tr, Role role, const Q& t0, const Q& t1) {
  const Finger& f = role == Role::at_end ? tr.end : tr.start;
  if (role == Role::moving && !tr.stands && !tr.legs.empty()) return route_sides(b, tr, t0, t1);
  if (!b.locus() || is_contact(f)) return {finger_state(b, tr, role, t0, t1)};
  if (role != Role::moving || tr.stands) return b.sides(f.s, f.s);
  Q lo = tr.a + t0 * tr.delta, hi = tr.a + t1 * tr.delta;
  if (hi < lo) std::swap(lo, hi);
  std::vector<State> out;
  for (int shift = -1; shift <= 1; ++shift) {
    const Q a = std::max(Q(lo + shift), Q(0)), z = std::min(Q(hi + shift), Q(1));
    // s = 1 alone is the point s = 0, which the range through 0 holds with the contact after the
    // origin (at a notch there, one of the finger's two: enough to prove a state).
    if (a > z || a == 1) continue;
    for (State& s : b.sides(a, z)) out.push_back(std::move(s));
  }
  return out;
}

struct Cofactors {
  std::array<int, 4> sign{};
  std::array<std::optional<Iv>, 4> value;
};

// The four cofactors of one state enclosure, with their certified signs.
Cofactors cofactors_of(const std::array<State, 4>& f, long prec) {
  std::array<Iv, 4> torque{Iv(prec), Iv(prec), Iv(prec), Iv(prec)};
  for (int i = 0; i < 4; ++i) torque[i] = f[i].contact.x * f[i].normal.y - f[i].contact.y * f[i].normal.x;
  const std::array<std::array<int, 3>, 4> without{{{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}}};
  Cofactors out;
  for (int k = 0; k < 4; ++k) {
    const auto& w = without[k];
    Iv v = det(f, torque, w[0], w[1], w[2]);
    if (k == 1 || k == 3) v = -v;
    out.sign[k] = parallel_normals(f, w[0], w[1], w[2]) ? 0 : v.sign();
    out.value[k] = v;
  }
  return out;
}

// The wrench (n, p × n) of a contact p with inward normal n.
Wrench wrench_of(const Point& p, const Point& n) { return {n.x, n.y, p.x * n.y - p.y * n.x}; }

// One choice of state per finger: the four cofactors' signs, or, with a finger at a notch, the
// positive span of every contact's wrench.
Conditions::Choice choice_of(const std::array<State, 4>& f, long prec) {
  Conditions::Choice out;
  out.at_notch = std::any_of(f.begin(), f.end(), [](const State& s) { return !s.notch.before.empty(); });
  if (!out.at_notch) {
    out.sign = cofactors_of(f, prec).sign;
    return out;
  }
  for (int i = 0; i < 4; ++i) {
    for (const auto& [p, n] : f[i].notch.before) out.wrenches.push_back(wrench_of(p, n));
    out.wrenches.push_back(wrench_of(f[i].contact, f[i].normal));
    out.contacts[i] = 1 + static_cast<int>(f[i].notch.before.size());
  }
  out.span = positive_span(out.wrenches);
  return out;
}

// Every choice of one side per finger (the first finger's sides varying slowest).
std::vector<Conditions::Choice> choices_of(const std::array<std::vector<State>, 4>& sides, long prec) {
  std::vector<Conditions::Choice> out;
  std::array<std::size_t, 4> pick{};
  for (;;) {
    out.push_back(choice_of({sides[0][pick[0]], sides[1][pick[1]], sides[2][pick[2]], sides[3][pick[3]]}, prec));
    int i = 3;
    while (i >= 0 && ++pick[i] == sides[i].size()) pick[i--] = 0;
    if (i < 0) return out;
  }
}

}  // namespace

Conditions conditions(const Query& q, const Boundary& b, const std::optional<Order>& order, int stage, const Q& t0,
                      const Q& t1) {
  const std::array<Travel, 4>& tr = b.travels();
  const std::array<Role, 4> role = roles(q, order, stage);
  std::array<State, 4> f{finger_state(b, tr[0], role[0], t0, t1), finger_state(b, tr[1], role[1], t0, t1),
                         finger_state(b, tr[2], role[2], t0, t1), finger_state(b, tr[3], role[3], t0, t1)};
  const long prec = b.prec();
  Conditions out;
  out.affine_cofactors = true;
  for (int i = 0; i < 4; ++i)
    if (role[i] == Role::moving && !tr[i].stands && f[i].segment < 0) out.affine_cofactors = false;
  const Cofactors joined = cofactors_of(f, prec);
  for (int k = 0; k < 4; ++k) out.sign[k] = joined.sign[k], out.value[k] = joined.value[k];
  if (b.locus()) {
    const std::array<std::vector<State>, 4> sides{
        finger_sides(b, tr[0], role[0], t0, t1), finger_sides(b, tr[1], role[1], t0, t1),
        finger_sides(b, tr[2], role[2], t0, t1), finger_sides(b, tr[3], role[3], t0, t1)};
    for (const auto& fs : sides)
      for (const State& s : fs) out.notch_in_range = out.notch_in_range || s.notch.in_range;
    if (std::any_of(sides.begin(), sides.end(),
                    [](const auto& s) { return s.size() > 1 || !s.front().notch.before.empty(); }))
      out.choices = choices_of(sides, prec);
  }
  const Iv four_r2 = Iv::of(Q(4), prec) * b.radius() * b.radius();
  for (int p = 0; p < 6; ++p) {
    const State& u = f[kPairs[p][0]];
    const State& v = f[kPairs[p][1]];
    const Iv dx = u.centre.x - v.centre.x, dy = u.centre.y - v.centre.y;
    const Iv d = dx * dx + dy * dy - four_r2;
    out.sign[4 + p] = d.sign();
    out.value[4 + p] = d;
  }
  // With every finger an exact contact the cofactors are exact rationals (unnormalised normals,
  // docs/model.md §3): their signs are decided exactly.
  bool all_contacts = true;
  for (int i = 0; i < 4; ++i) all_contacts = all_contacts && is_contact(q.from[i]) && exact_in_stage(tr[i], role[i]);
  if (all_contacts && t0 == t1) {
    const std::array<Q, 4> exact = contact_cofactors(contact_rows(q, tr, order, stage, t0));
    for (int k = 0; k < 4; ++k) out.sign[k] = sgn(exact[k]);
    // Where the centres are rational too (r and the |u| involved rational), so are the distances.
    if (const auto all = rational_contact_conditions(q, tr, order, stage, t0)) {
      for (int p = 0; p < 6; ++p) out.sign[4 + p] = sgn((*all)[4 + p]);
    } else {
      // Otherwise a distance the intervals leave open may be exactly 2r: |Δ|² − 4r² is a sum of
      // square roots of rationals (touch_is_exact).
      const std::array<ContactRow, 4> w = contact_rows(q, tr, order, stage, t0);
      for (int p = 0; p < 6; ++p)
        if (out.sign[4 + p] == 2 && touch_is_exact(w[kPairs[p][0]], w[kPairs[p][1]], squared_radius(q)))
          out.sign[4 + p] = 0;
    }
  }
  if (out.choices.empty()) {
    out.choices.emplace_back();
    for (int k = 0; k < 4; ++k) out.choices.back().sign[k] = out.sign[k];
  }
  return out;
}

namespace {

bool mixed(const std::array<int, 10>& s) {
  bool pos = false, neg = false;
  for (int k = 0; k < 4; ++k) pos = pos || s[k] == 1, neg = neg || s[k] == -1;
  return pos && neg;
}

}  // namespace

}  // namespace detail

using namespace detail;

bool certainly_invalid(const Query& q, const std::optional<Order>& order, int stage, const Q& t0, const Q& t1,
                       long precision) {
  const Boundary b(q, precision);
  const Conditions c = conditions(q, b, order, stage, t0, t1);
  for (int p = 0; p < 6; ++p)
    if (c.sign[4 + p] == -1 || (t0 == t1 && c.sign[4 + p] == 0)) return true;
  if (!c.single()) return false;  // a finger may be at a notch, touching twice: no cofactor rule there
  if (mixed(c.sign)) return true;
  if (t0 == t1)
    for (int k = 0; k < 4; ++k)
      if (c.sign[k] == 0) return true;
  return false;
}

ConditionValues condition_values(const Query& q, const std::optional<Order>& order, int stage, const Q& t,
                                 long precision) {
  const Boundary b(q, precision);
  const Conditions c = conditions(q, b, order, stage, t, t);
  ConditionValues out;
  for (int k = 0; k < 10; ++k) {
    mpfr_t m, w;
    mpfr_inits2(precision, m, w, static_cast<mpfr_ptr>(nullptr));
    mpfi_mid(m, c.value[k]->p());
    mpfi_diam_abs(w, c.value[k]->p());
    mpq_t x;
    mpq_init(x);
    mpfr_get_q(x, m);
    out.mid[k] = Q(x);
    mpq_clear(x);
    out.width = std::max(out.width, mpfr_get_d(w, MPFR_RNDU));
    mpfr_clears(m, w, static_cast<mpfr_ptr>(nullptr));
  }
  return out;
}

std::array<Q, 10> exact_contact_conditions(const Query& q, const std::optional<Order>& order, int stage, const Q& t) {
  const Boundary b(q, 64);
  const auto out = rational_contact_conditions(q, b.travels(), order, stage, t);
  if (!out) throw std::runtime_error("the finger centres are not rational");
  return *out;
}

}  // namespace recheck
