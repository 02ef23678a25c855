// docs/model.md §7: the sampled decision. Named cases first (a loss of form closure inside the motion,
// fingers passing each other), then the sample-count rule and the all-orders memo.
#include <gtest/gtest.h>

#include <numbers>

#include "model_fixtures.hpp"
#include "regrasp/model/feasibility.hpp"
#include "regrasp/model/form_closure.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace regrasp {
namespace {

using sampled::SampledChecker;

// The rectangle [0,4]×[0,2] with r = 1/10, one finger per edge. Form closure holds iff
// (x_b − x_t)(y_r − y_l) < 0 (torque balance of the four unit pushes; see form_closure_test).
class RectangleRegrasp : public ::testing::Test {
 protected:
  Problem p = test::problem_with_radius(test::rectangle_4x2(), "1/10");
  double L = p.boundary.length();
  double q = std::numbers::pi / 20;  // a quarter arc: r·π/2
  Grasp one_per_edge(double xb, double yr, double xt, double yl) const {
    return test::grasp(xb / L, (4 + q + yr) / L, (6 + 2 * q + 4 - xt) / L, (10 + 3 * q + 2 - yl) / L);
  }
  RegraspMotion motion(const Grasp& a, const Grasp& b) const {
    return RegraspMotion::make(a, b, {0, 1, 2, 3}, Interpolation::shortest);
  }
  // The state at a witness fails for the reason the witness gives.
  void expect_witness_holds(const Stage& stage, const Witness& w) const {
    std::array<FingerState, 4> f;
    for (int i = 0; i < 4; ++i) f[i] = p.boundary.state(stage.parameter(i, w.t));
    if (w.reason == FailureReason::form_closure) {
      std::array<Wrench, 4> ws{wrench(f[0]), wrench(f[1]), wrench(f[2]), wrench(f[3])};
      EXPECT_FALSE(in_form_closure(signs_of(cofactors(ws))));
    } else {
      EXPECT_GE(overlapping_pair({f[0].centre, f[1].centre, f[2].centre, f[3].centre}, p.radius), 0);
    }
  }
};

TEST_F(RectangleRegrasp, SmallShiftsKeepFormClosureForBothMethods) {
  const Grasp a = one_per_edge(1, 1.5, 3, 0.5), b = one_per_edge(1.2, 1.3, 2.8, 0.7);
  const SampledChecker checker(p, 0.95);
  EXPECT_EQ(checker.check_parallel(motion(a, b)).verdict, Verdict::valid);
  const SequentialAnswer s = checker.check_all_orders(motion(a, b));
  EXPECT_EQ(s.verdict, Verdict::valid);
  EXPECT_EQ(s.valid_orders.size(), 24u);
}

TEST_F(RectangleRegrasp, FormClosureLostInsideAParallelMotion) {
  // x_b − x_t = −1 + 4t flips at t = 1/4, y_r − y_l = 1.5 − 3t at t = 1/2: invalid on [1/4, 1/2].
  const Grasp a = one_per_edge(1.5, 1.75, 2.5, 0.25), b = one_per_edge(3.5, 0.25, 0.5, 1.75);
  const SampledChecker checker(p, 0.95);
  ASSERT_EQ(checker.check_grasp(a).verdict, Verdict::valid);
  ASSERT_EQ(checker.check_grasp(b).verdict, Verdict::valid);
  const RegraspAnswer r = checker.check_parallel(motion(a, b));
  ASSERT_EQ(r.verdict, Verdict::invalid);
  ASSERT_TRUE(r.witness);
  EXPECT_EQ(r.witness->reason, FailureReason::form_closure);
  EXPECT_EQ(r.witness->stage, 0);
  EXPECT_GE(r.witness->t, 0.25 - 1e-9);
  EXPECT_LE(r.witness->t, 0.5 + 1e-9);
  expect_witness_holds(parallel_stage(motion(a, b)), *r.witness);
  // Even the coarsest sampling (o = 0: steps of 2r) has samples inside the failing quarter.
  EXPECT_EQ(SampledChecker(p, 0.0).check_parallel(motion(a, b)).verdict, Verdict::invalid);
}

TEST_F(RectangleRegrasp, ExactContactsAreSampledAtTheirApproximateParameters) {
  // The motion of FormClosureLostInsideAParallelMotion given by exact contacts: edge 0 at
  // λ = x_b/4, edge 1 at y_r/2, edge 2 (from (4, 2) to (0, 2)) at (4 − x_t)/4, edge 3 at
  // (2 − y_l)/2. Their arc lengths are those of one_per_edge, so the sampled answers agree.
  auto on = [&](long e, double lambda) { return FingerPosition::on_edge(p.polygon, e, exact_rational(lambda), "c"); };
  auto contacts = [&](double xb, double yr, double xt, double yl) {
    return Grasp{on(0, xb / 4), on(1, yr / 2), on(2, (4 - xt) / 4), on(3, (2 - yl) / 2)};
  };
  const Grasp a = one_per_edge(1.5, 1.75, 2.5, 0.25), b = one_per_edge(3.5, 0.25, 0.5, 1.75);
  const Grasp ca = contacts(1.5, 1.75, 2.5, 0.25), cb = contacts(3.5, 0.25, 0.5, 1.75);
  const SampledChecker checker(p, 0.95);
  const RegraspAnswer by_parameters = checker.check_parallel(motion(a, b));
  const RegraspAnswer by_contacts = checker.check_parallel(motion(ca, cb));
  ASSERT_EQ(by_contacts.verdict, Verdict::invalid);
  ASSERT_TRUE(by_contacts.witness && by_parameters.witness);
  EXPECT_EQ(by_contacts.witness->t_exact, by_parameters.witness->t_exact);
  EXPECT_EQ(by_contacts.witness->reason, by_parameters.witness->reason);
  EXPECT_EQ(by_contacts.witness->cofactor, by_parameters.witness->cofactor);
  EXPECT_EQ(checker.check_grasp(ca).verdict, Verdict::valid);
  const SequentialAnswer all = checker.check_all_orders(motion(ca, cb));
  EXPECT_EQ(all.valid_orders, checker.check_all_orders(motion(a, b)).valid_orders);
}

TEST_F(RectangleRegrasp, NoOrderHelpsWhenOneDifferenceMustFlipAlone) {
  // Moving one finger at a time flips x_b − x_t while y_r − y_l stays put: every order fails.
  const Grasp a = one_per_edge(1.5, 1.75, 2.5, 0.25), b = one_per_edge(3.5, 0.25, 0.5, 1.75);
  const SampledChecker checker(p, 0.95);
  const RegraspMotion m = motion(a, b);
  const SequentialAnswer s = checker.check_all_orders(m);
  EXPECT_EQ(s.verdict, Verdict::invalid);
  EXPECT_TRUE(s.valid_orders.empty());
  ASSERT_TRUE(s.witness);
  ASSERT_TRUE(s.witness->order);
  EXPECT_EQ(*s.witness->order, (Order{0, 1, 2, 3}));  // the first order's failure
  expect_witness_holds(sequential_stages(m, *s.witness->order)[s.witness->stage], *s.witness);
  for (const Order& o : all_permutations()) {
    const RegraspAnswer one = checker.check_sequential(m, o);
    EXPECT_EQ(one.verdict, Verdict::invalid);
    ASSERT_TRUE(one.witness);
    expect_witness_holds(sequential_stages(m, o)[one.witness->stage], *one.witness);
  }
}

TEST_F(RectangleRegrasp, FingersThatWouldPassEachOtherOverlap) {
  // Send the bottom finger to the right finger's place and back: they meet on the arc at (4,0).
  const Grasp a = one_per_edge(3, 1, 3.5, 0.5);
  const SampledChecker checker(p, 0.95);
  ASSERT_EQ(checker.check_grasp(a).verdict, Verdict::valid);
  const Grasp swapped{a[1], a[0], a[2], a[3]};
  const RegraspMotion m = RegraspMotion::make(a, swapped, {0, 1, 2, 3}, Interpolation::shortest);
  const RegraspAnswer r = checker.check_parallel(m);
  ASSERT_EQ(r.verdict, Verdict::invalid);
  expect_witness_holds(parallel_stage(m), *r.witness);
  EXPECT_FALSE(keeps_cyclic_order(a, swapped, {0, 1, 2, 3}));
}

TEST(SampleIntervals, FollowTheOverlapRule) {
  // N = max(1, ⌈D / ((1 − o)·2r)⌉).
  EXPECT_EQ(sampled::sample_intervals(1.0, 0.25, 0.5), 4);  // step 0.25
  EXPECT_EQ(sampled::sample_intervals(1.01, 0.25, 0.5), 5);
  EXPECT_EQ(sampled::sample_intervals(3.0, 1.0, 0.75), 6);  // step 0.5
  EXPECT_EQ(sampled::sample_intervals(0.0, 1.0, 0.95), 1);  // a standing finger: both ends
  EXPECT_EQ(sampled::sample_intervals(0.1, 1.0, 0.0), 1);
}

TEST_F(RectangleRegrasp, TheWitnessNamesItsSample) {
  // At o = 0.5 the step is 2r·0.5 = 0.1 and the largest travel D = 2 (x moves 2): N = 20, or
  // 21 if D/step rounds just above 20 in double (the thesis's rule is computed in double).
  const Grasp a = one_per_edge(1.5, 1.75, 2.5, 0.25), b = one_per_edge(3.5, 0.25, 0.5, 1.75);
  const std::int64_t n =
      sampled::sample_intervals(parallel_stage(motion(a, b)).travel_length(p.boundary), p.radius, 0.5);
  EXPECT_TRUE(n == 20 || n == 21) << n;
  const RegraspAnswer r = SampledChecker(p, 0.5).check_parallel(motion(a, b));
  ASSERT_TRUE(r.witness);
  ASSERT_TRUE(r.witness->sample);
  const auto [k, of] = *r.witness->sample;
  EXPECT_EQ(of, n);
  EXPECT_EQ(r.witness->t_exact, ratio(k, of));
  EXPECT_DOUBLE_EQ(r.witness->t, static_cast<double>(k) / static_cast<double>(n));
}

TEST(SampleIntervals, RefuseMoreThanABillionSamples) {
  EXPECT_EQ(sampled::sample_intervals(1e9, 0.5, 0.0), 1000000000);
  try {
    sampled::sample_intervals(1e9 + 1e3, 0.5, 0.0);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("more than 10^9 is refused"), std::string::npos) << e.what();
  }
}

TEST(SampledChecker, RejectsAnOverlapOutsideTheUnitInterval) {
  const Problem p = test::problem_with_radius(test::rectangle_4x2(), "1/10");
  EXPECT_THROW(SampledChecker(p, 1.0), InputError);
  EXPECT_THROW(SampledChecker(p, -0.1), InputError);
  EXPECT_THROW(sampled::SampledBackend(1.0), InputError);
  EXPECT_EQ(sampled::SampledBackend(0.5).checker(p)->name(), "sampled");
}

TEST(AllOrders, EachOfThe32StagesIsDecidedAtMostOnce) {
  const Grasp a = test::grasp("1/10", "3/10", "5/10", "7/10"), b = test::grasp("2/10", "4/10", "6/10", "8/10");
  const RegraspMotion m = RegraspMotion::make(a, b, {0, 1, 2, 3}, Interpolation::shortest);
  int calls = 0;
  const SequentialAnswer all = decide_all_orders(m, [&](const Stage&) {
    ++calls;
    return RegraspAnswer::valid();
  });
  EXPECT_EQ(calls, 32);
  EXPECT_EQ(all.valid_orders.size(), 24u);
  // A stage that always fails when finger 2 moves first: every order starting with 2 is out.
  const SequentialAnswer some = decide_all_orders(m, [&](const Stage& s) {
    const bool first_is_2 = s.fingers[2].moves() && s.fingers[0].start().parameter().exact == a[0].parameter().exact &&
                            s.fingers[1].start().parameter().exact == a[1].parameter().exact &&
                            s.fingers[3].start().parameter().exact == a[3].parameter().exact;
    if (!first_is_2) return RegraspAnswer::valid();
    return RegraspAnswer::invalid(Witness{});
  });
  EXPECT_EQ(some.valid_orders.size(), 18u);
  for (const Order& o : some.valid_orders) EXPECT_NE(o[0], 2);
}

}  // namespace
}  // namespace regrasp
