// The built-in narrow passage does what its description says: P1 at r = d/25 gets level
// through the 12.5 gap only with some grasps. A body crossing the wall (x = 49-51) level, at one
// orientation and one height, passes every part of itself through the gap at that height, so
// its height (extent in y) there must be below 12.5; a grasp whose least height over all
// orientations is above 12.5 cannot cross level. It is not proved that it cannot cross at all:
// tilting and sliding on the way, its parts may pass the gap at different heights, and the part
// of it within the wall's thickness when its vertex mean crosses x = 50 is lower than 12.5 at
// some orientation (body_extent.hpp says why that part is what a proof would need).
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "regrasp/model/environment.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/model/grasp.hpp"
#include "regrasp/io/json_format.hpp"
#include "regrasp/model/placement.hpp"
#include "regrasp/plan/random_grasps.hpp"
#include "regrasp/sampled/sampled_checker.hpp"
#include "body_extent.hpp"
#include "builtin_data.hpp"

namespace regrasp {
namespace {

Problem p1() {
  return {Polygon(polygon_from_json(test::builtin_data("polygons/P1.json"), "P1")),
          FingerRadius::relative(Rational(25))};
}

constexpr double kWhole = std::numeric_limits<double>::infinity();

// The body turned to θ with its y-extent centred in the gap, at the wall's middle x = 50.
Placement centred_in_gap(const Problem& problem, const std::array<double, 4>& fingers, double theta) {
  const test::Span s = test::vertical_span(problem, fingers, theta);
  return {50, 20 - (s.lo + s.hi) / 2, theta};
}

constexpr double kGap = 12.5;

TEST(NarrowPassage, IsAThinWallWithAGapTwelveAndAHalfWide) {
  const Environment e = environment_from_json(test::builtin_data("environments/narrow_passage.json"), "narrow_passage");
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
// every orientation, so it cannot pass level, for either backend. Within the wall's thickness
// about its vertex mean it is only some 10.9 high at its lowest, so that it cannot pass at all is
// not proved (and not claimed).
TEST(NarrowPassage, TheReadmeGraspCannotPassLevelInAnyOrientation) {
  const Problem problem = p1();
  const Grasp g = {FingerParameter::make(0.1654, "f0"), FingerParameter::make(0.3491, "f1"),
                   FingerParameter::make(0.5813, "f2"), FingerParameter::make(0.6663, "f3")};
  EXPECT_EQ(exact::ExactChecker(problem).check_grasp(g).verdict, Verdict::valid);
  const test::LeastExtent least = test::least_extent(problem, parameter_values(g), kWhole);
  EXPECT_NEAR(least.extent, 13.14, 0.01);
  EXPECT_GT(least.bound, kGap);
  EXPECT_LT(test::least_extent(problem, parameter_values(g), 1).extent, 11);
  // Centred in the gap at its best orientation, it touches both walls.
  const Environment e = environment_from_json(test::builtin_data("environments/narrow_passage.json"), "narrow_passage");
  EXPECT_EQ(exact::ExactChecker(problem)
                .motion_validator(0.1)
                ->check_body(e, centred_in_gap(problem, parameter_values(g), least.theta), parameter_values(g))
                .clearance,
            Clearance::collides);
}

// Of 50 random grasps, about two in three are low enough to pass level; the lowest one, turned to its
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
    const test::LeastExtent least = test::least_extent(problem, parameter_values(grasps[i]), kWhole);
    pass += least.extent < kGap;
    blocked += least.bound > kGap;
    if (!lowest || least.extent < lowest->first) lowest = {least.extent, i};
  }
  EXPECT_EQ(pass + blocked, 50);
  EXPECT_GE(pass, 25);
  EXPECT_GE(blocked, 10);
  const auto f = parameter_values(grasps[lowest->second]);
  const Environment e = environment_from_json(test::builtin_data("environments/narrow_passage.json"), "narrow_passage");
  EXPECT_LT(lowest->first, 11.5);
  EXPECT_EQ(exact::ExactChecker(problem)
                .motion_validator(0.1)
                ->check_body(e, centred_in_gap(problem, f, test::least_extent(problem, f, kWhole).theta), f)
                .clearance,
            Clearance::free);
}

}  // namespace
}  // namespace regrasp
