// docs/model.md §6: finger travel under both interpolations, decided exactly.
#include <gtest/gtest.h>

#include "model_fixtures.hpp"
#include "regrasp/model/finger_travel.hpp"

namespace regrasp {
namespace {

Rational q(const char* t) { return parse_rational(t, "q"); }

TEST(Travel, ShortestWrapsThroughTheOrigin) {
  EXPECT_EQ(signed_travel(q("9/10"), q("1/10"), Interpolation::shortest), q("1/5"));
  EXPECT_EQ(signed_travel(q("1/10"), q("9/10"), Interpolation::shortest), q("-1/5"));
  EXPECT_EQ(signed_travel(q("1/10"), q("3/10"), Interpolation::shortest), q("1/5"));
}

TEST(Travel, DirectNeverWraps) {
  EXPECT_EQ(signed_travel(q("9/10"), q("1/10"), Interpolation::direct), q("-4/5"));
  EXPECT_EQ(signed_travel(q("1/10"), q("9/10"), Interpolation::direct), q("4/5"));
}

TEST(Travel, AHalfTurnTieGoesCounterClockwise) {
  EXPECT_EQ(signed_travel(q("0"), q("1/2"), Interpolation::shortest), q("1/2"));
  EXPECT_EQ(signed_travel(q("1/2"), q("0"), Interpolation::shortest), q("1/2"));
  EXPECT_EQ(signed_travel(q("3/4"), q("1/4"), Interpolation::shortest), q("1/2"));
}

TEST(Travel, TheHalfTurnComparisonIsExact) {
  // 1/2 + 10^-30 apart is not a tie: it goes clockwise, the other way round.
  const Rational a(0), b = q("1/2") + q("1/1000000000000000000000000000000");
  EXPECT_EQ(signed_travel(a, b, Interpolation::shortest), b - 1);
  // Doubles: 0.7 − 0.2 is not exactly 1/2 in binary, so the exact rule decides, not rounding.
  const Rational d = signed_travel(exact_rational(0.2), exact_rational(0.7), Interpolation::shortest);
  EXPECT_EQ(d, exact_rational(0.7) - exact_rational(0.2));
  EXPECT_LE(d, q("1/2"));
}

TEST(Travel, PositionWrapsIntoTheUnitInterval) {
  const FingerTravel t = FingerTravel::between(test::param("9/10"), test::param("1/10"), Interpolation::shortest);
  EXPECT_NEAR(t.at(0.25), 0.95, 1e-15);
  EXPECT_NEAR(t.at(0.75), 0.05, 1e-15);
  EXPECT_EQ(t.at(1.0), 0.1);
  EXPECT_EQ(t.at(0.5), 0.0);  // exactly through the origin
}

TEST(FingerParameter, OutsideTheUnitIntervalIsAnErrorNotWrapped) {
  EXPECT_THROW(test::param("1"), InputError);
  EXPECT_THROW(test::param("-1/100"), InputError);
  EXPECT_THROW(test::param(1.5), InputError);
  EXPECT_NO_THROW(test::param("0"));
  // The largest rational below 1 whose double rounds to 1 still gives a double below 1.
  const FingerParameter p = test::param("99999999999999999999/100000000000000000000");
  EXPECT_LT(p.value, 1.0);
}

}  // namespace
}  // namespace regrasp
