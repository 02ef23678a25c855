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
  auto fails_at = [&](const Rational& t, const Expr& value) {
    out.outcome = PairSeparation::fails, out.t = t, out.value = decimal(value);
    return out;
  };
  auto at = [&](const Expr& t) {
    const ExprPoint d{d0.x + t * change.x, d0.y + t * change.y};
    return dot(d, d) - four_r2;
  };
  // The ends first: most failures are there, at rational instants.
  if (const auto end = failing_end([&](int t) { return at(Expr(t)); })) {
    out.outcome = PairSeparation::fails;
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
  // a rational midpoint falls where q ≤ 0 (64 halvings). Below 2r that set has positive width
  // about t*, so a midpoint reaches it when it is wider than 2^-64, and a close enough rational
  // approximation of t* when it is narrower; exactly 2r, only t* itself is in it, reached when
  // it is dyadic or a rational of modest denominator.
  Rational lo(0), hi(1);
  for (int step = 0; step < 64; ++step) {
    const Rational mid = (lo + hi) / 2;
    if (const Expr q = at(expr(mid)); q.sign() <= 0) return fails_at(mid, q);
    if ((along0 + expr(mid) * dd).sign() < 0)
      lo = mid;
    else
      hi = mid;
  }
  if (least.sign() < 0) {
    // Below 2r on a stretch narrower than 2^-64 about t*: a rational within 2^-bits of t*
    // (CORE's approximation of −Δ_0·D/|D|², to `bits` bits) falls inside it once 2^-bits is
    // less than its half-width √(−least/|D|²) > 0.
    const Expr t_star = -along0 / dd;
    for (long bits = 128; bits <= (1L << 22); bits *= 2) {
      Rational t(t_star.approx(bits, bits).BigRatValue().get_mp());
      t = std::clamp(t, Rational(0), Rational(1));
      if (const Expr q = at(expr(t)); q.sign() <= 0) return fails_at(t, q);
    }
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
      if (const Expr value = at(expr(t)); t > 0 && t < 1 && value.sign() == 0) return fails_at(t, value);
      if (x == a) break;
      x = 1 / (x - a);
    }
  }
  out.outcome = least.sign() == 0 ? PairSeparation::touches : PairSeparation::undecided;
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
    out.outcome = PairSeparation::fails;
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
    const Ball tx = mul(k, sub(dux, mul(ux, along, prec), prec), prec),
               ty = mul(k, sub(duy, mul(uy, along, prec), prec), prec);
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

// The pair's separation times αβ as an element of Q[s][α, β] (proofs/contact_routes.md, claim 6):
// Σ c_m·α^m₀·β^m₁ over m = (m₀, m₁) ∈ {0, 1}² (bit k of the index), with α = |u_a(s)|/r and
// β = |u_b(s)|/r, square roots of polynomials in s with rational coefficients (r² is rational;
// r itself never enters). A root whose square is the square of a rational is that rational
// inside the coefficients instead, and never appears.
constexpr int kRoots = 2, kTerms = 1 << kRoots;

struct RootedPolynomial {
  std::array<RationalPolynomial, kTerms> c;
};

struct Roots {
  std::array<RationalPolynomial, kRoots> square;
  std::array<std::optional<Rational>, kRoots> rational;  // the root itself, when rational
};

RootedPolynomial product(const RootedPolynomial& x, const RootedPolynomial& y, const Roots& roots) {
  RootedPolynomial out;
  for (int i = 0; i < kTerms; ++i)
    for (int j = 0; j < kTerms; ++j) {
      if (x.c[i].degree() < 0 || y.c[j].degree() < 0) continue;
      RationalPolynomial term = x.c[i] * y.c[j];
      for (int k = 0; k < kRoots; ++k)
        if ((i & j) >> k & 1) term = term * roots.square[k];
      out.c[i ^ j] = out.c[i ^ j] + term;
    }
  return out;
}

// The root k's sign flipped: a ring homomorphism, as the root only enters through its square.
RootedPolynomial flipped(RootedPolynomial x, int k) {
  for (int m = 0; m < kTerms; ++m)
    if (m >> k & 1) x.c[m] = -x.c[m];
  return x;
}

bool involves(const RootedPolynomial& x, int k) {
  for (int m = 0; m < kTerms; ++m)
    if ((m >> k & 1) && x.c[m].degree() >= 0) return true;
  return false;
}

// The pair's setting: q·αβ, the roots, and which roots the norm multiplies out.
struct SquaredOut {
  Roots roots;
  RootedPolynomial x;
  std::array<bool, kRoots> normed{};
  RationalPolynomial n;
};

SquaredOut squared_out(const PieceCentre& a, const PieceCentre& b, const Rational& r2) {
  SquaredOut out;
  auto lin = [](const Rational& v0, const Rational& v1) { return RationalPolynomial::affine(v0, v1); };
  const RationalPolynomial uax = lin(a.u0.x, a.u1.x), uay = lin(a.u0.y, a.u1.y);
  const RationalPolynomial ubx = lin(b.u0.x, b.u1.x), uby = lin(b.u0.y, b.u1.y);
  const RationalPolynomial cx = lin(a.c0.x - b.c0.x, a.c1.x - b.c1.x), cy = lin(a.c0.y - b.c0.y, a.c1.y - b.c1.y);
  Roots& roots = out.roots;
  const RationalPolynomial per_r2(1 / r2);
  roots.square = {per_r2 * (uax * uax + uay * uay), per_r2 * (ubx * ubx + uby * uby)};
  for (int k = 0; k < kRoots; ++k)
    if (roots.square[k].degree() <= 0) roots.rational[k] = rational_sqrt(roots.square[k].coefficient(0));
  // Two turning fingers whose |u|² are in the ratio of a rational square μ² (u_b a rotation of
  // u_a, say): α = μβ, so α is that multiple of β, not a root of its own — otherwise the ring
  // would have zero divisors, (α − μβ)(α + μβ) = 0, and N could vanish identically.
  std::optional<Rational> alpha_per_beta;
  if (!roots.rational[0] && !roots.rational[1] && roots.square[0].degree() == roots.square[1].degree()) {
    const int d = roots.square[0].degree();
    const Rational ratio = roots.square[0].coefficient(d) / roots.square[1].coefficient(d);
    if ((roots.square[0] - RationalPolynomial(ratio) * roots.square[1]).degree() < 0)
      alpha_per_beta = rational_sqrt(ratio);
  }
  // c·α^m₀β^m₁, the rational roots multiplied into c, and α as μβ where it is.
  auto term = [&](RationalPolynomial c, int m) {
    RootedPolynomial t;
    if ((m & 1) && alpha_per_beta) {
      c = RationalPolynomial(*alpha_per_beta) * c, m &= ~1;
      if (m & 2)
        c = c * roots.square[1], m &= ~2;
      else
        m |= 2;
    }
    for (int k = 0; k < kRoots; ++k)
      if ((m >> k & 1) && roots.rational[k]) c = RationalPolynomial(*roots.rational[k]) * c, m &= ~(1 << k);
    t.c[m] = std::move(c);
    return t;
  };
  auto sum = [](const std::initializer_list<RootedPolynomial>& terms) {
    RootedPolynomial s;
    for (const RootedPolynomial& t : terms)
      for (int m = 0; m < kTerms; ++m) s.c[m] = s.c[m] + t.c[m];
    return s;
  };
  // Δ = C + u_a/α − u_b/β (u/α = r·u/|u|): q = |Δ|² − 4r² = |C|² − 2r² + 2(C·u_a)/α − 2(C·u_b)/β
  // − 2(u_a·u_b)/(αβ), so x = q·αβ = (|C|² − 2r²)αβ + 2(C·u_a)β − 2(C·u_b)α − 2(u_a·u_b).
  const RationalPolynomial two(Rational(2));
  out.x = sum({term(cx * cx + cy * cy - RationalPolynomial(2 * r2), 0b11), term(two * (cx * uax + cy * uay), 0b10),
               term(-(two * (cx * ubx + cy * uby)), 0b01), term(-(two * (uax * ubx + uay * uby)), 0)});
  // N: x times its conjugates, one root at a time, until no root is left.
  RootedPolynomial y = out.x;
  for (int k = 0; k < kRoots; ++k)
    if (involves(y, k)) y = product(y, flipped(y, k), roots), out.normed[k] = true;
  out.n = y.c[0];
  return out;
}

// The dyadic rational k/2^j (an end of a range made by halving [0, 1]) as an exact BigFloat.
CORE::BigFloat exact_dyadic(const Rational& q) {
  CORE::BigFloat f(CORE::BigInt(q.get_num().get_mpz_t()));
  for (std::size_t j = mpz_sizeinbase(q.get_den().get_mpz_t(), 2) - 1; j > 0; --j) f = f.div2();
  return f;
}

// p with integer coefficients (primitive: a positive multiple, the same zeros), for CORE.
CORE::Polynomial<CORE::BigInt> integer_polynomial(const RationalPolynomial& p) {
  const RationalPolynomial integral = primitive(p);
  std::vector<CORE::BigInt> c;
  for (int k = 0; k <= integral.degree(); ++k) c.emplace_back(integral.coefficient(k).get_num().get_mpz_t());
  return CORE::Polynomial<CORE::BigInt>(integral.degree(), c.data());
}

}  // namespace

RationalPolynomial separation_polynomial(const PieceCentre& a, const PieceCentre& b, const Rational& squared_radius) {
  return squared_out(a, b, squared_radius).n;
}

MovingSeparation algebraic_moving_separation(const PieceCentre& a, const PieceCentre& b,
                                             const Rational& squared_radius) {
  const Rational& r2 = squared_radius;
  const SquaredOut pair = squared_out(a, b, r2);
  MovingSeparation out;
  if (pair.n.degree() < 0) {
    out.outcome = PairSeparation::undecided, out.t = Rational(1, 2);
    return out;
  }
  const Expr radius = CORE::sqrt(expr(r2)), four_r2 = 4 * expr(r2);
  auto q_at = [&](const Expr& s) {
    auto centre_at = [&](const PieceCentre& f) {
      auto lin = [&](const Rational& a0, const Rational& a1) { return expr(a0) + s * expr(a1 - a0); };
      const ExprPoint u{lin(f.u0.x, f.u1.x), lin(f.u0.y, f.u1.y)};
      const Expr k = radius / CORE::sqrt(dot(u, u));
      return ExprPoint{lin(f.c0.x, f.c1.x) + k * u.x, lin(f.c0.y, f.c1.y) + k * u.y};
    };
    const ExprPoint ca = centre_at(a), cb = centre_at(b);
    const ExprPoint d{ca.x - cb.x, ca.y - cb.y};
    return dot(d, d) - four_r2;
  };
  // q's sign at the one zero of N in (lo, hi), in balls over the range: N is the product of x =
  // q·αβ and its conjugates (the normed roots' signs flipped). q's enclosure gives its sign when
  // it excludes 0; when it holds 0 and every conjugate's excludes 0, q is zero there, as their
  // product is. Else not known.
  auto sign_at_zero = [&](const ZeroRange& z, slong prec) -> std::optional<int> {
    const Ball s = hull(Ball::of(z.lo, prec), Ball::of(z.hi, prec), prec);
    auto value = [&](const RationalPolynomial& p) {
      Ball v(0);
      for (int k = p.degree(); k >= 0; --k) v = add(mul(v, s, prec), Ball::of(p.coefficient(k), prec), prec);
      return v;
    };
    std::array<Ball, kTerms> c;
    for (int m = 0; m < kTerms; ++m) c[m] = value(pair.x.c[m]);
    std::array<Ball, kRoots> root;
    for (int k = 0; k < kRoots; ++k) root[k] = sqrt(value(pair.roots.square[k]), prec);
    auto conjugate = [&](int flips) {
      Ball v(0);
      for (int m = 0; m < kTerms; ++m) {
        Ball t = c[m];
        for (int k = 0; k < kRoots; ++k)
          if (m >> k & 1) t = mul(t, (flips >> k & 1) ? neg(root[k]) : root[k], prec);
        v = add(v, t, prec);
      }
      return v;
    };
    const Ball q_factor = conjugate(0);
    if (q_factor.positive()) return 1;
    if (q_factor.negative()) return -1;
    for (int flips = 1; flips < kTerms; ++flips) {
      bool counted = true;  // a conjugate of N's product: only normed roots flipped
      for (int k = 0; k < kRoots; ++k) counted = counted && (!(flips >> k & 1) || pair.normed[k]);
      if (!counted) continue;
      const Ball other = conjugate(flips);
      if (!other.positive() && !other.negative()) return std::nullopt;
    }
    return 0;
  };
  const RationalPolynomial zeros = squarefree_part(pair.n);
  // Halves (lo, hi] towards its one zero until it is at most `width` wide and lo is no zero
  // (lo may be the zero before); the zero itself when a halving point hits it.
  auto narrow = [&](ZeroRange& z, const Rational& width) -> std::optional<Rational> {
    while (sign_at(zeros, z.lo) == 0 || z.hi - z.lo > width) {
      const Rational mid = (z.lo + z.hi) / 2;
      const int at_mid = sign_at(zeros, mid);
      if (at_mid == 0) return mid;
      (at_mid == sign_at(zeros, z.hi) ? z.hi : z.lo) = mid;
    }
    return std::nullopt;
  };
  // A rational zero of N: a failure when q ≤ 0 there.
  auto fails_at = [&](const Rational& t) {
    const Expr value = q_at(expr(t));
    if (value.sign() > 0) return false;
    out.outcome = PairSeparation::fails, out.t = t, out.value = decimal(value);
    return true;
  };
  // q > 0 at both ends (the caller's), so its first zero is the first zero of N at which q
  // vanishes; q keeps its sign between consecutive zeros of N.
  for (ZeroRange z : isolated_zeros(zeros, Rational(0), Rational(1), Rational(1, 1 << 20))) {
    if (sign_at(zeros, z.hi) == 0) {
      if (z.hi == 1) break;
      if (fails_at(z.hi)) return out;
      continue;
    }
    // Narrowed to 2^-64, so that its end shows the state; a rational zero, whatever its
    // denominator, is then named as itself (rational_zero decides whether it is one).
    if (const std::optional<Rational> hit = narrow(z, Rational(1, mpz_class(1) << 64))) {
      if (fails_at(*hit)) return out;
      continue;
    }
    if (const std::optional<Rational> rational = rational_zero(zeros, z)) {
      if (fails_at(*rational)) return out;
      continue;
    }
    // The zero is irrational (no halving point can hit it). q's sign there: by balls over ever
    // narrower ranges, else in CORE at the root itself.
    std::optional<int> sign;
    for (slong prec = 128; prec <= 1024 && !sign; prec *= 2) {
      (void)narrow(z, Rational(1, mpz_class(1) << (prec / 2)));
      sign = sign_at_zero(z, prec);
    }
    if (!sign)
      sign = q_at(CORE::rootOf(integer_polynomial(zeros), CORE::BFInterval(exact_dyadic(z.lo), exact_dyadic(z.hi))))
                 .sign();
    if (*sign != 0) continue;
    // q vanishes at the root: just after it (hi is before the next zero of N) q < 0 for a
    // crossing, a rational failure; q > 0 for a touch, and the root is the only failing instant.
    const Expr after = q_at(expr(z.hi));
    if (after.sign() < 0) {
      out.outcome = PairSeparation::fails, out.t = z.hi, out.value = decimal(after);
      return out;
    }
    out.outcome = PairSeparation::touches, out.t = z.lo, out.value = "0";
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
    out.outcome = PairSeparation::fails, out.t = s, out.value = std::move(value);
    out.precision = std::max(out.precision, precision);
    return out;
  };
  if (const auto end = failing_end([&](int s) { return exact_at(Rational(s)); }))
    return fails(end->first, end->second, 0);
  // Where the ranges stall, the pair is decided algebraically over the whole piece (claim 6).
  auto stalled = [&]() {
    MovingSeparation exact = algebraic_moving_separation(a, b, squared_radius);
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
    if (++ranges > max_ranges) return stalled();
    const Ball r = sqrt(Ball::of(squared_radius, prec), prec),
               four = mul(Ball(4), Ball::of(squared_radius, prec), prec);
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
      const Rational simple = simplest_between(std::max(Rational(0), Rational(range.lo - w)),
                                               std::min(Rational(1), Rational(range.hi + w)));
      const Expr v = exact_at(simple);
      if (v.sign() <= 0) return fails(simple, decimal(v), 0);
      return stalled();
    }
    todo.push_back({mid, range.hi, range.depth + 1});
    todo.push_back({range.lo, mid, range.depth + 1});
  }
  return out;
}

}  // namespace regrasp::exact
