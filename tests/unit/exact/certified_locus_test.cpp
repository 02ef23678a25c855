// The finger locus certified (certified_locus.hpp): hand-computed lengths of an L and a U, a
// pocket closed and open, a mouth exactly 2r wide that cannot be certified, proposals tampered
// with (a notch taken for a smooth junction, a piece cut short) refused, and every double locus
// of random simple polygons certified with its length enclosed.
#include "certified_locus.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "nonconvex_cases.hpp"

#include "regrasp/model/random.hpp"
#include "regrasp/model/random_polygon.hpp"

namespace regrasp::exact {
namespace {

Polygon polygon_of(const std::vector<Vec2>& v) {
  std::vector<RationalPoint> out;
  for (const Vec2& p : v) out.push_back({exact_rational(p.x), exact_rational(p.y)});
  return Polygon(out);
}

bool holds(const Ball& b, double v) { return b.lower() <= v && v <= b.upper(); }

LocusCertification certify(const Polygon& p, const Rational& r, const FingerLocus& proposed) {
  return certify_locus(p, Rational(r * r), proposed, 128);
}

const std::vector<Vec2> kL{{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 3}, {0, 3}};

TEST(CertifiedLocus, AnLsLengthIsItsPerimeterLessTwoRPlusFiveQuarterArcs) {
  // The reflex vertex (1, 1) cuts r off edge 2's offset and r off edge 3's, at the notch
  // (1 + r, 1 + r); the five convex vertices turn a quarter each: L = 14 − 2r + (5π/2) r.
  const Polygon l = polygon_of(kL);
  const Rational r(1, 5);
  const auto c = certify(l, r, finger_locus(l.vertices(), 0.2));
  ASSERT_TRUE(c.locus) << c.failure;
  EXPECT_EQ(c.locus->pieces.size(), 11u);  // six segments, and arcs at the five convex vertices
  EXPECT_TRUE(holds(c.locus->length, 14 - 0.4 + 2.5 * std::numbers::pi * 0.2)) << c.locus->length.text();
  int notches = 0;
  for (const CertifiedPiece& p : c.locus->pieces) {
    if (!p.notch) continue;
    ++notches;
    EXPECT_TRUE(holds(p.start.x, 1.2) && holds(p.start.y, 1.2));
    EXPECT_TRUE(p.feature.edge && p.feature.index == 3 && holds(p.from, 0.1));  // λ = r / |e_3|
  }
  EXPECT_EQ(notches, 1);
  EXPECT_TRUE(c.locus->pieces.front().feature.edge && c.locus->pieces.front().feature.index == 0);
}

// A U: a pocket 2 wide and 3 deep between walls at x = 2 and x = 4.
const std::vector<Vec2> kU{{0, 0}, {6, 0}, {6, 5}, {4, 5}, {4, 2}, {2, 2}, {2, 5}, {0, 5}};

TEST(CertifiedLocus, AUsPocketHoldsTheLocusBelowHalfItsWidthAndNotAbove) {
  const Polygon u = polygon_of(kU);
  // r = 1/2: the locus goes down the pocket: the walls' offsets 3 − r long each, the floor's
  // 2 − 2r (the two reflex corners are notches), the five outer edges whole (20), and quarter
  // arcs at the six convex vertices.
  const auto open = certify(u, Rational(1, 2), finger_locus(u.vertices(), 0.5));
  ASSERT_TRUE(open.locus) << open.failure;
  EXPECT_TRUE(holds(open.locus->length, 20 + 2.5 + 1 + 2.5 + 6 * std::numbers::pi / 2 * 0.5))
      << open.locus->length.text();
  // r = 5/4: the mouth (2 wide) is narrower than 2r: the locus bridges it by an arc–arc notch
  // pair about the mouth's corners (4, 5) and (2, 5), which are convex.
  const auto closed = certify(u, Rational(5, 4), finger_locus(u.vertices(), 1.25));
  ASSERT_TRUE(closed.locus) << closed.failure;
  for (const CertifiedPiece& p : closed.locus->pieces)
    EXPECT_FALSE(p.feature.edge && p.feature.index == 4) << "the pocket's floor is closed off";
}

TEST(CertifiedLocus, AMouthExactly2rWideIsNotCertified) {
  // At r = 1 the pocket is exactly 2r wide: the arcs about the mouth's corners touch at (3, 5).
  const Polygon u = polygon_of(kU);
  const auto c = certify(u, Rational(1), finger_locus(u.vertices(), 1.0));
  EXPECT_FALSE(c.locus);
  EXPECT_FALSE(c.failure.empty());
}

TEST(CertifiedLocus, AProposalWithANotchTakenForASmoothJunctionIsRefused) {
  const Polygon l = polygon_of(kL);
  FingerLocus proposed = finger_locus(l.vertices(), 0.2);
  ASSERT_EQ(proposed.notches.size(), 1u);
  proposed.notches.clear();
  const auto c = certify(l, Rational(1, 5), proposed);
  EXPECT_FALSE(c.locus);
  EXPECT_NE(c.failure.find("neither a notch nor a smooth junction"), std::string::npos) << c.failure;
}

TEST(CertifiedLocus, AProposalThatGoesRoundTwiceIsRefused) {
  // Every junction, clearance and the area are right for the L's locus listed twice over.
  const Polygon l = polygon_of(kL);
  FingerLocus twice = finger_locus(l.vertices(), 0.2);
  const std::size_t count = twice.pieces.size();
  for (std::size_t k = 0; k < count; ++k) twice.pieces.push_back(twice.pieces[k]);
  twice.notches.push_back(twice.notches.front() + count);
  const auto c = certify(l, Rational(1, 5), twice);
  EXPECT_FALSE(c.locus);
  EXPECT_NE(c.failure.find("two pieces may overlap"), std::string::npos) << c.failure;
}

TEST(CertifiedLocus, AProposalThatOverlapsThePolygonIsRefused) {
  // The L's locus proposed at r = 0.2 but certified at r = 0.3: its notch is then inside the
  // disc about the reflex corner's features, and the ends are off.
  const Polygon l = polygon_of(kL);
  const auto c = certify(l, Rational(3, 10), finger_locus(l.vertices(), 0.2));
  EXPECT_FALSE(c.locus);
  // A convex square's boundary proposed for the L: its pieces overlap the L's arm.
  const Polygon square = polygon_of({{0, 0}, {4, 0}, {4, 3}, {0, 3}});
  const auto d = certify(l, Rational(1, 5), finger_locus(square.vertices(), 0.2));
  EXPECT_FALSE(d.locus);
}

TEST(CertifiedLocus, APocketNarrowerThan2rByLessThanDoublesTellIsRefused) {
  // Walls 2 apart and r = 1 + 10^-13: the disc does not fit, but the double construction, which
  // takes a centre within 10^-12 of the size as free, proposes otherwise; so does the locus at
  // a radius 10^-12 smaller. Neither is certified at r.
  const Polygon u = polygon_of(kU);
  const Rational r = Rational(1) + Rational(1, 10000000000000L);
  for (const double proposed_r : {to_double(r), 0.999999999999}) {
    const auto c = certify(u, r, finger_locus(u.vertices(), proposed_r));
    EXPECT_FALSE(c.locus) << proposed_r;
  }
}

TEST(CertifiedLocus, APieceThatPassesWithinROfAnotherEdgeIsRefused) {
  // A C whose channel has a spike hanging from its roof, the tip (5, 3/2 + 10^-7) above the
  // floor y = 1: at r = 1/4 the floor's offset passes 10^-7 clear of the tip; at r = 1/4 + 10^-7
  // it comes within r of the spike's edges 5 and 6 (the channel is closed there), though every
  // junction of the r = 1/4 locus is still a certified corner within 10^-6 of its place.
  const Rational tip = Rational(3, 2) + Rational(1, 10000000);
  std::vector<RationalPoint> c{{Rational(0), Rational(0)},  {Rational(10), Rational(0)}, {Rational(10), Rational(1)},
                               {Rational(2), Rational(1)},  {Rational(2), Rational(3)},  {Rational(4), Rational(3)},
                               {Rational(5), tip},          {Rational(6), Rational(3)},  {Rational(10), Rational(3)},
                               {Rational(10), Rational(4)}, {Rational(0), Rational(4)}};
  const Polygon hook(c);
  const FingerLocus proposed = finger_locus(hook.vertices(), 0.25);
  const auto clear = certify(hook, Rational(1, 4), proposed);
  ASSERT_TRUE(clear.locus) << clear.failure;
  const auto closed = certify(hook, Rational(1, 4) + Rational(1, 10000000), proposed);
  EXPECT_FALSE(closed.locus);
  EXPECT_NE(closed.failure.find("may come nearer than r to edge"), std::string::npos) << closed.failure;
}

TEST(CertifiedLocus, TheConformanceShapesAreCertifiedAtBothRadii) {
  // L, U, flask, star and comb at d/25 and d/75: r² = d² / K² exactly.
  std::set<std::string> seen;
  test::for_each_nonconvex_case([&](const test::NonconvexCase& c) {
    const std::string key = c.query["polygon"].dump() + c.query["radius"].dump();
    if (!seen.insert(key).second) return;
    const Polygon p = polygon_of(c.vertices);
    const Rational k(c.query["radius"]["factor"].get<long>());
    const auto cert = certify_locus(p, Rational(p.squared_diameter() / (k * k)), finger_locus(p.vertices(), c.r), 128);
    EXPECT_TRUE(cert.locus) << c.expected["shape"] << ": " << cert.failure;
  });
  EXPECT_GE(seen.size(), 10u);
}

TEST(CertifiedLocus, EveryDoubleLocusOfRandomSimplePolygonsIsCertified) {
  int certified = 0, notches = 0;
  for (std::uint64_t k = 0; k < 60; ++k) {
    Rng rng = Rng::stream(21, k);
    const Polygon p(random_simple_polygon(rng));
    for (const double r : {0.03125, 0.125, 0.25, 0.375}) {
      const FingerLocus proposed = finger_locus(p.vertices(), r);
      const auto c = certify(p, exact_rational(r), proposed);
      ASSERT_TRUE(c.locus) << "polygon " << k << ", r " << r << ": " << c.failure;
      EXPECT_LT(std::fabs(c.locus->length.mid() - proposed.length), 1e-9 * proposed.length);
      EXPECT_LT(mag_get_d(arb_radref(c.locus->length.get())), 1e-25);
      ++certified;
      notches += static_cast<int>(proposed.notches.size());
    }
  }
  EXPECT_EQ(certified, 240);
  EXPECT_GT(notches, 100);
}

}  // namespace
}  // namespace regrasp::exact
