// The built-in narrow passage does what its description says: P1 at r = d/25 gets
// through the 12.5 gap only with some grasps. A body crossing the wall's line x = 49-51 inside
// the gap must fit between y = 13.75 and 26.25 at every instant, so its height (extent in y)
// at the orientation it crosses with must be below 12.5; a grasp whose least height over all
// orientations is above 12.5 cannot cross, and a path from it must regrasp.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <numbers>

#include "regrasp/model/environment.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/model/grasp.hpp"
#include "regrasp/io/json_format.hpp"
#include "regrasp/model/placement.hpp"
#include "regrasp/plan/random_grasps.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace regrasp {
namespace {

nlohmann::json data(const std::string& file) {
  std::ifstream in(std::string(REGRASP_DATA_DIR) + "/" + file);
  return nlohmann::json::parse(in);
}

Problem p1() {
  return {Polygon(polygon_from_json(data("polygons/P1.json"), "P1")), FingerRadius::relative(Rational(25))};
}

struct Span {
  double lo, hi;
};

// The body's extent in y at orientation θ, with its vertex mean at the origin.
Span vertical_span(const Problem& problem, const std::array<double, 4>& fingers, double theta) {
  const PlacedBody b = place_body(problem, fingers, {0, 0, theta});
  Span s{1e300, -1e300};
  for (const Vec2& v : b.polygon) s.lo = std::min(s.lo, v.y), s.hi = std::max(s.hi, v.y);
  for (const Vec2& c : b.centres)
    s.lo = std::min(s.lo, c.y - problem.radius), s.hi = std::max(s.hi, c.y + problem.radius);
  return s;
}

struct LeastHeight {
  double height;  ///< the least height on the grid
  double theta;   ///< where
  double bound;   ///< a lower bound of the height over all orientations
};

// Every point of the body turns about the origin, so its y changes at most at its distance ρ
// from it per radian and the height at most at 2ρ: between grid points h apart the height is
// at least the nearer grid value minus ρh.
LeastHeight least_height(const Problem& problem, const std::array<double, 4>& fingers) {
  const PlacedBody b = place_body(problem, fingers, {0, 0, 0});
  double rho = 0;
  for (const Vec2& v : b.polygon) rho = std::max(rho, norm(v));
  for (const Vec2& c : b.centres) rho = std::max(rho, norm(c));
  constexpr int steps = 7200;
  const double h = 2 * std::numbers::pi / steps;
  LeastHeight best{1e300, 0, 0};
  for (int k = 0; k < steps; ++k) {
    const Span s = vertical_span(problem, fingers, k * h);
    if (s.hi - s.lo < best.height) best.height = s.hi - s.lo, best.theta = k * h;
  }
  best.bound = best.height - rho * h;
  return best;
}

// The body turned to θ with its y-extent centred in the gap, at the wall's middle x = 50.
Placement centred_in_gap(const Problem& problem, const std::array<double, 4>& fingers, double theta) {
  const Span s = vertical_span(problem, fingers, theta);
  return {50, 20 - (s.lo + s.hi) / 2, theta};
}

constexpr double kGap = 12.5;

TEST(NarrowPassage, IsAThinWallWithAGapTwelveAndAHalfWide) {
  const Environment e = environment_from_json(data("environments/narrow_passage.json"), "narrow_passage");
  EXPECT_EQ(e.bounds().xmax, 100);
  EXPECT_EQ(e.bounds().ymax, 40);
  ASSERT_EQ(e.obstacles().size(), 2u);
  const auto lower = e.obstacles()[0].box(), upper = e.obstacles()[1].box();
  EXPECT_EQ(upper[1] - lower[3], kGap);
  for (const auto& box : {lower, upper}) {
    EXPECT_EQ(box[0], 49);
    EXPECT_EQ(box[2], 51);
  }
}

// The grasp docs/roadmaps.md's `regrasp plan` example starts and ends with: at least 13.1 high in
// every orientation, so it cannot pass, for either backend.
TEST(NarrowPassage, TheReadmeGraspCannotPassInAnyOrientation) {
  const Problem problem = p1();
  const Grasp g = {FingerParameter::make(0.1654, "f0"), FingerParameter::make(0.3491, "f1"),
                   FingerParameter::make(0.5813, "f2"), FingerParameter::make(0.6663, "f3")};
  EXPECT_EQ(exact::ExactChecker(problem).check_grasp(g).verdict, Verdict::valid);
  const LeastHeight least = least_height(problem, parameter_values(g));
  EXPECT_NEAR(least.height, 13.14, 0.01);
  EXPECT_GT(least.bound, kGap);
  // Centred in the gap at its best orientation, it touches both walls.
  const Environment e = environment_from_json(data("environments/narrow_passage.json"), "narrow_passage");
  EXPECT_EQ(exact::ExactChecker(problem)
                .motion_validator(0.1)
                ->check_body(e, centred_in_gap(problem, parameter_values(g), least.theta), parameter_values(g))
                .clearance,
            Clearance::collides);
}

// Of 50 random grasps, about two in three are low enough to pass; the lowest one, turned to its
// best orientation and centred in the gap, is collision-free for the exact checker, and every
// grasp is either certainly too high or low enough on the grid (none sits on the fence).
TEST(NarrowPassage, SomeGraspsPassAndOthersCannot) {
  const Problem problem = p1();
  const sampled::SampledChecker checker(problem, 0.95);
  Rng rng(1);
  const auto grasps = generate_valid_grasps(checker, 50, rng, 1000000).grasps;
  int pass = 0, blocked = 0;
  std::optional<std::pair<double, std::size_t>> lowest;
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    const LeastHeight least = least_height(problem, parameter_values(grasps[i]));
    pass += least.height < kGap;
    blocked += least.bound > kGap;
    if (!lowest || least.height < lowest->first) lowest = {least.height, i};
  }
  EXPECT_EQ(pass + blocked, 50);
  EXPECT_GE(pass, 25);
  EXPECT_GE(blocked, 10);
  const auto f = parameter_values(grasps[lowest->second]);
  const Environment e = environment_from_json(data("environments/narrow_passage.json"), "narrow_passage");
  EXPECT_LT(lowest->first, 11.5);
  EXPECT_EQ(exact::ExactChecker(problem)
                .motion_validator(0.1)
                ->check_body(e, centred_in_gap(problem, f, least_height(problem, f).theta), f)
                .clearance,
            Clearance::free);
}

}  // namespace
}  // namespace regrasp
