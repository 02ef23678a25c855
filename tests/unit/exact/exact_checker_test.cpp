// docs/model.md §8: the exact backend. Named hard cases first, then random cases against the sampled
// backend and the independent re-checker (tests/recheck/).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "motion_query.hpp"
#include "model_fixtures.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/io/answer_json.hpp"
#include "regrasp/io/builtin_data.hpp"
#include "regrasp/io/json_format.hpp"
#include "regrasp/plan/parallel_for.hpp"
#include "regrasp/plan/random_grasps.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace regrasp {
namespace {

using exact::ExactChecker;

// Every exact answer re-checks in the independent re-checker (tests/recheck/): a witness at its
// exact instant, a certificate on every range, each on the stages the re-checker builds itself
// from the motion's ends; for sequential answers, on the stages of the order they name. None of
// these motions is near a degeneracy, so `degenerate` is a failure too.
void expect_rechecks(const Problem& p, const RegraspMotion& m, const RegraspAnswer& a, std::optional<Order> order) {
  EXPECT_NE(a.verdict, Verdict::degenerate);
  EXPECT_EQ(test::recheck_answer(p, m, a, order), "");
}

class ExactRectangle : public ::testing::Test {
 protected:
  Problem p = test::problem_with_radius(test::rectangle_4x2(), "1/10");
  double L = p.boundary.length();
  double q = std::numbers::pi / 20;
  Grasp one_per_edge(double xb, double yr, double xt, double yl) const {
    return test::grasp(xb / L, (4 + q + yr) / L, (6 + 2 * q + 4 - xt) / L, (10 + 3 * q + 2 - yl) / L);
  }
  ExactChecker checker{p};
};

TEST_F(ExactRectangle, ThreePushesAlongParallelEdgesAreCertainlyNotFormClosure) {
  // Bottom x = 1 and 3, top x = 2 push vertically: their wrenches are dependent for every
  // position on those edges, so the cofactor without the left finger is exactly zero.
  const Grasp g = test::grasp(1 / L, 3 / L, (6 + 2 * q + 2) / L, (10 + 3 * q + 1) / L);
  const GraspAnswer a = checker.check_grasp(g);
  EXPECT_EQ(a.verdict, Verdict::invalid);
  EXPECT_FALSE(a.form_closure);
  EXPECT_EQ(a.failing_cofactor, 3);
  EXPECT_TRUE(a.feasible);
}

TEST_F(ExactRectangle, ThreeFingersOnOneEdgeTwoOfThemOverlappingNameTheZeroCofactor) {
  // Bottom x = 1, 1.1 and 3 (the first two 0.1 < 2r apart) and the left edge: cofactor 3 (without
  // the left finger) is exactly zero, the others are not. The grasp is invalid on both counts;
  // the failing cofactor is named by the one rule on all four signs — the zero, 3 — and not by
  // whichever signs were settled when the overlap made the verdict known.
  const Grasp g = test::grasp(1 / L, 1.1 / L, 3 / L, (10 + 3 * q + 1) / L);
  const GraspAnswer a = checker.check_grasp(g);
  EXPECT_EQ(a.verdict, Verdict::invalid);
  EXPECT_FALSE(a.form_closure);
  EXPECT_FALSE(a.feasible);
  EXPECT_EQ(a.overlapping_pair, 0);
  EXPECT_EQ(a.failing_cofactor, 3);
}

TEST(ExactBackend, AGraspLackingFormClosureWithOverlappingFingersNamesTheCofactorTheSampledOneNames) {
  // P4 at d/25, fingers 1 and 2 0.004 apart on one edge (overlapping): cofactor 3 is exactly
  // zero. Once the overlap made the verdict known the backend used to stop with cofactor 3 still
  // open and name cofactor 1 by the rule on three signs; the sampled backend names 3.
  const Problem p(*builtin_polygon("P4"), FingerRadius::relative(Rational(25)));
  const Grasp g = test::grasp(0.15061642402352393, 0.6348606582851885, 0.6390681405441619, 0.8680453071432968);
  const GraspAnswer e = ExactChecker(p).check_grasp(g), s = sampled::SampledChecker(p, 0.95).check_grasp(g);
  EXPECT_EQ(e.verdict, Verdict::invalid);
  EXPECT_EQ(e.overlapping_pair, s.overlapping_pair);
  EXPECT_EQ(e.failing_cofactor, 3);
  EXPECT_EQ(s.failing_cofactor, 3);
}

TEST(BothBackends, TheRectangleAtEveryScaleFrom1e_150To1e300) {
  // [0, 4s] × [0, 2s] with r = s/10: a similar problem at every scale, so the same parameters give
  // the same verdicts. Squared in the polygon's units, the sampled backend's distances overflowed
  // from s = 1e155 on (every grasp read as overlapping).
  const double L = 12 + std::numbers::pi / 5, q = std::numbers::pi / 20;
  const Grasp valid = test::grasp(1 / L, (4 + q + 1.5) / L, (6 + 2 * q + 1) / L, (10 + 3 * q + 1.5) / L);
  const Grasp overlapping = test::grasp(1 / L, 1.15 / L, (6 + 2 * q + 1) / L, (10 + 3 * q + 1.5) / L);
  const Grasp shifted = test::grasp(1.2 / L, (4 + q + 1.4) / L, (6 + 2 * q + 1.1) / L, (10 + 3 * q + 1.5) / L);
  for (const int e : {-150, -100, 0, 100, 150, 155, 200, 300}) {
    const std::string s = "e" + std::to_string(e);
    const Problem p(
        Polygon(test::points(
            {{"0", "0"}, {("4" + s).c_str(), "0"}, {("4" + s).c_str(), ("2" + s).c_str()}, {"0", ("2" + s).c_str()}})),
        FingerRadius::absolute(parse_rational("1e" + std::to_string(e - 1), "r")));
    const ExactChecker exact(p);
    const sampled::SampledChecker sampled(p, 0.95);
    for (const Checker* c : std::initializer_list<const Checker*>{&exact, &sampled}) {
      SCOPED_TRACE(c->name() + " at scale 1" + s);
      EXPECT_EQ(c->check_grasp(valid).verdict, Verdict::valid);
      const GraspAnswer o = c->check_grasp(overlapping);
      EXPECT_EQ(o.verdict, Verdict::invalid);
      EXPECT_EQ(o.overlapping_pair, 0);
      EXPECT_EQ(c->check_parallel(RegraspMotion::make(valid, shifted, {0, 1, 2, 3}, Interpolation::shortest)).verdict,
                Verdict::valid);
    }
  }
}

TEST_F(ExactRectangle, AHandComputedFormClosureGrasp) {
  const GraspAnswer a = checker.check_grasp(one_per_edge(1, 1.5, 3, 0.5));
  EXPECT_EQ(a.verdict, Verdict::valid);
  EXPECT_TRUE(a.form_closure);
  EXPECT_TRUE(a.feasible);
}

TEST_F(ExactRectangle, FormClosureLostOnAQuarterOfTheMotion) {
  // Invalid exactly on t ∈ [1/4, 1/2] (see sampled_checker_test): the witness lies there.
  const Grasp a = one_per_edge(1.5, 1.75, 2.5, 0.25), b = one_per_edge(3.5, 0.25, 0.5, 1.75);
  const RegraspMotion m = RegraspMotion::make(a, b, {0, 1, 2, 3}, Interpolation::shortest);
  const RegraspAnswer r = checker.check_parallel(m);
  ASSERT_EQ(r.verdict, Verdict::invalid);
  EXPECT_EQ(r.witness->reason, FailureReason::form_closure);
  EXPECT_GT(r.witness->t, 0.25 - 1e-9);
  EXPECT_LT(r.witness->t, 0.5 + 1e-9);
  expect_rechecks(p, m, r, std::nullopt);
}

TEST_F(ExactRectangle, SmallShiftsAreCertifiedForEveryOrder) {
  const Grasp a = one_per_edge(1, 1.5, 3, 0.5), b = one_per_edge(1.2, 1.3, 2.8, 0.7);
  const RegraspMotion m = RegraspMotion::make(a, b, {0, 1, 2, 3}, Interpolation::shortest);
  const RegraspAnswer par = checker.check_parallel(m);
  ASSERT_EQ(par.verdict, Verdict::valid);
  EXPECT_EQ(par.certificate->stages[0].cofactor_sign, 1);  // μ = (1, 2, 1, 2) > 0 at the start
  expect_rechecks(p, m, par, std::nullopt);
  const SequentialAnswer all = checker.check_all_orders(m);
  EXPECT_EQ(all.valid_orders.size(), 24u);
  for (const Order& o : all_permutations()) expect_rechecks(p, m, checker.check_sequential(m, o), o);
}

// Two fingers sliding along one edge at one speed stay a constant distance apart: the piece's
// quadratic rule finds no vertex, and the range's own enclosure shows the distance above 2r at
// once — the whole stage is one certified range (it was halved into 16, with balls at every end;
// docs/speed.md, BM_ParallelValid).
TEST(ExactBackend, TwoFingersSlidingTogetherAlongOneEdgeAreCertifiedInOneRange) {
  const Problem p(*builtin_polygon("P1"), FingerRadius::relative(Rational(75)));
  const exact::ExactChecker checker(p);
  const RegraspMotion m = RegraspMotion::make(test::grasp(0.03, 0.30, 0.52, 0.74), test::grasp(0.05, 0.32, 0.535, 0.76),
                                              {0, 1, 2, 3}, Interpolation::shortest);
  const RegraspAnswer a = checker.check_parallel(m);
  ASSERT_EQ(a.verdict, Verdict::valid);
  ASSERT_EQ(a.certificate->stages.size(), 1u);
  const std::vector<std::array<double, 2>> whole{{0.0, 1.0}};
  EXPECT_EQ(a.certificate->stages[0].ranges, whole);
  expect_rechecks(p, m, a, std::nullopt);
}

TEST_F(ExactRectangle, FingersSentPastEachOtherOverlap) {
  const Grasp a = one_per_edge(3, 1, 3.5, 0.5);
  const Grasp swapped{a[1], a[0], a[2], a[3]};
  const RegraspMotion m = RegraspMotion::make(a, swapped, {0, 1, 2, 3}, Interpolation::shortest);
  const RegraspAnswer r = checker.check_parallel(m);
  ASSERT_EQ(r.verdict, Verdict::invalid);
  expect_rechecks(p, m, r, std::nullopt);
}

TEST_F(ExactRectangle, TwoFingersOnOneArcAlwaysOverlap) {
  // Centres on one arc are on a circle of radius r, and the arc spans less than π (here π/2),
  // so two of them are closer than the diameter 2r: never feasible, wherever on the arc.
  const double arc = 4, y_top = 6 + 2 * q + 2, y_left = 10 + 3 * q + 1;
  const Grasp both_on_arc = test::grasp((arc + q / 8) / L, (arc + 7 * q / 8) / L, y_top / L, y_left / L);
  const GraspAnswer g = checker.check_grasp(both_on_arc);
  EXPECT_EQ(g.verdict, Verdict::invalid);
  EXPECT_EQ(g.overlapping_pair, 0);  // fingers 0 and 1
  // A regrasp that brings fingers 0 and 1 onto the arc around (4, 0) from both sides. Its end
  // overlaps (and, two pushes at one vertex, is not in form closure either: either reason is a
  // correct witness, docs/model.md §6); every answer re-checks.
  const Grasp start = test::grasp(2 / L, (arc + q + 1) / L, y_top / L, y_left / L);
  const Grasp end = test::grasp((arc + q / 4) / L, (arc + 3 * q / 4) / L, y_top / L, y_left / L);
  EXPECT_EQ(checker.check_grasp(end).overlapping_pair, 0);
  const RegraspMotion m = RegraspMotion::make(start, end, {0, 1, 2, 3}, Interpolation::shortest);
  const RegraspAnswer r = checker.check_parallel(m);
  ASSERT_EQ(r.verdict, Verdict::invalid);
  expect_rechecks(p, m, r, std::nullopt);
  for (const Order& o : {Order{0, 1, 2, 3}, Order{1, 0, 2, 3}}) {
    const RegraspAnswer seq = checker.check_sequential(m, o);
    ASSERT_EQ(seq.verdict, Verdict::invalid);
    expect_rechecks(p, m, seq, o);
  }
}

TEST_F(ExactRectangle, ADegenerateAnswerProvesAZeroNearby) {
  // Fingers 0 (bottom, x = a) and 2 (top, x = b) push along almost one line: with s_0 = 1/12 and
  // s_2 given to 38 digits, a − b ≈ 10^-37, so the cofactors containing both (μ_1, μ_3) are
  // far below what 64 bits resolve: `degenerate`. docs/model.md §8's contract is then proved: moving
  // one finger by 2^-40 changes the sign of the open cofactor, so a configuration where it is
  // exactly zero lies within 2^-40.
  const Grasp g{test::param("1/12"), test::param("9/20"), test::param("0.73341509127047555787403079466815393860"),
                test::param("93/100")};
  const ExactChecker coarse(p, exact::ExactOptions{64, 64, 40, 200000});
  const GraspAnswer a = coarse.check_grasp(g);
  ASSERT_EQ(a.verdict, Verdict::degenerate);
  ASSERT_TRUE(a.degeneracy);
  EXPECT_TRUE(a.degeneracy->condition == Condition::cofactor1 || a.degeneracy->condition == Condition::cofactor3);
  EXPECT_GE(a.degeneracy->nearby_finger, 0);
  EXPECT_EQ(a.degeneracy->nearby_bits, 40);
  // At the default 1024 bits the same grasp is decided.
  EXPECT_NE(checker.check_grasp(g).verdict, Verdict::degenerate);
  // A highest precision that is no power-of-two multiple of the start is reached all the same:
  // 64 bits, then 100.
  const GraspAnswer at_100 = ExactChecker(p, exact::ExactOptions{64, 100, 40, 200000}).check_grasp(g);
  ASSERT_EQ(at_100.verdict, Verdict::degenerate);
  EXPECT_EQ(at_100.degeneracy->precision, 100);
}

TEST_F(ExactRectangle, AFingerExactlyAtTheOrigin) {
  // s = 0 is the junction of A_0 and S_0: exactly the contact (0, 0) with normal (0, 1).
  const Grasp g = test::grasp(0.0, (4 + q + 1.5) / L, (6 + 2 * q + 1) / L, (10 + 3 * q + 1.5) / L);
  const GraspAnswer a = checker.check_grasp(g);
  EXPECT_NE(a.verdict, Verdict::degenerate);
  EXPECT_EQ(a.verdict, sampled::SampledChecker(p, 0.95).check_grasp(g).verdict);
  // Moving a finger away from the origin and back along the bottom edge.
  const RegraspMotion m = RegraspMotion::make(
      g, test::grasp(0.5 / L, g[1].parameter().value, g[2].parameter().value, g[3].parameter().value), {0, 1, 2, 3},
      Interpolation::shortest);
  expect_rechecks(p, m, checker.check_parallel(m), std::nullopt);
}

TEST(ExactOptions, NameEveryPrecisionADecisionMayUse) {
  EXPECT_EQ(exact::ExactOptions{}.precisions(), (std::vector<long>{64, 128, 256, 512, 1024}));
  // The collision question doubles up to the maximum and then uses it: 64, then 100.
  EXPECT_EQ((exact::ExactOptions{64, 100, 40, 200000}.precisions()), (std::vector<long>{64, 100}));
  EXPECT_EQ((exact::ExactOptions{96, 96, 40, 200000}.precisions()), (std::vector<long>{96}));
  // escalate asks them in turn until one settles, the highest included.
  for (const exact::ExactOptions& o :
       {exact::ExactOptions{}, exact::ExactOptions{64, 100, 40, 200000}, exact::ExactOptions{96, 96, 40, 200000}}) {
    std::vector<long> asked;
    EXPECT_EQ(o.escalate([&](long prec) {
      asked.push_back(prec);
      return false;
    }),
              o.max_precision);
    EXPECT_EQ(asked, o.precisions());
    asked.clear();
    EXPECT_EQ(o.escalate([&](long prec) {
      asked.push_back(prec);
      return true;
    }),
              o.start_precision);
    EXPECT_EQ(asked, std::vector<long>{o.start_precision});
  }
  const Problem p = test::problem_with_radius(test::rectangle_4x2(), "1/10");
  EXPECT_THROW(ExactChecker(p, exact::ExactOptions{16, 64, 40, 200000}), InputError);
  EXPECT_THROW(exact::ExactBackend(exact::ExactOptions{64, 32, 40, 200000}), InputError);
}

// A checker is bound to its problem when it is made; the backend makes one per problem.
TEST(ExactBackend, BindsACheckerToEachProblem) {
  const exact::ExactBackend backend;
  const Problem a = test::problem_with_radius(test::rectangle_4x2(), "1/10");
  const Problem b = test::problem_with_radius(test::rectangle_4x2(), "1/2");
  const auto ca = backend.checker(a), cb = backend.checker(b);
  EXPECT_EQ(&ca->problem(), &a);
  EXPECT_EQ(&cb->problem(), &b);
  EXPECT_EQ(ca->name(), "exact");
  // Two fingers 0.6 apart on the bottom edge: apart for r = 1/10, overlapping for r = 1/2.
  const double qa = std::numbers::pi / 20, qb = std::numbers::pi / 4;
  const double la = a.boundary.length(), lb = b.boundary.length();
  const Grasp ga = test::grasp(1 / la, 1.6 / la, (6 + 2 * qa + 2) / la, (10 + 3 * qa + 1) / la);
  const Grasp gb = test::grasp(1 / lb, 1.6 / lb, (6 + 2 * qb + 2) / lb, (10 + 3 * qb + 1) / lb);
  EXPECT_TRUE(ca->check_grasp(ga).feasible);
  EXPECT_FALSE(cb->check_grasp(gb).feasible);
  EXPECT_EQ(cb->check_grasp(gb).overlapping_pair, 0);
}

// Nothing in a checker changes after construction, so one checker answers from several threads
// at once exactly as from one (the grasp graph relies on it).
TEST(ExactChecker, AnswersFromSeveralThreadsAtOnceAsFromOne) {
  const Problem p = test::problem_with_radius(test::rectangle_4x2(), "1/5");
  const ExactChecker checker(p);
  Rng rng(17);
  const std::vector<Grasp> g = generate_valid_grasps(checker, 33, rng, 100000).grasps;
  std::vector<RegraspMotion> motions;
  for (std::size_t k = 0; k + 1 < g.size(); ++k)
    motions.push_back(RegraspMotion::make(g[k], g[k + 1],
                                          thesis_mapping(g[k], g[k + 1], Interpolation::shortest, Method::parallel),
                                          Interpolation::shortest));
  std::vector<Verdict> serial(motions.size()), threaded(motions.size());
  for (std::size_t k = 0; k < motions.size(); ++k) serial[k] = checker.check_parallel(motions[k]).verdict;
  parallel_for(
      static_cast<std::int64_t>(motions.size()), 4,
      [&](std::int64_t k) { threaded[k] = checker.check_parallel(motions[k]).verdict; }, {}, 1);
  EXPECT_EQ(threaded, serial);
  // Certified motions (the subdivision runs on every thread) and witnesses both occur.
  EXPECT_GT(std::count(serial.begin(), serial.end(), Verdict::valid), 0);
  EXPECT_GT(std::count(serial.begin(), serial.end(), Verdict::invalid), 0);
}

// Exact contacts on the rectangle [0,4]×[0,2], r = 1/10 (edges: 0 bottom, 1 right, 2 top going
// left, 3 left going down): form closure iff (x_b − x_t)(y_r − y_l) < 0.
class ExactContacts : public ::testing::Test {
 protected:
  Problem p = test::problem_with_radius(test::rectangle_4x2(), "1/10");
  ExactChecker checker{p};
  FingerPosition edge(long i, const char* lambda) const { return test::edge_contact(p.polygon, i, lambda); }
  FingerPosition vertex(long j, long dx, long dy) const { return test::vertex_contact(p.polygon, j, dx, dy); }
};

// Two answers for one static state: a settled verdict, and the same on both conditions.
void expect_same_settled_answer(const GraspAnswer& a, const GraspAnswer& b) {
  EXPECT_NE(a.verdict, Verdict::degenerate);
  EXPECT_EQ(a.verdict, b.verdict);
  EXPECT_EQ(a.form_closure, b.form_closure);
  EXPECT_EQ(a.feasible, b.feasible);
}

TEST_F(ExactContacts, FormClosureIsDecidedInRationals) {
  // x_b = 1, y_r = 3/2, x_t = 3, y_l = 1/2: μ ∝ (1, 2, 1, 2), form closure.
  const GraspAnswer fc = checker.check_grasp({edge(0, "1/4"), edge(1, "3/4"), edge(2, "1/4"), edge(3, "3/4")});
  EXPECT_EQ(fc.verdict, Verdict::valid);
  // x_t = 1 = x_b: μ_2 is exactly zero, which no enclosure could certify.
  const GraspAnswer zero = checker.check_grasp({edge(0, "1/4"), edge(1, "3/4"), edge(2, "3/4"), edge(3, "3/4")});
  EXPECT_EQ(zero.verdict, Verdict::invalid);
  EXPECT_FALSE(zero.form_closure);
  EXPECT_EQ(zero.failing_cofactor, 1);
  EXPECT_TRUE(zero.feasible);
}

TEST_F(ExactContacts, CentresExactlyTwoRadiiApartOverlap) {
  // Two fingers on the bottom edge at x = 1 and x = 6/5: centres exactly 2r = 1/5 apart.
  const GraspAnswer a = checker.check_grasp({edge(0, "1/4"), edge(0, "3/10"), edge(2, "1/4"), edge(3, "3/4")});
  EXPECT_FALSE(a.feasible);
  EXPECT_TRUE(a.feasible_decided);
  EXPECT_EQ(a.overlapping_pair, 0);
  // A hair further apart they are feasible.
  const GraspAnswer b = checker.check_grasp({edge(0, "1/4"), edge(0, "3001/10000"), edge(2, "1/4"), edge(3, "3/4")});
  EXPECT_TRUE(b.feasible);
}

TEST_F(ExactContacts, AFingerExactlyAtASegmentArcJunction) {
  // The end of edge 0 (λ = 1) and the start of the arc at vertex 1 (direction o_0 = (0, −1))
  // are one state: both descriptions give the same, settled answer.
  const Grasp on_segment{edge(0, "1"), edge(1, "3/4"), edge(2, "1/2"), edge(3, "1/2")};
  const Grasp on_arc{vertex(1, 0, -1), edge(1, "3/4"), edge(2, "1/2"), edge(3, "1/2")};
  const GraspAnswer a = checker.check_grasp(on_segment), b = checker.check_grasp(on_arc);
  expect_same_settled_answer(a, b);
  // x_b = 4 > x_t = 2 with y_r = 3/2 > y_l = 1: not form closure.
  EXPECT_FALSE(a.form_closure);
}

TEST_F(ExactContacts, AgreeWithTheSampledBackendAwayFromDegeneracy) {
  const sampled::SampledChecker sampled(p, 0.95);
  const Grasp g{vertex(1, 1, -1), edge(1, "3/4"), edge(2, "3/4"), edge(3, "1/3")};
  expect_same_settled_answer(checker.check_grasp(g), sampled.check_grasp(g));
  // Parameters and exact contacts mix.
  const Grasp mixed{edge(0, "1/4"), FingerPosition(test::param(0.4)), edge(2, "1/4"), edge(3, "3/4")};
  EXPECT_EQ(checker.check_grasp(mixed).verdict, sampled.check_grasp(mixed).verdict);
}

TEST_F(ExactContacts, BadContactsAreRefusedWithTheirReason) {
  auto message = [](auto&& make) -> std::string {
    try {
      make();
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message([&] { edge(4, "1/2"); }).find("edge 4 does not exist"), std::string::npos);
  EXPECT_NE(message([&] { edge(0, "3/2"); }).find("lambda 3/2 is outside [0, 1]"), std::string::npos);
  EXPECT_NE(message([&] { vertex(1, -1, -1); }).find("outside the normal cone of vertex 1"), std::string::npos);
  EXPECT_NE(message([&] { vertex(1, 0, 0); }).find("has no direction"), std::string::npos);
  EXPECT_NE(message([&] { vertex(7, 1, 0); }).find("vertex 7 does not exist"), std::string::npos);
  EXPECT_EQ(message([&] { vertex(1, 1, 0); }), "");   // o_1, the arc's end: inside (closed cone)
  EXPECT_EQ(message([&] { vertex(1, 0, -1); }), "");  // o_0, the arc's start
}

// Regrasps between exact contacts on the rectangle (x = 4λ on edge 0, y = 2λ on edge 1,
// x = 4 − 4λ on edge 2, y = 2 − 2λ on edge 3; r = 1/10, so every centre is rational).
class ExactContactMotions : public ExactContacts {
 protected:
  RegraspMotion motion(const Grasp& from, const Grasp& to) const {
    return RegraspMotion::make(from, to, {0, 1, 2, 3}, Interpolation::shortest, "m");
  }
  // An invalid answer whose witness is an exact zero of `reason`'s condition at t = `t`.
  static void expect_exact_zero(const RegraspAnswer& a, FailureReason reason, const char* t) {
    ASSERT_EQ(a.verdict, Verdict::invalid);
    EXPECT_EQ(a.witness->reason, reason);
    EXPECT_EQ(to_string(a.witness->t_exact), t);
    EXPECT_EQ(a.witness->enclosure.text(), "0");
    EXPECT_EQ(a.witness->precision, 0);  // exact rational arithmetic
  }
  // Every answer re-checks: independently (the re-checker's witness and certificate checks),
  // and for a certificate also at 33 exact instants of every stage in rational arithmetic
  // (cofactors of the certified sign, fingers more than 2r apart).
  void expect_rechecks(const RegraspMotion& m, const RegraspAnswer& a, std::optional<Order> order) const {
    EXPECT_NE(a.verdict, Verdict::degenerate);  // every quantity here is rational or decided in rationals
    EXPECT_EQ(test::recheck_answer(p, m, a, order), "");
    if (a.verdict != Verdict::valid) return;
    const recheck::Query q = test::recheck_query(p, m, order ? Method::sequential : Method::parallel, order);
    for (const CertifiedStage& s : a.certificate->stages)
      for (int k = 0; k <= 32; ++k) {
        const auto v = recheck::exact_contact_conditions(q, order, s.stage, recheck::Q(k, 32));
        for (int c = 0; c < 4; ++c) EXPECT_EQ(sgn(v[c]), s.cofactor_sign) << "stage " << s.stage << " t=" << k << "/32";
        for (int c = 4; c < 10; ++c) EXPECT_GT(sgn(v[c]), 0) << "stage " << s.stage << " t=" << k << "/32";
      }
  }
  // The ten conditions at t of a parallel contact motion, exactly.
  std::array<recheck::Q, 10> conditions_at(const RegraspMotion& m, const recheck::Q& t) const {
    return recheck::exact_contact_conditions(test::recheck_query(p, m, Method::parallel, std::nullopt), std::nullopt, 0,
                                             t);
  }
};

TEST_F(ExactContactMotions, CentresExactlyTwoRadiiApartAtOneInstant) {
  // Finger 0 slides right on the bottom edge (x 3.97 → 3.99), finger 1 up the right edge
  // (y 0.0525 → 0.0675). At t = 1/2 the centres are (3.98, −0.1) and (4.1, 0.06): 0.12² + 0.16²
  // = 0.04 = (2r)², exactly 2r apart (not feasible, docs/model.md §4), and farther at every other t
  // (the nearest point of a quadratic, proofs/affine_cofactors.md).
  const Grasp from{edge(0, "397/400"), edge(1, "21/800"), edge(2, "3/4"), edge(3, "1/2")};
  const Grasp to{edge(0, "399/400"), edge(1, "27/800"), edge(2, "3/4"), edge(3, "1/2")};
  const RegraspMotion m = motion(from, to);
  const RegraspAnswer a = checker.check_parallel(m);
  expect_exact_zero(a, FailureReason::finger_overlap, "1/2");
  EXPECT_EQ(a.witness->fingers, (std::array<int, 2>{0, 1}));
  EXPECT_EQ(conditions_at(m, recheck::Q(1, 2))[4], 0);
  expect_rechecks(m, a, std::nullopt);
  // One at a time: finger 1 must go first (finger 0 at 3.99 with finger 1 still at 0.0525 is
  // 0.0354 < 0.04 apart; finger 1 at 0.0675 first keeps them 0.04016 apart).
  const SequentialAnswer all = checker.check_all_orders(m);
  ASSERT_EQ(all.verdict, Verdict::valid);
  EXPECT_EQ(all.valid_orders.size(), 12u);
  for (const Order& o : all_permutations()) {
    const bool first_one = std::find(o.begin(), o.end(), 1) < std::find(o.begin(), o.end(), 0);
    const RegraspAnswer s = checker.check_sequential(m, o);
    EXPECT_EQ(s.verdict, first_one ? Verdict::valid : Verdict::invalid);
    expect_rechecks(m, s, o);
  }
}

TEST_F(ExactContactMotions, ACofactorTouchingZeroAtOneInstantBetweenStages) {
  // Pushes up at x = a (bottom), down at x = b (top), left at y = 1.5 (right), right at
  // y = 0.5 (left): form closure iff a ≠ b, the sign of a − b deciding the cofactors' sign
  // (fingers 0 and 1 push along one line when a = b, so the cofactors without them, μ_2 and
  // μ_3, vanish). Finger 0 goes 1 → 2, finger 1 goes 2 → 3: a − b = −1 throughout in
  // parallel; moving finger 0 first, a − b runs −1 → 0 → −1, touching zero at exactly one
  // instant (the end of stage 0) without changing sign.
  const Grasp from{edge(0, "1/4"), edge(2, "1/2"), edge(1, "3/4"), edge(3, "3/4")};
  const Grasp to{edge(0, "1/2"), edge(2, "1/4"), edge(1, "3/4"), edge(3, "3/4")};
  const RegraspMotion m = motion(from, to);
  const RegraspAnswer parallel = checker.check_parallel(m);
  EXPECT_EQ(parallel.verdict, Verdict::valid);
  expect_rechecks(m, parallel, std::nullopt);
  const RegraspAnswer touch = checker.check_sequential(m, Order{0, 1, 2, 3});
  expect_exact_zero(touch, FailureReason::form_closure, "1");
  EXPECT_EQ(touch.witness->stage, 0);
  EXPECT_TRUE(touch.witness->cofactor == 2 || touch.witness->cofactor == 3);
  expect_rechecks(m, touch, Order{0, 1, 2, 3});
  const SequentialAnswer all = checker.check_all_orders(m);
  ASSERT_EQ(all.verdict, Verdict::valid);
  for (const Order& o : all.valid_orders) EXPECT_LT(std::find(o.begin(), o.end(), 1), std::find(o.begin(), o.end(), 0));
  EXPECT_EQ(all.valid_orders.size(), 12u);
}

TEST_F(ExactContactMotions, RandomMotionsRecheck) {
  // One finger per edge, λ = k/64, each moving within its edge or standing.
  Rng rng(77);
  auto lambda = [&] { return std::to_string(1 + rng.next() % 63) + "/64"; };
  int valid = 0, invalid = 0;
  for (int k = 0; k < 150; ++k) {
    Grasp from, to;
    for (int i = 0; i < 4; ++i) {
      from[i] = edge(i, lambda().c_str());
      to[i] = rng.next() % 4 == 0 ? from[i] : edge(i, lambda().c_str());
    }
    const RegraspMotion m = motion(from, to);
    const RegraspAnswer a = checker.check_parallel(m);
    ASSERT_NE(a.verdict, Verdict::degenerate);
    (a.verdict == Verdict::valid ? valid : invalid)++;
    expect_rechecks(m, a, std::nullopt);
    const Order o{static_cast<int>(k % 4), static_cast<int>((k + 1) % 4), static_cast<int>((k + 2) % 4),
                  static_cast<int>((k + 3) % 4)};
    expect_rechecks(m, checker.check_sequential(m, o), o);
  }
  EXPECT_GT(valid, 10);
  EXPECT_GT(invalid, 10);
}

// Found by the stricter ExactContactVerdictsAreInvariantUnderStartingTheVertexListElsewhere:
// with r = d_P/26 irrational, the centres are enclosed in balls, and a pair whose distance does
// not change (both fingers standing, or moving alike along one edge) was left `degenerate`:
// the change Δ_1 − Δ_0 of balls never shrinks to zero. It is exactly rational (each finger keeps
// its normal), so a constant distance is decided by its start.
TEST(ExactContactMotionsWithIrrationalCentres, APairAtAConstantDistanceIsDecided) {
  const Problem p = test::problem_with_radius(
      Polygon(test::points({{"-18", "-18"}, {"0", "-18"}, {"1", "-15"}, {"-9", "8"}, {"-18", "3"}})), "1");
  const Problem q(p.polygon, FingerRadius::relative(Rational(26)));
  const exact::ExactChecker checker(q);
  auto edge = [&](long i, const char* l) { return test::edge_contact(q.polygon, i, l); };
  const Grasp standing{edge(4, "15/16"), edge(1, "13/16"), edge(0, "0"), edge(2, "1/16")};
  const RegraspMotion still = RegraspMotion::make(standing, standing, {0, 1, 2, 3}, Interpolation::shortest);
  const RegraspAnswer a = checker.check_parallel(still);
  EXPECT_NE(a.verdict, Verdict::degenerate);
  EXPECT_EQ(a.verdict == Verdict::valid, checker.check_grasp(standing).verdict == Verdict::valid);
  EXPECT_EQ(test::recheck_answer(q, still, a, std::nullopt), "");
  // Fingers 0 and 1 on edge 0, 1/4 apart, both moving +1/8: the pair's distance is constant.
  const Grasp from{edge(0, "1/8"), edge(0, "3/8"), edge(2, "1/2"), edge(3, "1/2")};
  const Grasp to{edge(0, "1/4"), edge(0, "1/2"), edge(2, "1/2"), edge(3, "1/2")};
  const RegraspMotion together = RegraspMotion::make(from, to, {0, 1, 2, 3}, Interpolation::shortest);
  const RegraspAnswer b = checker.check_parallel(together);
  EXPECT_NE(b.verdict, Verdict::degenerate);
  EXPECT_EQ(test::recheck_answer(q, together, b, std::nullopt), "");
}

TEST_F(ExactContactMotions, MotionsThatLeaveAnEdgeOrMixInParametersAreRefused) {
  const Grasp from{edge(0, "1/4"), edge(1, "1/2"), edge(2, "1/2"), edge(3, "1/2")};
  Grasp to = from;
  to[1] = edge(2, "3/4");
  EXPECT_THROW(
      {
        try {
          motion(from, to);
        } catch (const InputError& e) {
          EXPECT_NE(std::string(e.what()).find("finger 1"), std::string::npos) << e.what();
          EXPECT_NE(std::string(e.what()).find("within one edge"), std::string::npos) << e.what();
          throw;
        }
      },
      InputError);
  to = from;
  to[2] = FingerPosition(test::param("1/2"));
  EXPECT_THROW(motion(from, to), InputError);
}

TEST(ExactNarrow, ALossShorterThanTheSampleStepIsFoundWhereSamplingMissesIt) {
  // Conformance case pr97 (P-shaped pentagon, sequential order 0,1,3,2): form closure is lost
  // for less than one o = 0.95 step. Sampled says valid; exact finds the failing instant.
  std::ifstream in(std::string(REGRASP_TEST_DATA) + "/conformance/cases.jsonl");
  nlohmann::json q;
  for (std::string line; std::getline(in, line);)
    if (line.find("\"pr97\"") != std::string::npos) q = nlohmann::json::parse(line);
  ASSERT_FALSE(q.is_null());
  const Problem p(Polygon(vertices_from_json(q["polygon"], "polygon")),
                  FingerRadius::absolute(rational_from_json(q["radius"], "radius")));
  const Grasp from = grasp_from_json(q["from"], "from"), to = grasp_from_json(q["to"], "to");
  const Order order = permutation_from_json(q["order"], "order");
  const RegraspMotion m = RegraspMotion::make(from, to, {0, 1, 2, 3}, Interpolation::shortest);
  EXPECT_EQ(sampled::SampledChecker(p, 0.95).check_sequential(m, order).verdict, Verdict::valid);
  const RegraspAnswer exact = ExactChecker(p).check_sequential(m, order);
  ASSERT_EQ(exact.verdict, Verdict::invalid);
  expect_rechecks(p, m, exact, order);
  // Finer sampling finds it too once the step is shorter than the failing interval.
  EXPECT_EQ(sampled::SampledChecker(p, 0.9999).check_sequential(m, order).verdict, Verdict::invalid);
}

// Random regrasps between valid grasps of the built-in polygons and a rectangle: every exact
// answer re-checks independently; where a direct MPFI evaluation at t = k/16 finds a state
// certainly invalid, exact says invalid; and exact agrees with fine sampling where sampling
// fails (a failing sample is a real state: exact cannot call that motion valid).
TEST(ExactTranslated, ASmallPolygonFarFromTheOriginIsDecidedAsNearIt) {
  // P1 scaled by 10^-6 and moved by (100, 100): about the origin the torques carry a lever arm
  // 10^8 times the polygon, which made enclosures of turning normals useless (found by the
  // similarity property). Torques are taken about v_0 instead, which changes no cofactor
  // (proofs/cofactor_test.md, "Moment centre"): the verdicts equal those of the polygon at the
  // origin, none degenerate.
  std::ifstream in(std::string(REGRASP_DATA_DIR) + "/polygons/P1.json");
  const auto vertices = polygon_from_json(nlohmann::json::parse(in), "P1");
  auto moved = [&](const char* shift) {
    std::vector<RationalPoint> w = vertices;
    const Rational scale = parse_rational("1e-6", "scale"), d = parse_rational(shift, "shift");
    for (auto& v : w) v = {v.x * scale + d, v.y * scale + d};
    return Problem(Polygon(w), FingerRadius::relative(Rational(25)));
  };
  const Problem near = moved("0"), far = moved("100");
  const ExactChecker at_near(near), at_far(far);
  Rng rng(5);
  const auto g = generate_valid_grasps(at_near, 30, rng, 100000).grasps;
  for (std::size_t k = 0; k + 1 < g.size(); ++k) {
    const RegraspMotion m =
        RegraspMotion::make(g[k], g[k + 1], thesis_mapping(g[k], g[k + 1], Interpolation::shortest, Method::parallel),
                            Interpolation::shortest);
    const RegraspAnswer a = at_near.check_parallel(m), b = at_far.check_parallel(m);
    EXPECT_NE(b.verdict, Verdict::degenerate) << "pair " << k;
    EXPECT_EQ(a.verdict, b.verdict) << "pair " << k;
    expect_rechecks(far, m, b, std::nullopt);
  }
}

TEST(ExactRandom, AnswersRecheckAndAgreeWithFineSampling) {
  std::vector<Problem> problems;
  for (const char* name : {"P1", "P2", "P3", "P4"}) {
    std::ifstream in(std::string(REGRASP_DATA_DIR) + "/polygons/" + name + ".json");
    problems.emplace_back(Polygon(polygon_from_json(nlohmann::json::parse(in), name)),
                          FingerRadius::relative(Rational(25)));
  }
  problems.push_back(test::problem_with_radius(test::rectangle_4x2(), "1/5"));
  int cases = 0, valid = 0, invalid = 0, degenerate = 0;
  for (std::size_t pi = 0; pi < problems.size(); ++pi) {
    const Problem& p = problems[pi];
    const ExactChecker exact(p);
    const sampled::SampledChecker fine(p, 0.99), usual(p, 0.95);
    Rng rng(100 + pi);
    const auto grasps = generate_valid_grasps(usual, 151, rng, 1000000).grasps;
    for (std::size_t k = 0; k + 1 < grasps.size(); ++k) {
      for (Interpolation in : {Interpolation::shortest, Interpolation::direct}) {
        const Permutation map = thesis_mapping(grasps[k], grasps[k + 1], in, Method::parallel);
        const RegraspMotion m = RegraspMotion::make(grasps[k], grasps[k + 1], map, in);
        const RegraspAnswer e = exact.check_parallel(m);
        expect_rechecks(p, m, e, std::nullopt);
        if (k % 4 == 0) {
          for (int j = 0; j <= 16; ++j)
            if (recheck::certainly_invalid(test::recheck_query(p, m, Method::parallel, std::nullopt), std::nullopt, 0,
                                           recheck::Q(j, 16), recheck::Q(j, 16))) {
              EXPECT_EQ(e.verdict, Verdict::invalid) << "pair " << k << " t = " << j << "/16";
              break;
            }
        }
        if (fine.check_parallel(m).verdict == Verdict::invalid) {
          EXPECT_NE(e.verdict, Verdict::valid);
        }
        if (e.verdict == Verdict::valid) {
          // proofs/exact_valid_implies_sampled_valid.md: every sample is a state of the motion.
          for (double o : {0.5, 0.8, 0.9, 0.95, 0.97, 0.99})
            EXPECT_EQ(sampled::SampledChecker(p, o).check_parallel(m).verdict, Verdict::valid) << "o = " << o;
        }
        const Order order = all_permutations()[(k * 7) % 24];
        const RegraspAnswer s = exact.check_sequential(m, order);
        expect_rechecks(p, m, s, order);
        if (fine.check_sequential(m, order).verdict == Verdict::invalid) {
          EXPECT_NE(s.verdict, Verdict::valid);
        }
        for (const RegraspAnswer* a : {&e, &s}) {
          ++cases;
          valid += a->verdict == Verdict::valid;
          invalid += a->verdict == Verdict::invalid;
          degenerate += a->verdict == Verdict::degenerate;
        }
      }
    }
  }
  EXPECT_EQ(cases, 5 * 150 * 2 * 2);
  EXPECT_GT(valid, 20);
  EXPECT_GT(invalid, 20);
  EXPECT_EQ(degenerate, 0);  // random data is not degenerate
}

// check_all_orders decides each order as check_sequential does: its valid orders are those
// that one certifies, and an invalid answer shows the first invalid order's witness — also when
// the start grasp fails and only the first order's first stage is searched for its proof.
TEST(ExactRandom, AllOrdersAreEachOrderDecidedAlone) {
  const Problem p(*builtin_polygon("P2"), FingerRadius::relative(Rational(25)));
  const ExactChecker exact(p);
  const sampled::SampledChecker usual(p, 0.95);
  Rng rng(7);
  const auto valid = generate_valid_grasps(usual, 12, rng, 1000000).grasps;
  int failing_starts = 0, valid_answers = 0;
  for (int k = 0; k < 24; ++k) {
    // Half between random parameters (most start failing), half short moves from valid grasps.
    const Grasp a = k % 2 == 0 ? random_grasp(rng) : valid[static_cast<std::size_t>(k / 2) % valid.size()];
    Grasp b = random_grasp(rng);
    if (k % 2 == 1)
      for (int i = 0; i < 4; ++i)
        b[i] = FingerParameter::make(std::fmod(a[i].parameter().value + 0.002 * (i + 1), 1.0), "to");
    const RegraspMotion m = RegraspMotion::make(a, b, {0, 1, 2, 3}, Interpolation::shortest);
    const SequentialAnswer all = exact.check_all_orders(m);
    failing_starts += exact.check_grasp(a).verdict == Verdict::invalid;
    valid_answers += all.verdict == Verdict::valid;
    std::vector<Order> certified;
    std::optional<Witness> first_witness;
    for (const Order& order : all_permutations()) {
      const RegraspAnswer one = exact.check_sequential(m, order);
      if (one.verdict == Verdict::valid) certified.push_back(order);
      if (one.verdict == Verdict::invalid && !first_witness) first_witness = one.witness;
    }
    EXPECT_EQ(all.valid_orders, certified) << k;
    if (all.verdict != Verdict::invalid) continue;
    ASSERT_TRUE(all.witness && first_witness) << k;
    EXPECT_EQ(witness_to_json(*all.witness), witness_to_json(*first_witness)) << k;
  }
  EXPECT_GT(failing_starts, 6);
  EXPECT_GT(valid_answers, 3);
}

}  // namespace
}  // namespace regrasp
