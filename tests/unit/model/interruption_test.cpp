// A long decision stops when its thread's poll throws (interruption.hpp), and only then.
#include "regrasp/model/interruption.hpp"

#include <gtest/gtest.h>

#include "model_fixtures.hpp"
#include "regrasp/decide/checker.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/io/builtin_data.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace regrasp {
namespace {

struct Stop {};
int polls = 0;
void counting_poll() { ++polls; }
void stopping_poll() { throw Stop{}; }

// At a small radius (P1, d/50000) a sampled sequential regrasp: 24 orders of some 10^4 samples a stage.
RegraspMotion long_motion() {
  return RegraspMotion::make(test::grasp(0.03, 0.30, 0.52, 0.74), test::grasp(0.05, 0.32, 0.55, 0.76), {0, 1, 2, 3},
                             Interpolation::shortest);
}

TEST(Interruption, ADecisionPollsAndAThrowingPollStopsIt) {
  static const Problem problem(*builtin_polygon("P1"), FingerRadius::relative(Rational(50000)));
  const sampled::SampledChecker checker(problem, 0.95);
  const RegraspMotion motion = long_motion();
  polls = 0;
  {
    const InterruptScope scope(counting_poll);
    EXPECT_EQ(checker.check_all_orders(motion).verdict, Verdict::valid);
  }
  EXPECT_GT(polls, 0) << "the sample loop polls";
  {
    const InterruptScope scope(stopping_poll);
    EXPECT_THROW((void)checker.check_all_orders(motion), Stop);
  }
  // The scope gone, no poll: the decision runs to its answer.
  EXPECT_EQ(checker.check_all_orders(motion).verdict, Verdict::valid);
}

TEST(Interruption, ScopesNestAndRestoreThePreviousPoll) {
  polls = 0;
  {
    const InterruptScope outer(counting_poll);
    {
      const InterruptScope inner(stopping_poll);
      EXPECT_THROW(poll_interrupt(), Stop);
    }
    poll_interrupt();
    EXPECT_EQ(polls, 1);
  }
  poll_interrupt();  // none installed
  EXPECT_EQ(polls, 1);
  long counter = 0;
  const InterruptScope scope(counting_poll);
  for (int k = 0; k < 1000; ++k) poll_interrupt_every(counter, 256);
  EXPECT_EQ(polls, 1 + 3);  // at the 256th, 512th and 768th
}

}  // namespace
}  // namespace regrasp
