// docs/model.md §1: the polygon is validated exactly, and every bad input gets a message naming it.
#include <gtest/gtest.h>

#include "model_fixtures.hpp"
#include "regrasp/model/input_error.hpp"

namespace regrasp {
namespace {

using test::points;

std::string rejection(std::initializer_list<std::pair<const char*, const char*>> xy) {
  try {
    ConvexPolygon p(points(xy));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ConvexPolygon, AcceptsAStrictlyConvexCounterClockwisePolygon) {
  const ConvexPolygon r = test::rectangle_4x2();
  EXPECT_EQ(r.size(), 4u);
  EXPECT_EQ(r.squared_diameter(), Rational(20));  // the diagonal: 4² + 2²
  EXPECT_DOUBLE_EQ(r.diameter(), std::sqrt(20.0));
}

TEST(ConvexPolygon, RejectsFewerThanThreeVertices) {
  EXPECT_NE(rejection({{"0", "0"}, {"1", "0"}}).find("at least 3 vertices, got 2"), std::string::npos);
}

TEST(ConvexPolygon, RejectsARepeatedVertexNamingBoth) {
  const std::string m = rejection({{"0", "0"}, {"1", "0"}, {"1", "1"}, {"1", "0"}});
  EXPECT_NE(m.find("vertex 3 (1, 0) repeats vertex 1"), std::string::npos) << m;
}

TEST(ConvexPolygon, RejectsCollinearConsecutiveVerticesNamingTheMiddleOne) {
  const std::string m = rejection({{"0", "0"}, {"1", "0"}, {"2", "0"}, {"1", "1"}});
  EXPECT_NE(m.find("vertex 1 (1, 0) is collinear"), std::string::npos) << m;
}

TEST(ConvexPolygon, CollinearityIsDecidedExactlyNotInDoubles) {
  // (0,0), (1/3, 1/3), (2/3, 2/3) are exactly collinear; doubles of them are not.
  const std::string m = rejection({{"0", "0"}, {"1/3", "1/3"}, {"2/3", "2/3"}, {"0", "1"}});
  EXPECT_NE(m.find("vertex 1 (1/3, 1/3) is collinear"), std::string::npos) << m;
  // A turn of one part in 10^30 is still a turn.
  EXPECT_EQ(rejection({{"0", "0"}, {"1", "0"}, {"2", "1/1000000000000000000000000000000"}, {"0", "1"}}), "");
}

TEST(ConvexPolygon, RejectsClockwiseOrderAndSuggestsReversing) {
  const std::string m = rejection({{"0", "0"}, {"0", "2"}, {"4", "2"}, {"4", "0"}});
  EXPECT_NE(m.find("clockwise"), std::string::npos) << m;
  EXPECT_NE(m.find("reverse"), std::string::npos) << m;
}

TEST(ConvexPolygon, RejectsANonConvexPolygonNamingVertexAndEdge) {
  // A dart: vertex 2 at (2,1) dents the top.
  const std::string m = rejection({{"0", "0"}, {"4", "0"}, {"2", "1"}, {"2", "4"}});
  EXPECT_NE(m.find("not convex"), std::string::npos) << m;
  EXPECT_NE(m.find("edge"), std::string::npos) << m;
}

TEST(ConvexPolygon, RejectsAPentagramWhoseTurnsAreAllLeft) {
  // The five points of a regular-ish star visited every second vertex: all left turns, two windings.
  const std::string m = rejection({{"0", "10"}, {"-6", "-8"}, {"10", "3"}, {"-10", "3"}, {"6", "-8"}});
  EXPECT_NE(m.find("not convex"), std::string::npos) << m;
}

TEST(ConvexPolygon, RejectsWhatDoublePrecisionCannotCarry) {
  // Exactly valid, but the double-precision parts could not use them.
  EXPECT_NE(rejection({{"0", "0"}, {"1e400", "0"}, {"0", "1"}}).find("vertex 1 (≈1e+400, 0) is too large for double precision"),
            std::string::npos);
  EXPECT_NE(rejection({{"0", "0"}, {"1", "0"}, {"1", "1e-400"}}).find("edge 1 (vertex 1 to vertex 2) is too short"),
            std::string::npos);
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
