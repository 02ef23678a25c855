// Exact numbers of docs/model.md §1: JSON doubles mean their exact binary value; strings are exact.
#include <gtest/gtest.h>

#include "regrasp/model/input_error.hpp"
#include "regrasp/model/rational.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace regrasp {
namespace {

TEST(Rational, ParsesFractionsDecimalsAndExponentsExactly) {
  EXPECT_EQ(parse_rational("1/3", "x"), Rational(1, 3));
  EXPECT_EQ(parse_rational("-6/4", "x"), Rational(-3, 2));
  EXPECT_EQ(parse_rational("-1.25", "x"), Rational(-5, 4));
  EXPECT_EQ(parse_rational("0.1", "x"), Rational(1, 10));
  EXPECT_EQ(parse_rational("3e-2", "x"), Rational(3, 100));
  EXPECT_EQ(parse_rational("2.5E3", "x"), Rational(2500));
  EXPECT_EQ(parse_rational(".5", "x"), Rational(1, 2));
  EXPECT_EQ(parse_rational("+7", "x"), Rational(7));
}

TEST(Rational, LeadingZerosAreDecimalNotOctal) {
  // GMP reads "055" as octal unless told the base: "0.55" must be 11/20, not 45/100.
  EXPECT_EQ(parse_rational("0.55", "x"), Rational(11, 20));
  EXPECT_EQ(parse_rational("0.08", "x"), Rational(2, 25));
  EXPECT_EQ(parse_rational("010/3", "x"), Rational(10, 3));
  EXPECT_EQ(parse_rational("007", "x"), Rational(7));
}

TEST(Rational, DoubleConvertsToItsExactBinaryValue) {
  // 0.1 as a double is 3602879701896397 / 2^55, not 1/10.
  EXPECT_EQ(exact_rational(0.1), Rational(mpz_class("3602879701896397"), mpz_class("36028797018963968")));
  EXPECT_NE(exact_rational(0.1), Rational(1, 10));
  EXPECT_EQ(exact_rational(0.5), Rational(1, 2));
}

TEST(Rational, ExactRationalIsCanonical) {
  // exact_rational leaves out the gcd: mpq_set_d's result must already be in lowest terms with a
  // positive denominator, for integers, fractions, subnormals, huge values and both signs.
  std::vector<double> values{
      0.0,       -0.0,      1.0,         -1.0, 0.5,  3.5,          0x1p60, 0x1p100, 1e300, -0x1.fffffffffffffp1023,
      0x1p-1074, 0x1p-1022, 0x1.8p-1070, 0.1,  0.75, 1.0 - 0x1p-53};
  std::uint64_t state = 20261225;
  for (int k = 0; k < 100000; ++k) {
    // Every bit pattern but NaN and infinity: all exponents, mantissas and signs.
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    double d = 0;
    const std::uint64_t bits = state ^ (state >> 29);
    std::memcpy(&d, &bits, sizeof d);
    if (std::isfinite(d)) values.push_back(d);
  }
  for (const double d : values) {
    const Rational q = exact_rational(d);
    Rational canonical = q;
    canonical.canonicalize();
    ASSERT_EQ(mpz_cmp(q.get_num_mpz_t(), canonical.get_num_mpz_t()), 0) << d;
    ASSERT_EQ(mpz_cmp(q.get_den_mpz_t(), canonical.get_den_mpz_t()), 0) << d;
    ASSERT_GT(mpz_sgn(q.get_den_mpz_t()), 0) << d;
    ASSERT_EQ(to_double(q), d) << d;
  }
}

TEST(Rational, TextIsGmpsForEveryRational) {
  // to_string writes one-limb numerators and denominators itself: the same text as GMP's.
  std::vector<Rational> values{Rational(0),
                               Rational(1),
                               Rational(-1),
                               Rational(1, 2),
                               Rational(-7, 3),
                               Rational(mpz_class("18446744073709551615")),
                               Rational(mpz_class("-18446744073709551615"), 7),
                               Rational(mpz_class("18446744073709551616")),
                               Rational(1, mpz_class("18446744073709551616")),
                               Rational(mpz_class("-18446744073709551615"), mpz_class("18446744073709551614"))};
  std::uint64_t state = 7;
  for (int k = 0; k < 20000; ++k) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    // Numerators from a few bits to about 150 (zero, one limb, two, three).
    const auto shift = static_cast<unsigned long>(state >> 57);
    mpz_class num(static_cast<unsigned long>(state));
    if (shift < 40)
      num >>= shift;
    else
      num <<= shift - 40;
    mpz_class den = (mpz_class(1) << static_cast<unsigned long>(state % 90)) + (state % 3 == 0 ? 0 : 1);
    if (state & 1) num = -num;
    values.emplace_back(num, den);
    values.back().canonicalize();
  }
  for (const Rational& q : values) ASSERT_EQ(to_string(q), q.get_str()) << q.get_str();
}

TEST(Rational, RoundsToNearestDouble) {
  EXPECT_EQ(to_double(Rational(1, 3)), 1.0 / 3.0);
  EXPECT_EQ(to_double(Rational(1, 10)), 0.1);
  // 2^-60 above 1 rounds down to 1, 3·2^-54 above 1 rounds up to 1 + 2^-52.
  EXPECT_EQ(to_double(Rational(1) + Rational(1, mpz_class(1) << 60)), 1.0);
  EXPECT_EQ(to_double(Rational(1) + Rational(3, mpz_class(1) << 54)), 1.0 + 0x1p-52);
}

TEST(Rational, DyadicValuesRoundToNearestDoubleBelowTheNormalRangeToo) {
  // Differences of doubles (finger travels) are dyadic: 0.3 − 0.1 is exact, not 0.3 - 0.1 in double.
  const Rational d = exact_rational(0.3) - exact_rational(0.1);
  EXPECT_EQ(exact_rational(to_double(d)), d);  // 52 bits of numerator: representable
  EXPECT_EQ(to_double(exact_rational(0x1.fffffffffffffp-1) - exact_rational(0x1p-60)), 0x1.fffffffffffffp-1 - 0x1p-60);
  const Rational tiny(1, mpz_class(1) << 1075);  // half the least subnormal: a tie, to even (0)
  EXPECT_EQ(to_double(tiny), 0.0);
  EXPECT_EQ(to_double(3 * tiny / 2), 0x1p-1074);  // three quarters of it rounds up
  EXPECT_EQ(to_double(-5 * tiny), -0x1p-1073);    // 2.5 subnormal steps: a tie, to even (2)
  EXPECT_EQ(to_double(Rational(mpz_class(1) << 60, mpz_class(1) << 1200)), 0.0);  // 2^-1140: far below
}

TEST(Rational, SquareRootsRoundToTheNearestDouble) {
  EXPECT_EQ(sqrt_to_double(Rational(20)), std::sqrt(20.0));  // IEEE sqrt is correctly rounded
  EXPECT_EQ(sqrt_to_double(Rational(9, 4)), 1.5);            // exact squares are exact
  // (1 + 2^-53)², whose root is the midpoint between 1 and its successor: ties to even, 1.
  const Rational m = Rational(1) + Rational(1, mpz_class(1) << 53);
  EXPECT_EQ(sqrt_to_double(m * m), 1.0);
  const Rational m3 = Rational(1) + Rational(3, mpz_class(1) << 53);  // midpoint above 1 + 2^-52
  EXPECT_EQ(sqrt_to_double(m3 * m3), 1.0 + 0x1p-51);
}

TEST(Rational, RejectsMalformedTextNamingTheField) {
  for (const char* bad :
       {"", "abc", "1/0", "1/-2", "1.2.3", "--1", "1e", "0x10", "1/2/3", "1e99999999", "nan", "inf"}) {
    try {
      parse_rational(bad, "grasp[2]");
      ADD_FAILURE() << "accepted \"" << bad << "\"";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("grasp[2]"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace regrasp
