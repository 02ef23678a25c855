// docs/model.md §6, regrasps between exact contacts that pass vertices: the route (the shorter
// way round, legs in equal shares of time), and the exact decision of sequential stages on it
// (proofs/contact_routes.md), against the sampled backend.
#include <gtest/gtest.h>

#include "model_fixtures.hpp"
#include "motion_query.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/model/contact_route.hpp"
#include "regrasp/model/input_error.hpp"
#include "regrasp/model/regrasp_motion.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace regrasp {
namespace {

using test::edge_contact;
using test::vertex_contact;

// Rectangle [0,4] × [0,2], r = 1/10: L = 12 + π/5.
class ContactRoute_ : public ::testing::Test {
 protected:
  Polygon rect = test::rectangle_4x2();
  Rational r2{1, 100};
  FingerPosition edge(long i, const char* lambda) const { return edge_contact(rect, i, lambda); }
};
using ContactRouteTest = ContactRoute_;

TEST_F(ContactRouteTest, PassingOneVertexTakesThreeLegsInEqualShares) {
  // From (3, 0) on edge 0 to (4, 1/2) on edge 1: 1 + π/20 + 1/2 counter-clockwise, the rest
  // clockwise.
  const ContactRoute route = contact_route(rect, r2, edge(0, "3/4"), edge(1, "1/4"), "c");
  EXPECT_TRUE(route.counter_clockwise);
  ASSERT_EQ(route.legs.size(), 3u);
  EXPECT_FALSE(route.legs[0].arc);
  EXPECT_EQ(route.legs[0].lambda0, Rational(3, 4));
  EXPECT_EQ(route.legs[0].lambda1, Rational(1));
  EXPECT_TRUE(route.legs[1].arc);
  EXPECT_EQ(route.legs[1].index, 1u);
  EXPECT_EQ(route.legs[2].lambda1, Rational(1, 4));
  // t = 1/3 is the junction S_0|A_1 (the end of edge 0); t = 1/2 halfway round the arc, where the
  // direction is the mean of the unnormalised normals (0, −4) of edge 0 and (2, 0) of edge 1;
  // t = 5/6 halfway along the last leg.
  const FingerPosition j = route.at(Rational(1, 3));
  EXPECT_EQ(j.kind(), FingerPosition::Kind::edge);
  EXPECT_EQ(j.index(), 0u);
  EXPECT_EQ(j.lambda(), Rational(1));
  const FingerPosition mid = route.at(Rational(1, 2));
  ASSERT_EQ(mid.kind(), FingerPosition::Kind::vertex);
  EXPECT_EQ(mid.index(), 1u);
  EXPECT_EQ(mid.dx(), 1);
  EXPECT_EQ(mid.dy(), -2);
  EXPECT_EQ(route.at(Rational(5, 6)).lambda(), Rational(1, 8));
  EXPECT_TRUE(same_position(route.at(Rational(0)), edge(0, "3/4")));
  EXPECT_TRUE(same_position(route.at(Rational(1)), edge(1, "1/4")));
}

TEST_F(ContactRouteTest, TheShorterWayRoundIsTakenAndAnExactTieGoesCounterClockwise) {
  // From (1/2, 0) to (0, 3/2): counter-clockwise 3.5 + 4 + 0.5 + 3π/20, clockwise 0.5 + 0.5 + π/20.
  const ContactRoute cw = contact_route(rect, r2, edge(0, "1/8"), edge(3, "1/4"), "c");
  EXPECT_FALSE(cw.counter_clockwise);
  ASSERT_EQ(cw.legs.size(), 3u);
  EXPECT_EQ(cw.legs[0].lambda0, Rational(1, 8));
  EXPECT_EQ(cw.legs[0].lambda1, Rational(0));
  EXPECT_TRUE(cw.legs[1].arc);
  EXPECT_EQ(cw.legs[1].index, 0u);
  EXPECT_EQ(cw.legs[2].lambda0, Rational(1));
  EXPECT_EQ(cw.legs[2].lambda1, Rational(1, 4));
  // The middles of the long edges: both ways are 6 + π/10, exactly (opposite normals, equal
  // sums of square roots); the tie goes counter-clockwise, over five legs.
  const ContactRoute tie = contact_route(rect, r2, edge(0, "1/2"), edge(2, "1/2"), "c");
  EXPECT_TRUE(tie.counter_clockwise);
  EXPECT_EQ(tie.legs.size(), 5u);
  // Off the middle one way is shorter by a rational amount (no π involved): edge 2 runs from
  // (4, 2) to (0, 2), so λ = 1/3 is nearer counter-clockwise, λ = 2/3 clockwise.
  EXPECT_TRUE(contact_route(rect, r2, edge(0, "1/2"), edge(2, "1/3"), "c").counter_clockwise);
  EXPECT_FALSE(contact_route(rect, r2, edge(0, "1/2"), edge(2, "2/3"), "c").counter_clockwise);
}

TEST_F(ContactRouteTest, LegsOfTheSameVertexAndJunctionsAsVertexContacts) {
  // Turning at vertex 1 from (0, −1) to (1, −1): one arc leg, the route of a finger at a vertex.
  const ContactRoute turn =
      contact_route(rect, r2, vertex_contact(rect, 1, 0, -1), vertex_contact(rect, 1, 1, -1), "c");
  ASSERT_EQ(turn.legs.size(), 1u);
  EXPECT_TRUE(turn.legs[0].arc);
  // A vertex contact along o_0 is the end of edge 0: no zero-length leg is made.
  const ContactRoute from_junction = contact_route(rect, r2, vertex_contact(rect, 1, 0, -1), edge(1, "1/2"), "c");
  ASSERT_EQ(from_junction.legs.size(), 2u);
  EXPECT_TRUE(from_junction.legs[0].arc);
  EXPECT_FALSE(from_junction.legs[1].arc);
}

TEST_F(ContactRouteTest, AVertexContactAtTheEndOfItsConeMovesWithinThatEdge) {
  // Vertex 1 = (4, 0) with direction (0, −1) is the end of edge 0: to (2, 0) is a move within
  // edge 0 (λ from 1 to 1/2), no route, so a parallel regrasp takes it.
  const Problem problem = test::problem_with_radius(rect, "1/10");
  const Grasp from{vertex_contact(problem.polygon, 1, 0, -1), edge_contact(problem.polygon, 1, "1/2"),
                   edge_contact(problem.polygon, 2, "1/2"), edge_contact(problem.polygon, 3, "1/2")};
  Grasp to = from;
  to[0] = edge_contact(problem.polygon, 0, "1/2");
  const RegraspMotion m = RegraspMotion::make(from, to, {0, 1, 2, 3}, Interpolation::shortest, "from/to", problem);
  EXPECT_FALSE(m.fingers[0].route);
  EXPECT_EQ(m.fingers[0].delta, Rational(-1, 2));
  EXPECT_NO_THROW((void)parallel_stage(m));
}

class RoutedContactRegrasp : public ::testing::Test {
 protected:
  // The quadrilateral of issue 15's exact-contact cases, r = 1/10.
  Problem problem =
      test::problem_with_radius(Polygon(test::points({{"0", "0"}, {"4", "1"}, {"3", "3"}, {"0", "2"}})), "1/10");
  const Polygon& p = problem.polygon;
  Grasp contacts(const char* a, const char* b, const char* c, const char* d) const {
    return {edge_contact(p, 0, a), edge_contact(p, 1, b), edge_contact(p, 2, c), edge_contact(p, 3, d)};
  }
  RegraspMotion motion(const Grasp& from, const Grasp& to) const {
    return RegraspMotion::make(from, to, {0, 1, 2, 3}, Interpolation::shortest, "from/to", problem);
  }
};

TEST_F(RoutedContactRegrasp, AValidSequentialRegraspAcrossAVertexIsCertifiedAndSamplingAgrees) {
  // Finger 2 goes from the middle of edge 2 counter-clockwise round vertex 3 to edge 3 at
  // λ = 21/64, before finger 3.
  const Grasp from = contacts("1/8", "5/8", "1/2", "7/8");
  Grasp to = from;
  to[2] = edge_contact(p, 3, "21/64");
  const RegraspMotion m = motion(from, to);
  ASSERT_TRUE(m.fingers[2].route);
  EXPECT_TRUE(m.fingers[2].route->counter_clockwise);
  EXPECT_EQ(m.fingers[2].route->legs.size(), 3u);
  const auto exact = exact::ExactBackend().checker(problem);
  const auto sampled = sampled::SampledBackend(0.95).checker(problem);
  const SequentialAnswer e = exact->check_all_orders(m);
  ASSERT_EQ(e.verdict, Verdict::valid);
  ASSERT_TRUE(e.certificate);
  EXPECT_EQ(e.certificate->stages.size(), 4u);
  // Exact valid ⇒ sampled valid, order by order (proofs/exact_valid_implies_sampled_valid.md).
  const SequentialAnswer s = sampled->check_all_orders(m);
  for (const Order& o : e.valid_orders)
    EXPECT_NE(std::find(s.valid_orders.begin(), s.valid_orders.end(), o), s.valid_orders.end());
}

TEST_F(RoutedContactRegrasp, AZeroCofactorExactlyAtAJunctionIsInvalidThoughSamplingMissesIt) {
  // Finger 3 goes clockwise from edge 3 at λ = 7/8 round vertex 3 = (0, 2) to edge 2 at 3/4. At
  // t = 1/3 it is at the vertex pushing along edge 3's normal, the line y = 2, which meets the
  // normal lines of finger 0 (at (2, 1/2)) and finger 1 (at (25/8, 11/4)) in (13/8, 2): the
  // cofactor without finger 2 is exactly zero there (not form closure, docs/model.md §3).
  const Grasp from = contacts("1/2", "7/8", "1/2", "7/8");
  Grasp to = from;
  to[3] = edge_contact(p, 2, "3/4");
  to[2] = edge_contact(p, 2, "3/8");
  to[1] = edge_contact(p, 1, "1/2");
  const RegraspMotion m = motion(from, to);
  const Order order{3, 2, 1, 0};
  const RegraspAnswer e = exact::ExactBackend().checker(problem)->check_sequential(m, order);
  ASSERT_EQ(e.verdict, Verdict::invalid);
  ASSERT_TRUE(e.witness);
  EXPECT_EQ(e.witness->stage, 0);
  EXPECT_EQ(e.witness->t_exact, Rational(1, 3));
  EXPECT_EQ(e.witness->cofactor, 2);
  EXPECT_EQ(e.witness->enclosure.text(), "0");
  EXPECT_EQ(sampled::SampledBackend(0.95).checker(problem)->check_sequential(m, order).verdict, Verdict::valid);
}

TEST_F(RoutedContactRegrasp, AParallelRegraspPassesAVertexWhileOthersMoveOrStand) {
  const Grasp from = contacts("1/8", "5/8", "1/2", "7/8");
  Grasp to = from;
  to[2] = edge_contact(p, 3, "21/64");
  const auto exact = exact::ExactBackend().checker(problem);
  // Finger 2 alone: the parallel regrasp is its one stage, the sequential regrasp's stage that
  // moves it with the others standing where they are.
  const RegraspMotion alone = motion(from, to);
  const RegraspAnswer parallel = exact->check_parallel(alone);
  EXPECT_EQ(parallel.verdict, Verdict::valid);
  EXPECT_EQ(parallel.verdict, exact->check_sequential(alone, {2, 0, 1, 3}).verdict);
  // With finger 0 moving too (edge 0 from λ = 1/8 to 1/4), decided: at t = 1/3, the end of
  // finger 2's first leg, finger 2 pushes at vertex 3 = (0, 2) along edge 2's normal and finger
  // 0 is at λ = 1/6; that grasp is not in form closure (its cofactor 1 is −3/2 with the others
  // positive), which the state there shows by itself.
  to[0] = edge_contact(p, 0, "1/4");
  const RegraspMotion both = motion(from, to);
  const RegraspAnswer e = exact->check_parallel(both);
  ASSERT_EQ(e.verdict, Verdict::invalid);
  EXPECT_EQ(e.witness->t_exact, Rational(1, 3));
  EXPECT_EQ(e.witness->cofactor, 1);
  EXPECT_EQ(e.witness->enclosure.text(), "-3/2");
  const Grasp at_junction{edge_contact(p, 0, "1/6"), edge_contact(p, 1, "5/8"), edge_contact(p, 2, "1"),
                          edge_contact(p, 3, "7/8")};
  EXPECT_EQ(exact->check_grasp(at_junction).verdict, Verdict::invalid);
  EXPECT_EQ(test::recheck_answer(problem, both, e, std::nullopt), "");
  EXPECT_EQ(sampled::SampledBackend(0.95).checker(problem)->check_parallel(both).verdict, Verdict::invalid);
  // A stage made by hand with both moving is the parallel regrasp's stage.
  Stage by_hand;
  for (int i = 0; i < 4; ++i) by_hand.fingers[i] = {&both.fingers[i], StageFinger::Role::moving};
  EXPECT_EQ(dynamic_cast<const StagewiseChecker&>(*exact).check_stage_validity(by_hand).verdict, Verdict::invalid);
  // Without the problem the motion is refused as before (no route can be made).
  EXPECT_THROW((void)RegraspMotion::make(from, to, {0, 1, 2, 3}, Interpolation::shortest), InputError);
}

TEST_F(RoutedContactRegrasp, AParallelRegraspRoundAVertexWithAnotherMoverIsCertified) {
  // r = 1/18: finger 2 from near the end of edge 2 round vertex 3 = (0, 2) onto edge 3 at
  // λ = 11/128, while finger 3 below it moves down edge 3 from λ = 11/16 to 3/4, away from it.
  const Problem q = test::problem_with_radius(p, "1/18");
  const Polygon& g = q.polygon;
  const Grasp from{edge_contact(g, 0, "1/16"), edge_contact(g, 1, "13/16"), edge_contact(g, 2, "15/16"),
                   edge_contact(g, 3, "11/16")};
  const Grasp to{from[0], from[1], edge_contact(g, 3, "11/128"), edge_contact(g, 3, "3/4")};
  const RegraspMotion m = RegraspMotion::make(from, to, {0, 1, 2, 3}, Interpolation::shortest, "from/to", q);
  ASSERT_TRUE(m.fingers[2].route);
  EXPECT_EQ(m.fingers[2].route->legs.size(), 3u);
  const RegraspAnswer e = exact::ExactBackend().checker(q)->check_parallel(m);
  ASSERT_EQ(e.verdict, Verdict::valid);
  ASSERT_TRUE(e.certificate);
  EXPECT_EQ(test::recheck_answer(q, m, e, std::nullopt), "");
  // Exact valid ⇒ sampled valid (proofs/exact_valid_implies_sampled_valid.md).
  EXPECT_EQ(sampled::SampledBackend(0.95).checker(q)->check_parallel(m).verdict, Verdict::valid);
}

TEST_F(RoutedContactRegrasp, AParallelLossOfFormClosureMidTurnIsProvedByASignChange) {
  // Finger 2 from λ = 15/16 on edge 2 round vertex 3 onto edge 3 at 1/64, while finger 1 moves
  // up edge 1 (1/8 to 13/16) and finger 3 down edge 3 (1/16 to 11/16): during the turn
  // (t ∈ [1/3, 2/3]) a cofactor, a cubic there, crosses zero at an irrational instant.
  const Grasp from = contacts("3/8", "1/8", "15/16", "1/16");
  const Grasp to{from[0], edge_contact(p, 1, "13/16"), edge_contact(p, 3, "1/64"), edge_contact(p, 3, "11/16")};
  const RegraspMotion m = motion(from, to);
  const auto exact = exact::ExactBackend().checker(problem);
  const RegraspAnswer e = exact->check_parallel(m);
  ASSERT_EQ(e.verdict, Verdict::invalid);
  ASSERT_TRUE(e.witness && e.witness->sign_change);
  const Rational before = e.witness->sign_change->t_exact, after = e.witness->t_exact;
  EXPECT_GT(before, Rational(1, 3));
  EXPECT_LT(after, Rational(2, 3));
  EXPECT_LE(after - before, Rational(1, 3) / Rational(mpz_class(1) << 32));
  // The states at both instants are exact contact grasps, and the named cofactor's signs there
  // are opposite: one of them is a failing grasp or both are in form closure with opposite signs.
  EXPECT_EQ(test::recheck_answer(problem, m, e, std::nullopt), "");
  EXPECT_EQ(exact->check_parallel(motion(to, from)).verdict, Verdict::invalid);
}

}  // namespace
}  // namespace regrasp
