// The certified grasp quality (docs/model.md §15, proofs/epsilon_bounds.md): ε of grasps worked
// out by hand and by an independent brute force (tests/support/epsilon_reference.hpp), its
// invariances, and the least ε of regrasps against the states along them.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "epsilon_reference.hpp"
#include "model_fixtures.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/io/builtin_data.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace regrasp {
namespace {

constexpr double kPi = std::numbers::pi;

// The square [−1, 1]² (m = 0, ρ = √2) pushed at (−½, −1) up, (1, ½) left, (½, 1) down and
// (−1, −½) right: wrenches (0, 1, −k), (−1, 0, k), (0, −1, −k), (1, 0, k) with k = 1/(2√2). Each
// face of their tetrahedron lies at k/√(4k² + 1) = 1/(2√3) from the origin (by hand: the face of
// the first three has normal (0, −4k, −2)... up to sign, and so on by symmetry).
Problem square(const char* scale = "1", const char* dx = "0", const char* dy = "0") {
  const Rational s = parse_rational(scale, "s"), x = parse_rational(dx, "x"), y = parse_rational(dy, "y");
  std::vector<RationalPoint> v;
  for (const auto& [a, b] : std::vector<std::pair<int, int>>{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
    v.push_back({s * a + x, s * b + y});
  return Problem(Polygon(v), FingerRadius::absolute(s / 100));
}

Grasp pinwheel(const Problem& p, const char* first = "1/4") {
  return {test::edge_contact(p.polygon, 0, first), test::edge_contact(p.polygon, 1, "3/4"),
          test::edge_contact(p.polygon, 2, "1/4"), test::edge_contact(p.polygon, 3, "3/4")};
}

TEST(GraspQuality, TheSquaresPinwheelHasEpsilonOneOverTwoRootThree) {
  const Problem p = square();
  const exact::ExactChecker exact(p);
  const auto q = exact.grasp_quality(pinwheel(p));
  ASSERT_TRUE(q);
  const double expected = 1 / (2 * std::sqrt(3.0));
  EXPECT_LE(q->epsilon.lower, expected);
  EXPECT_GE(q->epsilon.upper, expected);
  EXPECT_LT(q->epsilon.upper - q->epsilon.lower, 1e-15);
  EXPECT_EQ(exact.check_grasp(pinwheel(p)).verdict, Verdict::valid);
}

TEST(GraspQuality, ANotClosedGraspHasEpsilonZeroExactly) {
  // Every edge's midpoint: the four wrenches have no torque of either sign to spare (cofactor 0).
  const Problem p = square();
  const exact::ExactChecker exact(p);
  const Grasp mid{test::edge_contact(p.polygon, 0, "1/2"), test::edge_contact(p.polygon, 1, "1/2"),
                  test::edge_contact(p.polygon, 2, "1/2"), test::edge_contact(p.polygon, 3, "1/2")};
  const auto q = exact.grasp_quality(mid);
  ASSERT_TRUE(q);
  EXPECT_EQ(q->epsilon.lower, 0.0);
  EXPECT_EQ(q->epsilon.upper, 0.0);
}

TEST(GraspQuality, EpsilonDoesNotChangeWhenThePolygonIsScaledOrMoved) {
  const Problem a = square(), b = square("3", "5", "-2");
  const auto qa = exact::ExactChecker(a).grasp_quality(pinwheel(a, "3/8"));
  const auto qb = exact::ExactChecker(b).grasp_quality(pinwheel(b, "3/8"));
  ASSERT_TRUE(qa && qb);
  EXPECT_GT(qa->epsilon.lower, 0.0);
  EXPECT_NEAR(qa->epsilon.value(), qb->epsilon.value(), 1e-14);
}

TEST(GraspQuality, TheSampledBackendDoesNotCertifyIt) {
  const Problem p = square();
  EXPECT_FALSE(sampled::SampledChecker(p, 0.95).grasp_quality(pinwheel(p)));
}

// The L of notch_state_test.cpp: r = 1/5, listed from its reflex vertex so Γ's origin is the
// notch (1.2, 1.2). Finger 0 there pushes at (1.2, 1) down and (1, 1.2) left; the others push
// right at (0, 2), up-right at the corner (0, 0), up at (3, 0). m = (5/3, 4/3), ρ = √65/3.
class QualityOfTheL : public ::testing::Test {
 protected:
  Problem p = test::problem_with_radius(
      Polygon(test::points({{"1", "1"}, {"1", "3"}, {"0", "3"}, {"0", "0"}, {"4", "0"}, {"4", "1"}})), "1/5");
  exact::ExactChecker exact{p};
  double s(double position) const { return position / p.boundary.length(); }
  static test::Wrench3 w(double px, double py, double nx, double ny) {
    return test::unit_wrench(px, py, nx, ny, 5.0 / 3, 4.0 / 3, std::sqrt(65.0) / 3);
  }
  // The five wrenches with the bottom finger at (x, 0).
  static std::vector<test::Wrench3> wrenches(double x) {
    const double h = std::sqrt(0.5);
    return {w(1.2, 1, 0, -1), w(1, 1.2, -1, 0), w(0, 2, 1, 0), w(0, 0, h, h), w(x, 0, 0, 1)};
  }
  Grasp at(double bottom) const { return test::grasp(0.0, s(3.8 + 0.2 * kPi), s(5.8 + 0.25 * kPi), s(bottom)); }
};

TEST_F(QualityOfTheL, AFingerAtTheNotchPushesWithBothContacts) {
  const auto q = exact.grasp_quality(at(8.8 + 0.3 * kPi));
  ASSERT_TRUE(q);
  const double expected = test::reference_epsilon(wrenches(3));
  EXPECT_GT(expected, 0.01);
  EXPECT_NEAR(q->epsilon.value(), expected, 1e-12);
  EXPECT_LE(q->epsilon.lower, q->epsilon.upper);
  // Without the leftward contact nothing pushes left: no form closure, ε 0.
  auto four = wrenches(3);
  four.erase(four.begin() + 1);
  EXPECT_EQ(test::reference_epsilon(four), 0.0);
}

// The bottom finger slides from (3, 0) to (2.5, 0) while finger 0 stands at the notch: the least ε
// over the motion lies within the certified bounds of the brute force's on a fine grid.
TEST_F(QualityOfTheL, TheLeastEpsilonOfAStageAtTheNotchMatchesTheBruteForce) {
  const double bottom = 8.8 + 0.3 * kPi;
  const RegraspMotion m = RegraspMotion::make(at(bottom), at(bottom - 0.5), {0, 1, 2, 3}, Interpolation::shortest);
  const auto q = exact.motion_quality({parallel_stage(m)}, nullptr);
  ASSERT_TRUE(q);
  EXPECT_TRUE(q->converged);
  EXPECT_FALSE(q->form_closure_lost);
  double least = 1;
  for (int k = 0; k <= 2000; ++k) least = std::min(least, test::reference_epsilon(wrenches(3 - 0.5 * k / 2000)));
  EXPECT_LE(q->least.lower, least + 1e-12);
  EXPECT_NEAR(q->least.upper, least, 1e-6);
  EXPECT_NEAR(test::reference_epsilon(wrenches(3 - 0.5 * q->t)), q->least.upper, 1e-9);
}

// A finger slides on the square's bottom edge between exact contacts, λ from 1/4 to 3/8, the
// others standing: the stage's states are rational, the brute force follows them by hand.
TEST(GraspQuality, TheLeastEpsilonOfAStageBetweenExactContacts) {
  const Problem p = square();
  const exact::ExactChecker exact(p);
  const RegraspMotion m =
      RegraspMotion::make(pinwheel(p), pinwheel(p, "3/8"), {0, 1, 2, 3}, Interpolation::shortest, "from/to", p);
  const auto q = exact.motion_quality(regrasp_stages(m, Method::sequential, Order{0, 1, 2, 3}), nullptr);
  ASSERT_TRUE(q);
  EXPECT_TRUE(q->converged);
  const double rho = std::sqrt(2.0);
  const auto state = [&](double x) {
    return std::vector<test::Wrench3>{
        test::unit_wrench(x, -1, 0, 1, 0, 0, rho), test::unit_wrench(1, 0.5, -1, 0, 0, 0, rho),
        test::unit_wrench(0.5, 1, 0, -1, 0, 0, rho), test::unit_wrench(-1, -0.5, 1, 0, 0, 0, rho)};
  };
  double least = 1;
  for (int k = 0; k <= 2000; ++k) least = std::min(least, test::reference_epsilon(state(-0.5 + 0.25 * k / 2000)));
  EXPECT_LT(least, 1 / (2 * std::sqrt(3.0)) - 0.01);  // it dips as the finger goes
  EXPECT_LE(q->least.lower, least + 1e-12);
  EXPECT_NEAR(q->least.upper, least, 1e-6);
}

// A regrasp of P1 that stays in form closure, in parallel and in every sequential stage: the
// least ε is at most every state's and at least the lower bound, to the tolerance.
TEST(GraspQuality, TheLeastEpsilonOfARegraspBoundsEveryStateAlongIt) {
  const Problem p = test::problem_with_radius(*builtin_polygon("P1"), "1/25");
  const exact::ExactChecker exact(p);
  const RegraspMotion m = RegraspMotion::make(test::grasp(0.03, 0.30, 0.52, 0.74), test::grasp(0.08, 0.34, 0.55, 0.80),
                                              {0, 1, 2, 3}, Interpolation::shortest);
  for (const Method method : {Method::parallel, Method::sequential}) {
    const std::vector<Stage> stages = regrasp_stages(m, method, Order{0, 1, 2, 3});
    ASSERT_EQ(exact.check_parallel(m).verdict, Verdict::valid);
    const auto q = exact.motion_quality(stages, nullptr);
    ASSERT_TRUE(q);
    EXPECT_TRUE(q->converged);
    EXPECT_LE(q->least.upper - q->least.lower, 1e-9 * q->least.upper);
    for (std::size_t k = 0; k < stages.size(); ++k)
      for (int i = 0; i <= 64; ++i) {
        const auto e = exact.grasp_quality(stages[k].at(Rational(i) / 64));
        ASSERT_TRUE(e);
        EXPECT_LE(q->least.lower, e->epsilon.upper);
      }
    const auto at = exact.grasp_quality(stages[static_cast<std::size_t>(q->stage)].at(q->t_exact));
    EXPECT_LE(at->epsilon.lower, q->least.upper);
  }
}

TEST(GraspQuality, ALossOfFormClosureIsAnEpsilonOfZeroAtTheWitness) {
  const Problem p = test::problem_with_radius(*builtin_polygon("P1"), "1/25");
  const exact::ExactChecker exact(p);
  const RegraspMotion m = RegraspMotion::make(test::grasp(0.1, 0.3, 0.55, 0.8), test::grasp(0.6, 0.85, 0.1, 0.35),
                                              {0, 1, 2, 3}, Interpolation::shortest);
  const RegraspAnswer a = exact.check_parallel(m);
  ASSERT_EQ(a.verdict, Verdict::invalid);
  ASSERT_EQ(a.witness->reason, FailureReason::form_closure);
  const auto q = exact.motion_quality({parallel_stage(m)}, &*a.witness);
  ASSERT_TRUE(q);
  EXPECT_TRUE(q->form_closure_lost);
  EXPECT_EQ(q->least.upper, 0.0);
  EXPECT_EQ(q->t_exact, a.witness->t_exact);
}

}  // namespace
}  // namespace regrasp
