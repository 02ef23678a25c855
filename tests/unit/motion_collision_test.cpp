// docs/model.md §10: motions checked for collision by samples (the sd rule), for both backends.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "backends.hpp"
#include "model_fixtures.hpp"
#include "regrasp/io/json_format.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/plan/motion_collision.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace regrasp {
namespace {

using test::points;

// The 2 × 2 square [0,2]², r = 1/4, fingers at the middles of edges 0–3: centres (1, −1/4),
// (9/4, 1), (1, 9/4), (−1/4, 1) at the identity placement (1, 1, 0).
struct Square {
  Problem problem = test::problem_with_radius(ConvexPolygon(points({{"0", "0"}, {"2", "0"}, {"2", "2"}, {"0", "2"}})), "1/4");
  std::array<double, 4> middles{};
  Square() {
    const double arc = problem.radius * std::numbers::pi / 2;
    for (int k = 0; k < 4; ++k) middles[k] = test::at_length(problem, 2 * k + k * arc + 1);
  }
  Grasp grasp(int shift) const {
    Grasp g;
    for (int i = 0; i < 4; ++i) g[i] = FingerParameter::make(middles[(i + shift) % 4], "g");
    return g;
  }
};

Environment scene(const std::string& obstacles) {
  return environment_from_json(nlohmann::json::parse(R"({"bounds": [[-20, -20], [20, 20]], "obstacles": )" + obstacles + "}"),
                               "scene");
}

class MotionCollisionTest : public ::testing::TestWithParam<int> {
 protected:
  std::unique_ptr<Checker> checker(const Problem& p) const { return test::sampled_or_exact(GetParam(), p); }
};

TEST(MoveIntervals, FollowTheSdRule) {
  EXPECT_EQ(move_intervals(1.0, 0.1), 10);
  EXPECT_EQ(move_intervals(1.0, 0.3), 4);
  EXPECT_EQ(move_intervals(0.0, 0.5), 1);
  EXPECT_THROW(move_intervals(1.0, 0.0), InputError);
}

// Moving right from x = −5 to 5 (d = 10, sd = 0.4: 25 intervals, x_k = −5 + 0.4k) towards a wall
// at x ≥ −1/2. Finger 1's disc reaches 1.5 right of the placement: it meets the wall first, at
// x_k ≥ −2, so at k = 8 (x = −1.8); the polygon itself would meet it only from x = −1.5.
TEST_P(MotionCollisionTest, AMoveStopsAtItsFirstCollidingSample) {
  const Square s;
  const Environment wall = scene("[[[-0.5, -10], [10, -10], [10, 10], [-0.5, 10]]]");
  std::array<double, 4> f = s.middles;
  const MotionClearance m = move_clearance(*checker(s.problem), wall, {-5, 1, 0}, {5, 1, 0}, f, 0.4);
  EXPECT_EQ(m.clearance, Clearance::collides);
  EXPECT_EQ(m.at, 8);
  EXPECT_EQ(m.samples, 9);
  EXPECT_DOUBLE_EQ(m.t, 8.0 / 25);
  EXPECT_EQ(m.answer.obstacle, 0);
  EXPECT_EQ(m.answer.part, 1);
  // Stopping short of it: free, every sample checked.
  const MotionClearance ok = move_clearance(*checker(s.problem), wall, {-5, 1, 0}, {-2.2, 1, 0}, f, 0.4);
  EXPECT_EQ(ok.clearance, Clearance::free);
  EXPECT_EQ(ok.samples, move_intervals(2.8, 0.4) + 1);
}

// Every finger moves on to the next edge's middle (parallel) or one by one (sequential): finger 0
// goes round the corner (2, 0) at distance r from it. A small obstacle 0.495 from the corner,
// at 45°, is met by its disc half-way round, though both ends are free.
TEST_P(MotionCollisionTest, ARegraspAtAFixedPlacementSweepsTheMovingFingers) {
  const Square s;
  const Environment corner = scene("[[[2.35, -0.35], [2.6, -0.35], [2.6, -0.6]]]");
  const Placement home{1, 1, 0};
  EXPECT_EQ(checker(s.problem)->check_body(corner, home, s.middles).clearance, Clearance::free);
  const RegraspMotion turn = RegraspMotion::make(s.grasp(0), s.grasp(1), {0, 1, 2, 3}, Interpolation::shortest);
  const MotionClearance par = regrasp_clearance_at(*checker(s.problem), corner, home, turn, Method::parallel, std::nullopt, 0.05);
  EXPECT_EQ(par.clearance, Clearance::collides);
  EXPECT_EQ(par.answer.part, 0);
  EXPECT_GT(par.t, 0.3);
  EXPECT_LT(par.t, 0.7);
  // Sequentially, finger 0 moving first meets it in stage 0; moving last, in stage 3.
  const MotionClearance first = regrasp_clearance_at(*checker(s.problem), corner, home, turn, Method::sequential, Order{0, 1, 2, 3}, 0.05);
  const MotionClearance last = regrasp_clearance_at(*checker(s.problem), corner, home, turn, Method::sequential, Order{1, 2, 3, 0}, 0.05);
  EXPECT_EQ(first.clearance, Clearance::collides);
  EXPECT_EQ(last.clearance, Clearance::collides);
  EXPECT_EQ(first.answer.part, 0);
  EXPECT_LT(first.at, last.at);
  // Without the obstacle every regrasp is free.
  EXPECT_EQ(regrasp_clearance_at(*checker(s.problem), scene("[]"), home, turn, Method::parallel, std::nullopt, 0.05).clearance,
            Clearance::free);
  // A combined motion that does not move the body is the regrasp at that placement.
  const MotionClearance c = combined_clearance(*checker(s.problem), corner, home, home, turn, Method::parallel, std::nullopt, 0.05);
  EXPECT_EQ(c.clearance, Clearance::collides);
  EXPECT_EQ(c.answer.part, 0);
  // Moving the body up by 1 while regrasping carries finger 0 clear of the obstacle at the
  // corner, since by half-way the body has risen by 1/2.
  const MotionClearance up = combined_clearance(*checker(s.problem), corner, home, {1, 2, 0}, turn, Method::parallel, std::nullopt, 0.05);
  EXPECT_EQ(up.clearance, Clearance::free);
  // Sequential combined motions take quarters of t: N is a multiple of 4.
  const MotionClearance seq = combined_clearance(*checker(s.problem), scene("[]"), home, {1, 2, 0}, turn, Method::sequential,
                                             Order{0, 1, 2, 3}, 0.05);
  EXPECT_EQ(seq.clearance, Clearance::free);
  EXPECT_EQ((seq.samples - 1) % 4, 0);
}

INSTANTIATE_TEST_SUITE_P(SampledAndExact, MotionCollisionTest, ::testing::Values(0, 1));

}  // namespace
}  // namespace regrasp
