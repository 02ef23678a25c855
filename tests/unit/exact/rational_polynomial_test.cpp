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
  const RationalPolynomial half =
      RationalPolynomial(Rational(-1)) + RationalPolynomial(Rational(2)) * root(0) * root(0);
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

TEST(RationalPolynomial, SquareFreePartsAndIsolatedZeros) {
  // p = (s − 1/3)²(s − 1/2)(2s² − 1): gcd(p, p') = s − 1/3 up to a factor, and the square-free
  // part (s − 1/3)(s − 1/2)(2s² − 1) has the zeros 1/3, 1/2, 1/√2 in (0, 1] and −1/√2 outside.
  const RationalPolynomial two_s2_1 =
      RationalPolynomial(Rational(-1)) + RationalPolynomial(Rational(2)) * root(0) * root(0);
  const RationalPolynomial p = root(Rational(1, 3)) * root(Rational(1, 3)) * root(Rational(1, 2)) * two_s2_1;
  const RationalPolynomial g = gcd(p, p.derivative());
  ASSERT_EQ(g.degree(), 1);
  EXPECT_EQ(-g.coefficient(0) / g.coefficient(1), Rational(1, 3));
  const RationalPolynomial q = squarefree_part(p);
  ASSERT_EQ(q.degree(), 4);
  EXPECT_EQ(q.at(Rational(1, 3)), 0);
  EXPECT_EQ(q.at(Rational(1, 2)), 0);
  const Rational width = Rational(1, 1 << 16);
  const std::vector<ZeroRange> zeros = isolated_zeros(q, Rational(0), Rational(1), width);
  ASSERT_EQ(zeros.size(), 3u);
  // 1/3 is no halving point: its range is 2^-16 wide at most; 1/2 is one, its range ends there.
  EXPECT_LT(zeros[0].lo, Rational(1, 3));
  EXPECT_GE(zeros[0].hi, Rational(1, 3));
  EXPECT_LE(zeros[0].hi - zeros[0].lo, width);
  EXPECT_EQ(zeros[1].hi, Rational(1, 2));
  EXPECT_LT(two_s2_1.at(zeros[2].lo), 0);
  EXPECT_GT(two_s2_1.at(zeros[2].hi), 0);
  EXPECT_LE(zeros[2].hi - zeros[2].lo, width);
  // Ordered, disjoint.
  EXPECT_LE(zeros[0].hi, zeros[1].lo);
  EXPECT_LE(zeros[1].hi, zeros[2].lo);
  // A zero at the range's upper end counts, one at its lower end does not.
  EXPECT_EQ(isolated_zeros(q, Rational(1, 2), Rational(1), width).size(), 1u);
  EXPECT_EQ(isolated_zeros(q, Rational(0), Rational(1, 2), width).size(), 2u);
  EXPECT_TRUE(isolated_zeros(RationalPolynomial(Rational(3)), Rational(0), Rational(1), width).empty());
}

// rational_zero decides whether an isolated zero is rational: (s − 1/p)(s − 2/p)(2s² − 1) for
// the prime p = 2^32 + 15 has the rational zeros 1/p and 2/p, closer together than a 2^-64 range
// could tell from simpler rationals, and the irrational 1/√2.
TEST(RationalPolynomial, RationalZerosAreNamedWhateverTheirDenominator) {
  const mpz_class prime("4294967311");
  const Rational one(mpz_class(1), prime), two(mpz_class(2), prime);
  const RationalPolynomial q = squarefree_part(
      root(one) * root(two) * (RationalPolynomial(Rational(-1)) + RationalPolynomial(Rational(2)) * root(0) * root(0)));
  std::vector<ZeroRange> zeros = isolated_zeros(q, Rational(0), Rational(1), Rational(1, 1 << 20));
  ASSERT_EQ(zeros.size(), 3u);
  EXPECT_EQ(rational_zero(q, zeros[0]), one);
  EXPECT_EQ(rational_zero(q, zeros[1]), two);
  ZeroRange root_half = zeros[2];
  EXPECT_EQ(rational_zero(q, root_half), std::nullopt);
  // Narrowed on the way, and still about 1/√2.
  EXPECT_LT(root_half.hi - root_half.lo, zeros[2].hi - zeros[2].lo);
  EXPECT_LT(2 * root_half.lo * root_half.lo, 1);
  EXPECT_GT(2 * root_half.hi * root_half.hi, 1);
}

TEST(RationalPolynomial, ChangeOfVariable) {
  // p(s) = s² − 1/4 with s = 2t − 1: 4t² − 4t + 3/4, zero at t = 1/4 and 3/4.
  const RationalPolynomial p = root(Rational(1, 2)) * root(Rational(-1, 2));
  const RationalPolynomial in_t = p.of_affine(Rational(2), Rational(-1));
  ASSERT_EQ(in_t.degree(), 2);
  EXPECT_EQ(in_t.coefficient(2), Rational(4));
  EXPECT_EQ(in_t.coefficient(1), Rational(-4));
  EXPECT_EQ(in_t.coefficient(0), Rational(3, 4));
  EXPECT_EQ(in_t.at(Rational(3, 4)), 0);
  EXPECT_EQ(RationalPolynomial(Rational(5)).of_affine(Rational(2), Rational(1)).at(Rational(7)), Rational(5));
}

}  // namespace
}  // namespace regrasp::exact
