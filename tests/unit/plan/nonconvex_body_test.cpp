// docs/model.md §11 among obstacles: a body that is not convex. The L [0,3]² less (1,3]², r = d/75,
// vertex mean m = (4/3, 4/3), which lies in its notch: relative to m the lower arm is
// [−4/3, 5/3] × [−4/3, −1/3], the left arm [−4/3, −1/3] × [−4/3, 5/3], and the notch x, y > −1/3.
// The points of the L nearest m are the feet (1/3 away) on its two inner edges. The fingers stand
// on the outer edges (parameters 0.1, 0.2 on the bottom, 0.75 on the top, 0.9 on the left edge).
// Each move is asked through the oracle of both backends, and each exact answer is re-checked
// (tests/recheck/).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "recheck.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/io/oracle.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace regrasp {
namespace {

using nlohmann::json;

json move(const json& obstacle, const json& from, const json& to) {
  return {{"query", "move"},
          {"polygon", json::parse("[[0, 0], [3, 0], [3, 1], [1, 1], [1, 3], [0, 3]]")},
          {"radius", {{"factor", 75}}},
          {"grasp", {0.1, 0.2, 0.75, 0.9}},
          {"environment", {{"bounds", json::parse("[[-10, -10], [20, 20]]")}, {"obstacles", json::array({obstacle})}}},
          {"from", from},
          {"to", to}};
}

// The exact answer, re-checked by the independent checker.
json exact_answer(const json& q) {
  const exact::ExactBackend backend;
  Oracle oracle(backend);
  json a = oracle.answer(q);
  EXPECT_EQ(recheck::check_move_answer(q, a), "") << q.dump() << "\n" << a.dump();
  return a;
}

std::string sampled_verdict(const json& q, double sd) {
  const sampled::SampledBackend backend(0.95);
  Oracle oracle(backend, sd);
  return oracle.answer(q).at("verdict");
}

// The post [5, 5.2]² with the body's vertex mean at (5, 5): relative to m it is [0, 1/5]², in the
// notch, apart from both arms (and inside the L's convex hull, which a convex body would fill).
const json kPost = json::parse("[[5, 5], [5.2, 5], [5.2, 5.2], [5, 5.2]]");

TEST(NonConvexBody, ItsNotchHoldsAPostAndLetsItOutTheOpenWay) {
  // Out through the notch's mouth, diagonally away (the post moves by (2, 2) relative to m): free.
  const json out = move(kPost, {5, 5, 0}, {3, 3, 0});
  EXPECT_EQ(exact_answer(out)["verdict"], "valid");
  EXPECT_EQ(sampled_verdict(out, 0.1), "valid");
  // Into the notch's corner (the post moves by −(1/2, 1/2) relative to m): its corner (0, 0)
  // reaches the reflex vertex (−1/3, −1/3) at t = 2/3, exactly, where both inner edges stop it.
  const json in = move(kPost, {5, 5, 0}, {5.5, 5.5, 0});
  const json a = exact_answer(in);
  ASSERT_EQ(a["verdict"], "invalid") << a.dump();
  EXPECT_EQ(a["witness"]["part"], "polygon");
  EXPECT_LE(a["witness"]["first_contact"][0].get<double>(), 2.0 / 3);
  EXPECT_GE(a["witness"]["first_contact"][1].get<double>(), 2.0 / 3);
  EXPECT_EQ(sampled_verdict(in, 0.1), "invalid");
}

TEST(NonConvexBody, ATurnAboutTheMeanInItsNotchNeverMeetsAPostAtTheMean) {
  // The post's farthest corner is √2/5 ≈ 0.283 from m, the L's nearest points 1/3: more than a
  // whole turn (6.5 rad) passes it, for both backends.
  const json q = move(kPost, {5, 5, 0}, {5, 5, 6.5});
  EXPECT_EQ(exact_answer(q)["verdict"], "valid");
  EXPECT_EQ(sampled_verdict(q, 0.1), "valid");
}

// Turning counter-clockwise by φ, the lower arm's inner edge stays tangent to the circle of radius
// 1/3 about m at the direction −π/2 + φ, the arm on its far side: a point at radius ρ ∈ (1/3, 4/3)
// and direction β is inside the arm iff |β + π/2 − φ| ≤ arccos(1/(3ρ)) (its foot falling within
// the edge). A small triangle with a vertex at ρ = 0.345, β = 1.5 − π/2 and two at ρ = 0.36,
// β ± 0.01 is first met by its vertex at β − 0.01, at φ = 1.49 − arccos(1/1.08) = 1.1027, and
// left by φ = 1.51 + arccos(1/1.08) = 1.8973: over the turn Δ = 2, t ∈ [0.5513, 0.9487]. At
// sd = 1/2 (N = ⌈0.5 · 2 / 0.5⌉ = 2) the samples are at t = 0, 1/2, 1, where the triangle lies in
// the notch (0.49 rad from the edge's window): the samples step over it.
TEST(NonConvexBody, AnInnerEdgeSweepsThroughAPostBetweenTwoSamples) {
  auto at = [](double radius, double angle) {
    return json::array({5 + radius * std::cos(angle), 5 + radius * std::sin(angle)});
  };
  const double beta = 1.5 - std::numbers::pi / 2;
  const json post = json::array({at(0.345, beta), at(0.36, beta + 0.01), at(0.36, beta - 0.01)});
  const json q = move(post, {5, 5, 0}, {5, 5, 2});
  EXPECT_EQ(sampled_verdict(q, 0.5), "valid");
  const json a = exact_answer(q);
  ASSERT_EQ(a["verdict"], "invalid") << a.dump();
  EXPECT_EQ(a["witness"]["part"], "polygon");
  EXPECT_LE(a["witness"]["first_contact"][0].get<double>(), 0.5514);
  EXPECT_GE(a["witness"]["t"].get<double>(), 0.5513);
  EXPECT_LE(a["witness"]["t"].get<double>(), 0.9487);
  // Samples 0.02 rad apart (sd = 0.01) fall in the window.
  EXPECT_EQ(sampled_verdict(q, 0.01), "invalid");
}

}  // namespace
}  // namespace regrasp
