// docs/model.md §3–§4: wrenches, the cofactor test, and feasibility, hand-computed on the rectangle
// [0,4]×[0,2] (see proofs/cofactor_test.md for why the cofactor signs decide positive span).
#include <gtest/gtest.h>

#include "model_fixtures.hpp"
#include "regrasp/model/feasibility.hpp"
#include "regrasp/model/form_closure.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace regrasp {
namespace {

FingerState contact(double cx, double cy, double nx, double ny) { return {{cx, cy}, {nx, ny}, {cx, cy}, 0}; }

// One finger per edge: bottom at x_b, right at y_r, top at x_t, left at y_l.
std::array<Wrench, 4> one_per_edge(double xb, double yr, double xt, double yl) {
  return {wrench(contact(xb, 0, 0, 1)), wrench(contact(4, yr, -1, 0)), wrench(contact(xt, 2, 0, -1)),
          wrench(contact(0, yl, 1, 0))};
}

TEST(Wrench, IsNormalAndMomentOfTheNormalAboutTheOrigin) {
  const Wrench w = wrench(contact(3, 2, 0, -1));
  EXPECT_EQ(w.fx, 0);
  EXPECT_EQ(w.fy, -1);
  EXPECT_EQ(w.torque, -3);  // c_x n_y − c_y n_x = 3·(−1) − 2·0
}

TEST(Cofactors, HandComputedFormClosureGrasp) {
  // w = (0,1,1), (−1,0,1.5), (0,−1,−3), (1,0,−0.5): μ = (1, 2, 1, 2) by hand.
  const auto w = one_per_edge(1, 1.5, 3, 0.5);
  const auto mu = cofactors(w);
  EXPECT_DOUBLE_EQ(mu[0], 1);
  EXPECT_DOUBLE_EQ(mu[1], 2);
  EXPECT_DOUBLE_EQ(mu[2], 1);
  EXPECT_DOUBLE_EQ(mu[3], 2);
  EXPECT_TRUE(in_form_closure(signs_of(mu)));
  // Σ μ_k w_k = 0.
  double fx = 0, fy = 0, tq = 0;
  for (int k = 0; k < 4; ++k) fx += mu[k] * w[k].fx, fy += mu[k] * w[k].fy, tq += mu[k] * w[k].torque;
  EXPECT_EQ(fx, 0);
  EXPECT_EQ(fy, 0);
  EXPECT_EQ(tq, 0);
}

TEST(Cofactors, AgreeWithTheThesisCramerRuleWhereItIsDefined) {
  // Thesis eq. 2.6–2.8: w4 = Σ α_i w_i, form closure iff every α_i < 0; α_i = μ_i / μ_4.
  const auto w = one_per_edge(1, 1.5, 3, 0.5);
  const auto mu = cofactors(w);
  const double d = det3(w[0], w[1], w[2]);
  ASSERT_NE(d, 0);
  const double alpha1 = det3(w[3], w[1], w[2]) / d, alpha2 = det3(w[0], w[3], w[2]) / d,
               alpha3 = det3(w[0], w[1], w[3]) / d;
  EXPECT_DOUBLE_EQ(alpha1, -mu[0] / mu[3]);
  EXPECT_DOUBLE_EQ(alpha2, -mu[1] / mu[3]);
  EXPECT_DOUBLE_EQ(alpha3, -mu[2] / mu[3]);
  EXPECT_LT(alpha1, 0);
  EXPECT_LT(alpha2, 0);
  EXPECT_LT(alpha3, 0);
}

TEST(Cofactors, TorqueBalanceOnTheWrongSideIsNotFormClosure) {
  // Equilibrium needs (x_b − x_t)(y_r − y_l) < 0; here both differences are positive.
  const auto mu = cofactors(one_per_edge(3, 1.5, 1, 0.5));
  EXPECT_FALSE(in_form_closure(signs_of(mu)));
}

TEST(Cofactors, AZeroCofactorIsNotFormClosure) {
  // x_b = x_t = 1: torque balance forces α_r = α_l = 0, so μ_2 = 0 exactly.
  const auto mu = cofactors(one_per_edge(1, 1.5, 1, 0.5));
  EXPECT_EQ(mu[1], 0);
  EXPECT_EQ(form_closure_failure(signs_of(mu)), 1);
}

TEST(Cofactors, ZeroDeterminantOfTheFirstThreeIsHandledWhereCramerDividesByZero) {
  // Fingers 0, 1, 2 push vertically (f_x = 0), so det(w1, w2, w3) = 0: the thesis's formula
  // divides by zero, the cofactor test just sees μ_4 = 0.
  std::array<Wrench, 4> w{wrench(contact(1, 0, 0, 1)), wrench(contact(1, 2, 0, -1)), wrench(contact(3, 0, 0, 1)),
                          wrench(contact(0, 1, 1, 0))};
  const auto mu = cofactors(w);
  EXPECT_EQ(det3(w[0], w[1], w[2]), 0);
  EXPECT_EQ(mu[3], 0);
  EXPECT_FALSE(in_form_closure(signs_of(mu)));
}

// The signs of the four cofactors, in short.
constexpr Sign P = Sign::positive, N = Sign::negative, Z = Sign::zero, U = Sign::undecided;

TEST(FormClosureFailure, NamesAZeroOrMinorityCofactor) {
  EXPECT_EQ(form_closure_failure({P, P, P, P}), -1);
  EXPECT_EQ(form_closure_failure({N, N, N, N}), -1);
  EXPECT_EQ(form_closure_failure({P, P, Z, P}), 2);
  EXPECT_EQ(form_closure_failure({P, N, P, P}), 1);
  EXPECT_EQ(form_closure_failure({N, N, P, N}), 2);
  EXPECT_EQ(form_closure_failure({P, P, N, N}), 2);
}

// A 2–2 split names the first cofactor whose sign differs from the first settled one's, whatever
// that sign is; unsettled signs (a certified backend's open enclosures) take no part.
TEST(FormClosureFailure, BreaksTiesAgainstTheFirstSettledSignAndSkipsUnsettledOnes) {
  EXPECT_EQ(form_closure_failure({N, P, N, P}), 1);
  EXPECT_EQ(form_closure_failure({N, N, P, P}), 2);
  EXPECT_EQ(form_closure_failure({U, N, P, P}), 1);
  EXPECT_EQ(form_closure_failure({U, P, N, U}), 2);
  EXPECT_EQ(form_closure_failure({P, U, P, P}), -1);
  EXPECT_EQ(form_closure_failure({U, U, U, U}), -1);
  EXPECT_EQ(form_closure_failure({U, P, Z, N}), 2);
}

TEST(Feasibility, CentresExactlyTwoRadiiApartOverlap) {
  const std::array<Vec2, 4> c{Vec2{0, 0}, Vec2{1, 0}, Vec2{5, 0}, Vec2{9, 0}};
  EXPECT_EQ(overlapping_pair(c, 0.5), 0);  // |c0 − c1| = 1 = 2r: not strictly apart
  EXPECT_EQ(overlapping_pair(c, 0.49), -1);
  const std::array<Vec2, 4> d{Vec2{0, 0}, Vec2{3, 0}, Vec2{6, 0}, Vec2{6.5, 0}};
  EXPECT_EQ(overlapping_pair(d, 0.3), 5);  // the pair (2, 3)
}

TEST(SampledGrasp, RectangleGraspsThroughTheBoundary) {
  const Problem p = test::problem_with_radius(test::rectangle_4x2(), "1/10");
  const double L = p.boundary.length(), q = std::numbers::pi / 20;  // a quarter arc is rπ/2
  auto s = [&](double len) { return len / L; };
  const sampled::SampledChecker checker(p, 0.95);
  // One finger per edge at x_b = 1, y_r = 1.5, x_t = 3, y_l = 0.5: form closure, feasible.
  const Grasp good = test::grasp(s(1), s(4 + q + 1.5), s(6 + 2 * q + 1), s(10 + 3 * q + 1.5));
  const GraspAnswer a = checker.check_grasp(good);
  EXPECT_EQ(a.verdict, Verdict::valid);
  EXPECT_TRUE(a.form_closure);
  EXPECT_TRUE(a.feasible);
  // Top finger moved to x_t = 0.5 < x_b: not form closure, still feasible.
  const Grasp tilted = test::grasp(s(1), s(4 + q + 1.5), s(6 + 2 * q + 3.5), s(10 + 3 * q + 1.5));
  const GraspAnswer b = checker.check_grasp(tilted);
  EXPECT_FALSE(b.form_closure);
  EXPECT_TRUE(b.feasible);
  EXPECT_EQ(b.verdict, Verdict::invalid);
  // Two fingers 0.15 apart on the bottom edge (< 2r = 0.2): infeasible.
  const Grasp crowded = test::grasp(s(1), s(1.15), s(6 + 2 * q + 1), s(10 + 3 * q + 1.5));
  const GraspAnswer c = checker.check_grasp(crowded);
  EXPECT_FALSE(c.feasible);
  EXPECT_EQ(c.overlapping_pair, 0);
  EXPECT_EQ(c.verdict, Verdict::invalid);
}

}  // namespace
}  // namespace regrasp
