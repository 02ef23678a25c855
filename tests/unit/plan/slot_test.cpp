// The built-in slot does what its description says, for the L at r = 1/5 (d/25), which the
// README's plan carries through it. The wall (x = 18.5-21.5) is solid but for the open slot
// y = 8.25-11.75; a body from the left room (vertex mean at x < 18.5) to the right one crosses
// x = 20 with its vertex mean, and then the part of it within 3/2 of the mean in x lies in the
// slot, less than 3.5 tall (body_extent.hpp). So upright the L cannot cross without turning, and
// with the plan's start grasp it cannot cross at all: a path from it regrasps.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numbers>

#include "body_extent.hpp"
#include "builtin_data.hpp"
#include "recheck.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/io/json_format.hpp"
#include "regrasp/io/oracle.hpp"
#include "regrasp/model/environment.hpp"
#include "regrasp/model/grasp.hpp"

namespace regrasp {
namespace {

Problem the_l() {
  return {Polygon(polygon_from_json(test::builtin_data("polygons/L.json"), "L")), FingerRadius::relative(Rational(25))};
}

Grasp grasp(const std::array<double, 4>& f) {
  return {FingerParameter::make(f[0], "f0"), FingerParameter::make(f[1], "f1"), FingerParameter::make(f[2], "f2"),
          FingerParameter::make(f[3], "f3")};
}

constexpr double kSlot = 3.5, kHalfWall = 1.5;
// The README plan's start and goal grasp: on the bottom (1.38, 0), on the foot's top (3.62, 1),
// and on the arcs of the corners (1, 3) and (0, 0): tall along both diagonals.
constexpr std::array<double, 4> kTall = {0.091, 0.3959, 0.6883, 0.9931};
// A grasp on the L's four sides (bottom, right end, the foot's top, left side).
constexpr std::array<double, 4> kLow = {0.1082, 0.3284, 0.5313, 0.8594};

TEST(Slot, IsAWallThreeThickWithASlotThreeAndAHalfHigh) {
  const Environment e = environment_from_json(test::builtin_data("environments/slot.json"), "slot");
  ASSERT_EQ(e.obstacles().size(), 3u);
  const auto& lower = e.obstacles()[0].exact_vertices();
  const auto& upper = e.obstacles()[1].exact_vertices();
  EXPECT_EQ(lower[6].y, Rational(33, 4));
  EXPECT_EQ(lower[7].y, Rational(33, 4));
  EXPECT_EQ(upper[0].y, Rational(47, 4));
  EXPECT_EQ(upper[1].y, Rational(47, 4));
  EXPECT_EQ(upper[0].y - lower[6].y, Rational(7, 2));
  for (const auto& side : {lower[7], upper[0]}) EXPECT_EQ(side.x, Rational(37, 2));
  for (const auto& side : {lower[6], upper[1]}) EXPECT_EQ(side.x, Rational(43, 2));
}

// Turned by π/2 about its vertex mean (5/3, 4/3), the foot's corners (0,0), (4,0), (4,1), (1,1)
// go to (4/3, -5/3), (4/3, 7/3), (1/3, 7/3), (1/3, -2/3): a bar 1 wide and 4 tall within 3/2
// of the mean, with any grasp.
TEST(Slot, UprightTheLCannotCrossWithoutTurning) {
  const PlacedBody b = place_body(the_l(), kLow, {0, 0, std::numbers::pi / 2});
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_LE(std::abs(b.polygon[i].x), kHalfWall) << i;
    lo = std::min(lo, b.polygon[i].y), hi = std::max(hi, b.polygon[i].y);
  }
  EXPECT_NEAR(b.polygon[0].x, 4.0 / 3, 1e-12);
  EXPECT_NEAR(b.polygon[2].x, 1.0 / 3, 1e-12);
  EXPECT_NEAR(hi - lo, 4, 1e-12);
  EXPECT_GT(hi - lo, kSlot);
}

TEST(Slot, ThePlansGraspCannotCrossAtAll) {
  const Problem problem = the_l();
  EXPECT_EQ(exact::ExactChecker(problem).check_grasp(grasp(kTall)).verdict, Verdict::valid);
  const test::LeastExtent within = test::least_extent(problem, kTall, kHalfWall);
  EXPECT_NEAR(within.extent, 3.75, 0.01);
  EXPECT_GT(within.bound, kSlot);
}

// The low grasp is 3.06 tall at its best orientation (about 3.72 rad): moved level there through
// the slot's middle, from the left room to the right, it is free for the exact backend (and
// the independent re-checker agrees), so with it the crossing needs no regrasp.
TEST(Slot, AGraspOnTheSidesCrossesLevel) {
  const Problem problem = the_l();
  EXPECT_EQ(exact::ExactChecker(problem).check_grasp(grasp(kLow)).verdict, Verdict::valid);
  const test::LeastExtent whole = test::least_extent(problem, kLow, std::numeric_limits<double>::infinity());
  EXPECT_NEAR(whole.extent, 3.06, 0.01);
  const test::Span s = test::vertical_span(problem, kLow, whole.theta);
  const double y = 10 - (s.lo + s.hi) / 2;
  const nlohmann::json slot = test::builtin_data("environments/slot.json");
  const nlohmann::json q = {{"query", "move"},
                            {"polygon", test::builtin_data("polygons/L.json").at("vertices")},
                            {"radius", {{"factor", 25}}},
                            {"grasp", kLow},
                            {"environment", {{"bounds", slot.at("bounds")}, {"obstacles", slot.at("obstacles")}}},
                            {"from", {12, y, whole.theta}},
                            {"to", {28, y, whole.theta}}};
  const exact::ExactBackend backend;
  Oracle oracle(backend);
  const nlohmann::json a = oracle.answer(q);
  EXPECT_EQ(a.at("verdict"), "valid") << a.dump();
  EXPECT_EQ(recheck::check_move_answer(q, a), "") << a.dump();
}

}  // namespace
}  // namespace regrasp
