// docs/model.md §10: environments (validated), placements, and the body's collision question in double.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "model_fixtures.hpp"
#include "regrasp/io/builtin_data.hpp"
#include "regrasp/io/json_format.hpp"
#include "regrasp/decide/body_collision.hpp"
#include "regrasp/decide/swept_collision.hpp"
#include "regrasp/model/environment.hpp"
#include "regrasp/model/obstacle_index.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/model/random.hpp"
#include "regrasp/sampled/sampled_checker.hpp"
#include "regrasp/model/placement.hpp"

namespace regrasp {
namespace {

using test::points;

Environment scene(const char* text) { return environment_from_json(nlohmann::json::parse(text), "scene"); }

std::string error_of(const char* text) {
  try {
    scene(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Environment, ReadsBoundsAndObstaclesTurningClockwiseListsAround) {
  const Environment e = scene(R"({"bounds": [[0, 0], [10, "15/2"]],
                                 "obstacles": [[[1, 1], [1, 2], [2, 2], [2, 1]],
                                               [[4, 1], [8, 1], [8, 5], [7, 5], [7, 2], [5, 2], [5, 5], [4, 5]]]})");
  EXPECT_EQ(e.bounds().ymax, Rational(15, 2));
  ASSERT_EQ(e.obstacles().size(), 2u);
  EXPECT_TRUE(e.obstacles()[0].reversed());  // given clockwise
  EXPECT_TRUE(e.obstacles()[0].convex());
  EXPECT_FALSE(e.obstacles()[1].reversed());
  EXPECT_FALSE(e.obstacles()[1].convex());  // a U
  const auto box = e.obstacles()[1].box();
  EXPECT_EQ(box[0], 4);
  EXPECT_EQ(box[3], 5);
  // The JSON form reads back to the same environment.
  const Environment again = environment_from_json(environment_to_json(e), "again");
  EXPECT_EQ(again.obstacles()[1].exact_vertices(), e.obstacles()[1].exact_vertices());
}

TEST(Environment, ErrorsNameTheObstacleAndWhatIsWrong) {
  const std::vector<std::pair<const char*, const char*>> cases{
      {R"({"bounds": [[0, 0], [10, 10]], "obstacles": [[[1, 1], [3, 3], [3, 1], [1, 3]]]})",
       "obstacles[0]: edges 0 and 2 cross or touch"},
      {R"({"bounds": [[0, 0], [10, 10]], "obstacles": [[[1, 1], [2, 1], [2, 2]], [[1, 1], [2, 1], [1, 1]]]})",
       "obstacles[1]: vertex 2 (1, 1) repeats vertex 0"},
      {R"({"bounds": [[0, 0], [10, 10]], "obstacles": [[[1, 1], [2, 1], [3, 1], [2, 2]]]})",
       "vertex 1 (2, 1) is collinear"},
      {R"({"bounds": [[0, 0], [10, 10]], "obstacles": [[[1, 1], [12, 1], [2, 2]]]})",
       "obstacle 0 vertex 1 (12, 1) lies outside the bounds"},
      {R"({"bounds": [[0, 0], [0, 10]]})", "xmin < xmax"},
      {R"({"obstacles": []})", "\"bounds\""},
      {R"({"bounds": [[0, 0], [10, 10]], "obstacles": [[[1, 1], [2, 1]]]})", "at least 3"},
      // An edge touching a non-neighbouring vertex is not simple either.
      {R"({"bounds": [[0, 0], [10, 10]], "obstacles": [[[0, 0], [4, 0], [4, 4], [2, 0], [0, 4]]]})", "cross or touch"}};
  for (const auto& [text, message] : cases) EXPECT_NE(error_of(text).find(message), std::string::npos) << text;
}

// The obstacles' R-tree answers which boxes meet a query box (touching counts), in index order,
// as a scan over every box does: a 30 × 30 grid of unit boxes at even coordinates, and a random
// box of queries against the scan.
TEST(Environment, AnObstacleOfTenThousandVerticesIsValidatedAtOnce) {
  // A star of 5,000 points in exact rationals (its inner and outer vertices alternate): all pairs
  // of edges compared took 93 s at 4,000 vertices; the sweep takes milliseconds.
  const std::size_t n = 10000;
  std::vector<RationalPoint> v;
  for (std::size_t k = 0; k < n; ++k) {
    const double a = 2 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n);
    const double r = k % 2 ? 40 : 36;
    v.push_back({exact_rational(50 + r * std::cos(a)), exact_rational(50 + r * std::sin(a))});
  }
  const Obstacle star(v, "scene.obstacles[0]");
  EXPECT_EQ(star.size(), n);
  EXPECT_FALSE(star.convex());
  // One outer vertex pulled across the star's middle: its edges cross others.
  v[1] = {Rational(50 - 45), Rational(50)};
  const std::string m = [&] {
    try {
      Obstacle(v, "scene.obstacles[0]");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  }();
  EXPECT_NE(m.find("cross or touch"), std::string::npos) << m;
}

TEST(ObstacleIndex, FindsTheBoxesThatMeetAQueryAsAScanDoes) {
  std::vector<std::array<double, 4>> boxes;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j) boxes.push_back({2.0 * i, 2.0 * j, 2.0 * i + 1, 2.0 * j + 1});
  const ObstacleIndex index(boxes);
  // [1, 2] × [0, 0.5]: touches box (0, 0) at x = 1 and box (1, 0) at x = 2.
  EXPECT_EQ(index.meeting({1, 0, 2, 0.5}), (std::vector<int>{0, 30}));
  // Strictly between the columns: nothing.
  EXPECT_TRUE(index.meeting({1.25, -5, 1.75, 100}).empty());
  EXPECT_TRUE(ObstacleIndex().meeting({0, 0, 1, 1}).empty());
  Rng rng(7);
  for (int k = 0; k < 200; ++k) {
    const double x = 70 * rng.uniform01() - 5, y = 70 * rng.uniform01() - 5, w = 10 * rng.uniform01(),
                 h = 10 * rng.uniform01();
    const std::array<double, 4> q{x, y, x + w, y + h};
    std::vector<int> scan;
    for (std::size_t b = 0; b < boxes.size(); ++b)
      if (boxes[b][0] <= q[2] && q[0] <= boxes[b][2] && boxes[b][1] <= q[3] && q[1] <= boxes[b][3])
        scan.push_back(static_cast<int>(b));
    EXPECT_EQ(index.meeting(q), scan) << k;
  }
}

TEST(Placement, TurnsAboutTheVertexMeanThenMovesIt) {
  const Problem p = test::problem_with_radius(test::rectangle_4x2(), "1/4");
  EXPECT_EQ(vertex_mean(p.polygon), (RationalPoint{Rational(2), Rational(1)}));
  const std::array<double, 4> fingers{0.1, 0.3, 0.6, 0.8};
  const PlacedBody still = place_body(p, fingers, {2, 1, 0});
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(still.polygon[i].x, p.polygon.vertex(i).x);
    EXPECT_DOUBLE_EQ(still.polygon[i].y, p.polygon.vertex(i).y);
  }
  // A quarter turn about (2, 1), then moved to (10, 20): (0, 0) − (2, 1) = (−2, −1) ↦ (1, −2).
  const PlacedBody turned = place_body(p, fingers, {10, 20, std::numbers::pi / 2});
  EXPECT_NEAR(turned.polygon[0].x, 11, 1e-12);
  EXPECT_NEAR(turned.polygon[0].y, 18, 1e-12);
  // Fingers turn with the polygon: the same distance from the placement point.
  for (int f = 0; f < 4; ++f)
    EXPECT_NEAR(std::hypot(turned.centres[f].x - 10, turned.centres[f].y - 20),
                std::hypot(still.centres[f].x - 2, still.centres[f].y - 1), 1e-12);
}

// P1 is far from symmetric: the mean of its vertices and its area centroid are more than a unit
// apart, so a body turned about the wrong one is visibly elsewhere (docs/model.md §10: the mean
// of the vertices).
TEST(Placement, P1TurnsAboutTheMeanOfItsVerticesNotItsAreaCentroid) {
  const Problem p(*builtin_polygon("P1"), FingerRadius::relative(Rational(25)));
  const auto& v = p.polygon.exact_vertices();
  Rational mx = 0, my = 0, area2 = 0, cx = 0, cy = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const RationalPoint& a = v[i];
    const RationalPoint& b = v[(i + 1) % v.size()];
    mx += a.x, my += a.y;
    const Rational cross = a.x * b.y - b.x * a.y;
    area2 += cross, cx += (a.x + b.x) * cross, cy += (a.y + b.y) * cross;
  }
  mx /= static_cast<long>(v.size()), my /= static_cast<long>(v.size());
  cx /= 3 * area2, cy /= 3 * area2;
  EXPECT_EQ(vertex_mean(p.polygon), (RationalPoint{mx, my}));
  EXPECT_GT(std::hypot(to_double(mx - cx), to_double(my - cy)), 1.0);
  // Turned by θ about (mx, my) and moved there to (x, y): v ↦ (x, y) + R(θ)(v − mean).
  const double theta = 1.1, x = 30, y = -7;
  const PlacedBody b = place_body(p, {0.1, 0.3, 0.6, 0.8}, {x, y, theta});
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double dx = to_double(v[i].x - mx), dy = to_double(v[i].y - my);
    EXPECT_NEAR(b.polygon[i].x, x + std::cos(theta) * dx - std::sin(theta) * dy, 1e-9) << i;
    EXPECT_NEAR(b.polygon[i].y, y + std::sin(theta) * dx + std::cos(theta) * dy, 1e-9) << i;
  }
}

TEST(Placement, DistanceAndInterpolationFollowModelSection10) {
  EXPECT_DOUBLE_EQ(placement_distance({0, 0, 0}, {3, 4, 1}), 5.5);
  // Direct: the full angle difference; shortest: the wrapped one.
  const Placement a{0, 0, 0.1}, b{0, 0, 2 * std::numbers::pi - 0.1};
  EXPECT_NEAR(placement_distance(a, b), 0.5 * (2 * std::numbers::pi - 0.2), 1e-12);
  EXPECT_NEAR(placement_distance(a, b, Interpolation::shortest), 0.1, 1e-12);
  const Placement mid = interpolate({0, 0, 0}, {2, 4, 1}, 0.5);
  EXPECT_EQ(mid, (Placement{1, 2, 0.5}));
  EXPECT_NEAR(interpolate(a, b, 0.5, Interpolation::shortest).theta, 0.0, 1e-12);
  EXPECT_EQ(interpolate(a, b, 1.0), b);
}

// docs/model.md §10: the shorter rotation's whole turns k are decided exactly, with π enclosed.
// The cases are the two wraps where the double reduction (std::remainder on the rounded
// difference) took the wrong k; their truths computed with π to 100 digits.
TEST(Placement, ShortestTurnTakesTheExactWholeTurns) {
  auto expect_turn = [](double from, double to, int sign, const char* why) {
    const Placement a{0, 0, from}, b{0, 0, to};
    const Turn t = turn_between(a, b, Interpolation::shortest);
    EXPECT_LE(t.enclosure[0], t.value) << why;
    EXPECT_LE(t.value, t.enclosure[1]) << why;
    EXPECT_LE(t.enclosure[1] - t.enclosure[0], 2 * std::nextafter(std::numbers::pi, 4.0) - 2 * std::numbers::pi) << why;
    // A half turn, the way the exact k says (both ends of the enclosure on that side).
    for (double end : t.enclosure) {
      EXPECT_GT(sign * end, 3.14159265358979) << why;
      EXPECT_LE(std::fabs(end), std::nextafter(std::numbers::pi, 4.0)) << why;
    }
    EXPECT_EQ(turn_value(a, b, Interpolation::shortest), t.value) << why;
    EXPECT_DOUBLE_EQ(placement_distance(a, b, Interpolation::shortest), 0.5 * std::fabs(t.value)) << why;
    EXPECT_EQ(interpolate(a, b, 0.5, Interpolation::shortest).theta, from + 0.5 * t.value) << why;
  };
  // θ_b − θ_a = π + 9.96e-17 exactly (rounded to fl(π) < π): k = 1, clockwise just under π.
  expect_turn(-1.5707963267948966, 1.5707963267948968, -1, "the wrap at π");
  expect_turn(1.5707963267948968, -1.5707963267948966, 1, "the wrap at −π");
  // θ_b − θ_a = 33π − 4.89e-16: k = 16, counter-clockwise just under π (the double took 17).
  expect_turn(0.0, 103.67255756846318, 1, "the wrap at 33π");
  expect_turn(-51.83627878423159, 51.83627878423159, 1, "the wrap at 33π, from −33π/2");
  expect_turn(0.0, -103.67255756846318, -1, "the wrap at −33π");
}

TEST(Placement, TurnEnclosesTheExactDifference) {
  // Direct: θ_b − θ_a = fl(π) + 2^-52 exactly, between two doubles; the value is its rounding.
  const Placement a{0, 0, -1.5707963267948966}, b{0, 0, 1.5707963267948968};
  const Turn direct = turn_between(a, b, Interpolation::direct);
  EXPECT_EQ(direct.value, b.theta - a.theta);
  EXPECT_EQ(direct.enclosure[0], std::numbers::pi);
  EXPECT_EQ(direct.enclosure[1], std::nextafter(std::numbers::pi, 4.0));
  // No turn: exactly zero either way.
  for (Interpolation r : {Interpolation::direct, Interpolation::shortest}) {
    const Turn none = turn_between(b, b, r);
    EXPECT_EQ(none.enclosure[0], 0.0);
    EXPECT_EQ(none.enclosure[1], 0.0);
  }
  // Far from the origin the whole turns are many, and the difference overflows a double: the
  // shorter turn is still within [−π, π] and ≡ θ_b − θ_a (mod 2π) where that can be checked.
  const Turn far = turn_between({0, 0, -1e308}, {0, 0, 1.7e308}, Interpolation::shortest);
  EXPECT_GE(far.enclosure[0], -std::nextafter(std::numbers::pi, 4.0));
  EXPECT_LE(far.enclosure[1], std::nextafter(std::numbers::pi, 4.0));
  EXPECT_LE(far.enclosure[1] - far.enclosure[0], 1e-15);
  for (double to : {7.0, -7.0, 1e6 + 0.5, -12345.678}) {
    const Turn t = turn_between({0, 0, 0.25}, {0, 0, to}, Interpolation::shortest);
    const double whole = (to - 0.25 - t.value) / (2 * std::numbers::pi);
    EXPECT_NEAR(whole, std::round(whole), 1e-9) << to;
    EXPECT_LE(std::fabs(t.value), std::numbers::pi) << to;
  }
}

// The 2 × 2 square [0,2]², r = 1/4, with a finger at the middle of each edge: centres (1, −1/4),
// (9/4, 1), (1, 9/4), (−1/4, 1) at the identity placement about its mean (1, 1).
struct SquareScene {
  Problem problem = test::problem_with_radius(Polygon(points({{"0", "0"}, {"2", "0"}, {"2", "2"}, {"0", "2"}})), "1/4");
  std::array<double, 4> fingers{};
  Placement home{1, 1, 0};
  SquareScene() {
    const double arc = problem.radius * std::numbers::pi / 2;  // a quarter circle at each corner
    for (int k = 0; k < 4; ++k) fingers[k] = test::at_length(problem, 2 * k + k * arc + 1);
  }
  const Checker* checker = nullptr;  // null: double_body_collision
  CollisionAnswer at(const std::string& obstacles, const char* bounds = "[[-10, -10], [10, 10]]",
                     const Placement* where = nullptr) const {
    const std::string text = std::string(R"({"bounds": )") + bounds + R"(, "obstacles": )" + obstacles + "}";
    const Environment e = scene(text.c_str());
    return checker ? checker->motion_validator(0.1)->check_body(e, where ? *where : home, fingers)
                   : double_body_collision(problem, e, where ? *where : home, fingers);
  }
};

// The same scenes for the double question and for both backends.
class BodyCollision : public ::testing::TestWithParam<int> {};

TEST_P(BodyCollision, HandMadeScenes) {
  SquareScene s;
  const sampled::SampledChecker sampled(s.problem, 0.95);
  const exact::ExactChecker exact(s.problem);
  s.checker = GetParam() == 0 ? nullptr : GetParam() == 1 ? static_cast<const Checker*>(&sampled) : &exact;
  const PlacedBody b = place_body(s.problem, s.fingers, s.home);
  EXPECT_NEAR(b.centres[0].x, 1, 1e-12);
  EXPECT_NEAR(b.centres[0].y, -0.25, 1e-12);
  EXPECT_NEAR(b.centres[2].y, 2.25, 1e-12);

  EXPECT_EQ(s.at("[]").clearance, Clearance::free);
  EXPECT_EQ(s.at("[[[5, 5], [6, 5], [6, 6]]]").clearance, Clearance::free);  // far away
  // Overlapping the polygon: obstacle 0, the polygon.
  auto a = s.at("[[[1, 1], [3, 1], [3, 3]]]");
  EXPECT_EQ(a.clearance, Clearance::collides);
  EXPECT_EQ(a.obstacle, 0);
  EXPECT_EQ(a.part, -1);
  // Touching counts: an obstacle sharing the edge x = 2 from y = 0.5 to 1.5 meets the polygon
  // (and finger 1's disc covers that edge's middle too; the polygon is checked first).
  a = s.at("[[[2, 0.5], [3, 0.5], [3, 1.5], [2, 1.5]]]");
  EXPECT_EQ(a.clearance, Clearance::collides);
  EXPECT_EQ(a.part, -1);
  // Below the square: only finger 0's disc reaches y = −0.15 (its lowest point is y = −0.5).
  a = s.at("[[[0.5, -1], [1.5, -1], [1, -0.4]]]");
  EXPECT_EQ(a.clearance, Clearance::collides);
  EXPECT_EQ(a.part, 0);
  EXPECT_EQ(s.at("[[[0.5, -1], [1.5, -1], [1, -0.6]]]").clearance, Clearance::free);
  // Finger 0's disc (centre (1, −1/4), r = 1/4) touching an obstacle's top edge y = −1/2 at
  // (1, −1/2): the squared distance minus r² is exactly zero, and touching is a collision.
  a = s.at("[[[0.5, -1], [1.5, -1], [1.5, -0.5], [0.5, -0.5]]]");
  EXPECT_EQ(a.clearance, Clearance::collides);
  EXPECT_EQ(a.part, 0);
  // A small obstacle inside the polygon, and a big one around the whole body.
  EXPECT_EQ(s.at("[[[0.9, 0.9], [1.1, 0.9], [1, 1.1]]]").clearance, Clearance::collides);
  a = s.at("[[[-5, -5], [5, -5], [5, 5], [-5, 5]]]");
  EXPECT_EQ(a.clearance, Clearance::collides);
  EXPECT_EQ(a.part, -1);
  // A U around the body, clear of it: the disc centres are inside the U's hull, not in the U.
  EXPECT_EQ(s.at("[[[-3, -3], [5, -3], [5, 5], [4, 5], [4, -2], [-2, -2], [-2, 5], [-3, 5]]]").clearance,
            Clearance::free);
  // The boundary: the polygon touching it, or a disc crossing it.
  a = s.at("[]", "[[0, -1], [5, 5]]");
  EXPECT_EQ(a.clearance, Clearance::collides);
  EXPECT_EQ(a.obstacle, -1);
  EXPECT_EQ(a.part, -1);
  a = s.at("[]", "[[-1, -0.4], [5, 5]]");  // finger 0 reaches y = −0.5
  EXPECT_EQ(a.clearance, Clearance::collides);
  EXPECT_EQ(a.obstacle, -1);
  EXPECT_EQ(a.part, 0);
  EXPECT_EQ(s.at("[]", "[[-1, -0.6], [5, 5]]").clearance, Clearance::free);
  // Turned by a quarter turn and moved: finger 0 now points along +x, at (x + 5/4, y).
  const Placement turned{5, 5, std::numbers::pi / 2};
  a = s.at("[[[6.4, 4], [7, 4], [7, 6], [6.4, 6]]]", "[[-10, -10], [10, 10]]", &turned);
  EXPECT_EQ(a.clearance, Clearance::collides);
  EXPECT_EQ(a.part, 0);
  EXPECT_EQ(s.at("[[[6.6, 4], [7, 4], [7, 6], [6.6, 6]]]", "[[-10, -10], [10, 10]]", &turned).clearance,
            Clearance::free);
}

INSTANTIATE_TEST_SUITE_P(DoubleSampledExact, BodyCollision, ::testing::Values(0, 1, 2));

// Random placements of P2-like bodies among random triangles: the certified answer agrees with
// the double one (no placement grazes an obstacle to within rounding), is never degenerate, and
// is settled by its double-interval filter.
TEST(BodyCollision, ExactAgreesWithDoubleOnRandomPlacements) {
  const Problem p = test::problem_with_radius(
      Polygon(points({{"0", "0"}, {"16", "0"}, {"17", "7"}, {"14", "13"}, {"8", "16"}, {"2", "14"}, {"-1", "8"}})),
      "1");
  const exact::ExactChecker exact(p);
  Rng rng(11);
  nlohmann::json obstacles = nlohmann::json::array();
  for (int k = 0; k < 12; ++k) {
    const double x = 10 + 80 * rng.uniform01(), y = 10 + 80 * rng.uniform01();
    obstacles.push_back({{x, y}, {x + 6, y + 1}, {x + 2, y + 5}});
  }
  const Environment e = environment_from_json({{"bounds", {{0, 0}, {100, 100}}}, {"obstacles", obstacles}}, "random");
  int collisions = 0, free = 0;
  for (int k = 0; k < 1500; ++k) {
    const Placement pl{100 * rng.uniform01(), 100 * rng.uniform01(), 2 * std::numbers::pi * rng.uniform01()};
    std::array<double, 4> f{rng.uniform01(), rng.uniform01(), rng.uniform01(), rng.uniform01()};
    const CollisionAnswer d = double_body_collision(p, e, pl, f), x = exact.motion_validator(0.1)->check_body(e, pl, f);
    ASSERT_EQ(x.clearance, d.clearance) << k;
    EXPECT_EQ(x.obstacle, d.obstacle) << k;
    EXPECT_EQ(x.part, d.part) << k;
    EXPECT_EQ(x.precision, 53) << k;  // settled by the double-interval filter
    (d.clearance == Clearance::free ? free : collisions) += 1;
  }
  // Both kinds occur, and collisions with obstacles as well as with the boundary.
  EXPECT_GT(free, 100);
  EXPECT_GT(collisions, 100);
}

}  // namespace
}  // namespace regrasp

namespace regrasp {
namespace {

// proofs/swept_translation.md, claims 2–4, by hand in doubles (every value below is exact in
// binary): the square [−1, 1]² swept by (10, 0) from x = −5 (the region [−6, 6] × [−1, 1]), its
// discs (r = 1/4) at its edges' middles, their centres' paths at y = −5/4, 0, 5/4, 0. Indexed
// [target + 1][part + 1].
TEST(SweptCollision, EachPartsSweptRegionMeetsWhatItCrosses) {
  struct Exactly {
    double of(const Rational& q) const { return to_double(q); }
    Sign sign(double v) const { return sign_of(v); }
    std::array<double, 2> bounds(double v) const { return {v, v}; }
  };
  auto body_at = [](double x) {
    BodyGeometry<double> b;
    b.polygon = {{x - 1, -1}, {x + 1, -1}, {x + 1, 1}, {x - 1, 1}};
    b.centres = {{{x, -1.25}, {x + 1.25, 0}, {x, 1.25}, {x - 1.25, 0}}};
    b.radius = 0.25, b.squared_radius = 0.0625;
    return b;
  };
  auto swept_in = [&](const std::string& bounds, const std::string& obstacles) {
    const Environment e = environment_from_json(
        nlohmann::json::parse(R"({"bounds": )" + bounds + R"(, "obstacles": )" + obstacles + "}"), "swept");
    return swept_collision(body_at(-5), body_at(5), e, Exactly{});
  };
  const std::string wide = "[[-12, -12], [12, 12]]";
  // A wall x ∈ [0, 1/8], y ∈ [−9/8, 3/2] between the ends: of the polygon's region only the
  // vertices' paths (y = ±1) cross it — its corners lie above and below the region. The bottom

  const SweptPairs wall = swept_in(wide, "[[[0, -1.125], [0.125, -1.125], [0.125, 1.5], [0, 1.5]]]");
  EXPECT_EQ(wall[1][0], Truth::yes);
  EXPECT_EQ(wall[1][1], Truth::yes);
  EXPECT_EQ(wall[1][2], Truth::yes);
  EXPECT_EQ(wall[0][0], Truth::no);
  // A box inside the region: no path crosses it, the region holds its corners; the bottom
  // disc's path passes 3/4 below it.
  const SweptPairs box = swept_in(wide, "[[[0, -0.5], [0.5, -0.5], [0.5, 0.5], [0, 0.5]]]");
  EXPECT_EQ(box[1][0], Truth::yes);
  EXPECT_EQ(box[1][1], Truth::no);
  // Above everything: the top disc's capsule ends 1/2 below it.
  const SweptPairs above = swept_in(wide, "[[[-3, 2], [3, 2], [3, 3], [-3, 3]]]");
  for (std::size_t part = 0; part < 5; ++part) EXPECT_EQ(above[1][part], Truth::no) << part;
  // The workspace's side at x = 49/8: the polygon ends at 6 inside it, the right disc at 13/2 beyond.
  const SweptPairs side = swept_in("[[-12, -12], [6.125, 12]]", "[]");
  EXPECT_EQ(side[0][0], Truth::no);
  EXPECT_EQ(side[0][2], Truth::yes);
  EXPECT_EQ(side[0][3], Truth::no);
}

// A touch at coordinates no binary ball holds exactly: the triangle (0,0), (1,0), (0,1) turns
// about its mean (1/3, 1/3), so at (1/2, 1/2, 0) its corner sits at (1/6, 1/6), where an obstacle
// given in exact thirds touches it. At θ = 0 the polygon's coordinates are rational and the touch
// is decided exactly (a collision, precision 0). A finger's disc is placed through L, which holds
// π, but on the bottom edge its centre's height is rational: its disc, tangent to a box whose top
// is at 1/6 − 2r = 19/150, or to the workspace's bottom there, touches it exactly (parallel
// edges, proofs/swept_translation.md claim 9); balls alone only shrink around it.
TEST(BodyCollision, ATouchAtNonDyadicCoordinatesIsExactForThePolygonAndADiscOnAParallelEdge) {
  const Problem p = test::problem_with_radius(Polygon(points({{"0", "0"}, {"1", "0"}, {"0", "1"}})), "1/50");
  const exact::ExactChecker exact(p);
  const Environment e = environment_from_json(
      nlohmann::json::parse(R"({"bounds": [[-2, -2], [2, 2]], "obstacles": [[["1/6", "1/6"], [-1, 0], [0, -1]]]})"),
      "touch");
  // Fingers on the long edge, away from the touching corner.
  const std::array<double, 4> f{0.40, 0.45, 0.55, 0.60};
  const CollisionAnswer a = exact.motion_validator(0.1)->check_body(e, {0.5, 0.5, 0}, f);
  EXPECT_EQ(a.clearance, Clearance::collides);
  EXPECT_EQ(a.part, -1);
  EXPECT_EQ(a.precision, 0);
  // Moved by 2^-20 either way the answer is certain.
  EXPECT_EQ(exact.motion_validator(0.1)->check_body(e, {0.5 - 0x1p-20, 0.5 - 0x1p-20, 0}, f).clearance,
            Clearance::collides);
  EXPECT_EQ(exact.motion_validator(0.1)->check_body(e, {0.5 + 0x1p-20, 0.5 + 0x1p-20, 0}, f).clearance,
            Clearance::free);
  // Finger 0 on the bottom edge, its centre at y = 1/6 − 1/50, over the box's top at 19/150.
  const Environment under = environment_from_json(
      nlohmann::json::parse(
          R"({"bounds": [[-2, -2], [2, 2]], "obstacles": [[[0.3, "19/150"], [0.3, -1], [0.7, -1], [0.7, "19/150"]]]})"),
      "under");
  const std::array<double, 4> g{0.1, 0.45, 0.55, 0.60};
  const CollisionAnswer disc = exact.motion_validator(0.1)->check_body(under, {0.5, 0.5, 0}, g);
  EXPECT_EQ(disc.clearance, Clearance::collides);
  EXPECT_EQ(disc.part, 0);
  EXPECT_EQ(disc.obstacle, 0);
  EXPECT_EQ(disc.precision, 0);
  const Environment floor =
      environment_from_json(nlohmann::json::parse(R"({"bounds": [[-2, "19/150"], [2, 2]], "obstacles": []})"), "floor");
  const CollisionAnswer side = exact.motion_validator(0.1)->check_body(floor, {0.5, 0.5, 0}, g);
  EXPECT_EQ(side.clearance, Clearance::collides);
  EXPECT_EQ(side.part, 0);
  EXPECT_EQ(side.obstacle, -1);
  EXPECT_EQ(exact.motion_validator(0.1)->check_body(floor, {0.5, 0.5 + 0x1p-20, 0}, g).clearance, Clearance::free);
  EXPECT_EQ(exact.motion_validator(0.1)->check_body(under, {0.5, 0.5 + 0x1p-20, 0}, g).clearance, Clearance::free);
  EXPECT_EQ(exact.motion_validator(0.1)->check_body(under, {0.5, 0.5 - 0x1p-20, 0}, g).clearance, Clearance::collides);
}

}  // namespace
}  // namespace regrasp
