// docs/model.md §5: the portable generator and random grasps.
#include <gtest/gtest.h>

#include <algorithm>

#include "model_fixtures.hpp"
#include "regrasp/plan/random_grasps.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace regrasp {
namespace {

TEST(Rng, MatchesAnIndependentXoshiro256StarStarWithSplitMix64Seeding) {
  // Reference values from a separate implementation of the published algorithms.
  Rng rng(42);
  EXPECT_EQ(rng.next(), 0x15780b2e0c2ec716ULL);
  EXPECT_EQ(rng.next(), 0x6104d9866d113a7eULL);
  EXPECT_EQ(rng.next(), 0xae17533239e499a1ULL);
  Rng u(42);
  EXPECT_EQ(u.uniform01(), 0.08386297105988216);
  EXPECT_EQ(u.uniform01(), 0.3789802506626686);
}

TEST(Rng, StreamsDifferAndRepeat) {
  Rng a = Rng::stream(7, 0), b = Rng::stream(7, 1), c = Rng::stream(7, 0);
  const auto x = a.next();
  EXPECT_NE(x, b.next());
  EXPECT_EQ(x, c.next());
}

TEST(RandomGrasps, AreSortedAndInTheUnitInterval) {
  Rng rng(3);
  for (int k = 0; k < 1000; ++k) {
    const Grasp g = random_grasp(rng);
    for (int i = 0; i < 4; ++i) {
      EXPECT_GE(g[i].parameter().value, 0.0);
      EXPECT_LT(g[i].parameter().value, 1.0);
      EXPECT_EQ(exact_rational(g[i].parameter().value), g[i].parameter().exact);
    }
    EXPECT_TRUE(
        std::is_sorted(g.begin(), g.end(), [](auto& a, auto& b) { return a.parameter().exact < b.parameter().exact; }));
  }
}

TEST(RandomGrasps, CountEveryRejectionInExactlyOneClass) {
  const Problem p = test::problem_with_radius(test::rectangle_4x2(), "1/4");
  const sampled::SampledChecker checker(p, 0.95);
  Rng rng(11);
  const GeneratedGrasps g = generate_valid_grasps(checker, 20, rng, 100000);
  ASSERT_EQ(g.grasps.size(), 20u);
  const auto& c = g.counts;
  EXPECT_EQ(c.attempts, 20 + c.form_closure + c.distance + c.both);
  EXPECT_GT(c.form_closure, 0);
  EXPECT_GT(c.both, 0);
  // Replaying the draws classifies them the same way.
  Rng replay(11);
  RejectionCounts recount;
  int valid = 0;
  while (valid < 20) {
    const GraspAnswer a = checker.check_grasp(random_grasp(replay));
    ++recount.attempts;
    if (a.verdict == Verdict::valid)
      ++valid;
    else if (!a.form_closure && !a.feasible)
      ++recount.both;
    else if (!a.form_closure)
      ++recount.form_closure;
    else
      ++recount.distance;
  }
  EXPECT_EQ(recount.attempts, c.attempts);
  EXPECT_EQ(recount.form_closure, c.form_closure);
  EXPECT_EQ(recount.distance, c.distance);
  EXPECT_EQ(recount.both, c.both);
}

TEST(RandomGrasps, GiveUpWithAClearMessage) {
  // 50 valid grasps cannot come from a budget of 3 draws.
  const Problem p = test::problem_with_radius(test::rectangle_4x2(), "1/4");
  const sampled::SampledChecker checker(p, 0.95);
  Rng rng(1);
  try {
    generate_valid_grasps(checker, 50, rng, 3);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("in 3 random draws"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace regrasp
