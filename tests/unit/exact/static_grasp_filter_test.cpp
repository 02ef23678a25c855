// The exact backend's static grasp filter (exact/src/static_grasp_filter.cpp,
// proofs/static_grasp_filter.md): every sign it gives is the sign of the exact condition, checked
// against Arb balls at 256 bits on random grasps of convex polygons, on grasps at the features'
// junctions and on grasps whose conditions are exactly or nearly zero; and it decides nearly
// every random grasp (else it would only cost time).
#include "static_grasp_filter.hpp"

#include <gtest/gtest.h>

#include "certified_boundary.hpp"
#include "problem_geometry.hpp"
#include "model_fixtures.hpp"
#include "regrasp/io/builtin_data.hpp"
#include "regrasp/model/form_closure.hpp"
#include "regrasp/model/random.hpp"

namespace regrasp {
namespace {

using exact::Ball;
using exact::CertifiedBoundary;
using exact::StaticGraspFilter;

// The ten conditions at parameters given as doubles, in Arb at 256 bits.
std::array<Ball, kConditionCount> ball_conditions(const CertifiedBoundary& b, const std::array<double, 4>& s) {
  std::array<exact::FingerEnclosure, 4> f;
  for (int i = 0; i < 4; ++i) f[i] = b.enclose(exact_rational(s[i]), exact_rational(s[i]));
  std::array<WrenchT<Ball>, 4> w;
  for (int i = 0; i < 4; ++i) w[i] = make_wrench(f[i].contact.x, f[i].contact.y, f[i].normal.x, f[i].normal.y);
  std::array<Ball, kConditionCount> out;
  const CofactorMinors<Ball> minors(w);
  for (int k = 0; k < 4; ++k) out[k] = minors.cofactor(k);
  const Ball four_r2 = Ball::of(Rational(4), 256) * b.radius() * b.radius();
  for (int q = 0; q < 6; ++q) {
    const auto& pr = kFingerPairs[q];
    const Ball dx = f[pr[0]].centre.x - f[pr[1]].centre.x, dy = f[pr[0]].centre.y - f[pr[1]].centre.y;
    out[4 + q] = dx * dx + dy * dy - four_r2;
  }
  return out;
}

// Every sign the filter gives is the balls' (which are certain wherever the filter is: a
// condition the balls leave open at 256 bits is within 10^-70 of zero), and every condition
// farther from zero than twice its bound has one (its double is then beyond the bound). How many
// conditions it gave a sign; −1 when it refused the grasp.
int expect_agreement(const StaticGraspFilter& filter, const CertifiedBoundary& b256, const std::array<double, 4>& s) {
  StaticGraspFilter::Signs quick;
  if (!filter.signs(s, quick)) return -1;
  const std::array<Ball, kConditionCount> exact = ball_conditions(b256, s);
  int decided = 0;
  for (int c = 0; c < kConditionCount; ++c) {
    const std::string at = "condition " + std::to_string(c) + " at " + std::to_string(s[0]) + ", " +
                           std::to_string(s[1]) + ", " + std::to_string(s[2]) + ", " + std::to_string(s[3]);
    if (std::fabs(exact[c].mid()) > 2 * filter.bounds()[c]) {
      // Beyond twice its bound, the double is beyond the bound.
      EXPECT_NE(quick[c], Sign::undecided) << at;
    }
    if (quick[c] == Sign::undecided) continue;
    ++decided;
    if (quick[c] == Sign::zero)  // an exact zero (parallel edges): the balls only hold it
      EXPECT_TRUE(exact[c].sign() == Sign::undecided || exact[c].sign() == Sign::zero) << at;
    else
      EXPECT_EQ(quick[c], exact[c].sign()) << at;
  }
  return decided;
}

TEST(StaticGraspFilter, TheSeriesCoefficientsAreTheNearestDoubles) {
  for (int k = 1; k <= 4; ++k) {
    EXPECT_EQ(StaticGraspFilter::kCosCoefficient[k], 1.0 / ((2 * k - 1) * (2 * k)));
    EXPECT_EQ(StaticGraspFilter::kSinCoefficient[k], 1.0 / ((2 * k) * (2 * k + 1)));
  }
}

TEST(StaticGraspFilter, RandomGraspsOfConvexPolygonsAreDecidedAsTheBallsDecideThem) {
  Rng rng(35);
  for (const char* name : {"P1", "P2", "P3", "P4"})
    for (const char* factor : {"25", "75", "2"}) {
      const Problem p(*builtin_polygon(name), FingerRadius::relative(Rational(factor)));
      const exact::ProblemGeometry geometry(p, {64, 256});
      const CertifiedBoundary& b256 = geometry.boundary(256);
      const StaticGraspFilter& filter = geometry.static_grasp();
      ASSERT_TRUE(filter.usable());
      int refused = 0, grasps = 300;
      for (int k = 0; k < grasps; ++k) {
        const std::array<double, 4> s{rng.uniform01(), rng.uniform01(), rng.uniform01(), rng.uniform01()};
        refused += expect_agreement(filter, b256, s) < 0;
      }
      // A random position is near a junction (within ~10^-13 of L) about never.
      EXPECT_EQ(refused, 0) << name << " d/" << factor;
    }
}

TEST(StaticGraspFilter, FingersAtTheJunctionsAreLeftToTheIntervalsOrDecidedRightly) {
  const Problem p(*builtin_polygon("P2"), FingerRadius::relative(Rational(25)));
  const exact::ProblemGeometry geometry(p, {64, 256});
  const CertifiedBoundary &b64 = geometry.boundary(64), &b256 = geometry.boundary(256);
  const StaticGraspFilter& filter = geometry.static_grasp();
  for (std::size_t m = 1; m < b64.features().size(); ++m) {
    const double sigma = b64.features()[m].start.mid() / b64.length().mid();
    // At the junction's own parameter (within a few ulps of its position): which feature holds
    // the finger is beyond the doubles, so the finger is refused.
    EXPECT_LT(expect_agreement(filter, b256, {sigma, 0.3, 0.55, 0.8}), 0) << "junction " << m;
    // A little farther, the feature is certain and the grasp decided, rightly.
    for (const double d : {-1e-14, -1e-15, 1e-15, 1e-14, 1e-12})
      EXPECT_GE(expect_agreement(filter, b256, {sigma + d, 0.3, 0.55, 0.8}), 0) << "junction " << m << ", " << d;
  }
}

TEST(StaticGraspFilter, ConditionsThatAreZeroAreNeverGivenASign) {
  // The rectangle [0,4]×[0,2] at r = 1/10: three fingers on the parallel bottom and top edges
  // make the cofactor of the fourth exactly zero (proofs/parallel_contacts.md), whatever the
  // positions; two fingers 2r apart along the bottom edge touch. L = 12 + π/5.
  const Problem p = test::problem_with_radius(test::rectangle_4x2(), "1/10");
  const exact::ProblemGeometry geometry(p, {64, 256});
  const CertifiedBoundary &b64 = geometry.boundary(64), &b256 = geometry.boundary(256);
  const StaticGraspFilter& filter = geometry.static_grasp();
  const double L = b64.length().mid();
  Rng rng(7);
  for (int k = 0; k < 200; ++k) {
    const double x0 = 0.5 + 3 * rng.uniform01(), x1 = 0.5 + 3 * rng.uniform01(), x2 = 0.5 + 3 * rng.uniform01();
    const double q = 3.141592653589793 / 20;  // a quarter arc's length
    // Fingers 0 and 1 on the bottom edge, 2 on the top (x measured from the right), 3 on the right.
    const std::array<double, 4> s{x0 / L, x1 / L, (6 + 2 * q + (4 - x2)) / L, (4 + q + 1) / L};
    StaticGraspFilter::Signs quick;
    if (!filter.signs(s, quick)) continue;
    EXPECT_EQ(quick[3], Sign::zero) << "cofactor 3 is exactly zero";
    expect_agreement(filter, b256, s);
    // Fingers 0 and 1 exactly 2r apart (up to the parameters' rounding).
    const std::array<double, 4> touch{x0 / L, (x0 + 0.2) / L, s[2], s[3]};
    expect_agreement(filter, b256, touch);
    if (filter.signs(touch, quick)) {
      EXPECT_EQ(quick[4], Sign::undecided) << "fingers 0 and 1 touch, to 1e-16";
    }
    // Fingers 0 (bottom) and 2 (top) at one x: their normals' lines coincide and the cofactor of
    // finger 3 (left) is zero but for the parameters' rounding, with no parallel-edge rule for it.
    const std::array<double, 4> opposite{x0 / L, s[3], (6 + 2 * q + (4 - x0)) / L, (10 + 3 * q + (2 - 1.3)) / L};
    int decided = expect_agreement(filter, b256, opposite);
    if (decided >= 0 && filter.signs(opposite, quick)) {
      EXPECT_EQ(quick[3], Sign::undecided) << "the cofactor is below 1e-12";
    }
  }
}

// The hardest grasps for a bound: a finger moved, by bisection in double, to where one of the
// conditions changes sign — within an ulp of its zero — on every built-in convex polygon. The
// filter must leave that condition undecided or give the balls' sign.
TEST(StaticGraspFilter, GraspsBisectedOntoAZeroOfEachConditionAreNeverMisjudged) {
  Rng rng(3535);
  for (const char* name : {"P1", "P2", "P3", "P4"}) {
    const Problem p(*builtin_polygon(name), FingerRadius::relative(Rational(25)));
    const exact::ProblemGeometry geometry(p, {64, 256});
    const CertifiedBoundary& b256 = geometry.boundary(256);
    const StaticGraspFilter& filter = geometry.static_grasp();
    int bisected = 0;
    for (int k = 0; k < 60; ++k) {
      std::array<double, 4> lo{rng.uniform01(), rng.uniform01(), rng.uniform01(), rng.uniform01()};
      std::array<double, 4> hi = lo;
      const auto finger = static_cast<std::size_t>(k % 4);
      hi[finger] = std::fmod(lo[finger] + 0.02, 1.0);
      StaticGraspFilter::Signs a, b;
      if (!filter.signs(lo, a) || !filter.signs(hi, b)) continue;
      for (int c = 0; c < kConditionCount; ++c) {
        if (a[c] == Sign::undecided || b[c] == Sign::undecided || a[c] == b[c] || a[c] == Sign::zero) continue;
        // A sign change of condition c between the two: bisect the finger's parameter onto it.
        std::array<double, 4> u = lo, v = hi;
        for (int step = 0; step < 60; ++step) {
          std::array<double, 4> mid = u;
          mid[finger] = u[finger] + (v[finger] - u[finger]) / 2;
          StaticGraspFilter::Signs m;
          if (!filter.signs(mid, m) || m[c] == Sign::undecided) {
            u = mid;
            break;
          }
          (m[c] == a[c] ? u : v) = mid;
        }
        expect_agreement(filter, b256, u);
        expect_agreement(filter, b256, v);
        ++bisected;
      }
    }
    EXPECT_GT(bisected, 20) << name;
  }
}

TEST(StaticGraspFilter, IsNotUsedForASimplePolygonsLocus) {
  const Problem p(*builtin_polygon("L"), FingerRadius::relative(Rational(25)));
  const exact::ProblemGeometry geometry(p, {64});
  const StaticGraspFilter& filter = geometry.static_grasp();
  EXPECT_FALSE(filter.usable());
  StaticGraspFilter::Signs quick;
  EXPECT_FALSE(filter.signs({0.1, 0.3, 0.5, 0.7}, quick));
}

}  // namespace
}  // namespace regrasp
