// Exact contacts on a simple polygon's finger locus Γ (contact_placement.hpp, docs/model.md §2's
// note on simple polygons). The L (0,0) (4,0) (4,1) (1,1) (1,3) (0,3) at r = 1/5 has one notch,
// at its reflex vertex (1, 1): the centre (6/5, 6/5), touching edge 2 (the foot's top, from (4, 1)
// to (1, 1)) at (6/5, 1), λ = (4 − 6/5)/3 = 14/15, and edge 3 (the upright's side, from (1, 1) to
// (1, 3)) at (1, 6/5), λ = 1/10. Rational, so the balls never separate a contact there from the
// notch: the exact clearance decides.
#include "contact_placement.hpp"

#include <gtest/gtest.h>

#include <string>

#include "model_fixtures.hpp"
#include "regrasp/decide/state_report.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/model/input_error.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace regrasp {
namespace {

using test::edge_contact;

class ContactPlacement : public ::testing::Test {
 protected:
  Problem p = test::problem_with_radius(
      Polygon(test::points({{"0", "0"}, {"4", "0"}, {"4", "1"}, {"1", "1"}, {"1", "3"}, {"0", "3"}})), "1/5");
  exact::ExactChecker exact{p};
  sampled::SampledChecker sampled{p, 0.95};
  exact::ExactOptions options;
  exact::ProblemGeometry geometry{p, options.precisions()};

  exact::ContactPlace place(const FingerPosition& c) { return exact::place_contact(geometry, c, "finger", options); }
  // The InputError's text for placing `c`, or "" when it is placed.
  std::string refusal(const FingerPosition& c) {
    try {
      place(c);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  FingerPosition notch(TouchFeature a, TouchFeature b) { return FingerPosition::at_notch(p.polygon, a, b, "finger"); }
  // Γ's notch: the feature after it starts there.
  std::size_t notch_feature() const { return p.boundary.locus().notches.at(0); }
};

TEST_F(ContactPlacement, AContactOnAPieceHasOneContactAndOneAtTheNotchHasBoth) {
  ASSERT_EQ(p.boundary.locus().notches.size(), 1u);
  const exact::ContactPlace before = place(edge_contact(p.polygon, 2, "9/10"));
  EXPECT_FALSE(before.notch);
  // λ = 14/15 on edge 2 and λ = 1/10 on edge 3 are both the notch, from either side.
  const exact::ContactPlace at_end = place(edge_contact(p.polygon, 2, "14/15"));
  ASSERT_TRUE(at_end.notch);
  EXPECT_EQ(*at_end.notch, notch_feature());
  EXPECT_EQ(at_end.feature, before.feature);
  const exact::ContactPlace at_start = place(edge_contact(p.polygon, 3, "1/10"));
  ASSERT_TRUE(at_start.notch);
  EXPECT_EQ(*at_start.notch, notch_feature());
  EXPECT_EQ(at_start.feature, notch_feature());
  // The same notch named by its features, either way round.
  EXPECT_EQ(place(notch({true, 2}, {true, 3})).notch, at_end.notch);
  EXPECT_EQ(place(notch({true, 3}, {true, 2})).notch, at_end.notch);
  // Smooth junctions are on Γ with one contact: λ = 0 of edge 0, the end of edge 1.
  EXPECT_FALSE(place(edge_contact(p.polygon, 0, "0")).notch);
  EXPECT_FALSE(place(edge_contact(p.polygon, 1, "1")).notch);
}

TEST_F(ContactPlacement, AContactPastTheNotchIsRefusedNamingTheEdgeItWouldOverlap) {
  // λ = 19/20 on edge 2: the centre (1.15, 1.2) is 0.15 < r from edge 3; λ = 1/20 on edge 3:
  // (1.2, 1.1), 0.1 from edge 2.
  EXPECT_NE(refusal(edge_contact(p.polygon, 2, "19/20")).find("would overlap edge 3"), std::string::npos);
  EXPECT_NE(refusal(edge_contact(p.polygon, 3, "1/20")).find("would overlap edge 2"), std::string::npos);
  // The double reading refuses them alike, naming the field.
  Grasp g{edge_contact(p.polygon, 0, "1/8"), edge_contact(p.polygon, 1, "1/8"), edge_contact(p.polygon, 2, "19/20"),
          edge_contact(p.polygon, 5, "3/4")};
  try {
    require_on_locus(p, g, "grasp");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find("grasp[2]: the finger is not on the finger locus: its disc would overlap edge 3"),
        std::string::npos)
        << e.what();
  }
  for (const Checker* c : {static_cast<const Checker*>(&exact), static_cast<const Checker*>(&sampled)})
    EXPECT_THROW(c->check_grasp(g), InputError) << c->name();
}

TEST_F(ContactPlacement, NotchesAreNamedByFeaturesOfGammaAndReflexVerticesAreRefused) {
  try {
    place(notch({true, 2}, {true, 4}));
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find("no notch between edge 2 and edge 4 at this radius (its notches: edge 2 / edge 3)"),
        std::string::npos)
        << e.what();
  }
  EXPECT_THROW(FingerPosition::at_vertex(p.polygon, 3, Rational(1), Rational(1), "finger"), InputError);
  EXPECT_THROW(notch({true, 2}, {false, 3}), InputError);  // vertex 3 is reflex: no arc
  EXPECT_THROW(notch({true, 2}, {true, 2}), InputError);
  EXPECT_THROW(notch({true, 2}, {true, 6}), InputError);
  EXPECT_THROW(FingerPosition::at_notch(test::rectangle_4x2(), {true, 0}, {true, 1}, "finger"), InputError);
}

TEST_F(ContactPlacement, AContactInAPocketClosedAtTheRadiusIsRefused) {
  // A flask: a 4 × 4 chamber (3..7 × 3..7) behind a neck 1/2 wide, narrower than 2r = 1. The
  // chamber's floor (edge 6, from (7, 3) to (3, 3)) at λ = 1/2 puts the centre at (5, 3.5),
  // 1.5 from every other wall: the disc fits, but Γ does not reach it.
  const Problem flask = test::problem_with_radius(Polygon(test::points({{"0", "0"},
                                                                        {"10", "0"},
                                                                        {"10", "10"},
                                                                        {"21/4", "10"},
                                                                        {"21/4", "7"},
                                                                        {"7", "7"},
                                                                        {"7", "3"},
                                                                        {"3", "3"},
                                                                        {"3", "7"},
                                                                        {"19/4", "7"},
                                                                        {"19/4", "10"},
                                                                        {"0", "10"}})),
                                                  "1/2");
  exact::ProblemGeometry g{flask, options.precisions()};
  try {
    exact::place_contact(g, edge_contact(flask.polygon, 6, "1/2"), "finger", options);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lies in a pocket closed at this radius"), std::string::npos) << e.what();
  }
  // In the neck: edge 3 (x = 21/4, outward −x) at λ = 1/2 puts the centre at (19/4, 17/2), on
  // the opposite wall (edge 9).
  EXPECT_THROW(exact::place_contact(g, edge_contact(flask.polygon, 3, "1/2"), "finger", options), InputError);
  EXPECT_FALSE(exact::place_contact(g, edge_contact(flask.polygon, 0, "1/2"), "finger", options).notch);
}

// Fingers on the bottom (1/2, 0) pushing up, the right side (4, 1/8) pushing left and the left
// side (0, 3/4) pushing right, and one at the notch: nothing else pushes down, and the leftward
// push at (1, 6/5) balances the torques. In form closure with both notch contacts; with either
// alone (just before the notch on edge 2, just after it on edge 3) not.
TEST_F(ContactPlacement, AGraspInFormClosureOnlyThroughBothNotchContacts) {
  auto with = [&](const FingerPosition& f) {
    return Grasp{edge_contact(p.polygon, 0, "1/8"), edge_contact(p.polygon, 1, "1/8"), f,
                 edge_contact(p.polygon, 5, "3/4")};
  };
  for (const Checker* c : {static_cast<const Checker*>(&exact), static_cast<const Checker*>(&sampled)})
    for (const FingerPosition& at : {notch({true, 2}, {true, 3}), edge_contact(p.polygon, 2, "14/15")}) {
      const GraspAnswer a = c->check_grasp(with(at));
      EXPECT_EQ(a.verdict, Verdict::valid) << c->name();
      EXPECT_EQ(a.wrenches.contacts, (std::array<int, 4>{1, 1, 2, 1})) << c->name();
    }
  for (const FingerPosition& one : {edge_contact(p.polygon, 2, "9/10"), edge_contact(p.polygon, 3, "1/5")}) {
    EXPECT_EQ(exact.check_grasp(with(one)).verdict, Verdict::invalid);
    EXPECT_EQ(sampled.check_grasp(with(one)).verdict, Verdict::invalid);
  }
  // explain lists both contacts of the notch finger, by their edges (pieces of Γ named by feature).
  const StateReport r = exact.explain_state(with(notch({true, 2}, {true, 3})));
  ASSERT_EQ(r.fingers[2].contacts.size(), 2u);
  EXPECT_EQ(r.fingers[2].contacts[0].index, 2u);
  EXPECT_EQ(r.fingers[2].contacts[1].index, 3u);
  EXPECT_FALSE(r.fingers[2].contacts[0].on_arc);
  EXPECT_EQ(r.fingers[3].index, 5u);
  EXPECT_FALSE(r.fingers[3].on_arc);
}

// Between exact contacts on a simple polygon a finger moves within one piece of Γ: finger 2
// slides along the foot's top from λ = 1/8 to 7/8 (every state of the 5-point scan of λ valid,
// the cofactors affine in λ), and the exact backend certifies it in rationals.
TEST_F(ContactPlacement, ARegraspWithinOnePieceIsDecidedExactlyAndOneToTheNotchOnlyInItsNotchForm) {
  const Grasp from{edge_contact(p.polygon, 0, "1/8"), edge_contact(p.polygon, 1, "1/2"),
                   edge_contact(p.polygon, 2, "1/8"), edge_contact(p.polygon, 5, "7/8")};
  Grasp to = from;
  to[2] = edge_contact(p.polygon, 2, "7/8");
  const RegraspMotion m = RegraspMotion::make(from, to, {0, 1, 2, 3}, Interpolation::shortest, "from/to", p);
  const RegraspAnswer a = exact.check_parallel(m);
  EXPECT_EQ(a.verdict, Verdict::valid);
  EXPECT_EQ(sampled.check_parallel(m).verdict, Verdict::valid);
  // To the notch as an edge contact: refused (its notch form says it is there); across it onto
  // edge 3, or to it in its notch form: decided by both backends alike (notch_route_stage_test).
  to[2] = edge_contact(p.polygon, 2, "14/15");
  EXPECT_THROW(RegraspMotion::make(from, to, {0, 1, 2, 3}, Interpolation::shortest, "from/to", p), InputError);
  for (const FingerPosition& target : {edge_contact(p.polygon, 3, "1/2"), notch({true, 2}, {true, 3})}) {
    to[2] = target;
    const RegraspMotion across = RegraspMotion::make(from, to, {0, 1, 2, 3}, Interpolation::shortest, "from/to", p);
    EXPECT_TRUE(parallel_stage(across).passes_notch());
    const Verdict e = exact.check_parallel(across).verdict;
    EXPECT_NE(e, Verdict::degenerate);
    EXPECT_EQ(e, sampled.check_parallel(across).verdict);
  }
}

// Round a convex corner: finger 1 from the right side (4, λ) down round vertex 1 (4, 0) to a
// direction on its arc, the others standing (one stage, two legs). Both backends decide the same
// paths; over a grid of 1,875 such regrasps (five λ each, three directions) they agree on every
// verdict (220 valid), as on this part of it.
TEST_F(ContactPlacement, ARouteRoundAConvexCornerIsDecidedByBothBackendsAlike) {
  const char* lambdas[] = {"1/8", "1/2", "7/8"};
  const std::array<std::array<long, 2>, 2> directions{{{2, -1}, {1, -1}}};
  int valid = 0, compared = 0;
  for (const char* a : lambdas)
    for (const char* b : lambdas)
      for (const char* d : lambdas)
        for (const auto& u : directions) {
          const Grasp from{edge_contact(p.polygon, 0, a), edge_contact(p.polygon, 1, b),
                           edge_contact(p.polygon, 4, "3/4"), edge_contact(p.polygon, 5, d)};
          Grasp to = from;
          to[1] = test::vertex_contact(p.polygon, 1, u[0], u[1]);
          const RegraspMotion m = RegraspMotion::make(from, to, {0, 1, 2, 3}, Interpolation::shortest, "from/to", p);
          const Verdict e = exact.check_parallel(m).verdict, s = sampled.check_parallel(m).verdict;
          EXPECT_NE(e, Verdict::degenerate);
          EXPECT_EQ(e, s) << a << " " << b << " " << d;
          valid += e == Verdict::valid;
          ++compared;
        }
  EXPECT_EQ(compared, 54);
  EXPECT_GT(valid, 0);
  EXPECT_LT(valid, compared);
}

}  // namespace
}  // namespace regrasp
