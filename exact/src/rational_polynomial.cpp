// Rational polynomials and their first zero in (0, 1) (rational_polynomial.hpp): Euclid's
// algorithm for the repeated zeros, a Sturm sequence for the simple ones, all in rationals.
#include "rational_polynomial.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>

namespace regrasp::exact {

RationalPolynomial::RationalPolynomial(const Rational& constant) : c_{constant} { trim(); }

RationalPolynomial RationalPolynomial::affine(const Rational& at0, const Rational& at1) {
  RationalPolynomial p;
  p.c_ = {at0, at1 - at0};
  p.trim();
  return p;
}

const Rational& RationalPolynomial::coefficient(int k) const {
  static const Rational zero(0);
  return k >= 0 && k < static_cast<int>(c_.size()) ? c_[static_cast<std::size_t>(k)] : zero;
}

void RationalPolynomial::trim() {
  while (!c_.empty() && sgn(c_.back()) == 0) c_.pop_back();
}

Rational RationalPolynomial::at(const Rational& s) const {
  Rational v(0);
  for (auto k = c_.rbegin(); k != c_.rend(); ++k) v = v * s + *k;
  return v;
}

RationalPolynomial RationalPolynomial::derivative() const {
  RationalPolynomial d;
  for (std::size_t k = 1; k < c_.size(); ++k) d.c_.push_back(c_[k] * static_cast<long>(k));
  d.trim();
  return d;
}

RationalPolynomial RationalPolynomial::of_affine(const Rational& a, const Rational& b) const {
  RationalPolynomial inner, out;
  inner.c_ = {b, a};
  inner.trim();
  for (auto k = c_.rbegin(); k != c_.rend(); ++k) out = out * inner + RationalPolynomial(*k);
  return out;
}

RationalPolynomial operator+(const RationalPolynomial& a, const RationalPolynomial& b) {
  RationalPolynomial s;
  const int n = std::max(a.degree(), b.degree());
  for (int k = 0; k <= n; ++k) s.c_.push_back(a.coefficient(k) + b.coefficient(k));
  s.trim();
  return s;
}

RationalPolynomial operator-(const RationalPolynomial& a) {
  RationalPolynomial m = a;
  for (Rational& x : m.c_) x = -x;
  return m;
}

RationalPolynomial operator-(const RationalPolynomial& a, const RationalPolynomial& b) { return a + (-b); }

RationalPolynomial operator*(const RationalPolynomial& a, const RationalPolynomial& b) {
  RationalPolynomial m;
  if (a.degree() < 0 || b.degree() < 0) return m;
  m.c_.assign(a.c_.size() + b.c_.size() - 1, Rational(0));
  for (std::size_t i = 0; i < a.c_.size(); ++i)
    for (std::size_t j = 0; j < b.c_.size(); ++j) m.c_[i + j] += a.c_[i] * b.c_[j];
  m.trim();
  return m;
}

void RationalPolynomial::divide(const RationalPolynomial& a, const RationalPolynomial& b, RationalPolynomial& q,
                                RationalPolynomial& r) {
  if (b.degree() < 0) throw std::logic_error("RationalPolynomial::divide: division by zero");
  q = RationalPolynomial();
  r = a;
  const int db = b.degree();
  if (r.degree() >= db) q.c_.assign(static_cast<std::size_t>(r.degree() - db + 1), Rational(0));
  while (r.degree() >= db) {
    const int shift = r.degree() - db;
    const Rational k = r.c_.back() / b.c_.back();
    q.c_[static_cast<std::size_t>(shift)] = k;
    for (int j = 0; j <= db; ++j) r.c_[static_cast<std::size_t>(shift + j)] -= k * b.c_[static_cast<std::size_t>(j)];
    r.c_.pop_back();  // exactly zero now
    r.trim();
  }
  q.trim();
}

RationalPolynomial gcd(RationalPolynomial a, RationalPolynomial b) {
  while (b.degree() >= 0) {
    RationalPolynomial q, r;
    RationalPolynomial::divide(a, b, q, r);
    a = std::move(b);
    b = std::move(r);
  }
  return a;
}

RationalPolynomial primitive(const RationalPolynomial& p) {
  mpz_class scale(1), common(0);
  for (int k = 0; k <= p.degree(); ++k)
    mpz_lcm(scale.get_mpz_t(), scale.get_mpz_t(), p.coefficient(k).get_den().get_mpz_t());
  for (int k = 0; k <= p.degree(); ++k) {
    const mpz_class v = p.coefficient(k).get_num() * (scale / p.coefficient(k).get_den());
    mpz_gcd(common.get_mpz_t(), common.get_mpz_t(), v.get_mpz_t());
  }
  if (p.degree() < 0) return p;
  Rational factor(scale, common);
  factor.canonicalize();
  return RationalPolynomial(factor) * p;
}

int sign_at(const RationalPolynomial& p, const Rational& x) {
  bool integral = true;
  for (int k = 0; k <= p.degree() && integral; ++k) integral = p.coefficient(k).get_den() == 1;
  if (!integral) return sgn(p.at(x));
  if (p.degree() < 0) return 0;
  // Σ c_k a^k b^(n−k) for x = a/b (b > 0): p(x)·b^n, by Horner in integers.
  const mpz_class &a = x.get_num(), &b = x.get_den();
  mpz_class v = p.coefficient(p.degree()).get_num(), power(1);
  for (int k = p.degree() - 1; k >= 0; --k) {
    power *= b;
    v = v * a + p.coefficient(k).get_num() * power;
  }
  return sgn(v);
}

RationalPolynomial squarefree_part(const RationalPolynomial& p) {
  RationalPolynomial q, rest;
  RationalPolynomial::divide(p, gcd(p, p.derivative()), q, rest);
  return primitive(q);
}

namespace {

// The Sturm sequence of a square-free q: q, q', then the negated remainders, each primitive
// (a positive factor changes no sign, and keeps the coefficients from growing).
std::vector<RationalPolynomial> sturm_sequence(const RationalPolynomial& q) {
  std::vector<RationalPolynomial> sturm{primitive(q), primitive(q.derivative())};
  while (sturm.back().degree() > 0) {
    RationalPolynomial quotient, r;
    RationalPolynomial::divide(sturm[sturm.size() - 2], sturm.back(), quotient, r);
    if (r.degree() < 0) break;
    sturm.push_back(primitive(-r));
  }
  return sturm;
}

// The sign variations of a Sturm sequence at s, zeros skipped.
int variations(const std::vector<RationalPolynomial>& sturm, const Rational& s) {
  int count = 0, last = 0;
  for (const RationalPolynomial& p : sturm) {
    const int v = sign_at(p, s);
    if (v == 0) continue;
    if (last != 0 && v != last) ++count;
    last = v;
  }
  return count;
}

}  // namespace

Rational simplest_between(const Rational& lo, const Rational& hi) {
  mpz_class whole;
  mpz_cdiv_q(whole.get_mpz_t(), lo.get_num().get_mpz_t(), lo.get_den().get_mpz_t());
  if (Rational(whole) <= hi) return Rational(whole);
  // lo and hi share their whole part w: the simplest of 1/(hi − w) and 1/(lo − w), inverted.
  mpz_fdiv_q(whole.get_mpz_t(), lo.get_num().get_mpz_t(), lo.get_den().get_mpz_t());
  const Rational w(whole);
  return w + 1 / simplest_between(1 / (hi - w), 1 / (lo - w));
}

std::optional<Rational> rational_zero(const RationalPolynomial& p, ZeroRange& range) {
  if (sign_at(p, range.hi) == 0) return range.hi;
  const mpz_class& lead = p.coefficient(p.degree()).get_num();
  const Rational width(1, lead * lead);
  const int at_hi = sign_at(p, range.hi);
  while (range.hi - range.lo >= width) {
    const Rational mid = (range.lo + range.hi) / 2;
    const int at_mid = sign_at(p, mid);
    if (at_mid == 0) return mid;
    (at_mid == at_hi ? range.hi : range.lo) = mid;
  }
  const Rational simple = simplest_between(range.lo, range.hi);
  if (sign_at(p, simple) == 0) return simple;
  return std::nullopt;
}

std::vector<ZeroRange> isolated_zeros(const RationalPolynomial& p, const Rational& lo, const Rational& hi,
                                      const Rational& width) {
  std::vector<ZeroRange> out;
  if (p.degree() <= 0) return out;
  const std::vector<RationalPolynomial> sturm = sturm_sequence(p);
  // V(a) − V(b) zeros in (a, b], also when a or b is one (just after a simple zero, p and p'
  // agree in sign, so V there is V at the zero); earliest range first.
  struct Range {
    Rational lo, hi;
    int v_lo, v_hi;
  };
  std::vector<Range> todo{{lo, hi, variations(sturm, lo), variations(sturm, hi)}};
  while (!todo.empty()) {
    const Range r = todo.back();
    todo.pop_back();
    const int count = r.v_lo - r.v_hi;
    if (count == 0) continue;
    if (count == 1 && (r.hi - r.lo <= width || sign_at(p, r.hi) == 0)) {
      out.push_back({r.lo, r.hi});
      continue;
    }
    Rational mid = (r.lo + r.hi) / 2;
    const int v_mid = variations(sturm, mid);
    todo.push_back({mid, r.hi, v_mid, r.v_hi});
    todo.push_back({r.lo, mid, r.v_lo, v_mid});
  }
  return out;
}

FirstZero first_zero(const RationalPolynomial& p, int bits) {
  if (p.degree() > 3) throw std::logic_error("first_zero: degree above 3");
  if (sgn(p.at(Rational(0))) == 0 || sgn(p.at(Rational(1))) == 0) throw std::logic_error("first_zero: zero at an end");
  FirstZero out;
  if (p.degree() <= 0) return out;
  // The repeated zeros are those of g = gcd(p, p'), of degree at most 2; degree 2 only for
  // p = c(s − a)³, so g's zero is rational either way.
  const RationalPolynomial g = gcd(p, p.derivative());
  std::optional<Rational> repeated;
  if (g.degree() == 1) repeated = -g.coefficient(0) / g.coefficient(1);
  if (g.degree() == 2) repeated = -g.coefficient(1) / (2 * g.coefficient(2));
  if (repeated && !(sgn(*repeated) > 0 && *repeated < 1)) repeated.reset();
  // q = p / g has the zeros of p, each simple: its Sturm sequence counts them in (a, b] as
  // V(a) − V(b), for a not a zero.
  RationalPolynomial q, rest;
  RationalPolynomial::divide(p, g, q, rest);
  const std::vector<RationalPolynomial> sturm = sturm_sequence(q);
  Rational lo(0), hi(1);
  int v_lo = variations(sturm, lo), v_hi = variations(sturm, hi);
  if (v_lo == v_hi) return out;
  const Rational width = Rational(1) / Rational(mpz_class(1) << bits);
  for (;;) {
    if (v_lo - v_hi == 1) {
      // One zero in (lo, hi]: the repeated one if it lies there, else a simple one.
      if (repeated && *repeated > lo && *repeated <= hi) {
        out.kind = FirstZero::Kind::exact, out.t = *repeated;
        return out;
      }
      if (sgn(q.at(hi)) == 0) {
        out.kind = FirstZero::Kind::exact, out.t = hi;
        return out;
      }
      if (hi - lo <= width) {
        const Rational simple = simplest_between(lo, hi);
        if (sgn(q.at(simple)) == 0) {
          out.kind = FirstZero::Kind::exact, out.t = simple;
        } else {
          out.kind = FirstZero::Kind::sign_change, out.before = lo, out.t = hi;
        }
        return out;
      }
    }
    const Rational mid = (lo + hi) / 2;
    const int v_mid = variations(sturm, mid);
    if (v_lo - v_mid >= 1) {
      hi = mid, v_hi = v_mid;
    } else {
      lo = mid, v_lo = v_mid;
    }
  }
}

}  // namespace regrasp::exact
