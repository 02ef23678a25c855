// docs/model.md §6: finger travel under both interpolations, decided exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "model_fixtures.hpp"
#include "regrasp/model/finger_travel.hpp"
#include "regrasp/model/input_error.hpp"
#include "regrasp/model/problem.hpp"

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

TEST(Travel, AHalfTurnTieBetweenNonDyadicEndsGoesCounterClockwiseToo) {
  // Thirds and sixths are not dyadic: GMP's rationals decide these ties.
  EXPECT_EQ(signed_travel(q("1/3"), q("5/6"), Interpolation::shortest), q("1/2"));
  EXPECT_EQ(signed_travel(q("5/6"), q("1/3"), Interpolation::shortest), q("1/2"));
  EXPECT_EQ(signed_travel(q("1/6"), q("2/3"), Interpolation::shortest), q("1/2"));
}

TEST(Travel, EveryPairOfDoublesTravelsAsTheExactRuleSays) {
  // Small dyadic ends are subtracted in 64-bit integers: the same lowest-terms rational as the
  // rule on GMP's rationals, for doubles of every size in [0, 1) (the smallest go to GMP), ties
  // and wraps included, under both interpolations.
  std::vector<double> values{0.0, 0.5, 0.25, 0.75, 1.0 - 0x1p-53, 0x1p-61, 0x1p-62, 0x1p-70, 0x1p-1074, 0.1, 0.6};
  std::uint64_t state = 99;
  for (int k = 0; k < 400; ++k) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const double u = static_cast<double>(state >> 11) * 0x1p-53;  // [0, 1)
    values.push_back(k % 4 == 0 ? std::ldexp(u, -static_cast<int>(state % 80)) : u);
  }
  for (const double a : values)
    for (const double b : {values[static_cast<std::size_t>(a * 97) % values.size()], std::fmod(a + 0.5, 1.0), a}) {
      for (const Interpolation i : {Interpolation::shortest, Interpolation::direct}) {
        const Rational x = exact_rational(a), y = exact_rational(b);
        Rational expected = y - x;
        if (i == Interpolation::shortest) {
          if (expected > q("1/2")) expected -= 1;
          if (expected <= q("-1/2")) expected += 1;
        }
        const Rational got = signed_travel(x, y, i);
        ASSERT_EQ(got, expected) << a << " -> " << b;
        Rational canonical = got;
        canonical.canonicalize();
        ASSERT_EQ(mpz_cmp(got.get_den_mpz_t(), canonical.get_den_mpz_t()), 0) << a << " -> " << b;
        ASSERT_EQ(mpz_cmp(got.get_num_mpz_t(), canonical.get_num_mpz_t()), 0) << a << " -> " << b;
      }
    }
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

// On the L (0,0) (4,0) (4,1) (1,1) (1,3) (0,3) at r = 1/5 (docs/model.md §6 on a simple
// polygon): Γ has one notch, at the reflex corner (1, 1); elsewhere its pieces meet smoothly, and
// a finger between exact contacts follows them the shorter way round.
class LocusTravel : public ::testing::Test {
 protected:
  Problem p = test::problem_with_radius(
      Polygon(test::points({{"0", "0"}, {"4", "0"}, {"4", "1"}, {"1", "1"}, {"1", "3"}, {"0", "3"}})), "1/5");
  FingerTravel travel(const FingerPosition& a, const FingerPosition& b) {
    return FingerTravel::on_locus(a, b, "finger", p);
  }
};

TEST_F(LocusTravel, AFingerFollowsThePiecesOfGammaRoundAConvexCorner) {
  // From (4, 1/8) on the right side down to its start and round vertex 1 (4, 0) to the
  // direction (2, −1): clockwise, two legs — λ from 1/8 to 0 on edge 1, then the arc from o_1 =
  // (1, 0) (unnormalised (1, 0)) to (2, −1).
  const FingerTravel t = travel(test::edge_contact(p.polygon, 1, "1/8"), test::vertex_contact(p.polygon, 1, 2, -1));
  ASSERT_TRUE(t.route);
  EXPECT_FALSE(t.route->counter_clockwise);
  ASSERT_EQ(t.route->legs.size(), 2u);
  EXPECT_FALSE(t.route->legs[0].arc);
  EXPECT_EQ(t.route->legs[0].index, 1u);
  EXPECT_EQ(t.route->legs[0].lambda0, q("1/8"));
  EXPECT_EQ(t.route->legs[0].lambda1, q("0"));
  EXPECT_TRUE(t.route->legs[1].arc);
  EXPECT_EQ(t.route->legs[1].index, 1u);
  EXPECT_EQ(t.route->legs[1].d1, (RationalPoint{q("2"), q("-1")}));
  EXPECT_EQ(sgn(t.route->legs[1].d0.x), 1);
  EXPECT_EQ(sgn(t.route->legs[1].d0.y), 0);
  // Half-way, at t = 1/2, the finger is at the corner's junction: edge 1 at λ = 0.
  EXPECT_TRUE(same_position(canonical_contact(p.polygon, t.at(q("1/2"))), test::edge_contact(p.polygon, 1, "0")));
  // Along the foot's top (edge 2) and within it: λ affine, no route.
  EXPECT_FALSE(travel(test::edge_contact(p.polygon, 2, "1/8"), test::edge_contact(p.polygon, 2, "7/8")).route);
}

TEST_F(LocusTravel, AWayThroughTheNotchHasALegOnEachSideMarkedAtIt) {
  // Edge 2 at λ = 1/2 to edge 3 at λ = 1/2: the shorter way (1.3 + 1 against the rest, 12 or so)
  // passes the notch (6/5, 6/5): λ = 14/15 on edge 2, λ = 1/10 on edge 3. Its two legs meet
  // there, their ends the nearest rationals of those λ in double, marked as the notch.
  const FingerTravel t = travel(test::edge_contact(p.polygon, 2, "1/2"), test::edge_contact(p.polygon, 3, "1/2"));
  ASSERT_TRUE(t.route);
  EXPECT_TRUE(t.route->counter_clockwise);
  EXPECT_TRUE(t.route->meets_notch());
  ASSERT_EQ(t.route->legs.size(), 2u);
  const ContactLeg &foot = t.route->legs[0], &upright = t.route->legs[1];
  EXPECT_EQ(foot.index, 2u);
  EXPECT_EQ(foot.lambda0, q("1/2"));
  EXPECT_FALSE(foot.notch0);
  EXPECT_TRUE(foot.notch1);
  EXPECT_NEAR(to_double(foot.lambda1), 14.0 / 15, 1e-15);
  EXPECT_EQ(upright.index, 3u);
  EXPECT_TRUE(upright.notch0);
  EXPECT_NEAR(to_double(upright.lambda0), 0.1, 1e-15);
  EXPECT_EQ(upright.lambda1, q("1/2"));
  EXPECT_EQ(upright.piece, foot.piece + 1);
  // At t = 1/2 the finger is at the notch itself, in its notch form; the clockwise way back has
  // the same legs reversed.
  EXPECT_TRUE(t.at(q("1/2")).is_notch());
  const FingerTravel back = travel(test::edge_contact(p.polygon, 3, "1/2"), test::edge_contact(p.polygon, 2, "1/2"));
  ASSERT_TRUE(back.route);
  EXPECT_FALSE(back.route->counter_clockwise);
  EXPECT_EQ(back.route->legs[0].index, 3u);
  EXPECT_TRUE(back.route->legs[0].notch1);
  EXPECT_TRUE(back.route->legs[1].notch0);
}

TEST_F(LocusTravel, ANotchEndsAMoveInItsNotchFormOnly) {
  const FingerPosition notch = FingerPosition::at_notch(p.polygon, {true, 2}, {true, 3}, "finger");
  // Into the notch along edge 2: one leg, its end marked; at t = 1 the notch as given.
  const FingerTravel t = travel(test::edge_contact(p.polygon, 2, "1/2"), notch);
  ASSERT_TRUE(t.route);
  ASSERT_EQ(t.route->legs.size(), 1u);
  EXPECT_TRUE(t.route->legs[0].notch1);
  EXPECT_TRUE(t.at(q("1")).is_notch());
  // Out of it up edge 3: the leg on edge 3, its start marked.
  const FingerTravel out = travel(notch, test::edge_contact(p.polygon, 3, "1/2"));
  ASSERT_TRUE(out.route);
  ASSERT_EQ(out.route->legs.size(), 1u);
  EXPECT_EQ(out.route->legs[0].index, 3u);
  EXPECT_TRUE(out.route->legs[0].notch0);
  // Standing at the notch in its notch form: a travel that does not move. The notch as an edge
  // contact (λ = 14/15), moved to or stood at, or past it: refused.
  EXPECT_FALSE(travel(notch, notch).moves());
  EXPECT_THROW(travel(test::edge_contact(p.polygon, 2, "1/2"), test::edge_contact(p.polygon, 2, "14/15")), InputError);
  EXPECT_THROW(travel(test::edge_contact(p.polygon, 2, "14/15"), test::edge_contact(p.polygon, 2, "14/15")),
               InputError);
  EXPECT_THROW(travel(test::edge_contact(p.polygon, 2, "1/2"), test::edge_contact(p.polygon, 2, "19/20")), InputError);
}

}  // namespace
}  // namespace regrasp
