// Regrasps between exact contacts whose routes pass notches of Γ, or start or end at one
// (notch_route_stage.hpp, docs/model.md §6 and §8, proofs/notch_continuity.md,
// proofs/contact_routes.md claim 7). Two polygons:
//
// - The L (0,0) (4,0) (4,1) (1,1) (1,3) (0,3) at r = 1/5: one notch, the centre (6/5, 6/5),
//   touching edge 2 (y = 1, pushing down) at (6/5, 1), λ = 14/15, and edge 3 (x = 1, pushing
//   left) at (1, 6/5), λ = 1/10.
// - The built-in star at d/25 (points at distance 2, inner vertices (±1/2, ±1/2)): four notches,
//   one at each inner vertex, symmetric under quarter turns and under the reflection in y = x.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "model_fixtures.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/io/answer_json.hpp"
#include "regrasp/io/builtin_data.hpp"
#include "regrasp/model/finger_state.hpp"
#include "regrasp/model/form_closure.hpp"
#include "regrasp/model/input_error.hpp"
#include "regrasp/model/regrasp_motion.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace regrasp {
namespace {

using test::edge_contact;

// The four cofactors in double of the motion's state at t, each finger read at its first
// contact (a finger at a notch: the piece before it in Γ's order).
std::array<double, 4> cofactors_at(const Problem& p, const RegraspMotion& m, const Rational& t) {
  const Grasp g = parallel_stage(m).at(t);
  std::array<Wrench, 4> w;
  for (int i = 0; i < 4; ++i) w[i] = wrench(approximate_state(p, g[i]));
  return {cofactor(w, 0), cofactor(w, 1), cofactor(w, 2), cofactor(w, 3)};
}

class NotchRouteOnTheL : public ::testing::Test {
 protected:
  Problem p = test::problem_with_radius(
      Polygon(test::points({{"0", "0"}, {"4", "0"}, {"4", "1"}, {"1", "1"}, {"1", "3"}, {"0", "3"}})), "1/5");
  exact::ExactChecker exact{p};
  sampled::SampledChecker sampled{p, 0.95};
  FingerPosition the_notch() const { return FingerPosition::at_notch(p.polygon, {true, 2}, {true, 3}, "finger"); }
  RegraspMotion parallel(const Grasp& from, const Grasp& to) const {
    return RegraspMotion::make(from, to, {0, 1, 2, 3}, Interpolation::shortest, "from/to", p);
  }
};

// Lost just after the notch. Fingers A at (1/4, 0) on edge 0 (wrench (0, 1, 1/4)), B at (4, 1/2)
// on edge 1 ((−1, 0, 1/2)), D at (0, 3/8) on edge 5 ((1, 0, −3/8)); C from (5/2, 1) on edge 2,
// pushing down ((0, −1, −x)), through the notch and up edge 3 to (1, 2), pushing left. On edge
// 2 a null combination has equal weights α on A and C, β on B and D, and torque
// α(1/4 − x) + β/8 = 0: positive for every x > 1/4, so every state there is in form closure,
// and so is the notch state, which holds its limit's four wrenches (x = 6/5) and one more. Past
// the notch no finger pushes down: the cofactor without A, det(B, D, C), has a zero column and
// is exactly 0 at every instant after t = 1/2 (two legs).
TEST_F(NotchRouteOnTheL, ARegraspThroughTheNotchIsLostJustAfterIt) {
  const Grasp from{edge_contact(p.polygon, 0, "1/16"), edge_contact(p.polygon, 1, "1/2"),
                   edge_contact(p.polygon, 2, "1/2"), edge_contact(p.polygon, 5, "7/8")};
  Grasp to = from;
  to[2] = edge_contact(p.polygon, 3, "1/2");
  const RegraspMotion through = parallel(from, to);
  const RegraspAnswer a = exact.check_parallel(through);
  ASSERT_EQ(a.verdict, Verdict::invalid);
  EXPECT_GT(a.witness->t_exact, Rational(1, 2));
  EXPECT_LT(a.witness->t_exact, Rational(1));
  EXPECT_EQ(a.witness->reason, FailureReason::form_closure);
  EXPECT_EQ(a.witness->cofactor, 0);
  EXPECT_EQ(a.witness->enclosure.text(), "0");
  EXPECT_EQ(sampled.check_parallel(through).verdict, Verdict::invalid);
  // Up to the notch and into it the regrasp holds: the piece on edge 2 one part with its sign,
  // the notch instant t = 1 one of its own.
  to[2] = the_notch();
  const RegraspAnswer into = exact.check_parallel(parallel(from, to));
  ASSERT_EQ(into.verdict, Verdict::valid);
  ASSERT_EQ(into.certificate->stages.size(), 2u);
  EXPECT_NE(into.certificate->stages[0].cofactor_sign, 0);
  EXPECT_TRUE(into.certificate->stages[1].across_notch);
  EXPECT_EQ(into.certificate->stages[1].ranges[0], (std::array<double, 2>{1.0, 1.0}));
  EXPECT_EQ(sampled.check_parallel(parallel(from, to)).verdict, Verdict::valid);
}

// At the boundary of form closure the exact backend says so rather than guess. A at (6/5, 0)
// instead ((0, 1, 6/5)), B at (4, 1/2), D at (0, 3/8), C from (3, 1) along edge 2: the torque
// balance α(6/5 − x) + β/8 = 0 has positive weights for every x > 6/5, but at the notch x = 6/5
// itself A and C's downward push are opposite, and C's leftward push (−1, 0, 6/5) does not help
// (β/8 + ε(6/5 − 3/8) = 0 has no solution with β, ε ≥ 0 not both zero): the notch state lacks
// form closure, every earlier state has it. The plane that separates the notch state's wrenches
// passes through A's and C's exactly, a zero that ball arithmetic cannot show, and the states
// just before tend to the boundary: `degenerate`, never `valid`; sampling (at the notch with both contacts, in double)
// says `invalid`. Stopped just before the notch the regrasp is valid in both backends.
TEST_F(NotchRouteOnTheL, AtTheBoundaryOfFormClosureTheNotchStateIsNotGuessed) {
  const Grasp from{edge_contact(p.polygon, 0, "3/10"), edge_contact(p.polygon, 1, "1/2"),
                   edge_contact(p.polygon, 2, "1/3"), edge_contact(p.polygon, 5, "7/8")};
  Grasp to = from;
  to[2] = the_notch();
  const RegraspMotion into = parallel(from, to);
  const RegraspAnswer a = exact.check_parallel(into);
  ASSERT_EQ(a.verdict, Verdict::degenerate);
  // It names what stayed open: a cofactor on the last 2^-40 of the stage before the notch, where
  // the single-contact state tends to the boundary.
  ASSERT_TRUE(a.degeneracy && a.degeneracy->condition);
  EXPECT_TRUE(is_cofactor(*a.degeneracy->condition));
  EXPECT_EQ(a.degeneracy->t1, Rational(1));
  EXPECT_EQ(a.degeneracy->t0, Rational(1) - Rational(mpq_class(1, mpz_class(1) << 40)));
  EXPECT_EQ(sampled.check_parallel(into).verdict, Verdict::invalid);
  // To x = 6/5 + 3/100 (λ = 139/150).
  to[2] = edge_contact(p.polygon, 2, "139/150");
  EXPECT_EQ(exact.check_parallel(parallel(from, to)).verdict, Verdict::valid);
  EXPECT_EQ(sampled.check_parallel(parallel(from, to)).verdict, Verdict::valid);
}

// Out of the notch and back, with the fingers of the first test: every state on edge 2 and the
// notch state are in form closure.
TEST_F(NotchRouteOnTheL, ARegraspOutOfTheNotchHasTheNotchInstantAsAPartOfItsOwn) {
  const Grasp at_notch{edge_contact(p.polygon, 0, "1/16"), edge_contact(p.polygon, 1, "1/2"), the_notch(),
                       edge_contact(p.polygon, 5, "7/8")};
  Grasp away = at_notch;
  away[2] = edge_contact(p.polygon, 2, "1/2");
  const RegraspAnswer a = exact.check_parallel(parallel(at_notch, away));
  ASSERT_EQ(a.verdict, Verdict::valid);
  ASSERT_TRUE(a.certificate);
  ASSERT_EQ(a.certificate->stages.size(), 2u);
  EXPECT_TRUE(a.certificate->stages[0].across_notch);
  EXPECT_EQ(a.certificate->stages[0].ranges[0], (std::array<double, 2>{0.0, 0.0}));
  EXPECT_FALSE(a.certificate->stages[1].across_notch);
  EXPECT_NE(a.certificate->stages[1].cofactor_sign, 0);
  EXPECT_EQ(sampled.check_parallel(parallel(at_notch, away)).verdict, Verdict::valid);
  // And back into it: the certificate's parts the other way round.
  const RegraspAnswer back = exact.check_parallel(parallel(away, at_notch));
  ASSERT_EQ(back.verdict, Verdict::valid);
  EXPECT_TRUE(back.certificate->stages.back().across_notch);
}

// A move's end at the notch is given in its notch form, and so is a finger standing there.
TEST_F(NotchRouteOnTheL, ANotchEndAndAFingerStandingAtTheNotchAreGivenInTheirNotchForm) {
  const Grasp from{edge_contact(p.polygon, 0, "3/10"), edge_contact(p.polygon, 1, "1/2"),
                   edge_contact(p.polygon, 2, "1/3"), edge_contact(p.polygon, 5, "7/8")};
  Grasp to = from;
  // λ = 14/15 on edge 2 is the notch: as an edge contact it would say which side only in double.
  to[2] = edge_contact(p.polygon, 2, "14/15");
  try {
    parallel(from, to);
    ADD_FAILURE() << "a move to the notch given as an edge contact was made";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("notch form"), std::string::npos) << e.what();
  }
  Grasp stands = from;
  stands[2] = to[2];
  stands[0] = edge_contact(p.polygon, 0, "1/2");
  try {
    parallel(to, stands);
    ADD_FAILURE() << "a finger standing at the notch as an edge contact was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("finger 2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("notch form"), std::string::npos) << e.what();
  }
}

// Finger C standing at the notch (6/5, 6/5) through the regrasp, touching edge 2 at (6/5, 1)
// (wrench (0, −1, −6/5)) and edge 3 at (1, 6/5) ((−1, 0, 6/5)); A at (1/4, 0) on edge 0
// ((0, 1, 1/4)), B at (4, 1/2) on edge 1 ((−1, 0, 1/2)), D on edge 5 at (0, y) ((1, 0, −y)). A
// null combination has α on A equal to C's downward push, D's weight the sum of B's and C's
// leftward ones, and torque −19α/20 + β(1/2 − y) + γ(6/5 − y) = 0: positive weights exist
// exactly when y < 6/5. D moving from λ = 7/8 (y = 3/8) to λ = 3/4 (y = 3/4): every state in form
// closure, one part across the notch (no common sign: five wrenches). To λ = 1/8 (y = 21/8): y
// passes 6/5 at t = 11/30, lost there and after; the witness names the state's contact counts
// and a separating pair. Both backends agree.
TEST_F(NotchRouteOnTheL, AFingerStandingAtTheNotchHoldsByBothContactsThroughTheRegrasp) {
  const Grasp from{edge_contact(p.polygon, 0, "1/16"), edge_contact(p.polygon, 1, "1/2"), the_notch(),
                   edge_contact(p.polygon, 5, "7/8")};
  Grasp kept = from, lost = from;
  kept[3] = edge_contact(p.polygon, 5, "3/4");
  lost[3] = edge_contact(p.polygon, 5, "1/8");
  const RegraspAnswer a = exact.check_parallel(parallel(from, kept));
  ASSERT_EQ(a.verdict, Verdict::valid);
  ASSERT_TRUE(a.certificate);
  for (const CertifiedStage& part : a.certificate->stages) {
    EXPECT_TRUE(part.across_notch);
    EXPECT_EQ(part.cofactor_sign, 0);
  }
  EXPECT_EQ(sampled.check_parallel(parallel(from, kept)).verdict, Verdict::valid);
  const RegraspAnswer b = exact.check_parallel(parallel(from, lost));
  ASSERT_EQ(b.verdict, Verdict::invalid);
  EXPECT_GE(b.witness->t_exact, Rational(11, 30));
  EXPECT_EQ(b.witness->reason, FailureReason::form_closure);
  EXPECT_EQ(b.witness->wrenches.contacts, (std::array<int, 4>{1, 1, 2, 1}));
  EXPECT_GE(b.witness->wrenches.separating_pair[0], 0);
  EXPECT_EQ(sampled.check_parallel(parallel(from, lost)).verdict, Verdict::invalid);
  // Sequentially, D alone moves in its stage; C stands at the notch in all four.
  const RegraspMotion sequential = RegraspMotion::make(from, kept, {0, 1, 2, 3}, Interpolation::shortest, "from/to", p);
  EXPECT_EQ(exact.check_sequential(sequential, {3, 2, 1, 0}).verdict, Verdict::valid);
}

class NotchRouteOnTheStar : public ::testing::Test {
 protected:
  Problem p{*builtin_polygon("star"), FingerRadius::relative(Rational(25))};
  exact::ExactChecker exact{p};
  sampled::SampledChecker sampled{p, 0.95};
  RegraspMotion parallel(const Grasp& from, const Grasp& to) const {
    return RegraspMotion::make(from, to, {0, 1, 2, 3}, Interpolation::shortest, "from/to", p);
  }
};

// One finger through a notch, both sides in form closure (proofs/notch_continuity.md claim 3):
// finger 0 from edge 0 to edge 1 round the inner vertex (1/2, 1/2), the others standing. The
// cofactor without finger 0 is continuous at the notch instant t = 1/2 (two legs), the three
// with it jump; the common sign is the same on both sides.
TEST_F(NotchRouteOnTheStar, OneFingerThroughANotchKeepsTheCommonSign) {
  const Grasp from{edge_contact(p.polygon, 0, "1/8"), edge_contact(p.polygon, 3, "1/8"),
                   edge_contact(p.polygon, 4, "1/8"), edge_contact(p.polygon, 7, "1/8")};
  Grasp to = from;
  to[0] = edge_contact(p.polygon, 1, "1/8");
  const RegraspMotion m = parallel(from, to);
  ASSERT_TRUE(parallel_stage(m).passes_notch());
  const RegraspAnswer a = exact.check_parallel(m);
  ASSERT_EQ(a.verdict, Verdict::valid);
  ASSERT_EQ(a.certificate->stages.size(), 3u);
  EXPECT_EQ(a.certificate->stages[1].ranges[0], (std::array<double, 2>{0.5, 0.5}));
  EXPECT_TRUE(a.certificate->stages[1].across_notch);
  EXPECT_EQ(a.certificate->stages[0].cofactor_sign, a.certificate->stages[2].cofactor_sign);
  EXPECT_EQ(sampled.check_parallel(m).verdict, Verdict::valid);
  const Rational eps(1, 1 << 20);
  const std::array<double, 4> before = cofactors_at(p, m, Rational(1, 2) - eps);
  const std::array<double, 4> after = cofactors_at(p, m, Rational(1, 2) + eps);
  EXPECT_NEAR(before[0], after[0], 1e-4);
  for (int k = 1; k < 4; ++k) EXPECT_GT(std::fabs(before[k] - after[k]), 0.05) << "cofactor " << k;
}

// A route of three legs (finger 0 from the tip (2, 0), pushing along (1, 0), round its arc, down
// edge 0 and through the notch at (1/2, 1/2) to edge 1): the notch instant is t = 2/3, which no
// double is, and the certificate names it exactly, in its parts and in JSON.
TEST_F(NotchRouteOnTheStar, ANotchInstantOfAThreeLegRouteIsCertifiedExactly) {
  const Grasp from{FingerPosition::at_vertex(p.polygon, 0, Rational(1), Rational(0), "from"),
                   edge_contact(p.polygon, 3, "1/8"), edge_contact(p.polygon, 4, "1/8"),
                   edge_contact(p.polygon, 7, "1/8")};
  Grasp to = from;
  to[0] = edge_contact(p.polygon, 1, "1/8");
  const RegraspMotion m = parallel(from, to);
  ASSERT_EQ(parallel_stage(m).leg_cuts(),
            (std::vector<Rational>{Rational(0), Rational(1, 3), Rational(2, 3), Rational(1)}));
  const RegraspAnswer a = exact.check_parallel(m);
  ASSERT_EQ(a.verdict, Verdict::valid);
  bool named = false;
  for (const CertifiedStage& part : a.certificate->stages)
    if (part.across_notch) {
      ASSERT_EQ(part.exact_ranges.size(), 1u);
      named = part.exact_ranges[0] == (std::array<Rational, 2>{Rational(2, 3), Rational(2, 3)});
    }
  EXPECT_TRUE(named);
  const std::string text = certificate_to_json(*a.certificate).dump();
  EXPECT_NE(text.find(R"(["2/3","2/3"])"), std::string::npos) << text;
  EXPECT_NE(text.find(R"(["1/3","2/3"])"), std::string::npos) << text;
}

// Four fingers through four notches at once (claim 5). From edges 0, 3, 4, 7 to edges 1, 2, 5,
// 6, each at λ = 1/2: the reflection in y = x maps edge 0 to edge 1 and edge 3 to edge 2 (and 4
// to 5, 7 to 6) with λ to 1 − λ, so it maps the state at t to the state at 1 − t. A reflection
// reverses orientation: every cofactor (a 3×3 determinant of wrenches) changes sign. So a valid
// regrasp must have opposite common signs on the two halves — and it is valid: every state is
// in form closure, the sign flipping at t = 1/2, where all four fingers stand at notches.
TEST_F(NotchRouteOnTheStar, FourFingersThroughNotchesAtOnceFlipTheCommonSign) {
  const Grasp from{edge_contact(p.polygon, 0, "1/2"), edge_contact(p.polygon, 3, "1/2"),
                   edge_contact(p.polygon, 4, "1/2"), edge_contact(p.polygon, 7, "1/2")};
  const Grasp to{edge_contact(p.polygon, 1, "1/2"), edge_contact(p.polygon, 2, "1/2"),
                 edge_contact(p.polygon, 5, "1/2"), edge_contact(p.polygon, 6, "1/2")};
  const RegraspMotion m = parallel(from, to);
  const RegraspAnswer a = exact.check_parallel(m);
  ASSERT_EQ(a.verdict, Verdict::valid);
  ASSERT_EQ(a.certificate->stages.size(), 3u);
  EXPECT_EQ(a.certificate->stages[0].cofactor_sign, -a.certificate->stages[2].cofactor_sign);
  EXPECT_NE(a.certificate->stages[0].cofactor_sign, 0);
  EXPECT_TRUE(a.certificate->stages[1].across_notch);
  EXPECT_EQ(sampled.check_parallel(m).verdict, Verdict::valid);
  // The symmetry in numbers: μ_k(t) = −μ_k(1 − t).
  const std::array<double, 4> quarter = cofactors_at(p, m, Rational(1, 4));
  const std::array<double, 4> three_quarters = cofactors_at(p, m, Rational(3, 4));
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(quarter[k], -three_quarters[k], 1e-12) << "cofactor " << k;
  // At the notch instant every finger has both contacts.
  const Grasp at_half = parallel_stage(m).at(Rational(1, 2));
  for (const FingerPosition& f : at_half) EXPECT_TRUE(f.is_notch());
}

}  // namespace
}  // namespace regrasp
