// The re-checker's own finger locus Γ (tests/recheck/finger_locus.cpp) against the library's
// (finger_locus.hpp), which shares no code with it: the same pieces in the same order from the
// same origin, the same notches and the same length, on the built-in simple polygons at both of
// the thesis's radii and on random simple polygons; and a hand-computed case, the L.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "recheck.hpp"
#include "regrasp/io/builtin_data.hpp"
#include "regrasp/model/finger_locus.hpp"
#include "regrasp/model/random.hpp"
#include "regrasp/model/random_polygon.hpp"

namespace regrasp {
namespace {

std::vector<std::array<recheck::Q, 2>> exact(const std::vector<RationalPoint>& v) {
  std::vector<std::array<recheck::Q, 2>> out;
  for (const RationalPoint& p : v) out.push_back({p.x, p.y});
  return out;
}

recheck::Q squared_diameter(const std::vector<RationalPoint>& v) {
  recheck::Q best = 0;
  for (const RationalPoint& a : v)
    for (const RationalPoint& b : v)
      best = std::max(best, recheck::Q((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y)));
  return best;
}

// Both loci of the polygon at r = d_P / factor agree piece by piece.
void expect_same_locus(const std::vector<RationalPoint>& v, long factor, const std::string& what) {
  const recheck::Q r2 = squared_diameter(v) / (factor * factor);
  const recheck::LocusSummary mine = recheck::finger_locus_summary(exact(v), r2);
  std::vector<Vec2> doubles;
  for (const RationalPoint& p : v) doubles.push_back({p.x.get_d(), p.y.get_d()});
  const FingerLocus theirs = finger_locus(doubles, std::sqrt(r2.get_d()));
  ASSERT_EQ(mine.pieces.size(), theirs.pieces.size()) << what;
  std::size_t notches = 0;
  for (std::size_t k = 0; k < mine.pieces.size(); ++k) {
    const LocusPiece& p = theirs.pieces[k];
    EXPECT_EQ(mine.pieces[k].feature.edge, p.kind == LocusPiece::Kind::segment) << what << ", piece " << k;
    EXPECT_EQ(mine.pieces[k].feature.index, p.feature) << what << ", piece " << k;
    // The library lists the pieces that start at a notch; here each piece says whether one follows.
    const std::size_t next = (k + 1) % mine.pieces.size();
    const bool notch = std::find(theirs.notches.begin(), theirs.notches.end(), next) != theirs.notches.end();
    EXPECT_EQ(mine.pieces[k].notch_after, notch) << what << ", after piece " << k;
    notches += mine.pieces[k].notch_after;
  }
  EXPECT_EQ(notches, theirs.notches.size()) << what;
  EXPECT_LE(mine.length[0], mine.length[1]);
  EXPECT_LT(mine.length[1] - mine.length[0], 1e-12) << what;
  EXPECT_NEAR(mine.length[0], theirs.length, 1e-9 * theirs.length) << what;
}

TEST(RecheckFingerLocus, TheLAtAFifthHasOneNotchAtItsReflexCorner) {
  // (0,0) (4,0) (4,1) (1,1) (1,3) (0,3) at r = 1/5: the edges 4, 1, 3, 2, 1, 3, of which the two
  // at the reflex corner (1, 1) lose r each to the notch at (6/5, 6/5), and five convex corners'
  // quarter turns, 5 · (π/2) · (1/5).
  const std::vector<std::array<recheck::Q, 2>> l{{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 3}, {0, 3}};
  const recheck::LocusSummary g = recheck::finger_locus_summary(l, recheck::Q(1, 25));
  ASSERT_EQ(g.pieces.size(), 11u);  // six segments, five arcs
  int notches = 0;
  for (const auto& p : g.pieces) notches += p.notch_after;
  EXPECT_EQ(notches, 1);
  // The origin is edge 0's piece; the notch lies between edge 2's piece and edge 3's.
  EXPECT_TRUE(g.pieces[0].feature.edge);
  EXPECT_EQ(g.pieces[0].feature.index, 0u);
  EXPECT_TRUE(g.pieces[4].feature.edge && g.pieces[4].feature.index == 2u && g.pieces[4].notch_after);
  const double length = 4 + 1 + 2.8 + 1.8 + 3 + 1 + 5 * (std::numbers::pi / 2) / 5;
  EXPECT_LE(g.length[0], length + 1e-12);
  EXPECT_GE(g.length[1], length - 1e-12);
}

TEST(RecheckFingerLocus, AgreesWithTheLibrarysOnTheBuiltInShapes) {
  for (const char* name : {"L", "U", "star", "comb"})
    for (const long factor : {25L, 75L})
      EXPECT_NO_THROW(expect_same_locus(builtin_polygon(name)->exact_vertices(), factor,
                                        std::string(name) + " at d/" + std::to_string(factor)))
          << name << " at d/" << factor;
}

TEST(RecheckFingerLocus, AgreesWithTheLibrarysOnRandomSimplePolygons) {
  int with_notches = 0;
  for (std::uint64_t k = 0; k < 60; ++k) {
    Rng rng = Rng::stream(23, k);
    const std::vector<RationalPoint> v = random_simple_polygon(rng);
    for (const long factor : {10L, 25L, 75L}) {
      expect_same_locus(v, factor, "polygon " + std::to_string(k) + " at d/" + std::to_string(factor));
      const recheck::LocusSummary g = recheck::finger_locus_summary(exact(v), squared_diameter(v) / (factor * factor));
      with_notches += std::any_of(g.pieces.begin(), g.pieces.end(), [](const auto& p) { return p.notch_after; });
    }
  }
  EXPECT_GE(with_notches, 120);  // not vacuous: most have notches
}

}  // namespace
}  // namespace regrasp
