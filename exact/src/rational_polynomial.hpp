// Polynomials in one variable with rational coefficients, and the first zero of one inside
// (0, 1) (private to exact/). On a piece of a parallel regrasp between exact contacts in which a
// finger turns at a vertex while others move, every wrench is affine in the piece's time and
// every cofactor a cubic with rational coefficients (proofs/contact_routes.md, claim 5): its
// zeros decide form closure on the piece, and a cubic's repeated zeros are rational. The zeros
// of a polynomial of any degree are isolated too: a separation squared out to a polynomial
// (proofs/contact_routes.md, claim 6) has its candidate zeros among them.
#pragma once

#include <optional>
#include <vector>

#include "regrasp/model/rational.hpp"

namespace regrasp::exact {

class RationalPolynomial {
 public:
  RationalPolynomial() = default;
  RationalPolynomial(const Rational& constant);  // NOLINT: a constant is a polynomial
  /// The affine polynomial worth `at0` at 0 and `at1` at 1.
  static RationalPolynomial affine(const Rational& at0, const Rational& at1);

  /// −1 for the zero polynomial.
  int degree() const { return static_cast<int>(c_.size()) - 1; }
  /// The coefficient of s^k (0 beyond the degree).
  const Rational& coefficient(int k) const;
  Rational at(const Rational& s) const;
  RationalPolynomial derivative() const;
  /// x ↦ p(a·x + b): the same polynomial in another variable affine in this one.
  RationalPolynomial of_affine(const Rational& a, const Rational& b) const;

  friend RationalPolynomial operator+(const RationalPolynomial& a, const RationalPolynomial& b);
  friend RationalPolynomial operator-(const RationalPolynomial& a, const RationalPolynomial& b);
  friend RationalPolynomial operator-(const RationalPolynomial& a);
  friend RationalPolynomial operator*(const RationalPolynomial& a, const RationalPolynomial& b);
  /// Euclidean division: a = q·b + r with deg r < deg b (b not zero).
  static void divide(const RationalPolynomial& a, const RationalPolynomial& b, RationalPolynomial& q,
                     RationalPolynomial& r);

 private:
  void trim();
  std::vector<Rational> c_;  // c_[k]: the coefficient of s^k; no zero leading coefficient
};

/// The greatest common divisor (up to a rational factor; the zero polynomial only for a = b = 0).
RationalPolynomial gcd(RationalPolynomial a, RationalPolynomial b);

/// p times the positive rational that makes its coefficients integers without a common factor
/// (the zero polynomial for p = 0): the same signs everywhere, cheaper to evaluate.
RationalPolynomial primitive(const RationalPolynomial& p);

/// The sign (−1, 0, +1) of p(x), in integers when p's coefficients are (primitive's).
int sign_at(const RationalPolynomial& p, const Rational& x);

/// p / gcd(p, p'), primitive: the same zeros, each simple (p not zero).
RationalPolynomial squarefree_part(const RationalPolynomial& p);

/// A range (lo, hi] holding exactly one zero of a polynomial; the zero is hi itself when the
/// polynomial vanishes there.
struct ZeroRange {
  Rational lo, hi;
};

/// The zeros of a square-free p (squarefree_part) in (lo, hi], lo < hi, in increasing order,
/// each in a range of its own made by halving (lo, hi] (so the ends are lo + k(hi − lo)/2^j) and
/// at most `width` wide — Sturm's theorem counts them.
std::vector<ZeroRange> isolated_zeros(const RationalPolynomial& p, const Rational& lo, const Rational& hi,
                                      const Rational& width);

/// The simplest rational (least denominator, then least numerator) in [lo, hi], 0 ≤ lo ≤ hi:
/// an exact zero of modest denominator inside a narrow enclosure is found by testing it.
Rational simplest_between(const Rational& lo, const Rational& hi);

/// The zero of a square-free primitive p (squarefree_part) in `range` when it is rational, else
/// nothing: decided, not searched. A rational zero a/b in lowest terms has b dividing p's leading
/// coefficient A, and two rationals of denominators at most |A| differ by at least 1/A², so once
/// the range is narrower than that the simplest rational in it is the zero if any rational is.
/// `range` is narrowed (by halving) on the way and still holds its one zero.
std::optional<Rational> rational_zero(const RationalPolynomial& p, ZeroRange& range);

/// Where a polynomial first vanishes strictly inside (0, 1).
struct FirstZero {
  enum class Kind { none, exact, sign_change };
  Kind kind = Kind::none;
  /// exact: the zero itself (rational). sign_change: the zero lies in (before, t], where the
  /// polynomial has opposite non-zero signs at both ends and no other zero.
  Rational before, t;
};

/// The first zero of p in (0, 1), for p of degree at most 3, not zero at 0 or 1 (std::logic_error
/// otherwise). A repeated zero (where p touches 0 without changing sign) is rational for such a
/// degree and found exactly, and so is a simple one that is the simplest rational of its
/// isolating interval once that is at most 2^-bits wide; any other simple zero is isolated to
/// that width.
FirstZero first_zero(const RationalPolynomial& p, int bits = 32);

}  // namespace regrasp::exact
