// States with a finger standing exactly at the origin's notch (notch_state.hpp, docs/model.md §3's
// note on more than four wrenches): the L listed from its reflex vertex (1, 1), so Γ's origin is
// the notch (1.2, 1.2) at r = 1/5 and s = 0 has both contacts, (1.2, 1) pushing down and (1, 1.2)
// pushing left (wrenches 0 and 1, in Γ's order). Positions from the origin by hand: the inner
// side x = 1 up to (1, 3) (1.8), A, the top (1), A, the left side down from y = 3 (3), A, the
// bottom from x = 0 (4), A, the right side (1), A, the foot's top back to x = 1.2 (2.8); each
// arc a quarter, 0.1π; L = 13.6 + 0.5π.
#include "notch_state.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "model_fixtures.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace regrasp {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kLeftTwo = 3.8 + 0.2 * kPi;  // (0, 2), pushing right
constexpr double kCorner = 5.8 + 0.25 * kPi;  // the arc about (0, 0) at 45°, pushing up-right
constexpr double kBottom = 8.8 + 0.3 * kPi;   // (3, 0), pushing up

class NotchState : public ::testing::Test {
 protected:
  Problem p = test::problem_with_radius(
      Polygon(test::points({{"1", "1"}, {"1", "3"}, {"0", "3"}, {"0", "0"}, {"4", "0"}, {"4", "1"}})), "1/5");
  double s(double position) const { return position / p.boundary.length(); }
  exact::ExactChecker exact{p};
  sampled::SampledChecker sampled{p, 0.95};
  std::array<const Checker*, 2> both{&exact, &sampled};
};

// The bottom finger slides from (3, 0) to (2.5, 0) while finger 0 stands at the notch. Form
// closure needs both notch contacts throughout (nothing else pushes left, or down): with the
// bottom at (x, 0), the null combination of bottom, left side, 45° arc, down and leftward
// contacts has the bottom's share 1, the left side's 9/(5y − 6) at y = 2, all positive, so every
// state is valid. The exact backend certifies the whole stage with five wrenches at once (parts
// across_notch); before that, side by side alone, it could not.
TEST_F(NotchState, AFingerStandingAtTheNotchKeepsBothContactsThroughAStage) {
  EXPECT_NEAR(p.boundary.length(), 13.6 + 0.5 * kPi, 1e-12);
  const Grasp from = test::grasp(0.0, s(kLeftTwo), s(kCorner), s(kBottom));
  const Grasp to = test::grasp(0.0, s(kLeftTwo), s(kCorner), s(kBottom - 0.5));
  const RegraspMotion m = RegraspMotion::make(from, to, {0, 1, 2, 3}, Interpolation::shortest);
  const RegraspAnswer a = exact.check_parallel(m);
  ASSERT_EQ(a.verdict, Verdict::valid);
  ASSERT_TRUE(a.certificate);
  double covered = 0;
  for (const CertifiedStage& part : a.certificate->stages) {
    EXPECT_TRUE(part.across_notch);
    for (const auto& range : part.ranges) covered += range[1] - range[0];
  }
  EXPECT_EQ(covered, 1.0);
  EXPECT_EQ(sampled.check_parallel(m).verdict, Verdict::valid);
  // A hair off the notch finger 0 has one contact, and the stage is lost at once.
  const RegraspMotion off = RegraspMotion::make(test::grasp(1e-9, s(kLeftTwo), s(kCorner), s(kBottom)),
                                                test::grasp(1e-9, s(kLeftTwo), s(kCorner), s(kBottom - 0.5)),
                                                {0, 1, 2, 3}, Interpolation::shortest);
  for (const Checker* c : both) EXPECT_EQ(c->check_parallel(off).verdict, Verdict::invalid);
}

// The left-side finger slides down from (0, 2) to (0, 0) past y = 6/5 (t = 2/5), where its
// rightward push meets the notch's leftward contact head on: below it the left share 9/(5y − 6)
// is negative and no null combination is positive. The witness names finger 0's two contacts
// and the pair (0, 1): y = down × leftward = (−6/5, 6/5, −1) has y · w ≤ 0 for every wrench
// (−9/5 for the bottom, −y' + 6/5 for the left side at (0, y'), 0 for the arc and the notch).
TEST_F(NotchState, ALossNamesBothContactsAndTheSeparatingPair) {
  const Grasp from = test::grasp(0.0, s(kLeftTwo), s(kCorner), s(kBottom));
  const Grasp to = test::grasp(0.0, s(kLeftTwo + 2), s(kCorner), s(kBottom));
  const RegraspMotion m = RegraspMotion::make(from, to, {0, 1, 2, 3}, Interpolation::shortest);
  for (const Checker* c : both) {
    const RegraspAnswer a = c->check_parallel(m);
    ASSERT_EQ(a.verdict, Verdict::invalid);
    ASSERT_TRUE(a.witness);
    EXPECT_EQ(a.witness->reason, FailureReason::form_closure);
    EXPECT_GT(a.witness->t, 0.4);
    EXPECT_EQ(a.witness->cofactor, -1);
    EXPECT_EQ(a.witness->wrenches.contacts, (std::array<int, 4>{2, 1, 1, 1}));
    EXPECT_EQ(a.witness->wrenches.separating_pair, (std::array<int, 2>{0, 1}));
    // The state at the witness's instant is a grasp that lacks form closure, by both backends.
    const Grasp at = test::grasp(0.0, s(kLeftTwo + 2 * a.witness->t), s(kCorner), s(kBottom));
    for (const Checker* d : both) {
      const GraspAnswer g = d->check_grasp(at);
      EXPECT_EQ(g.verdict, Verdict::invalid);
      EXPECT_FALSE(g.form_closure);
      EXPECT_EQ(g.wrenches.separating_pair, (std::array<int, 2>{0, 1}));
    }
  }
  // Above y = 6/5 the state holds (y = 1.3 at t = 0.35).
  for (const Checker* c : both)
    EXPECT_EQ(c->check_grasp(test::grasp(0.0, s(kLeftTwo + 0.7), s(kCorner), s(kBottom))).verdict, Verdict::valid);
}

// A finger parameter is at the origin's notch only when it is exactly 0 and the origin is one.
TEST_F(NotchState, OnlyAnExactZeroIsAtTheOriginNotch) {
  const exact::ProblemGeometry geometry(p, {64});
  EXPECT_TRUE(exact::at_origin_notch(geometry, Rational(0)));
  EXPECT_FALSE(exact::at_origin_notch(geometry, Rational(1e-300)));
  const Problem convex =
      test::problem_with_radius(Polygon(test::points({{"0", "0"}, {"4", "0"}, {"4", "3"}, {"0", "3"}})), "1/5");
  EXPECT_FALSE(exact::at_origin_notch(exact::ProblemGeometry(convex, {64}), Rational(0)));
}

}  // namespace
}  // namespace regrasp
