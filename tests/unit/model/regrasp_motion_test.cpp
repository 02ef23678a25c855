// docs/model.md §6: motions as stages (sequential stages share 32 distinct stages) and pieces.
#include <gtest/gtest.h>

#include "model_fixtures.hpp"
#include "regrasp/model/input_error.hpp"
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
  EXPECT_EQ(g.end()[0].parameter().exact, Rational(3, 4));
}

TEST(RegraspMotion, SequentialStagesMoveOneFingerFromWhereTheOthersStand) {
  const Grasp a = grasp("1/10", "3/10", "5/10", "7/10"), b = grasp("2/10", "4/10", "6/10", "8/10");
  const RegraspMotion m = RegraspMotion::make(a, b, {0, 1, 2, 3}, Interpolation::shortest);
  const auto stages = sequential_stages(m, {2, 0, 3, 1});
  // Stage 1 moves finger 0; finger 2 already stands at its target, fingers 1, 3 at their starts.
  const Stage& s = stages[1];
  EXPECT_TRUE(s.fingers[0].moves());
  EXPECT_FALSE(s.fingers[1].moves());
  EXPECT_EQ(s.fingers[2].start().parameter().exact, Rational(3, 5));
  EXPECT_EQ(s.fingers[1].start().parameter().exact, Rational(3, 10));
  EXPECT_EQ(s.fingers[3].start().parameter().exact, Rational(7, 10));
  // The last stage ends in the target grasp.
  for (int i = 0; i < 4; ++i) EXPECT_EQ(stages[3].fingers[i].end().parameter().exact, b[i].parameter().exact);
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

// Between exact contacts a finger stands or moves within one edge (finger_travel.hpp).
class ContactRegrasp : public ::testing::Test {
 protected:
  const Problem p = test::problem_with_radius(test::rectangle_4x2(), "1/2");
  FingerPosition edge(long i, const char* lambda) const { return test::edge_contact(p.polygon, i, lambda); }
  FingerPosition vertex(long j, long dx, long dy) const { return test::vertex_contact(p.polygon, j, dx, dy); }
  std::string refusal(const Grasp& from, const Grasp& to) const {
    try {
      RegraspMotion::make(from, to, {0, 1, 2, 3}, Interpolation::shortest, "from/to");
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  }
};

TEST_F(ContactRegrasp, FingersStandOrMoveAlongTheirEdgeAtConstantSpeed) {
  const Grasp from{edge(0, "1/4"), vertex(2, 1, 1), edge(2, "1/2"), edge(3, "1/3")};
  const Grasp to{edge(0, "3/4"), vertex(2, 2, 2), edge(2, "1/2"), edge(3, "0")};
  const RegraspMotion m = RegraspMotion::make(from, to, {0, 1, 2, 3}, Interpolation::shortest);
  EXPECT_TRUE(m.between_contacts());
  EXPECT_EQ(m.fingers[0].delta, Rational(1, 2));
  EXPECT_FALSE(m.fingers[1].moves());  // the same direction, scaled
  EXPECT_FALSE(m.fingers[2].moves());
  EXPECT_EQ(m.fingers[3].delta, Rational(-1, 3));
  const Grasp half = parallel_stage(m).at(Rational(1, 2));
  EXPECT_EQ(half[0].lambda(), Rational(1, 2));
  EXPECT_EQ(half[3].lambda(), Rational(1, 6));
  EXPECT_TRUE(same_position(half[1], from[1]));
  // Sequential stage moving finger 3 after finger 0: finger 0 stands at its target, finger 1 at
  // its start (as given: direction (1, 1)), finger 3 halfway.
  const Grasp seq = sequential_stage(m, 3, 0b0001).at(Rational(1, 2));
  EXPECT_EQ(seq[0].lambda(), Rational(3, 4));
  EXPECT_EQ(seq[1].dx(), 1);
  EXPECT_EQ(seq[3].lambda(), Rational(1, 6));
  EXPECT_EQ(sequential_stage(m, 0, 0b1110).at(Rational(0))[1].dx(), 2);  // finger 1 moved: to's data
}

TEST_F(ContactRegrasp, ParametersAtARationalTimeWrapExactly) {
  const Grasp a = grasp("19/20", "1/4", "1/2", "3/4"), b = grasp("1/20", "1/4", "1/2", "3/4");
  const RegraspMotion m = RegraspMotion::make(a, b, {0, 1, 2, 3}, Interpolation::shortest);
  EXPECT_FALSE(m.between_contacts());
  EXPECT_EQ(parallel_stage(m).at(Rational(1, 4))[0].parameter().exact, Rational(39, 40));
  EXPECT_EQ(parallel_stage(m).at(Rational(3, 4))[0].parameter().exact, Rational(1, 40));
  EXPECT_EQ(parallel_stage(m).at(Rational(1))[0].parameter().exact, Rational(1, 20));
}

TEST_F(ContactRegrasp, MixingKindsOrLeavingAnEdgeIsRefusedNamingTheFinger) {
  const Grasp on_edges{edge(0, "1/4"), edge(1, "1/2"), edge(2, "1/2"), edge(3, "1/2")};
  Grasp mixed = on_edges;
  mixed[2] = test::param("1/2");
  EXPECT_EQ(refusal(on_edges, mixed),
            "from/to: finger 2: a regrasp between exact contacts needs every finger given exactly (or every finger "
            "by parameter)");
  // Finger 0 stands on parameters while finger 2's target is exact: finger 0 is named first.
  Grasp params = grasp("1/10", "3/10", "5/10", "7/10"), one_exact = params;
  one_exact[2] = edge(2, "0");
  EXPECT_EQ(refusal(params, one_exact),
            "from/to: finger 0: a regrasp between exact contacts needs every finger given exactly (or every finger "
            "by parameter)");
  Grasp leaves = on_edges;
  leaves[1] = edge(2, "1/2");
  EXPECT_EQ(refusal(on_edges, leaves),
            "from/to: finger 1: between exact contacts a finger stands or moves within one edge (both contacts on "
            "the same edge); give the regrasp by parameters to pass a vertex");
  Grasp to_vertex = on_edges;
  to_vertex[0] = vertex(1, 1, -1);
  EXPECT_NE(refusal(on_edges, to_vertex).find("finger 0: between exact contacts"), std::string::npos);
}

}  // namespace
}  // namespace regrasp
