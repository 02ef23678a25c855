// The finger locus Γ of a simple polygon in double precision (finger_locus.hpp): hand-computed
// lengths and notches on a square and a U (a pocket open and closed off), and on random simple
// polygons the offset of CGAL's own Minkowski-sum package (approximated_offset_2): the same
// length and the same notches.
#include "regrasp/model/finger_locus.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Gps_circle_segment_traits_2.h>
#include <CGAL/approximated_offset_2.h>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "nonconvex_cases.hpp"
#include "regrasp/io/builtin_data.hpp"
#include "regrasp/model/offset_boundary.hpp"
#include "regrasp/model/positive_span.hpp"
#include "regrasp/model/random.hpp"
#include "regrasp/model/wrench.hpp"
#include "regrasp/model/random_polygon.hpp"

namespace regrasp {
namespace {

constexpr double pi = std::numbers::pi;

std::vector<Vec2> u_shape() { return {{0, 0}, {6, 0}, {6, 5}, {4, 5}, {4, 2}, {2, 2}, {2, 5}, {0, 5}}; }

// Γ is closed and each piece starts where the one before ends, at distance r from the polygon.
void expect_closed(const FingerLocus& g) {
  ASSERT_FALSE(g.pieces.empty());
  for (std::size_t k = 0; k < g.pieces.size(); ++k) {
    const LocusPiece& before = g.pieces[(k + g.pieces.size() - 1) % g.pieces.size()];
    EXPECT_LT(norm(g.pieces[k].start - before.end), 1e-9) << k;
  }
}

TEST(FingerLocus, ASquareIsItsOffsetBoundary) {
  const std::vector<Vec2> square{{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  const FingerLocus g = finger_locus(square, 0.5);
  expect_closed(g);
  EXPECT_EQ(g.pieces.size(), 8u);
  EXPECT_TRUE(g.notches.empty());
  EXPECT_NEAR(g.length, 16 + 2 * pi * 0.5, 1e-12);
  // The origin: edge 0's offset segment at λ = 0, v_0 + r o_0.
  EXPECT_EQ(g.pieces[0].kind, LocusPiece::Kind::segment);
  EXPECT_EQ(g.pieces[0].feature, 0u);
  EXPECT_NEAR(g.pieces[0].start.x, 0, 1e-15);
  EXPECT_NEAR(g.pieces[0].start.y, -0.5, 1e-15);
}

TEST(FingerLocus, AUWithAWidePocketHasANotchAtEachReflexCorner) {
  // r = 0.4 in a pocket 2 wide: the offsets of the pocket's walls and floor meet at the two
  // reflex corners (4, 2) and (2, 2), at (3.6, 2.4) and (2.4, 2.4). Edges 6 + 5 + 2 + 2.6 + 1.2
  // + 2.6 + 2 + 5 of offset segments and six quarter turns of arc.
  const FingerLocus g = finger_locus(u_shape(), 0.4);
  expect_closed(g);
  EXPECT_NEAR(g.length, 26.4 + 6 * (pi / 2) * 0.4, 1e-9);
  ASSERT_EQ(g.notches.size(), 2u);
  EXPECT_NEAR(g.pieces[g.notches[0]].start.x, 3.6, 1e-12);
  EXPECT_NEAR(g.pieces[g.notches[0]].start.y, 2.4, 1e-12);
  EXPECT_NEAR(g.pieces[g.notches[1]].start.x, 2.4, 1e-12);
  // As parameters: the bottom 6, the right side 5, the top's 2 and the wall's 2.6 with three
  // quarter arcs (0.2π each) before the first; the floor's 1.2 more before the second.
  const std::vector<double> at = notch_parameters(g);
  ASSERT_EQ(at.size(), 2u);
  EXPECT_NEAR(at[0], (15.6 + 0.6 * pi) / g.length, 1e-12);
  EXPECT_NEAR(at[1], (16.8 + 0.6 * pi) / g.length, 1e-12);
}

TEST(FingerLocus, AUWhosePocketMouthIsNarrowerThan2rIsClosedOff) {
  // r = 1.2 over a mouth 2 wide: the arcs about the mouth's corners (4, 5) and (2, 5) meet at
  // (3, 5 + √(1.44 − 1)); nothing of the pocket is on Γ.
  const double r = 1.2, h = std::sqrt(r * r - 1), spread = std::atan2(h, 1);
  const FingerLocus g = finger_locus(u_shape(), r);
  expect_closed(g);
  EXPECT_NEAR(g.length, 20 + 2 * r * (pi / 2 - spread) + 4 * (pi / 2) * r, 1e-9);
  ASSERT_EQ(g.notches.size(), 1u);
  EXPECT_NEAR(g.pieces[g.notches[0]].start.x, 3, 1e-12);
  EXPECT_NEAR(g.pieces[g.notches[0]].start.y, 5 + h, 1e-12);
  for (const LocusPiece& p : g.pieces)
    if (p.kind == LocusPiece::Kind::segment) {
      EXPECT_TRUE(p.feature < 3 || p.feature > 5) << "edge " << p.feature;
    }
}

TEST(FingerLocus, OnAConvexPolygonItsStatesAreTheOffsetBoundarys) {
  // P1's vertices: every s gives the centre, contact and normal of OffsetBoundary::state.
  const Polygon p1 = *builtin_polygon("P1");
  const double r = p1.diameter() / 25;
  const OffsetBoundary boundary(p1, r);
  const FingerLocus g = finger_locus(p1.vertices(), r);
  EXPECT_NEAR(g.length, boundary.length(), 1e-12);
  for (int k = 0; k < 1000; ++k) {
    const double s = k / 1000.0;
    const FingerState expected = boundary.state(s);
    const LocusState got = locus_state(p1.vertices(), r, g, s);
    ASSERT_EQ(got.contacts.size(), 1u) << s;
    EXPECT_LT(norm(got.centre - expected.centre), 1e-12) << s;
    EXPECT_LT(norm(got.contacts[0].point - expected.contact), 1e-12) << s;
    EXPECT_LT(norm(got.contacts[0].normal - expected.normal), 1e-12) << s;
  }
}

TEST(FingerLocus, AFingerAtANotchTouchesBothFeatures) {
  // The U at r = 0.4: the notch at (3.6, 2.4) touches the pocket's wall x = 4 at (4, 2.4) and its
  // floor y = 2 at (3.6, 2), pushing right and down.
  const FingerLocus g = finger_locus(u_shape(), 0.4);
  const LocusState at = notch_state(u_shape(), 0.4, g, 0);
  EXPECT_LT(norm(at.centre - Vec2{3.6, 2.4}), 1e-12);
  ASSERT_EQ(at.contacts.size(), 2u);
  EXPECT_LT(norm(at.contacts[0].point - Vec2{4, 2.4}), 1e-12);
  EXPECT_LT(norm(at.contacts[0].normal - Vec2{1, 0}), 1e-12);
  EXPECT_LT(norm(at.contacts[1].point - Vec2{3.6, 2}), 1e-12);
  EXPECT_LT(norm(at.contacts[1].normal - Vec2{0, -1}), 1e-12);
  // Just before and just after, one contact each: the wall's, then the floor's.
  double s = 0;
  for (std::size_t k = 0; k < g.notches[0]; ++k) s += g.pieces[k].length;
  const LocusState before = locus_state(u_shape(), 0.4, g, (s - 1e-6) / g.length);
  const LocusState after = locus_state(u_shape(), 0.4, g, (s + 1e-6) / g.length);
  ASSERT_EQ(before.contacts.size(), 1u);
  ASSERT_EQ(after.contacts.size(), 1u);
  EXPECT_LT(norm(before.contacts[0].normal - Vec2{1, 0}), 1e-12);
  EXPECT_LT(norm(after.contacts[0].normal - Vec2{0, -1}), 1e-12);
}

TEST(FingerLocus, AGraspInFormClosureOnlyBecauseAFingerAtANotchPushesAtBothContacts) {
  // The U at r = 0.4: fingers 1 and 2 under the bottom edge push up, finger 3 on the right side
  // pushes left; finger 0 at the pocket's notch pushes right on the wall and down on the floor.
  // Five wrenches span; without either of the notch's two, nothing pushes down or nothing right.
  const double r = 0.4;
  const FingerLocus g = finger_locus(u_shape(), r);
  double notch = 0;
  for (std::size_t k = 0; k < g.notches[0]; ++k) notch += g.pieces[k].length;
  const std::array<double, 4> s{notch / g.length, 0, 0.03, 0.35};
  std::vector<Wrench> others;
  for (std::size_t i = 1; i < 4; ++i)
    for (const LocusContact& c : locus_state(u_shape(), r, g, s[i]).contacts)
      others.push_back(make_wrench(c.point.x, c.point.y, c.normal.x, c.normal.y));
  ASSERT_EQ(others.size(), 3u);
  std::vector<Wrench> five = others;
  for (const LocusContact& c : notch_state(u_shape(), r, g, 0).contacts)
    five.push_back(make_wrench(c.point.x, c.point.y, c.normal.x, c.normal.y));
  EXPECT_TRUE(positive_span(five).spans);
  // Feasible too: the centres apart (the notch's centre is finger 0's).
  EXPECT_TRUE(locus_grasp(u_shape(), r, g, {(notch + 1e-9) / g.length, 0, 0.03, 0.35}).feasible);
  for (const LocusContact& c : notch_state(u_shape(), r, g, 0).contacts) {
    std::vector<Wrench> four = others;
    four.push_back(make_wrench(c.point.x, c.point.y, c.normal.x, c.normal.y));
    EXPECT_FALSE(positive_span(four).spans)
        << "the notch's contact at (" << c.point.x << ", " << c.point.y << ") alone";
  }
}

TEST(FingerLocus, ConformanceGraspsAwayFromNotchesAgree) {
  // The independent implementation's grasps on simple polygons (tests/data/conformance/), those
  // with no finger at a notch — which side of a notch a double lies on is for the exact locus —
  // read in double: the same verdict, each with a margin of at least 2.5e-4.
  std::size_t checked = 0, valid = 0;
  test::for_each_nonconvex_case([&](const test::NonconvexCase& c) {
    if (c.query["query"] != "grasp" || c.expected["notch"].get<bool>()) return;
    const LocusGrasp g =
        locus_grasp(c.vertices, c.r, finger_locus(c.vertices, c.r), c.query["grasp"].get<std::array<double, 4>>());
    EXPECT_EQ(g.form_closure && g.feasible ? "valid" : "invalid", c.expected["verdict"].get<std::string>())
        << c.query["id"];
    ++checked;
    valid += c.expected["verdict"] == "valid";
  });
  EXPECT_EQ(checked, 13u);
  EXPECT_GE(valid, 5u);
}

TEST(FingerLocus, ATenThousandVertexCombHasANotchAtEveryReflexCorner) {
  // Teeth and gaps of width 1 at r = 0.3: every gap open (2r < 1), so each reflex corner of a gap's
  // floor is a notch and each convex corner an arc (an R-tree keeps this near-linear: 15 ms here,
  // where comparing every piece with every edge took 7.5 s).
  const long width = 4999;
  std::vector<Vec2> v{{0, 0}, {double(width), 0}, {double(width), 20}};
  for (long x = width - 1; x >= 1; --x) {
    const bool down = (width - 1 - x) % 2 == 0;
    v.push_back({double(x), down ? 20.0 : 10.0});
    v.push_back({double(x), down ? 10.0 : 20.0});
  }
  v.push_back({0, 20});
  ASSERT_EQ(v.size(), 10000u);
  std::size_t reflex = 0;
  for (std::size_t i = 0; i < v.size(); ++i)
    reflex += cross(v[i] - v[(i + v.size() - 1) % v.size()], v[(i + 1) % v.size()] - v[i]) < 0;
  const FingerLocus g = finger_locus(v, 0.3);
  expect_closed(g);
  EXPECT_EQ(g.notches.size(), reflex);
  EXPECT_EQ(g.pieces.size(), v.size() + (v.size() - reflex));  // every edge's segment, every convex corner's arc
}

// CGAL's offset: the outer boundary's length (segments and arcs of its circles) and its corners.
struct CgalOffset {
  double length = 0;
  std::size_t corners = 0;
};

CgalOffset cgal_offset(const std::vector<Vec2>& vertices, double r) {
  using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
  CGAL::Polygon_2<Kernel> polygon;
  for (const Vec2& v : vertices) polygon.push_back(Kernel::Point_2(v.x, v.y));
  const auto offset = CGAL::approximated_offset_2(polygon, r, 1e-12);
  const auto& outer = offset.outer_boundary();
  CgalOffset out;
  // Each x-monotone curve's length and its tangents at both ends, in the boundary's order.
  std::vector<std::pair<Vec2, Vec2>> tangents;
  for (auto c = outer.curves_begin(); c != outer.curves_end(); ++c) {
    const Vec2 a{CGAL::to_double(c->source().x()), CGAL::to_double(c->source().y())};
    const Vec2 b{CGAL::to_double(c->target().x()), CGAL::to_double(c->target().y())};
    if (c->is_linear()) {
      out.length += norm(b - a);
      tangents.push_back({(1 / norm(b - a)) * (b - a), (1 / norm(b - a)) * (b - a)});
      continue;
    }
    const auto& circle = c->supporting_circle();
    const Vec2 o{CGAL::to_double(circle.center().x()), CGAL::to_double(circle.center().y())};
    const double radius = std::sqrt(CGAL::to_double(circle.squared_radius()));
    const bool ccw = c->orientation() == CGAL::COUNTERCLOCKWISE;
    double turn = std::atan2(cross(a - o, b - o), dot(a - o, b - o));
    if (ccw && turn < 0) turn += 2 * pi;
    if (!ccw && turn > 0) turn -= 2 * pi;
    out.length += radius * std::fabs(turn);
    auto tangent = [&](Vec2 p) {
      const Vec2 d = (1 / radius) * (p - o);
      return ccw ? Vec2{-d.y, d.x} : Vec2{d.y, -d.x};
    };
    tangents.push_back({tangent(a), tangent(b)});
  }
  for (std::size_t k = 0; k < tangents.size(); ++k)
    out.corners +=
        std::fabs(cross(tangents[(k + tangents.size() - 1) % tangents.size()].second, tangents[k].first)) > 1e-6;
  return out;
}

TEST(FingerLocus, AgreesWithCgalsOffsetOnRandomSimplePolygons) {
  // Not vacuous: notches on most of them, and pockets closing as r grows (fewer notches).
  std::size_t with_notches = 0, closing = 0;
  for (std::uint64_t k = 0; k < 40; ++k) {
    Rng rng = Rng::stream(11, k);
    std::vector<Vec2> v;
    for (const RationalPoint& p : random_simple_polygon(rng)) v.push_back({to_double(p.x), to_double(p.y)});
    std::size_t smallest_radius_notches = 0;
    for (const double r : {0.02, 0.08, 0.2, 0.4}) {
      const FingerLocus g = finger_locus(v, r);
      if (r == 0.02) smallest_radius_notches = g.notches.size(), with_notches += !g.notches.empty();
      if (r == 0.4) closing += g.notches.size() < smallest_radius_notches;
      expect_closed(g);
      const CgalOffset c = cgal_offset(v, r);
      EXPECT_NEAR(g.length, c.length, 1e-6) << "polygon " << k << ", r = " << r;
      EXPECT_EQ(g.notches.size(), c.corners) << "polygon " << k << ", r = " << r;
    }
  }
  EXPECT_GE(with_notches, 30u);
  EXPECT_GE(closing, 1u);
  std::cout << with_notches << " of 40 with notches at r = 0.02; " << closing << " with fewer at r = 0.4\n";
}

TEST(FingerLocus, AgreesWithCgalsOffsetOnPocketsOpenAndClosed) {
  // A comb of three pockets 1, 2 and 3 wide (depth 4), the U, and a flask (a chamber 4 wide
  // behind a neck 1 wide), from every pocket open to all closed: a chamber left behind a closed
  // neck is a hole of the offset, not part of Γ.
  const std::vector<Vec2> comb{{0, 0}, {12, 0}, {12, 5}, {11, 5}, {11, 1}, {8, 1}, {8, 5}, {7, 5},
                               {7, 1}, {5, 1},  {5, 5},  {4, 5},  {4, 1},  {3, 1}, {3, 5}, {0, 5}};
  const std::vector<Vec2> flask{{0, 0}, {10, 0}, {10, 8}, {5.5, 8}, {5.5, 6}, {7, 6},
                                {7, 2}, {3, 2},  {3, 6},  {4.5, 6}, {4.5, 8}, {0, 8}};
  for (const auto& shape : {comb, u_shape(), flask})
    for (const double r : {0.3, 0.7, 1.2, 1.7, 2.5}) {
      const FingerLocus g = finger_locus(shape, r);
      expect_closed(g);
      const CgalOffset c = cgal_offset(shape, r);
      EXPECT_NEAR(g.length, c.length, 1e-6) << shape.size() << " vertices, r = " << r;
      EXPECT_EQ(g.notches.size(), c.corners) << shape.size() << " vertices, r = " << r;
    }
}

}  // namespace
}  // namespace regrasp
