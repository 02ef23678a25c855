// The sampled rule on the finger locus of a simple polygon (locus_sampling.hpp): on a convex
// polygon it is the sampled checker's, and on the independent implementation's simple polygons
// its dense sampling finds the exact verdict of the regrasps that cross no notch.
#include "regrasp/sampled/locus_sampling.hpp"

#include <gtest/gtest.h>

#include "model_fixtures.hpp"
#include "nonconvex_cases.hpp"
#include "regrasp/io/builtin_data.hpp"
#include "regrasp/model/finger_mapping.hpp"
#include "regrasp/model/random.hpp"
#include "regrasp/model/regrasp_motion.hpp"
#include "regrasp/plan/random_grasps.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace regrasp {
namespace {

TEST(LocusSampling, OnAConvexPolygonItIsTheSampledCheckersRegrasps) {
  const Problem problem(*builtin_polygon("P1"), FingerRadius::relative(Rational(25)));
  const sampled::SampledChecker checker(problem, 0.95);
  const FingerLocus locus = finger_locus(problem.polygon.vertices(), problem.radius);
  Rng rng(3);
  const GeneratedGrasps g = generate_valid_grasps(checker, 40, rng, 100000);
  int valid = 0, sequential_valid = 0;
  for (std::size_t k = 0; k + 1 < g.grasps.size(); ++k) {
    const Grasp& a = g.grasps[k];
    const Grasp& b = g.grasps[k + 1];
    const RegraspMotion motion = RegraspMotion::make(a, b, {0, 1, 2, 3}, Interpolation::shortest);
    const bool expected = checker.check_parallel(motion).verdict == Verdict::valid;
    std::array<double, 4> from{}, to{};
    for (std::size_t i = 0; i < 4; ++i) from[i] = a[i].parameter().value, to[i] = b[i].parameter().value;
    const auto got = sampled::sample_locus_parallel_regrasp(problem.polygon.vertices(), problem.radius, locus, from, to,
                                                            Interpolation::shortest, 0.95);
    EXPECT_EQ(got.valid, expected) << k;
    // And one at a time, in a few of the 24 orders.
    for (const Order& order : {Order{0, 1, 2, 3}, Order{3, 1, 0, 2}, Order{2, 3, 1, 0}}) {
      const bool sequential = checker.check_sequential(motion, order).verdict == Verdict::valid;
      EXPECT_EQ(sampled::sample_locus_sequential_regrasp(problem.polygon.vertices(), problem.radius, locus, from, to,
                                                         Interpolation::shortest, order, 0.95)
                    .valid,
                sequential)
          << k;
      sequential_valid += sequential;
    }
    EXPECT_EQ(got.samples,
              sampled::sample_intervals(parallel_stage(motion).travel_length(problem.boundary), problem.radius, 0.95))
        << k;
    valid += expected;
  }
  EXPECT_GT(valid, 0);
  EXPECT_LT(valid, 39);
  EXPECT_GT(sequential_valid, 0);
  EXPECT_LT(sequential_valid, 3 * 39);
}

TEST(LocusSampling, DenseSamplesFindTheExactVerdictOfConformanceRegraspsThatCrossNoNotch) {
  std::size_t checked = 0;
  test::for_each_nonconvex_case([&](const test::NonconvexCase& c) {
    if (c.query["query"] != "regrasp" || c.expected["notch"].get<bool>()) return;
    const auto got = sampled::sample_locus_parallel_regrasp(
        c.vertices, c.r, finger_locus(c.vertices, c.r), c.query["from"].get<std::array<double, 4>>(),
        c.query["to"].get<std::array<double, 4>>(), Interpolation::shortest, 0.9999);
    EXPECT_EQ(got.valid ? "valid" : "invalid", c.expected["verdict"].get<std::string>()) << c.query["id"];
    ++checked;
  });
  EXPECT_EQ(checked, 12u);  // 6 valid, 6 invalid
}

}  // namespace
}  // namespace regrasp
