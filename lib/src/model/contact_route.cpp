#include "regrasp/model/contact_route.hpp"

#include <algorithm>
#include <string>
#include <utility>

#include "mpfr_bounds.hpp"
#include "regrasp/model/input_error.hpp"

namespace regrasp {
namespace {

using model_detail::Bounds;

Rational cross(const RationalPoint& a, const RationalPoint& b) { return a.x * b.y - a.y * b.x; }
Rational dot(const RationalPoint& a, const RationalPoint& b) { return a.x * b.x + a.y * b.y; }
bool same_direction(const RationalPoint& a, const RationalPoint& b) {
  return sgn(cross(a, b)) == 0 && sgn(dot(a, b)) > 0;
}

// A point of the offset boundary as the walk sees it: on an edge at λ, or on a vertex's arc
// with an outward direction.
struct Spot {
  bool arc = false;
  std::size_t index = 0;
  Rational lambda;
  RationalPoint d;
};

// Where a counter-clockwise walk from a canonical contact starts: the end of an edge is the
// start of the next arc.
Spot start_spot(const Polygon& p, const FingerPosition& c) {
  const std::size_t n = p.size();
  if (c.kind() == FingerPosition::Kind::vertex) return {true, c.index(), Rational(0), {c.dx(), c.dy()}};
  if (c.lambda() == 1) return {true, (c.index() + 1) % n, Rational(0), exact_outward_normal(p, c.index())};
  return {false, c.index(), c.lambda(), {}};
}

// The legs of the counter-clockwise walk from a to b (canonical, on different features or
// behind one another), zero-length legs left out.
std::vector<ContactLeg> counter_clockwise_legs(const Polygon& p, const FingerPosition& a, const FingerPosition& b) {
  const std::size_t n = p.size();
  std::vector<ContactLeg> legs;
  Spot at = start_spot(p, a);
  auto push_edge = [&](std::size_t i, const Rational& from, const Rational& to) {
    if (from != to) legs.push_back({false, i, from, to, {}, {}});
  };
  auto push_arc = [&](std::size_t j, const RationalPoint& from, const RationalPoint& to) {
    if (!same_direction(from, to)) legs.push_back({true, j, Rational(0), Rational(0), from, to});
  };
  // At most every feature once, and the one it started on again.
  for (std::size_t step = 0; step <= 2 * n + 1; ++step) {
    if (!at.arc) {
      const std::size_t i = at.index;
      if (b.kind() == FingerPosition::Kind::edge && b.index() == i && b.lambda() >= at.lambda) {
        push_edge(i, at.lambda, b.lambda());
        return legs;
      }
      push_edge(i, at.lambda, Rational(1));
      at = {true, (i + 1) % n, Rational(0), exact_outward_normal(p, i)};
    } else {
      const std::size_t j = at.index;
      const RationalPoint end = exact_outward_normal(p, j);
      if (b.kind() == FingerPosition::Kind::vertex && b.index() == j) {
        const RationalPoint db{b.dx(), b.dy()};
        if (sgn(cross(at.d, db)) >= 0) {
          push_arc(j, at.d, db);
          return legs;
        }
      }
      push_arc(j, at.d, end);
      at = {false, j, Rational(0), {}};
    }
  }
  throw std::logic_error("contact_route: the walk did not reach its target");
}

std::vector<ContactLeg> reversed(std::vector<ContactLeg> legs) {
  std::reverse(legs.begin(), legs.end());
  for (ContactLeg& l : legs) {
    std::swap(l.lambda0, l.lambda1);
    std::swap(l.d0, l.d1);
  }
  return legs;
}

// Whether Σ c_k √q_k (q_k > 0) is exactly zero: square roots of rationals whose ratios are not
// squares of rationals are linearly independent over the rationals, so the sum is zero iff
// each class of q's with square ratios has coefficients summing to zero (with √(q_k/q_l)
// rational inside a class).
bool sum_of_roots_is_zero(const std::vector<std::pair<Rational, Rational>>& terms) {
  std::vector<std::pair<Rational, Rational>> classes;  // (q of the class, coefficient of √q)
  for (const auto& [c, q] : terms) {
    bool placed = false;
    for (auto& [q0, sum] : classes) {
      const Rational ratio = q / q0;
      const mpz_class& num = ratio.get_num();
      const mpz_class& den = ratio.get_den();
      if (!mpz_perfect_square_p(num.get_mpz_t()) || !mpz_perfect_square_p(den.get_mpz_t())) continue;
      mpz_class rn, rd;
      mpz_sqrt(rn.get_mpz_t(), num.get_mpz_t());
      mpz_sqrt(rd.get_mpz_t(), den.get_mpz_t());
      sum += c * Rational(rn, rd);
      placed = true;
      break;
    }
    if (!placed) classes.emplace_back(q, c);
  }
  return std::all_of(classes.begin(), classes.end(), [](const auto& k) { return sgn(k.second) == 0; });
}

RationalPoint outward_at(const Polygon& p, const FingerPosition& c) {
  if (c.kind() == FingerPosition::Kind::vertex) return {c.dx(), c.dy()};
  return exact_outward_normal(p, c.index());
}

}  // namespace

FingerPosition ContactLeg::at(const Polygon& p, const Rational& tau) const {
  if (!arc) return FingerPosition::on_edge(p, static_cast<long>(index), lambda0 + tau * (lambda1 - lambda0), "route");
  const Rational s = 1 - tau;
  return canonical_contact(
      p, FingerPosition::at_vertex(p, static_cast<long>(index), s * d0.x + tau * d1.x, s * d0.y + tau * d1.y, "route"));
}

std::size_t ContactRoute::leg_of(const Rational& t, Rational& tau) const {
  const Rational scaled = t * static_cast<long>(legs.size());
  // The whole part of t·m, less one at a junction instant (the earlier leg holds it).
  mpz_class k;
  mpz_cdiv_q(k.get_mpz_t(), scaled.get_num().get_mpz_t(), scaled.get_den().get_mpz_t());
  long leg = std::clamp(k.get_si() - 1, 0L, static_cast<long>(legs.size()) - 1);
  tau = scaled - leg;
  return static_cast<std::size_t>(leg);
}

bool ContactRoute::meets_notch() const {
  return std::any_of(legs.begin(), legs.end(), [](const ContactLeg& l) { return l.meets_notch(); });
}

FingerPosition ContactRoute::at(const Rational& t) const {
  Rational tau;
  const std::size_t k = leg_of(t, tau);
  // Where two legs meet at a notch the finger is at the notch itself, touching both features
  // (docs/model.md §6), not at the nearest rationals its legs hold for it.
  if (tau == 1 && legs[k].notch1 && k + 1 < legs.size()) {
    auto feature = [](const ContactLeg& l) { return TouchFeature{!l.arc, l.index}; };
    return FingerPosition::at_notch(*polygon, feature(legs[k]), feature(legs[k + 1]), "route");
  }
  return legs[k].at(*polygon, tau);
}

ContactRoute contact_route(const Polygon& p, const Rational& squared_radius, const FingerPosition& a0,
                           const FingerPosition& b0, std::string_view what) {
  const FingerPosition a = canonical_contact(p, a0), b = canonical_contact(p, b0);
  ContactRoute route;
  route.polygon = &p;
  route.legs = counter_clockwise_legs(p, a, b);
  // Within one arc (b ahead of a) the way round the other side is longer than the rest of the
  // boundary, which is longer than half of it: no comparison needed.
  if (route.legs.size() == 1 && route.legs[0].arc) return route;
  const std::size_t n = p.size();
  // Counter-clockwise length S + r·B (S on segments, B the angle turned on arcs) against the
  // whole L = P + 2πr: the way is counter-clockwise iff D = 2(S + rB) − L ≤ 0.
  std::vector<std::pair<Rational, Rational>> twice_s_minus_p;  // (coefficient, |e|²)
  std::vector<Rational> covered(n, Rational(0));
  for (const ContactLeg& l : route.legs)
    if (!l.arc) covered[l.index] += l.lambda1 - l.lambda0;
  for (std::size_t i = 0; i < n; ++i) {
    const RationalPoint e = exact_edge_vector(p, i);
    twice_s_minus_p.emplace_back(2 * covered[i] - 1, dot(e, e));
  }
  const RationalPoint na = outward_at(p, a), nb = outward_at(p, b);
  int sign = 0;
  if (sgn(cross(na, nb)) == 0 && sgn(dot(na, nb)) < 0) {
    // B = π: D = 2S − P, algebraic; an exact zero is a tie.
    if (sum_of_roots_is_zero(twice_s_minus_p)) return route;
  }
  for (mpfr_prec_t prec = 64; prec <= 4096 && sign == 0; prec *= 2) {
    // D = (2S − P) + 2r(B − π).
    Bounds d(prec), c(prec), root(prec), pi(prec), angle(prec), b_minus_pi(prec), twice_r(prec), two(prec), r(prec);
    for (const auto& [k, q] : twice_s_minus_p) {
      c.set(k);
      root.set_sqrt(q);
      d.add_product(c, root);
    }
    pi.set_pi();
    for (const ContactLeg& l : route.legs)
      if (l.arc) {
        angle.set_angle(l.d0, l.d1, pi);
        b_minus_pi.add(angle);
      }
    b_minus_pi.subtract(pi);
    two.set(Rational(2));
    r.set_sqrt(squared_radius);
    twice_r.add_product(two, r);
    d.add_product(twice_r, b_minus_pi);
    sign = d.sign();
  }
  if (sign == 0)
    throw InputError(std::string(what) +
                     ": the two ways round between these contacts are too close in length to choose "
                     "the shorter (at 4096 bits)");
  if (sign > 0) {
    route.counter_clockwise = false;
    route.legs = reversed(counter_clockwise_legs(p, b, a));
  }
  return route;
}

}  // namespace regrasp
