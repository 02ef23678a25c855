// The notches of a simple polygon's finger locus enclosed exactly (locus_junction.hpp): hand-made
// centres (two edges, two vertices), a degenerate corner with three features at r, and, on random
// simple polygons, every notch the double locus finds — of all three kinds — enclosed within a
// hair of its double point and certified to touch those two features alone.
#include "locus_junction.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "regrasp/model/random.hpp"
#include "regrasp/model/random_polygon.hpp"

namespace regrasp::exact {
namespace {

std::vector<RationalPoint> exact(const std::vector<Vec2>& v) {
  std::vector<RationalPoint> out;
  for (const Vec2& p : v) out.push_back({exact_rational(p.x), exact_rational(p.y)});
  return out;
}

bool holds(const Ball& b, double v) { return b.lower() <= v && v <= b.upper(); }

// The ball's radius (its bounds in double are an ulp apart at best).
double radius(const Ball& b) { return mag_get_d(arb_radref(b.get())); }

TEST(LocusJunction, TwoEdgesOfAUsPocketMeetAtARationalCentre) {
  // The U at r = 2/5: the wall x = 4 and the floor y = 2 offset inwards meet at (3.6, 2.4).
  const std::vector<Vec2> u{{0, 0}, {6, 0}, {6, 5}, {4, 5}, {4, 2}, {2, 2}, {2, 5}, {0, 5}};
  const auto c = junction_centre(exact(u), ratio(4, 25), {true, 3}, {true, 4}, {3.6, 2.4}, 128);
  ASSERT_TRUE(c);
  EXPECT_TRUE(holds(c->x, 3.6) && holds(c->y, 2.4)) << c->x.text() << ", " << c->y.text();
  EXPECT_LT(radius(c->x), 1e-30);
}

TEST(LocusJunction, TwoVerticesAcrossAFlasksNeckMeetAboveIt) {
  // The neck's corners (5.5, 8) and (4.5, 8) at r = 7/10: circles meet at (5, 8 + √(0.49 − 0.25)).
  const std::vector<Vec2> flask{{0, 0}, {10, 0}, {10, 8}, {5.5, 8}, {5.5, 6}, {7, 6},
                                {7, 2}, {3, 2},  {3, 6},  {4.5, 6}, {4.5, 8}, {0, 8}};
  const auto c = junction_centre(exact(flask), ratio(49, 100), {false, 3}, {false, 10}, {5, 8.5}, 128);
  ASSERT_TRUE(c);
  EXPECT_TRUE(holds(c->x, 5)) << c->x.text();
  EXPECT_NEAR(c->y.mid(), 8 + std::sqrt(0.24), 1e-15);
  EXPECT_LT(radius(c->y), 1e-30);
  // Across a mouth exactly 2r wide the circles touch: a tangency, no notch of its own.
  EXPECT_FALSE(junction_centre(exact(flask), ratio(1, 4), {false, 3}, {false, 10}, {5, 8}, 128));
}

TEST(LocusJunction, APocketExactly2rWideHasThreeFeaturesAtROnItsFloor) {
  // The U's pocket is 2 wide: at r = 1 the offsets of both walls and of the floor meet at (3, 3),
  // r from all three — no isolated notch (the exact locus must decide it as a degenerate corner).
  const std::vector<Vec2> u{{0, 0}, {6, 0}, {6, 5}, {4, 5}, {4, 2}, {2, 2}, {2, 5}, {0, 5}};
  const auto c = junction_centre(exact(u), Rational(1), {true, 3}, {true, 4}, {3, 3}, 128);
  ASSERT_TRUE(c);
  EXPECT_TRUE(holds(c->x, 3) && holds(c->y, 3));
  EXPECT_FALSE(notch_is_isolated(exact(u), Rational(1), *c, {TouchedFeature{true, 3}, TouchedFeature{true, 4}}, 128));
  // At r = 2/5 the same corner is a notch with those two contacts alone.
  const auto d = junction_centre(exact(u), ratio(4, 25), {true, 3}, {true, 4}, {3.6, 2.4}, 128);
  ASSERT_TRUE(d);
  EXPECT_TRUE(notch_is_isolated(exact(u), ratio(4, 25), *d, {TouchedFeature{true, 3}, TouchedFeature{true, 4}}, 128));
}

TEST(LocusJunction, EveryNotchOfTheDoubleLocusIsEnclosedExactly) {
  std::array<int, 3> kinds{};  // two edges, an edge and a vertex, two vertices
  for (std::uint64_t k = 0; k < 60; ++k) {
    Rng rng = Rng::stream(13, k);
    const std::vector<RationalPoint> polygon = random_simple_polygon(rng);
    std::vector<Vec2> v;
    for (const RationalPoint& p : polygon) v.push_back({to_double(p.x), to_double(p.y)});
    for (const double r : {0.03125, 0.125, 0.25, 0.375}) {
      const FingerLocus locus = finger_locus(v, r);
      const Rational r2 = exact_rational(r) * exact_rational(r);
      for (std::size_t n = 0; n < locus.notches.size(); ++n) {
        const auto [a, b] = notch_features(locus, n);
        const Vec2 at = locus.pieces[locus.notches[n]].start;
        const auto c = junction_centre(polygon, r2, a, b, at, 128);
        ASSERT_TRUE(c) << "polygon " << k << ", r " << r << ", notch " << n;
        EXPECT_LT(std::hypot(c->x.mid() - at.x, c->y.mid() - at.y), 1e-9) << "polygon " << k << ", r " << r;
        EXPECT_LT(radius(c->x), 1e-25);
        EXPECT_TRUE(notch_is_isolated(polygon, r2, *c, {a, b}, 128)) << "polygon " << k << ", r " << r;
        ++kinds[a.edge && b.edge ? 0 : a.edge || b.edge ? 1 : 2];
      }
    }
  }
  EXPECT_GT(kinds[0], 0);
  EXPECT_GT(kinds[1], 0);
  EXPECT_GT(kinds[2], 0);
}

}  // namespace
}  // namespace regrasp::exact
