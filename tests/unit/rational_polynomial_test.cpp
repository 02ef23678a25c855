// Rational polynomials and their first zero in (0, 1) (exact/src/rational_polynomial.hpp), which
// decide the cubic cofactors of a parallel regrasp passing a vertex (proofs/contact_routes.md).
#include <gtest/gtest.h>

#include <stdexcept>

#include "rational_polynomial.hpp"

namespace regrasp::exact {
namespace {

// s − a
RationalPolynomial root(const Rational& a) { return RationalPolynomial::affine(-a, 1 - a); }

TEST(RationalPolynomial, ArithmeticAndEvaluation) {
  // (s − 1/3)²(s + 1) = s³ + s²/3 − 5s/9 + 1/9.
  const RationalPolynomial p = root(Rational(1, 3)) * root(Rational(1, 3)) * root(Rational(-1));
  ASSERT_EQ(p.degree(), 3);
  EXPECT_EQ(p.coefficient(3), Rational(1));
  EXPECT_EQ(p.coefficient(2), Rational(1, 3));
  EXPECT_EQ(p.coefficient(1), Rational(-5, 9));
  EXPECT_EQ(p.coefficient(0), Rational(1, 9));
  EXPECT_EQ(p.at(Rational(2)), Rational(25, 3));
  const RationalPolynomial d = p.derivative();  // 3s² + 2s/3 − 5/9
  EXPECT_EQ(d.at(Rational(1, 3)), Rational(0));
  EXPECT_EQ((p - p).degree(), -1);
  EXPECT_EQ((p + (-p)).degree(), -1);
  RationalPolynomial q, r;
  RationalPolynomial::divide(p, root(Rational(-1)), q, r);
  EXPECT_EQ(r.degree(), -1);
  EXPECT_EQ(q.at(Rational(1, 3)), Rational(0));
  EXPECT_EQ(q.at(Rational(0)), Rational(1, 9));
}

TEST(RationalPolynomial, SimplestRationalInARange) {
  EXPECT_EQ(simplest_between(Rational(3, 10), Rational(7, 20)), Rational(1, 3));
  EXPECT_EQ(simplest_between(Rational(1, 4), Rational(1, 2)), Rational(1, 2));
  EXPECT_EQ(simplest_between(Rational(0), Rational(1, 7)), Rational(0));
  EXPECT_EQ(simplest_between(Rational(5, 2), Rational(7, 2)), Rational(3));
  const Rational eps = Rational(1) / Rational(mpz_class(1) << 80);
  EXPECT_EQ(simplest_between(Rational(2, 7) - eps, Rational(2, 7) + eps), Rational(2, 7));
}

TEST(RationalPolynomial, TheFirstZeroInsideTheUnitInterval) {
  // A touch (a double zero) at 1/3: found exactly, though p never changes sign there.
  const FirstZero touch = first_zero(root(Rational(1, 3)) * root(Rational(1, 3)) * root(Rational(-1)));
  EXPECT_EQ(touch.kind, FirstZero::Kind::exact);
  EXPECT_EQ(touch.t, Rational(1, 3));
  // A triple zero at 2/5 (gcd(p, p') of degree 2).
  const RationalPolynomial cube = root(Rational(2, 5)) * root(Rational(2, 5)) * root(Rational(2, 5));
  EXPECT_EQ(first_zero(cube).kind, FirstZero::Kind::exact);
  EXPECT_EQ(first_zero(cube).t, Rational(2, 5));
  // Simple rational zeros: the first of 1/4, 3/4 (and 2 outside); 1/3 of an affine one.
  const FirstZero quarter = first_zero(root(Rational(1, 4)) * root(Rational(3, 4)) * root(Rational(2)));
  EXPECT_EQ(quarter.kind, FirstZero::Kind::exact);
  EXPECT_EQ(quarter.t, Rational(1, 4));
  EXPECT_EQ(first_zero(RationalPolynomial::affine(Rational(-1), Rational(2))).t, Rational(1, 3));
  // 2s² − 1: the zero 1/√2 lies in (before, t], at most 2^-32 wide, the signs opposite there.
  const RationalPolynomial half = RationalPolynomial(Rational(-1)) + RationalPolynomial(Rational(2)) * root(0) * root(0);
  const FirstZero irrational = first_zero(half);
  ASSERT_EQ(irrational.kind, FirstZero::Kind::sign_change);
  EXPECT_LT(half.at(irrational.before), 0);
  EXPECT_GT(half.at(irrational.t), 0);
  EXPECT_LE(irrational.t - irrational.before, Rational(1) / Rational(mpz_class(1) << 32));
  EXPECT_LE(first_zero(half, 80).t - first_zero(half, 80).before, Rational(1) / Rational(mpz_class(1) << 80));
  // No zero inside: zeros outside only, or a double zero beyond 1, or a constant.
  EXPECT_EQ(first_zero(root(Rational(2)) * root(Rational(-1)) * root(Rational(3))).kind, FirstZero::Kind::none);
  EXPECT_EQ(first_zero(root(Rational(3, 2)) * root(Rational(3, 2))).kind, FirstZero::Kind::none);
  EXPECT_EQ(first_zero(RationalPolynomial(Rational(5))).kind, FirstZero::Kind::none);
  // Outside the contract: a zero at an end, or a degree above 3.
  EXPECT_THROW((void)first_zero(root(Rational(0)) * root(Rational(2))), std::logic_error);
  EXPECT_THROW((void)first_zero(root(Rational(2)) * root(Rational(2)) * root(Rational(2)) * root(Rational(2))),
               std::logic_error);
}

}  // namespace
}  // namespace regrasp::exact
