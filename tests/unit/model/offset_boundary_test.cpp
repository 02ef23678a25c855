// docs/model.md §2: the offset boundary, its origin and parametrisation, contacts and inward normals.
// Hand-computed on the rectangle [0,4]×[0,2] with r = 1/2: features S0 (bottom, 4), A1 (π/4),
// S1 (right, 2), A2, S2 (top, 4), A3, S3 (left, 2), A0; L = 12 + π.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "model_fixtures.hpp"

namespace regrasp {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTol = 1e-12;

class RectangleBoundary : public ::testing::Test {
 protected:
  Problem p = test::problem_with_radius(test::rectangle_4x2(), "1/2");
  FingerState at(double length) { return p.boundary.state(test::at_length(p, length)); }
};

void expect_near(Vec2 actual, Vec2 expected) {
  EXPECT_NEAR(actual.x, expected.x, kTol);
  EXPECT_NEAR(actual.y, expected.y, kTol);
}

TEST_F(RectangleBoundary, LengthIsPerimeterPlusCircumference) {
  EXPECT_NEAR(p.boundary.length(), 12 + kPi, kTol);
  ASSERT_EQ(p.boundary.features().size(), 8u);
  const auto& f = p.boundary.features();
  EXPECT_EQ(f[0].kind, BoundaryFeature::Kind::segment);
  EXPECT_EQ(f[0].index, 0u);
  EXPECT_EQ(f[1].kind, BoundaryFeature::Kind::arc);
  EXPECT_EQ(f[1].index, 1u);  // the arc after S0 goes round vertex 1
  EXPECT_EQ(f[7].index, 0u);  // the last feature is A0
  EXPECT_NEAR(f[1].length, kPi / 4, kTol);
  EXPECT_NEAR(f[2].start, 4 + kPi / 4, kTol);
}

TEST_F(RectangleBoundary, OriginIsTheStartOfTheFirstSegment) {
  const FingerState s = p.boundary.state(0.0);
  expect_near(s.centre, {0, -0.5});
  expect_near(s.contact, {0, 0});
  expect_near(s.normal, {0, 1});
  EXPECT_EQ(s.feature, 0);
}

TEST_F(RectangleBoundary, FingerOnASegment) {
  const FingerState s = at(4 + kPi / 4 + 1);  // the middle of S1, the right edge
  expect_near(s.contact, {4, 1});
  expect_near(s.centre, {4.5, 1});
  expect_near(s.normal, {-1, 0});
}

TEST_F(RectangleBoundary, FingerOnAnArcTouchesTheVertex) {
  const FingerState s = at(4 + kPi / 8);  // halfway round vertex (4, 0): φ = π/4
  const double h = std::sqrt(0.5);
  expect_near(s.contact, {4, 0});
  expect_near(s.normal, {-h, h});
  expect_near(s.centre, {4 + 0.5 * h, -0.5 * h});
  EXPECT_EQ(s.feature, 1);
}

TEST_F(RectangleBoundary, AJunctionBelongsToTheFeatureStartingThereAndBothFormulasAgree) {
  const auto& b = p.boundary;
  const FingerState segment_end = b.state_on_feature(0, 4.0);
  const FingerState arc_start = b.state_on_feature(1, 0.0);
  expect_near(segment_end.centre, arc_start.centre);
  expect_near(segment_end.normal, arc_start.normal);
  expect_near(segment_end.contact, arc_start.contact);
  EXPECT_EQ(b.feature_at(b.feature_start_parameter(1)), 1u);
  EXPECT_EQ(b.feature_at(b.feature_start_parameter(2)), 2u);
  // The arc/segment junction: end of A1, start of S1, contact (4,0), normal (−1,0).
  const FingerState s = b.state(b.feature_start_parameter(2));
  expect_near(s.contact, {4, 0});
  expect_near(s.normal, {-1, 0});
}

TEST_F(RectangleBoundary, JustBelowOneIsOnTheLastArcNextToTheOrigin) {
  const double s = std::nextafter(1.0, 0.0);
  EXPECT_EQ(p.boundary.feature_at(s), 7u);
  expect_near(p.boundary.state(s).centre, {0, -0.5});
  const FingerState mid = at(p.boundary.length() - kPi / 8);
  const double h = std::sqrt(0.5);
  expect_near(mid.normal, {h, h});  // u = (−h, −h) at vertex (0,0)
}

TEST(OffsetBoundary, RelativeRadiusIsTheDiameterOverK) {
  const Problem p(test::rectangle_4x2(), FingerRadius::relative(Rational(25)));
  EXPECT_DOUBLE_EQ(p.radius, std::sqrt(20.0) / 25);
  EXPECT_NEAR(p.boundary.length(), 12 + 2 * kPi * std::sqrt(20.0) / 25, kTol);
}

}  // namespace
}  // namespace regrasp
