// docs/model.md §1, §11: the polygon is validated exactly, and every bad input gets a message naming it.
#include <gtest/gtest.h>

#include "model_fixtures.hpp"
#include "regrasp/model/input_error.hpp"
#include "regrasp/model/random.hpp"
#include "regrasp/model/random_polygon.hpp"

namespace regrasp {
namespace {

using test::points;

std::string rejection(std::initializer_list<std::pair<const char*, const char*>> xy) {
  try {
    Polygon p(points(xy));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Polygon, AcceptsAStrictlyConvexCounterClockwisePolygon) {
  const Polygon r = test::rectangle_4x2();
  EXPECT_EQ(r.size(), 4u);
  EXPECT_EQ(r.squared_diameter(), Rational(20));  // the diagonal: 4² + 2²
  EXPECT_DOUBLE_EQ(r.diameter(), std::sqrt(20.0));
}

TEST(Polygon, RejectsFewerThanThreeVertices) {
  EXPECT_NE(rejection({{"0", "0"}, {"1", "0"}}).find("at least 3 vertices, got 2"), std::string::npos);
}

TEST(Polygon, RejectsARepeatedVertexNamingBoth) {
  const std::string m = rejection({{"0", "0"}, {"1", "0"}, {"1", "1"}, {"1", "0"}});
  EXPECT_NE(m.find("vertex 3 (1, 0) repeats vertex 1"), std::string::npos) << m;
}

TEST(Polygon, RejectsCollinearConsecutiveVerticesNamingTheMiddleOne) {
  const std::string m = rejection({{"0", "0"}, {"1", "0"}, {"2", "0"}, {"1", "1"}});
  EXPECT_NE(m.find("vertex 1 (1, 0) is collinear"), std::string::npos) << m;
}

TEST(Polygon, CollinearityIsDecidedExactlyNotInDoubles) {
  // (0,0), (1/3, 1/3), (2/3, 2/3) are exactly collinear; doubles of them are not.
  const std::string m = rejection({{"0", "0"}, {"1/3", "1/3"}, {"2/3", "2/3"}, {"0", "1"}});
  EXPECT_NE(m.find("vertex 1 (1/3, 1/3) is collinear"), std::string::npos) << m;
  // A turn of one part in 10^30 is still a turn.
  EXPECT_EQ(rejection({{"0", "0"}, {"1", "0"}, {"2", "1/1000000000000000000000000000000"}, {"0", "1"}}), "");
}

TEST(Polygon, RejectsClockwiseOrderAndSuggestsReversing) {
  const std::string m = rejection({{"0", "0"}, {"0", "2"}, {"4", "2"}, {"4", "0"}});
  EXPECT_NE(m.find("clockwise"), std::string::npos) << m;
  EXPECT_NE(m.find("reverse"), std::string::npos) << m;
}

TEST(Polygon, AcceptsASimpleNonConvexPolygonAndSaysItIsNotConvex) {
  // A dart: vertex 2 at (2,1) dents the bottom (docs/model.md §11); a rectangle stays convex.
  const Polygon dart(points({{"0", "0"}, {"4", "0"}, {"2", "1"}, {"2", "4"}}));
  EXPECT_FALSE(dart.is_convex());
  EXPECT_TRUE(test::rectangle_4x2().is_convex());
  // Its hull is the triangle (0,0), (4,0), (2,4): the diameter 2² + 4² from either base end.
  EXPECT_EQ(dart.squared_diameter(), Rational(20));
  EXPECT_EQ(dart.vertex_mean(), (RationalPoint{Rational(2), Rational(5, 4)}));
}

TEST(Polygon, RejectsASelfIntersectingPolygonNamingTheTwoEdges) {
  // A bow tie: edge 0, (0,0)–(2,2), crosses edge 2, (2,0)–(0,2).
  const std::string m = rejection({{"0", "0"}, {"2", "2"}, {"2", "0"}, {"0", "2"}});
  EXPECT_NE(m.find("edges 0 and 2 cross or touch; a polygon must be simple"), std::string::npos) << m;
  // A vertex on a non-neighbouring edge touches it: vertex 4 (2,0) lies on edge 0.
  const std::string t = rejection({{"0", "0"}, {"4", "0"}, {"4", "2"}, {"3", "2"}, {"2", "0"}, {"1", "2"}});
  EXPECT_NE(t.find("cross or touch"), std::string::npos) << t;
}

TEST(Polygon, RejectsAPentagramWhoseTurnsAreAllLeft) {
  // The five points of a regular-ish star visited every second vertex: all left turns, two
  // windings, so its edges cross.
  const std::string m = rejection({{"0", "10"}, {"-6", "-8"}, {"10", "3"}, {"-10", "3"}, {"6", "-8"}});
  EXPECT_NE(m.find("cross or touch; a polygon must be simple"), std::string::npos) << m;
}

TEST(Polygon, AClockwiseNonConvexPolygonIsSaidToBeClockwise) {
  const std::string m = rejection({{"2", "4"}, {"2", "1"}, {"4", "0"}, {"0", "0"}});
  EXPECT_NE(m.find("listed clockwise"), std::string::npos) << m;
}

TEST(Polygon, RejectsWhatDoublePrecisionCannotCarry) {
  // Exactly valid, but the double-precision parts could not use them.
  EXPECT_NE(rejection({{"0", "0"}, {"1e400", "0"}, {"0", "1"}})
                .find("vertex 1 (≈1e+400, 0) is too large for double precision"),
            std::string::npos);
  EXPECT_NE(rejection({{"0", "0"}, {"1", "0"}, {"1", "1e-400"}}).find("edge 1 (vertex 1 to vertex 2) is too short"),
            std::string::npos);
}

TEST(Polygon, TheDiameterByRotatingCalipersIsTheLargestVertexDistance) {
  // Against every pair of vertices, on random convex polygons and on thin and many-sided ones.
  auto brute = [](const Polygon& p) {
    Rational best(0);
    const auto& v = p.exact_vertices();
    for (std::size_t i = 0; i < v.size(); ++i)
      for (std::size_t j = i + 1; j < v.size(); ++j) {
        const Rational dx = v[i].x - v[j].x, dy = v[i].y - v[j].y;
        if (dx * dx + dy * dy > best) best = dx * dx + dy * dy;
      }
    return best;
  };
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    Rng rng = Rng::stream(seed, 7);
    const Polygon p = random_convex_polygon(rng);
    EXPECT_EQ(p.squared_diameter(), brute(p)) << "seed " << seed;
  }
  // A simple polygon's diameter is its hull's: the same as every pair's.
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    Rng rng = Rng::stream(seed, 8);
    const Polygon p(random_simple_polygon(rng));
    EXPECT_EQ(p.squared_diameter(), brute(p)) << "seed " << seed;
  }
  // Two parabolas, y = i² below and y = 2m² − i² above: 4m vertices.
  for (long m : {1L, 2L, 7L, 40L}) {
    std::vector<RationalPoint> v;
    for (long i = -m; i <= m; ++i) v.push_back({Rational(i), Rational(i * i)});
    for (long i = m - 1; i > -m; --i) v.push_back({Rational(i), Rational(2 * m * m - i * i)});
    const Polygon p(v);
    EXPECT_EQ(p.squared_diameter(), brute(p)) << "m " << m;
  }
}

TEST(Polygon, AHundredThousandVerticesAreValidated) {
  // The two-parabola polygon of 10^5 vertices: valid (the checks are linear;
  // tests/benchmark measures the time).
  const long m = 25000;
  std::vector<RationalPoint> v;
  for (long i = -m; i <= m; ++i) v.push_back({Rational(i), Rational(i * i)});
  for (long i = m - 1; i > -m; --i) v.push_back({Rational(i), Rational(2 * m * m - i * i)});
  const Polygon p(v);
  EXPECT_EQ(p.size(), 100000u);
  // The farthest pair is (0, 0) and (0, 2m²), 2m² apart: (i − j)² + (2m² − i² − j²)² is largest
  // at i = j = 0 (the horizontal chord at y = m² is only 2m).
  EXPECT_EQ(p.squared_diameter(), Rational(4 * m * m) * Rational(m * m));
}

TEST(Problem, RejectsARadiusDoublePrecisionCannotCarry) {
  EXPECT_THROW(test::problem_with_radius(test::rectangle_4x2(), "1e-300"), InputError);
  EXPECT_THROW(test::problem_with_radius(test::rectangle_4x2(), "1e-13"), InputError);  // below 1e-12 d_P
  EXPECT_THROW(test::problem_with_radius(test::rectangle_4x2(), "1e400"), InputError);
  EXPECT_NO_THROW(test::problem_with_radius(test::rectangle_4x2(), "1e-6"));
  EXPECT_THROW(FingerRadius::absolute(Rational(0)), InputError);
  EXPECT_THROW(FingerRadius::relative(Rational(-3)), InputError);
}

}  // namespace
}  // namespace regrasp
