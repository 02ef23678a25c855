// Exact separations of exact contacts (algebraic_separation.hpp), in CORE's Expr.
#include "algebraic_separation.hpp"

#include <CGAL/CORE_Expr.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <utility>

#include "ball.hpp"
#include "rational_polynomial.hpp"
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

std::optional<Rational> rational_sqrt(const Rational& q) {
  if (sgn(q) < 0) return std::nullopt;
  const mpz_class& n = q.get_num();
  const mpz_class& d = q.get_den();
  if (!mpz_perfect_square_p(n.get_mpz_t()) || !mpz_perfect_square_p(d.get_mpz_t())) return std::nullopt;
  mpz_class rn, rd;
  mpz_sqrt(rn.get_mpz_t(), n.get_mpz_t());
  mpz_sqrt(rd.get_mpz_t(), d.get_mpz_t());
  return Rational(rn, rd);
}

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

ContactCentre PieceCentre::at(const Rational& s) const {
  const Rational r = 1 - s;
  return {{r * c0.x + s * c1.x, r * c0.y + s * c1.y}, {r * u0.x + s * u1.x, r * u0.y + s * u1.y}};
}

namespace {

// q(s) and q'(s) of a piece's pair over the range S (a ball), at `prec` bits: with
// c(s) = c + r·u/|u|, c'(s) = Δc + r(Δu/|u| − u(u·Δu)/|u|³) for the fixed changes Δc, Δu.
struct PairBalls {
  Ball q, dq;
};

PairBalls pair_balls(const PieceCentre& a, const PieceCentre& b, const Ball& radius, const Ball& four_r2, const Ball& s,
                     slong prec) {
  auto lin = [&](const Rational& v0, const Rational& v1) {
    return add(Ball::of(v0, prec), mul(s, Ball::of(v1 - v0, prec), prec), prec);
  };
  struct Moving {
    Ball x, y, dx, dy;
  };
  auto centre_of = [&](const PieceCentre& f) {
    const Ball ux = lin(f.u0.x, f.u1.x), uy = lin(f.u0.y, f.u1.y);
    const Ball dux = Ball::of(f.u1.x - f.u0.x, prec), duy = Ball::of(f.u1.y - f.u0.y, prec);
    const Ball uu = add(mul(ux, ux, prec), mul(uy, uy, prec), prec);
    const Ball length = sqrt(uu, prec);
    const Ball k = div(radius, length, prec);
    const Ball along = div(add(mul(ux, dux, prec), mul(uy, duy, prec), prec), uu, prec);
    // r(Δu − u·(u·Δu)/|u|²)/|u|
    const Ball tx = mul(k, sub(dux, mul(ux, along, prec), prec), prec), ty = mul(k, sub(duy, mul(uy, along, prec), prec), prec);
    return Moving{add(lin(f.c0.x, f.c1.x), mul(k, ux, prec), prec), add(lin(f.c0.y, f.c1.y), mul(k, uy, prec), prec),
                  add(Ball::of(f.c1.x - f.c0.x, prec), tx, prec), add(Ball::of(f.c1.y - f.c0.y, prec), ty, prec)};
  };
  const Moving p = centre_of(a), o = centre_of(b);
  const Ball dx = sub(p.x, o.x, prec), dy = sub(p.y, o.y, prec);
  const Ball ddx = sub(p.dx, o.dx, prec), ddy = sub(p.dy, o.dy, prec);
  return {sub(add(mul(dx, dx, prec), mul(dy, dy, prec), prec), four_r2, prec),
          mul(Ball(2), add(mul(dx, ddx, prec), mul(dy, ddy, prec), prec), prec)};
}

}  // namespace

namespace {

// x + √R·y with rational polynomials x and y: the separation of a finger turning at a vertex
// from one on an edge lies in Q(√R)[s], R = r²/|u|² for the edge's outward direction u
// (proofs/contact_routes.md, claim 6).
struct SurdPolynomial {
  RationalPolynomial x, y;
};

SurdPolynomial times(const SurdPolynomial& a, const SurdPolynomial& b, const Rational& R) {
  return {a.x * b.x + RationalPolynomial(R) * a.y * b.y, a.x * b.y + a.y * b.x};
}

SurdPolynomial scaled(const SurdPolynomial& a, const RationalPolynomial& k) { return {k * a.x, k * a.y}; }

SurdPolynomial minus(const SurdPolynomial& a, const SurdPolynomial& b) { return {a.x - b.x, a.y - b.y}; }

// What a turning finger's pair with one on an edge shares: the vertex v, the edge's outward
// direction w, r², |w|², R = r²/|w|² and √R when it is rational.
struct PairSetting {
  PairSetting(const PieceCentre& turning, const PieceCentre& mover, const Rational& squared_radius)
      : v(turning.c0), w(mover.u0), r2(squared_radius), ww(w.x * w.x + w.y * w.y), R(r2 / ww), root_R(rational_sqrt(R)) {}
  RationalPoint v, w;
  Rational r2, ww, R;
  std::optional<Rational> root_R;
};

// The dyadic rational k/2^j (an end of a range made by halving [0, 1]) as an exact BigFloat.
CORE::BigFloat exact_dyadic(const Rational& q) {
  CORE::BigFloat f(CORE::BigInt(q.get_num().get_mpz_t()));
  for (std::size_t j = mpz_sizeinbase(q.get_den().get_mpz_t(), 2) - 1; j > 0; --j) f = f.div2();
  return f;
}

// p with integer coefficients (scaled by the denominators' least common multiple), for CORE.
CORE::Polynomial<CORE::BigInt> integer_polynomial(const RationalPolynomial& p) {
  mpz_class scale(1);
  for (int k = 0; k <= p.degree(); ++k) mpz_lcm(scale.get_mpz_t(), scale.get_mpz_t(), p.coefficient(k).get_den().get_mpz_t());
  std::vector<CORE::BigInt> c;
  for (int k = 0; k <= p.degree(); ++k) {
    const mpz_class v = p.coefficient(k).get_num() * (scale / p.coefficient(k).get_den());
    c.emplace_back(v.get_mpz_t());
  }
  return CORE::Polynomial<CORE::BigInt>(p.degree(), c.data());
}

}  // namespace

RationalPolynomial separation_polynomial(const PieceCentre& turning, const PieceCentre& mover,
                                         const Rational& squared_radius) {
  // The turning finger's centre is v + r·u/|u| (v the vertex, u(s) affine); the other's is
  // c(s) + √R·w, with w its edge's fixed outward direction and √R = r/|w|. With X = v − c(s),
  // the difference is X − √R·w + r·u/|u|, so q = F + 2r·G/|u| with F = |X − √R·w|² − 3r² and
  // G = (X − √R·w)·u, and q·|u| = F|u| + 2rG vanishes only where P = F²|u|² − 4r²G² does.
  const PairSetting setting(turning, mover, squared_radius);
  const RationalPoint &v = setting.v, &w = setting.w;
  const Rational &r2 = setting.r2, &R = setting.R;
  const RationalPolynomial ux = RationalPolynomial::affine(turning.u0.x, turning.u1.x);
  const RationalPolynomial uy = RationalPolynomial::affine(turning.u0.y, turning.u1.y);
  const RationalPolynomial Xx = RationalPolynomial::affine(v.x - mover.c0.x, v.x - mover.c1.x);
  const RationalPolynomial Xy = RationalPolynomial::affine(v.y - mover.c0.y, v.y - mover.c1.y);
  const RationalPolynomial Xw = RationalPolynomial(w.x) * Xx + RationalPolynomial(w.y) * Xy;
  // |X − √R·w|² = X·X + R|w|² − 2√R X·w, and R|w|² = r².
  const SurdPolynomial F{Xx * Xx + Xy * Xy - RationalPolynomial(2 * r2), RationalPolynomial(Rational(-2)) * Xw};
  const SurdPolynomial G{Xx * ux + Xy * uy, -(RationalPolynomial(w.x) * ux + RationalPolynomial(w.y) * uy)};
  const RationalPolynomial uu = ux * ux + uy * uy;
  const SurdPolynomial P = minus(scaled(times(F, F, R), uu), scaled(times(G, G, R), RationalPolynomial(4 * r2)));
  // In rationals: P itself when √R is rational, else P times its conjugate (√R → −√R).
  return setting.root_R ? P.x + RationalPolynomial(*setting.root_R) * P.y : P.x * P.x - RationalPolynomial(R) * P.y * P.y;
}

MovingSeparation algebraic_moving_separation(const PieceCentre& turning, const PieceCentre& mover,
                                             const Rational& squared_radius) {
  const PairSetting setting(turning, mover, squared_radius);
  const RationalPoint &v = setting.v, &w = setting.w;
  const Rational &r2 = setting.r2, &R = setting.R;
  const std::optional<Rational>& root_R = setting.root_R;
  const RationalPolynomial N = separation_polynomial(turning, mover, squared_radius);
  MovingSeparation out;
  if (N.degree() < 0) {
    out.outcome = MovingSeparation::Outcome::undecided, out.t = Rational(1, 2);
    return out;
  }
  const Expr radius = CORE::sqrt(expr(r2)), four_r2 = 4 * expr(r2);
  auto q_at = [&](const Expr& s) {
    auto lin = [&](const Rational& a0, const Rational& a1) { return expr(a0) + s * expr(a1 - a0); };
    const ExprPoint u{lin(turning.u0.x, turning.u1.x), lin(turning.u0.y, turning.u1.y)};
    const Expr k = radius / CORE::sqrt(dot(u, u)), kw = radius / CORE::sqrt(expr(setting.ww));
    const ExprPoint d{expr(v.x) + k * u.x - lin(mover.c0.x, mover.c1.x) - kw * expr(w.x),
                      expr(v.y) + k * u.y - lin(mover.c0.y, mover.c1.y) - kw * expr(w.y)};
    return dot(d, d) - four_r2;
  };
  // q's sign at the one zero of N in (lo, hi), in balls over the range: q·|u| = F|u| + 2rG is
  // one of N's factors, the others its mirror F|u| − 2rG and, when √R is irrational, the same
  // two with −√R. q's enclosure gives its sign when it excludes 0; when it holds 0 and every
  // other factor's excludes 0, q is zero there, as their product is. Else not known.
  auto sign_at_zero = [&](const ZeroRange& z, slong prec) -> std::optional<int> {
    const Ball s = hull(Ball::of(z.lo, prec), Ball::of(z.hi, prec), prec);
    auto lin = [&](const Rational& a0, const Rational& a1) {
      return add(Ball::of(a0, prec), mul(s, Ball::of(a1 - a0, prec), prec), prec);
    };
    auto dot2 = [&](const Ball& ax, const Ball& ay, const Ball& bx, const Ball& by) {
      return add(mul(ax, bx, prec), mul(ay, by, prec), prec);
    };
    const Ball ux = lin(turning.u0.x, turning.u1.x), uy = lin(turning.u0.y, turning.u1.y);
    const Ball length = sqrt(dot2(ux, uy, ux, uy), prec), two_r = mul(Ball(2), sqrt(Ball::of(r2, prec), prec), prec);
    const Ball Bx = lin(v.x - mover.c0.x, v.x - mover.c1.x), By = lin(v.y - mover.c0.y, v.y - mover.c1.y);
    const Ball root = root_R ? Ball::of(*root_R, prec) : sqrt(Ball::of(R, prec), prec);
    // (F|u| + 2rG, F|u| − 2rG) with ±√R: the first with +√R is q·|u|.
    auto factors = [&](const Ball& k) {
      const Ball Wx = sub(Bx, mul(k, Ball::of(w.x, prec), prec), prec), Wy = sub(By, mul(k, Ball::of(w.y, prec), prec), prec);
      const Ball Fu = mul(sub(dot2(Wx, Wy, Wx, Wy), Ball::of(3 * r2, prec), prec), length, prec);
      const Ball rG = mul(two_r, dot2(Wx, Wy, ux, uy), prec);
      return std::pair<Ball, Ball>{add(Fu, rG, prec), sub(Fu, rG, prec)};
    };
    const auto [q_factor, mirror] = factors(root);
    std::vector<Ball> others{mirror};
    if (!root_R) {  // N = P·P̄: the conjugate's two as well
      const auto [conjugate, conjugate_mirror] = factors(neg(root));
      others.push_back(conjugate), others.push_back(conjugate_mirror);
    }
    if (q_factor.positive()) return 1;
    if (q_factor.negative()) return -1;
    for (const Ball& o : others)
      if (!o.positive() && !o.negative()) return std::nullopt;
    return 0;
  };
  const RationalPolynomial zeros = squarefree_part(N);
  // q > 0 at both ends (the caller's), so its first zero is the first zero of N at which q
  // vanishes; q keeps its sign between consecutive zeros of N.
  for (ZeroRange z : isolated_zeros(zeros, Rational(0), Rational(1), Rational(1, 1 << 20))) {
    if (sgn(zeros.at(z.hi)) == 0) {
      if (z.hi == 1) break;
      const Expr value = q_at(expr(z.hi));
      if (value.sign() > 0) continue;
      out.outcome = MovingSeparation::Outcome::fails, out.t = z.hi, out.value = decimal(value);
      return out;
    }
    // Move lo off a rational zero of N before it, keeping the one irrational zero inside, and
    // narrow the range to 2^-64 (opposite signs at its ends), so that its end shows the state.
    while (sgn(zeros.at(z.lo)) == 0 || z.hi - z.lo > Rational(1, mpz_class(1) << 64)) {
      const Rational mid = (z.lo + z.hi) / 2;
      (sgn(zeros.at(mid)) == sgn(zeros.at(z.hi)) ? z.hi : z.lo) = mid;
    }
    // A rational zero of modest denominator is the simplest rational of so narrow a range.
    if (const Rational simple = simplest_between(z.lo, z.hi); sgn(zeros.at(simple)) == 0) {
      const Expr value = q_at(expr(simple));
      if (value.sign() > 0) continue;
      out.outcome = MovingSeparation::Outcome::fails, out.t = simple, out.value = decimal(value);
      return out;
    }
    // q's sign at the zero: by balls over ever narrower ranges, else in CORE at the root itself.
    std::optional<int> sign;
    for (slong prec = 128; prec <= 1024 && !sign; prec *= 2) {
      while (z.hi - z.lo > Rational(1, mpz_class(1) << (prec / 2))) {
        const Rational mid = (z.lo + z.hi) / 2;
        (sgn(zeros.at(mid)) == sgn(zeros.at(z.hi)) ? z.hi : z.lo) = mid;
      }
      sign = sign_at_zero(z, prec);
    }
    if (!sign)
      sign = q_at(CORE::rootOf(integer_polynomial(zeros), CORE::BFInterval(exact_dyadic(z.lo), exact_dyadic(z.hi)))).sign();
    if (*sign != 0) continue;
    // q vanishes at the root: just after it (hi is before the next zero of N) q < 0 for a
    // crossing, a rational failure; q > 0 for a touch, and the root is the only failing instant.
    const Expr after = q_at(expr(z.hi));
    if (after.sign() < 0) {
      out.outcome = MovingSeparation::Outcome::fails, out.t = z.hi, out.value = decimal(after);
      return out;
    }
    out.outcome = MovingSeparation::Outcome::touches, out.t = z.lo, out.value = "0";
    out.instant = IrrationalZero{zeros, z.lo, z.hi};
    return out;
  }
  return out;
}

MovingSeparation moving_separation(const PieceCentre& a, const PieceCentre& b, const Rational& squared_radius,
                                   int max_depth, int max_ranges) {
  const Expr radius = CORE::sqrt(expr(squared_radius)), four_r2 = 4 * expr(squared_radius);
  auto exact_at = [&](const Rational& s) {
    const ExprPoint d = difference(a.at(s), b.at(s), radius);
    return dot(d, d) - four_r2;
  };
  MovingSeparation out;
  auto fails = [&](const Rational& s, std::string value, long precision) {
    out.outcome = MovingSeparation::Outcome::fails, out.t = s, out.value = std::move(value);
    out.precision = std::max(out.precision, precision);
    return out;
  };
  if (const auto end = failing_end([&](int s) { return exact_at(Rational(s)); })) return fails(end->first, end->second, 0);
  // Where the ranges stall: one turning finger and one on an edge are decided algebraically over
  // the whole piece (claim 6; the ranges before are apart, so q's first zero is not among them);
  // two turning at once are left open about `at`.
  auto stalled = [&](const Rational& at) {
    const bool a_turns = !(a.u0 == a.u1), b_turns = !(b.u0 == b.u1);
    if (a_turns == b_turns) {
      out.outcome = MovingSeparation::Outcome::undecided, out.t = at;
      return out;
    }
    MovingSeparation exact = a_turns ? algebraic_moving_separation(a, b, squared_radius)
                                     : algebraic_moving_separation(b, a, squared_radius);
    exact.precision = out.precision;
    return exact;
  };
  // Ranges are taken earliest first, and both ends of each are known apart.
  struct Range {
    Rational lo, hi;
    int depth;
  };
  std::vector<Range> todo{{Rational(0), Rational(1), 0}};
  int ranges = 0;
  while (!todo.empty()) {
    const Range range = todo.back();
    todo.pop_back();
    const slong prec = 128 + 2 * range.depth;
    out.precision = std::max(out.precision, static_cast<long>(prec));
    const Rational mid = (range.lo + range.hi) / 2;
    if (++ranges > max_ranges) return stalled(mid);
    const Ball r = sqrt(Ball::of(squared_radius, prec), prec), four = mul(Ball(4), Ball::of(squared_radius, prec), prec);
    const Ball s = hull(Ball::of(range.lo, prec), Ball::of(range.hi, prec), prec);
    const PairBalls over = pair_balls(a, b, r, four, s, prec);
    // Apart throughout; or monotone, so the nearer end (apart) is the least.
    if (over.q.positive() || over.dq.positive() || over.dq.negative()) continue;
    const Ball m = Ball::of(mid, prec);
    const PairBalls at_mid = pair_balls(a, b, r, four, m, prec);
    if (at_mid.q.negative()) return fails(mid, at_mid.q.text(), prec);
    // The mean-value form: q(S) ⊂ q(m) + q'(S)·(S − m).
    if (add(at_mid.q, mul(over.dq, sub(s, m, prec), prec), prec).positive()) continue;
    if (!at_mid.q.positive()) {
      const Expr v = exact_at(mid);
      if (v.sign() <= 0) return fails(mid, decimal(v), 0);
    }
    if (range.depth >= max_depth) {
      // A touch at a rational instant of modest denominator is named exactly; else open. The
      // ranges beside a touch's are as hard to settle, so the touch may lie in a neighbour.
      const Rational w = 2 * (range.hi - range.lo);
      const Rational simple = simplest_between(std::max(Rational(0), Rational(range.lo - w)), std::min(Rational(1), Rational(range.hi + w)));
      const Expr v = exact_at(simple);
      if (v.sign() <= 0) return fails(simple, decimal(v), 0);
      return stalled(mid);
    }
    todo.push_back({mid, range.hi, range.depth + 1});
    todo.push_back({range.lo, mid, range.depth + 1});
  }
  return out;
}

}  // namespace regrasp::exact
