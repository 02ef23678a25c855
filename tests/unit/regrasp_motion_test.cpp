// docs/model.md §6: motions as stages (sequential stages share 32 distinct stages) and pieces.
#include <gtest/gtest.h>

#include "model_fixtures.hpp"
#include "regrasp/model/regrasp_motion.hpp"

namespace regrasp {
namespace {

using test::grasp;

TEST(RegraspMotion, FollowsTheMapping) {
  const Grasp a = grasp("0", "1/4", "1/2", "3/4"), b = grasp("3/4", "0", "1/4", "1/2");
  const RegraspMotion m = RegraspMotion::make(a, b, {1, 2, 3, 0}, Interpolation::shortest);
  for (int i = 0; i < 4; ++i) EXPECT_FALSE(m.fingers[i].moves()) << i;
  const RegraspMotion g = RegraspMotion::make(a, b, {0, 1, 2, 3}, Interpolation::shortest);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(g.fingers[i].delta, Rational(-1, 4)) << i;
  EXPECT_EQ(g.end()[0].exact, Rational(3, 4));
}

TEST(RegraspMotion, SequentialStagesMoveOneFingerFromWhereTheOthersStand) {
  const Grasp a = grasp("1/10", "3/10", "5/10", "7/10"), b = grasp("2/10", "4/10", "6/10", "8/10");
  const RegraspMotion m = RegraspMotion::make(a, b, {0, 1, 2, 3}, Interpolation::shortest);
  const auto stages = sequential_stages(m, {2, 0, 3, 1});
  // Stage 1 moves finger 0; finger 2 already stands at its target, fingers 1, 3 at their starts.
  const Stage& s = stages[1];
  EXPECT_TRUE(s.fingers[0].moves());
  EXPECT_FALSE(s.fingers[1].moves());
  EXPECT_EQ(s.fingers[2].start().exact, Rational(3, 5));
  EXPECT_EQ(s.fingers[1].start().exact, Rational(3, 10));
  EXPECT_EQ(s.fingers[3].start().exact, Rational(7, 10));
  // The last stage ends in the target grasp.
  for (int i = 0; i < 4; ++i) EXPECT_EQ(stages[3].fingers[i].end().exact, b[i].exact);
}

TEST(RegraspMotion, PiecesSplitWhereAFingerChangesFeature) {
  // Rectangle [0,4]×[0,2], r = 1/2, L = 12 + π. Finger 0 travels from the middle of S0
  // (length 2) to the middle of S1 (length 4 + π/4 + 1): it crosses the junctions S0|A1 and
  // A1|S1, so the stage has three pieces: on S0, on A1, on S1.
  const Problem p = test::problem_with_radius(test::rectangle_4x2(), "1/2");
  const double L = p.boundary.length(), q = std::numbers::pi / 4;
  const Grasp a = grasp(2 / L, 7 / L, 9 / L, 11 / L), b = grasp((5 + q) / L, 7 / L, 9 / L, 11 / L);
  const RegraspMotion m = RegraspMotion::make(a, b, {0, 1, 2, 3}, Interpolation::shortest);
  const auto ps = pieces(parallel_stage(m), p.boundary);
  ASSERT_EQ(ps.size(), 3u);
  const double travel = 3 + q;
  EXPECT_NEAR(ps[0].t1, 2 / travel, 1e-12);
  EXPECT_NEAR(ps[1].t1, (2 + q) / travel, 1e-12);
  EXPECT_EQ(ps[0].feature[0], 0);
  EXPECT_EQ(ps[1].feature[0], 1);
  EXPECT_EQ(ps[2].feature[0], 2);
  EXPECT_EQ(ps[2].t1, 1.0);
}

TEST(RegraspMotion, WrapAroundTravelCrossesTheOrigin) {
  const Problem p = test::problem_with_radius(test::rectangle_4x2(), "1/2");
  const Grasp a = grasp("19/20", "1/4", "1/2", "3/4"), b = grasp("1/20", "1/4", "1/2", "3/4");
  const RegraspMotion shortest = RegraspMotion::make(a, b, {0, 1, 2, 3}, Interpolation::shortest);
  EXPECT_EQ(shortest.fingers[0].delta, Rational(1, 10));
  const auto ps = pieces(parallel_stage(shortest), p.boundary);
  ASSERT_EQ(ps.size(), 2u);  // on A0, then on S0 after the origin
  EXPECT_EQ(ps[0].feature[0], 7);
  EXPECT_EQ(ps[1].feature[0], 0);
  EXPECT_NEAR(ps[0].t1, 0.5, 1e-12);
  const RegraspMotion direct = RegraspMotion::make(a, b, {0, 1, 2, 3}, Interpolation::direct);
  EXPECT_EQ(direct.fingers[0].delta, Rational(-9, 10));
  EXPECT_GT(pieces(parallel_stage(direct), p.boundary).size(), 6u);  // nearly all the way round
}

}  // namespace
}  // namespace regrasp
