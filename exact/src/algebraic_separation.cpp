// Exact separations of exact contacts (algebraic_separation.hpp), in CORE's Expr.
#include "algebraic_separation.hpp"

#include <CGAL/CORE_Expr.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <utility>

#include "regrasp/model/finger_position.hpp"
#include "regrasp/model/form_closure.hpp"

namespace regrasp::exact {
namespace {

using CORE::Expr;

Expr expr(const Rational& q) { return Expr(CORE::BigRat(q.get_mpq_t())); }

struct ExprPoint {
  Expr x, y;
};

Expr dot(const ExprPoint& a, const ExprPoint& b) { return a.x * b.x + a.y * b.y; }

ExprPoint centre(const ContactCentre& c, const Expr& radius) {
  const Expr length = CORE::sqrt(expr(c.outward.x * c.outward.x + c.outward.y * c.outward.y));
  const Expr k = radius / length;
  return {expr(c.contact.x) + k * expr(c.outward.x), expr(c.contact.y) + k * expr(c.outward.y)};
}

ExprPoint difference(const ContactCentre& a, const ContactCentre& b, const Expr& radius) {
  const ExprPoint ca = centre(a, radius), cb = centre(b, radius);
  return {ca.x - cb.x, ca.y - cb.y};
}

// A decimal for a witness's value; "0" for an exact zero.
std::string decimal(const Expr& v) {
  if (v.sign() == 0) return "0";
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v.doubleValue());
  return text;
}

// The first end (t = 0, then 1) where the separation condition q(t) = |Δ|² − 4r² is at most
// zero, with its value's decimal.
template <class Condition>
std::optional<std::pair<int, std::string>> failing_end(const Condition& q) {
  for (int end = 0; end < 2; ++end) {
    const Expr v = q(end);
    if (v.sign() <= 0) return std::pair<int, std::string>{end, decimal(v)};
  }
  return std::nullopt;
}

}  // namespace

ContactCentre contact_centre(const Problem& problem, const FingerPosition& contact) {
  const RationalPoint n = exact_inward_normal(problem.polygon, contact);
  return {exact_contact_point(problem.polygon, contact), {-n.x, -n.y}};
}

std::array<Rational, 4> exact_cofactors(const Problem& problem, const Grasp& contacts) {
  std::array<WrenchT<Rational>, 4> w;
  for (int i = 0; i < 4; ++i) {
    const RationalPoint c = exact_contact_point(problem.polygon, contacts[i]);
    const RationalPoint n = exact_inward_normal(problem.polygon, contacts[i]);
    w[i] = make_wrench(c.x, c.y, n.x, n.y);
  }
  return cofactors(w);
}

int separation_sign(const ContactCentre& a, const ContactCentre& b, const Rational& squared_radius) {
  const Expr radius = CORE::sqrt(expr(squared_radius));
  const ExprPoint d = difference(a, b, radius);
  return (dot(d, d) - 4 * expr(squared_radius)).sign();
}

StageSeparation stage_separation(const ContactCentre& a0, const ContactCentre& b0, const ContactCentre& a1,
                                 const ContactCentre& b1, const Rational& squared_radius) {
  const Expr radius = CORE::sqrt(expr(squared_radius)), four_r2 = 4 * expr(squared_radius);
  const ExprPoint d0 = difference(a0, b0, radius), d1 = difference(a1, b1, radius);
  const ExprPoint change{d1.x - d0.x, d1.y - d0.y};
  StageSeparation out;
  auto at = [&](const Expr& t) {
    const ExprPoint d{d0.x + t * change.x, d0.y + t * change.y};
    return dot(d, d) - four_r2;
  };
  // The ends first: most failures are there, at rational instants.
  if (const auto end = failing_end([&](int t) { return at(Expr(t)); })) {
    out.outcome = StageSeparation::Outcome::fails;
    out.t = Rational(end->first);
    out.value = end->second;
    return out;
  }
  const Expr dd = dot(change, change), along0 = dot(d0, change), along1 = dot(d1, change);
  // No change, or |Δ|² monotone on [0, 1]: the nearest point is an end, and both are apart.
  if (dd.sign() == 0 || along0.sign() >= 0 || along1.sign() <= 0) return out;
  // The least separation, at t* = −Δ_0·D / |D|² strictly inside.
  const Expr least = dot(d0, d0) - along0 * along0 / dd - four_r2;
  if (least.sign() > 0) return out;
  // At most 2r at t*: bisect on the sign of q'(t) = 2(Δ_0·D + t|D|²), which brackets t*, until
  // a rational midpoint falls where q ≤ 0. Below 2r that set has positive width about t*, so a
  // midpoint reaches it; exactly 2r, only t* itself is in it, reached when it is dyadic.
  Rational lo(0), hi(1);
  for (int step = 0; step < 4096; ++step) {
    const Rational mid = (lo + hi) / 2;
    const Expr q = at(expr(mid));
    if (q.sign() <= 0) {
      out.outcome = StageSeparation::Outcome::fails;
      out.t = mid;
      out.value = decimal(q);
      return out;
    }
    if ((along0 + expr(mid) * dd).sign() < 0)
      lo = mid;
    else
      hi = mid;
    // A touch at an instant that is not dyadic: no midpoint will reach it.
    if (least.sign() == 0 && step >= 64) break;
  }
  if (least.sign() == 0) {
    // A touch at t*: when t* is a rational of modest denominator, it is a convergent of its
    // double's continued fraction, and q(t*) = 0 exactly names it.
    const double target = (-along0 / dd).doubleValue();
    double x = target;
    Rational p0(0), q0(1), p1(1), q1(0);  // convergents h/k: h_{-2}/k_{-2} = 0/1, h_{-1}/k_{-1} = 1/0
    for (int term = 0; term < 40 && std::isfinite(x); ++term) {
      const double a = std::floor(x);
      const Rational h = Rational(a) * p1 + p0, k = Rational(a) * q1 + q0;
      p0 = p1, q0 = q1, p1 = h, q1 = k;
      const Rational t = h / k;
      const Expr value = at(expr(t));
      if (t > 0 && t < 1 && value.sign() == 0) {
        out.outcome = StageSeparation::Outcome::fails;
        out.t = t;
        out.value = decimal(value);
        return out;
      }
      if (x == a) break;
      x = 1 / (x - a);
    }
  }
  out.outcome = least.sign() == 0 ? StageSeparation::Outcome::touches_inside : StageSeparation::Outcome::undecided;
  return out;
}

ArcSeparation arc_separation(const RationalPoint& vertex, const RationalPoint& d0, const RationalPoint& d1,
                             const ContactCentre& other, const Rational& squared_radius) {
  const Expr radius = CORE::sqrt(expr(squared_radius)), four_r2 = 4 * expr(squared_radius);
  const ExprPoint q = centre(other, radius);
  // |c(t) − q|² − 4r² at the rational local instant t, c(t) = v + r·d(t)/|d(t)|.
  auto at = [&](const Rational& t) {
    const RationalPoint d{(1 - t) * d0.x + t * d1.x, (1 - t) * d0.y + t * d1.y};
    const Expr k = radius / CORE::sqrt(expr(d.x * d.x + d.y * d.y));
    const ExprPoint diff{expr(vertex.x) + k * expr(d.x) - q.x, expr(vertex.y) + k * expr(d.y) - q.y};
    return dot(diff, diff) - four_r2;
  };
  // The ends decide (proofs/contact_routes.md, claim 2): the nearest point of the arc to q is an
  // end unless the direction from v to q lies within the leg, and then q is itself on the arc,
  // within 2r of both ends.
  ArcSeparation out;
  if (const auto end = failing_end([&](int t) { return at(Rational(t)); })) {
    out.outcome = ArcSeparation::Outcome::fails;
    out.t = Rational(end->first);
    out.value = end->second;
  }
  return out;
}

}  // namespace regrasp::exact
