// The sweep that decides simple polygons (simple_polygon.hpp): hand-drawn cases, and the sweep
// against all pairs of edges compared one by one on random chains of small integer vertices,
// where touching, collinear and vertical edges are frequent.
#include "regrasp/model/simple_polygon.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <string>

#include "regrasp/model/input_error.hpp"

namespace regrasp {
namespace {

std::vector<RationalPoint> chain(std::initializer_list<std::pair<long, long>> points) {
  std::vector<RationalPoint> v;
  for (const auto& [x, y] : points) v.push_back({Rational(x), Rational(y)});
  return v;
}

// Every pair of edges that are not neighbours, compared one by one (the definition).
bool some_edges_meet(const std::vector<RationalPoint>& v) {
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j)
      if (!(i == 0 && j == n - 1) && segments_meet(v[i], v[(i + 1) % n], v[j], v[(j + 1) % n])) return true;
  return false;
}

bool valid_input(const std::vector<RationalPoint>& v) {
  const std::size_t n = v.size();
  if (n < 3 || repeated_vertex(v)) return false;
  for (std::size_t i = 0; i < n; ++i)
    if (orientation(v[(i + n - 1) % n], v[i], v[(i + 1) % n]) == 0) return false;
  return true;
}

TEST(SimplePolygon, AConvexAndAConcavePolygonAreSimple) {
  EXPECT_FALSE(meeting_edges(chain({{0, 0}, {4, 0}, {4, 4}, {0, 4}})));
  // A U: its pocket's walls face each other, apart.
  EXPECT_FALSE(meeting_edges(chain({{0, 0}, {6, 0}, {6, 5}, {4, 5}, {4, 2}, {2, 2}, {2, 5}, {0, 5}})));
}

TEST(SimplePolygon, ABowTieNamesItsCrossingEdges) {
  // Edges 0 (0,0)-(4,4) and 2 (4,0)-(0,4) cross at (2, 2).
  const auto m = meeting_edges(chain({{0, 0}, {4, 4}, {4, 0}, {0, 4}}));
  ASSERT_TRUE(m);
  EXPECT_EQ(*m, std::make_pair(std::size_t{0}, std::size_t{2}));
}

TEST(SimplePolygon, AVertexTouchingAnEdgeIsAMeeting) {
  // Vertex 3 (2, 0) lies on edge 0 from (0, 0) to (4, 0): edges 0 and 2 (and 3) touch there.
  const auto m = meeting_edges(chain({{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}}));
  ASSERT_TRUE(m);
  EXPECT_EQ(m->first, 0u);
  EXPECT_TRUE(m->second == 2 || m->second == 3) << m->second;
}

TEST(SimplePolygon, VerticalEdgesCrossingAHorizontalOne) {
  // A hook whose vertical edge 4 (3,5)-(3,-1) passes through the horizontal edge 0 (0,0)-(6,0).
  const auto m = meeting_edges(chain({{0, 0}, {6, 0}, {6, 5}, {3, 5}, {3, -1}, {0, -1}}));
  ASSERT_TRUE(m);
  EXPECT_EQ(*m, std::make_pair(std::size_t{0}, std::size_t{3}));
}

TEST(SimplePolygon, ACrossingFoundOnlyWhenTheEdgesBetweenLeave) {
  // Edges 0 (0,0)-(20,10) and 2 (20,0)-(0,10) cross at (10, 5), but from x = 0 to x = 3 edges 5
  // and 4 lie between them: they become neighbours in the sweep only when edge 5 leaves at
  // (3, 5), and no later event compares them.
  const auto m = meeting_edges(chain({{0, 0}, {20, 10}, {20, 0}, {0, 10}, {1, 5}, {3, 5}}));
  ASSERT_TRUE(m);
  EXPECT_EQ(*m, std::make_pair(std::size_t{0}, std::size_t{2}));
}

TEST(SimplePolygon, RepeatedVertexNamesTheFirstRepeat) {
  const auto r = repeated_vertex(chain({{0, 0}, {4, 0}, {1, 1}, {4, 0}, {0, 4}, {1, 1}}));
  ASSERT_TRUE(r);
  EXPECT_EQ(*r, std::make_pair(std::size_t{1}, std::size_t{3}));
  EXPECT_FALSE(repeated_vertex(chain({{0, 0}, {4, 0}, {0, 4}})));
}

TEST(SimplePolygon, TenThousandVerticesAreDecidedAtOnce) {
  // A comb of 2,500 teeth (10^4 vertices): all pairs would be 5·10^7 exact segment tests.
  std::vector<RationalPoint> v;
  const long teeth = 2500;
  for (long k = 0; k < teeth; ++k)
    for (const auto& [x, y] : {std::pair{2 * k, 0L}, {2 * k + 1, 0L}, {2 * k + 1, 10L}, {2 * k + 2, 10L}})
      v.push_back({Rational(x), Rational(y == 0 ? 0 : 10)});
  v.back().y = 11;  // the last tooth's top corner: no three in a row along the top
  v.push_back({Rational(2 * teeth + 1), Rational(-1)});
  v.push_back({Rational(-1), Rational(-1)});
  ASSERT_TRUE(valid_input(v));
  EXPECT_FALSE(meeting_edges(v));
  // Moving one tooth's top into its neighbour makes two edges cross.
  v[4 * 1000 + 3].x = Rational(2 * 1000 + 4);
  EXPECT_TRUE(meeting_edges(v));
}

// The message validate_simple_polygon gives, or "" for a polygon it accepts.
std::string refusal(const std::vector<RationalPoint>& v) {
  try {
    validate_simple_polygon(v, "polygon");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SimplePolygon, ValidationAcceptsAUAndNamesWhatIsWrongOtherwise) {
  const auto u = chain({{0, 0}, {6, 0}, {6, 5}, {4, 5}, {4, 2}, {2, 2}, {2, 5}, {0, 5}});
  EXPECT_EQ(refusal(u), "");
  EXPECT_EQ(refusal(std::vector<RationalPoint>(u.rbegin(), u.rend())),
            "polygon: the vertices are listed clockwise; list them counter-clockwise (reverse the order)");
  EXPECT_EQ(refusal(chain({{0, 0}, {4, 4}, {4, 0}, {0, 4}})),
            "polygon: edges 0 and 2 cross or touch; a polygon must be simple");
  EXPECT_EQ(refusal(chain({{0, 0}, {4, 0}, {4, 4}, {4, 0}, {0, 4}})), "polygon: vertex 3 (4, 0) repeats vertex 1");
  EXPECT_EQ(refusal(chain({{0, 0}, {2, 0}, {4, 0}, {0, 4}})),
            "polygon: vertex 1 (2, 0) is collinear with its neighbours, vertices 0 and 2; remove it");
  EXPECT_EQ(refusal(chain({{0, 0}, {1, 0}})), "polygon: needs at least 3 vertices, got 2");
}

TEST(SimplePolygon, ATenThousandVertexCombIsValidated) {
  // Counter-clockwise: the bottom left to right, up the right end, then from right to left down
  // and up between teeth of width 1 (gaps down to y = 10), and back down the left end.
  const long width = 4999;
  std::vector<RationalPoint> v{
      {Rational(0), Rational(0)}, {Rational(width), Rational(0)}, {Rational(width), Rational(20)}};
  for (long x = width - 1; x >= 1; --x) {
    const bool down = (width - 1 - x) % 2 == 0;
    v.push_back({Rational(x), Rational(down ? 20 : 10)});
    v.push_back({Rational(x), Rational(down ? 10 : 20)});
  }
  v.push_back({Rational(0), Rational(20)});
  ASSERT_EQ(v.size(), 10000u);
  EXPECT_EQ(refusal(v), "");
  // One gap's floor pushed below the bottom edge: its walls cross it.
  v[3 + 2 * 1000 + 1].y = Rational(-1);
  EXPECT_NE(refusal(v).find("cross or touch"), std::string::npos) << refusal(v);
}

RC_GTEST_PROP(SimplePolygon, TheSweepAgreesWithAllPairs, ()) {
  const auto count = *rc::gen::inRange<std::size_t>(3, 12);
  const auto coordinate = rc::gen::inRange<long>(0, 6);
  // Random points made a valid chain: repeats skipped, then vertices in line with their
  // neighbours dropped until none is.
  std::vector<RationalPoint> v;
  for (std::size_t k = 0; k < count; ++k) {
    const RationalPoint p{Rational(*coordinate), Rational(*coordinate)};
    if (std::find(v.begin(), v.end(), p) == v.end()) v.push_back(p);
  }
  for (bool dropped = true; dropped && v.size() >= 3;) {
    dropped = false;
    for (std::size_t i = 0; i < v.size() && v.size() >= 3; ++i)
      if (orientation(v[(i + v.size() - 1) % v.size()], v[i], v[(i + 1) % v.size()]) == 0) {
        v.erase(v.begin() + static_cast<long>(i));
        dropped = true;
      }
  }
  RC_PRE(valid_input(v));
  const std::size_t n = v.size();
  const auto m = meeting_edges(v);
  RC_ASSERT(m.has_value() == some_edges_meet(v));
  if (m) {
    // The pair named meets, and is no pair of neighbours.
    const auto [i, j] = *m;
    RC_ASSERT(i < j);
    RC_ASSERT(!(j == i + 1 || (i == 0 && j == n - 1)));
    RC_ASSERT(segments_meet(v[i], v[(i + 1) % n], v[j], v[(j + 1) % n]));
  }
}

}  // namespace
}  // namespace regrasp
