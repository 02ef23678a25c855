// The built-in polygons match the thesis's descriptions (§3.5): P1 thin with one long edge,
// P2 fat with one long edge, P3 fat with about equal edges, P4 thin with about equal edges;
// "thin" is a narrowest-bounding-box aspect near 2, "fat" near 1. Beside them, the non-convex
// L, U, star and comb.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "regrasp/model/polygon.hpp"
#include "regrasp/model/environment.hpp"
#include "regrasp/io/builtin_data.hpp"
#include "regrasp/io/json_format.hpp"
#include "regrasp/model/problem.hpp"

namespace regrasp {
namespace {

Polygon load(const std::string& name) {
  std::ifstream in(std::string(REGRASP_DATA_DIR) + "/polygons/" + name + ".json");
  return Polygon(polygon_from_json(nlohmann::json::parse(in), name));
}

// The narrowest bounding box of a convex polygon has a side on an edge (rotating calipers):
// its aspect is length / width for the edge direction of least width.
double narrowest_box_aspect(const Polygon& p) {
  double best_width = 1e300, best_length = 0;
  const auto& v = p.vertices();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 e = v[(i + 1) % v.size()] - v[i];
    const Vec2 u = (1 / norm(e)) * e;
    double lo = 1e300, hi = -1e300, across = 0;
    for (const Vec2& w : v) {
      lo = std::min(lo, dot(w - v[i], u));
      hi = std::max(hi, dot(w - v[i], u));
      across = std::max(across, std::fabs(cross(u, w - v[i])));
    }
    if (across < best_width) best_width = across, best_length = hi - lo;
  }
  return best_length / best_width;
}

std::vector<double> sorted_edges(const Polygon& p) {
  std::vector<double> e;
  for (std::size_t i = 0; i < p.size(); ++i) e.push_back(norm(p.vertex((i + 1) % p.size()) - p.vertex(i)));
  std::sort(e.rbegin(), e.rend());
  return e;
}

bool thin(const Polygon& p) { return narrowest_box_aspect(p) > 1.8 && narrowest_box_aspect(p) < 2.3; }
bool fat(const Polygon& p) { return narrowest_box_aspect(p) < 1.25; }
bool one_long_edge(const Polygon& p) {
  auto e = sorted_edges(p);
  return e[0] > 1.8 * e[1];
}
bool about_equal_edges(const Polygon& p) {
  auto e = sorted_edges(p);
  return e.front() < 1.6 * e.back();
}

TEST(BuiltinPolygons, P1IsThinWithOneLongEdge) {
  const auto p = load("P1");
  EXPECT_TRUE(thin(p)) << narrowest_box_aspect(p);
  EXPECT_TRUE(one_long_edge(p));
}

TEST(BuiltinPolygons, P2IsFatWithOneLongEdge) {
  const auto p = load("P2");
  EXPECT_TRUE(fat(p)) << narrowest_box_aspect(p);
  EXPECT_TRUE(one_long_edge(p));
}

TEST(BuiltinPolygons, P3IsFatWithAboutEqualEdges) {
  const auto p = load("P3");
  EXPECT_TRUE(fat(p)) << narrowest_box_aspect(p);
  EXPECT_TRUE(about_equal_edges(p));
  EXPECT_FALSE(one_long_edge(p));
}

TEST(BuiltinPolygons, P4IsThinWithAboutEqualEdges) {
  const auto p = load("P4");
  EXPECT_TRUE(thin(p)) << narrowest_box_aspect(p);
  EXPECT_TRUE(about_equal_edges(p));
  EXPECT_FALSE(one_long_edge(p));
}

TEST(BuiltinPolygons, TheCheckBitesOnARectangle) {
  // A 2:1 rectangle is thin, and its edges are neither about equal nor one long.
  const Polygon r(
      {{Rational(0), Rational(0)}, {Rational(2), Rational(0)}, {Rational(2), Rational(1)}, {Rational(0), Rational(1)}});
  EXPECT_NEAR(narrowest_box_aspect(r), 2.0, 1e-12);
  EXPECT_FALSE(fat(r));
  EXPECT_FALSE(one_long_edge(r));
  EXPECT_FALSE(about_equal_edges(r));
}

// The non-convex built-ins (docs/model.md §1), each a shape a reader knows, with its notches of Γ
// counted by hand at the thesis's radii: the L's one reflex vertex; the U's slot (0.7 wide)
// bridged by one notch above its mouth at d/25 (2r = 1.13) and open at d/75 (2r = 0.38), a notch
// at each of its two reflex bottom corners; the star's four inner vertices; the comb's wide gap
// (2) open at both radii and its narrow one (0.4) bridged at d/25 (2r = 0.49), open at d/75.
int notches(const char* name, long factor) {
  const Problem p(*builtin_polygon(name), FingerRadius::relative(Rational(factor)));
  return static_cast<int>(p.boundary.locus().notches.size());
}

TEST(BuiltinPolygons, NonConvexShapesHaveTheirNotches) {
  for (const char* name : {"L", "U", "star", "comb"}) {
    ASSERT_TRUE(builtin_polygon(name)) << name;
    EXPECT_FALSE(builtin_polygon(name)->is_convex()) << name;
    const Polygon file = load(name);
    ASSERT_EQ(builtin_polygon(name)->size(), file.size()) << name;
    for (std::size_t i = 0; i < file.size(); ++i)
      EXPECT_EQ(builtin_polygon(name)->exact_vertex(i), file.exact_vertex(i));
  }
  EXPECT_EQ(notches("L", 25), 1);
  EXPECT_EQ(notches("L", 75), 1);
  EXPECT_EQ(notches("U", 25), 1);
  EXPECT_EQ(notches("U", 75), 2);
  EXPECT_EQ(notches("star", 25), 4);
  EXPECT_EQ(notches("star", 75), 4);
  EXPECT_EQ(notches("comb", 25), 3);
  EXPECT_EQ(notches("comb", 75), 4);
  // The U's slot walls (some 7 deep each) are on Γ only when the slot is open: even against the
  // larger radius's longer arcs (2π · 0.38 more), Γ is more than 10 longer.
  const Problem closed(*builtin_polygon("U"), FingerRadius::relative(Rational(25)));
  const Problem open(*builtin_polygon("U"), FingerRadius::relative(Rational(75)));
  EXPECT_GT(open.boundary.length(), closed.boundary.length() + 10);
}

// The star is symmetric under quarter turns, so its notches lie exactly a quarter of Γ apart.
TEST(BuiltinPolygons, TheStarsNotchesAreAQuarterApart) {
  const Problem p(*builtin_polygon("star"), FingerRadius::relative(Rational(25)));
  const FingerLocus& locus = p.boundary.locus();
  ASSERT_EQ(locus.notches.size(), 4u);
  std::vector<double> at;  // where each notch's piece starts, as a fraction of Γ
  double position = 0;
  for (std::size_t k = 0; k < locus.pieces.size(); ++k) {
    if (std::find(locus.notches.begin(), locus.notches.end(), k) != locus.notches.end())
      at.push_back(position / locus.length);
    position += locus.pieces[k].length;
  }
  for (std::size_t k = 1; k < 4; ++k) EXPECT_NEAR(at[k] - at[k - 1], 0.25, 1e-12) << k;
}

// The built-in workspaces are valid described environments (the narrow passage and the slot have
// their own tests in narrow_passage_test.cpp and slot_test.cpp).
TEST(BuiltinEnvironments, AreValidAndDescribed) {
  for (const char* name : {"open", "cluttered", "narrow_passage", "slot"}) {
    std::ifstream in(std::string(REGRASP_DATA_DIR) + "/environments/" + name + ".json");
    ASSERT_TRUE(in) << name;
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_TRUE(j.contains("description")) << name;
    const Environment e = environment_from_json(j, name);
    EXPECT_GT(e.bounds().xmax, e.bounds().xmin) << name;
    if (std::string(name) == "cluttered") {
      const auto non_convex =
          std::count_if(e.obstacles().begin(), e.obstacles().end(), [](const Obstacle& o) { return !o.convex(); });
      EXPECT_EQ(non_convex, 3);  // two Ls and a U
    }
    if (std::string(name) == "slot") {
      // The wall's two halves, each with a shelf, and the cup: none convex (the slot's
      // measures in slot_test.cpp).
      ASSERT_EQ(e.obstacles().size(), 3u);
      for (const Obstacle& o : e.obstacles()) EXPECT_FALSE(o.convex());
    }
  }
}

}  // namespace
}  // namespace regrasp
