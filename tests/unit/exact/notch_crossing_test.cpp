// Regrasps and grasps through notches of Γ (notch_crossing.hpp, docs/model.md §2's note and §8,
// proofs/notch_continuity.md), on an L whose one reflex vertex (1, 1) makes the notch (1.2, 1.2)
// at r = 1/5. Γ's pieces from the origin (0, −0.2) are computed by hand: S_0 (4), A_1, S_1 (1),
// A_2, S_2 from x = 4 to 1.2 (2.8), the notch, S_3 from y = 1.2 to 3 (1.8), A_4, S_4 (1), A_5,
// S_5 (3), A_0; each arc a quarter, 0.1π; L = 13.6 + 0.5π.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "model_fixtures.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/model/form_closure.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace regrasp {
namespace {

constexpr double kPi = std::numbers::pi;

Polygon an_l() {
  return Polygon(test::points({{"0", "0"}, {"4", "0"}, {"4", "1"}, {"1", "1"}, {"1", "3"}, {"0", "3"}}));
}

// Arc-length positions on the L's Γ (r = 1/5).
constexpr double kNotch = 7.8 + 0.2 * kPi;         // (1.2, 1.2): contacts (1.2, 1) and (1, 1.2)
constexpr double kBottomHalf = 0.5;                // contact (0.5, 0), pushing up
constexpr double kBottomTwo = 2;                   // contact (2, 0)
constexpr double kTopCorner = 9.6 + 0.25 * kPi;    // the arc about (1, 3) at 45°: pushing down-left
constexpr double kLeftTwo = 11.6 + 0.4 * kPi;      // contact (0, 2), pushing right
constexpr double kLeftOneHalf = 12.1 + 0.4 * kPi;  // contact (0, 1.5)
constexpr double kRightHalf = 4.5 + 0.1 * kPi;     // contact (4, 0.5), pushing left
constexpr double kFootTop = kNotch - 0.3;          // contact (1.5, 1), pushing down
constexpr double kInnerSide = kNotch + 0.3;        // contact (1, 1.5), pushing left

class NotchCrossing : public ::testing::Test {
 protected:
  Problem p = test::problem_with_radius(an_l(), "1/5");
  double s(double position) const { return position / p.boundary.length(); }
  exact::ExactChecker exact{p};
  sampled::SampledChecker sampled{p, 0.95};

  std::array<double, 4> cofactors(const std::array<double, 4>& positions) const {
    std::array<Wrench, 4> w;
    for (int i = 0; i < 4; ++i) w[i] = wrench(p.boundary.state(s(positions[i])));
    return {cofactor(w, 0), cofactor(w, 1), cofactor(w, 2), cofactor(w, 3)};
  }
};

TEST_F(NotchCrossing, TheLsLocusIsAsComputedByHand) {
  EXPECT_NEAR(p.boundary.length(), 13.6 + 0.5 * kPi, 1e-12);
  const FingerState before = p.boundary.state(s(kFootTop)), after = p.boundary.state(s(kInnerSide));
  EXPECT_NEAR(before.contact.x, 1.5, 1e-12);
  EXPECT_NEAR(before.normal.y, -1, 1e-12);
  EXPECT_NEAR(after.contact.y, 1.5, 1e-12);
  EXPECT_NEAR(after.normal.x, -1, 1e-12);
}

// Finger 3 passes the notch from the foot's top (pushing down) to the inner side (pushing left)
// while three fingers stand: bottom (0.5, 0), the corner (1, 3) at 45° and the left side at
// y = 2. Both sides are in form closure by hand: a positive null combination with the corner's
// and the left side's shares b, b and the moving finger's d = 0.5b/(x − 0.5) > 0 before (at
// (x, 1)), d = 0.5b/(2 − y) > 0 after (at (1, y)), at rank 3. The three
// cofactors that hold finger 3's wrench jump at the notch; the one without it is continuous
// (proofs/notch_continuity.md), so the common sign is the same on both sides.
TEST_F(NotchCrossing, OneFingerThroughANotchKeepsTheCommonSign) {
  const double eps = 1e-7;
  const auto before = cofactors({kBottomHalf, kTopCorner, kLeftTwo, kNotch - eps});
  const auto after = cofactors({kBottomHalf, kTopCorner, kLeftTwo, kNotch + eps});
  EXPECT_NEAR(before[3], after[3], 1e-9);  // finger 3 left out: continuous
  for (int k = 0; k < 3; ++k) EXPECT_GT(std::fabs(before[k] - after[k]), 0.05) << "cofactor " << k;
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(std::signbit(before[k]), std::signbit(before[3])) << k;
    EXPECT_EQ(std::signbit(after[k]), std::signbit(before[3])) << k;
  }
  const Grasp from = test::grasp(s(kBottomHalf), s(kTopCorner), s(kLeftTwo), s(kFootTop));
  const Grasp to = test::grasp(s(kBottomHalf), s(kTopCorner), s(kLeftTwo), s(kInnerSide));
  const RegraspMotion m = RegraspMotion::make(from, to, {0, 1, 2, 3}, Interpolation::shortest);
  const RegraspAnswer a = exact.check_parallel(m);
  ASSERT_EQ(a.verdict, Verdict::valid);
  ASSERT_TRUE(a.certificate);
  int across = 0;
  std::vector<int> signs;
  for (const CertifiedStage& part : a.certificate->stages) {
    if (part.across_notch) {
      ++across;
      EXPECT_EQ(part.cofactor_sign, 0);
      // The crossing is at t = 1/2 (0.3 of arc length either side), in a span some 10^-12 wide.
      EXPECT_LT(part.ranges.front()[0], 0.5);
      EXPECT_GT(part.ranges.back()[1], 0.5);
      EXPECT_LT(part.ranges.back()[1] - part.ranges.front()[0], 1e-9);
    } else {
      signs.push_back(part.cofactor_sign);
    }
  }
  EXPECT_EQ(across, 1);
  ASSERT_EQ(signs.size(), 2u);
  EXPECT_EQ(signs[0], signs[1]);  // the lemma's consequence
  EXPECT_EQ(signs[0], std::signbit(before[3]) ? -1 : 1);
  EXPECT_EQ(sampled.check_parallel(m).verdict, Verdict::valid);
}

// The same crossing with bottom (2, 0), left (0, 1.5) and right (4, 0.5): before the notch the
// foot's top balances the bottom (form closure while x < 2); after it nothing pushes down. The
// regrasp is lost at once after the notch instant t = 1/2, and the exact witness is there.
TEST_F(NotchCrossing, ARegraspLostJustAfterTheNotch) {
  const Grasp from = test::grasp(s(kBottomTwo), s(kLeftOneHalf), s(kRightHalf), s(kFootTop));
  const Grasp to = test::grasp(s(kBottomTwo), s(kLeftOneHalf), s(kRightHalf), s(kInnerSide));
  EXPECT_EQ(exact.check_grasp(from).verdict, Verdict::valid);
  const GraspAnswer end = exact.check_grasp(to);
  EXPECT_EQ(end.verdict, Verdict::invalid);
  EXPECT_FALSE(end.form_closure);
  const RegraspMotion m = RegraspMotion::make(from, to, {0, 1, 2, 3}, Interpolation::shortest);
  const RegraspAnswer a = exact.check_parallel(m);
  ASSERT_EQ(a.verdict, Verdict::invalid);
  ASSERT_TRUE(a.witness);
  EXPECT_EQ(a.witness->reason, FailureReason::form_closure);
  EXPECT_GT(a.witness->t, 0.5);
  EXPECT_LT(a.witness->t, 0.5 + 1e-9);  // the first instant the search can show past the notch
  // Just before the notch the state is valid, so no failure lies there.
  const Grasp before = test::grasp(s(kBottomTwo), s(kLeftOneHalf), s(kRightHalf), s(kNotch - 1e-6));
  EXPECT_EQ(exact.check_grasp(before).verdict, Verdict::valid);
  EXPECT_EQ(sampled.check_parallel(m).verdict, Verdict::invalid);
}

// The L with its vertex list started at the reflex vertex: Γ's origin is the notch (1.2, 1.2)
// itself, so s = 0 has both contacts — (1.2, 1) pushing down and (1, 1.2) pushing left. With
// the bottom at (3, 0), the left side at y = 2 and the arc about (0, 0) at 45° (pushing up-right),
// neither contact alone gives form closure (nothing would push left, or down), and both do: the
// null combination 0.8 A + 1.8 C + G + 1.8 N_down + 2.8 N_left = 0 is positive, at rank 3.
TEST(NotchGrasp, AFingerAtTheOriginNotchUsesBothContacts) {
  const Problem p = test::problem_with_radius(
      Polygon(test::points({{"1", "1"}, {"1", "3"}, {"0", "3"}, {"0", "0"}, {"4", "0"}, {"4", "1"}})), "1/5");
  const double L = p.boundary.length();
  EXPECT_NEAR(L, 13.6 + 0.5 * kPi, 1e-12);
  const double left_two = (3.8 + 0.2 * kPi) / L, corner = (5.8 + 0.25 * kPi) / L, bottom = (8.8 + 0.3 * kPi) / L;
  const exact::ExactChecker exact(p);
  const sampled::SampledChecker sampled(p, 0.95);
  const Grasp at_notch = test::grasp(0.0, left_two, corner, bottom);
  for (const Checker* c : {static_cast<const Checker*>(&exact), static_cast<const Checker*>(&sampled)}) {
    const GraspAnswer a = c->check_grasp(at_notch);
    EXPECT_EQ(a.verdict, Verdict::valid);
    EXPECT_TRUE(a.form_closure);
    EXPECT_TRUE(a.feasible);
    // Either side of the notch, one contact: not form closure.
    for (double side : {1e-9, 1 - 1e-9}) {
      const GraspAnswer one = c->check_grasp(test::grasp(side, left_two, corner, bottom));
      EXPECT_EQ(one.verdict, Verdict::invalid) << side;
      EXPECT_FALSE(one.form_closure) << side;
    }
  }
}

}  // namespace
}  // namespace regrasp
