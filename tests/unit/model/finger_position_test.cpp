// docs/model.md §2, §5: one type for where a finger is, a parameter or an exact contact.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "model_fixtures.hpp"
#include "regrasp/io/json_format.hpp"
#include "regrasp/model/grasp.hpp"

namespace regrasp {
namespace {

class FingerPositions : public ::testing::Test {
 protected:
  // The rectangle [0,4] × [0,2] with r = 1/2: L = 12 + π; S_0 starts at 0, A_1 at 4, and A_0
  // (the last feature) at 12 + 3π/4.
  const Problem p = test::problem_with_radius(test::rectangle_4x2(), "1/2");
  FingerPosition edge(long i, const char* lambda) const { return test::edge_contact(p.polygon, i, lambda); }
  FingerPosition vertex(long j, long dx, long dy) const { return test::vertex_contact(p.polygon, j, dx, dy); }
};

TEST_F(FingerPositions, HoldOnlyTheDataOfTheirKind) {
  const FingerPosition s = test::param("1/3"), e = edge(2, "1/4"), v = vertex(1, 1, -1);
  EXPECT_TRUE(s.is_parameter());
  EXPECT_EQ(s.parameter().exact, Rational(1, 3));
  EXPECT_EQ(e.kind(), FingerPosition::Kind::edge);
  EXPECT_EQ(e.index(), 2u);
  EXPECT_EQ(e.lambda(), Rational(1, 4));
  EXPECT_EQ(v.kind(), FingerPosition::Kind::vertex);
  EXPECT_EQ(v.index(), 1u);
  EXPECT_EQ(v.dx(), 1);
  EXPECT_EQ(v.dy(), -1);
  EXPECT_TRUE(e.is_contact() && v.is_contact() && !s.is_contact());
  EXPECT_EQ(e.with_lambda(Rational(3, 4)).lambda(), Rational(3, 4));
  EXPECT_EQ(e.with_lambda(Rational(3, 4)).index(), 2u);
  // A default position is parameter 0, so a default grasp is a grasp of parameters.
  EXPECT_TRUE(all_parameters(Grasp{}));
  EXPECT_FALSE(all_parameters(Grasp{s, s, e, s}));
  EXPECT_TRUE(all_contacts(Grasp{e, v, e, v}));
  EXPECT_FALSE(all_contacts(Grasp{e, v, s, v}));
}

TEST_F(FingerPositions, ContactsOutsideThePolygonOrTheConeAreRefusedByName) {
  auto message = [](auto make) {
    try {
      make();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message([&] { edge(4, "0"); }), "c: edge 4 does not exist; the polygon has edges 0-3");
  EXPECT_EQ(message([&] { edge(0, "5/4"); }), "c: lambda 5/4 is outside [0, 1]");
  EXPECT_EQ(message([&] { vertex(1, 0, 0); }), "c: direction (0, 0) has no direction");
  // At vertex 1 = (4, 0) the cone runs from o_0 = (0, −1) to o_1 = (1, 0): (−1, −1) is outside.
  EXPECT_NE(message([&] { vertex(1, -1, -1); }).find("outside the normal cone of vertex 1"), std::string::npos);
}

TEST_F(FingerPositions, EqualAsPositionsWhenDirectionsArePositiveMultiples) {
  EXPECT_TRUE(same_position(vertex(1, 1, -1), vertex(1, 3, -3)));
  EXPECT_FALSE(same_position(vertex(1, 1, -1), vertex(1, 1, -2)));
  EXPECT_FALSE(same_position(vertex(1, 1, -1), vertex(2, 1, 1)));
  EXPECT_TRUE(same_position(edge(0, "1/2"), edge(0, "2/4")));
  EXPECT_FALSE(same_position(edge(0, "1/2"), edge(2, "1/2")));
  EXPECT_TRUE(same_position(FingerPosition(test::param("1/2")), FingerPosition(test::param("2/4"))));
  EXPECT_FALSE(same_position(FingerPosition(test::param("0")), edge(0, "0")));
}

TEST_F(FingerPositions, AVertexContactAlongAnEdgeNormalIsThatEdgesEnd) {
  // (0, −1) is o_0, the start of vertex 1's cone: the junction with S_0 at λ = 1.
  const FingerPosition c = canonical_contact(p.polygon, vertex(1, 0, -1));
  ASSERT_EQ(c.kind(), FingerPosition::Kind::edge);
  EXPECT_EQ(c.index(), 0u);
  EXPECT_EQ(c.lambda(), 1);
  const FingerPosition d = canonical_contact(p.polygon, vertex(1, 2, 0));
  ASSERT_EQ(d.kind(), FingerPosition::Kind::edge);
  EXPECT_EQ(d.index(), 1u);
  EXPECT_EQ(d.lambda(), 0);
  EXPECT_EQ(canonical_contact(p.polygon, vertex(1, 1, -1)).kind(), FingerPosition::Kind::vertex);
}

TEST_F(FingerPositions, ApproximateParametersAreArcLengthOverL) {
  const double L = 12 + std::numbers::pi;
  EXPECT_NEAR(approximate_parameter(p.boundary, edge(0, "1/2")), 2 / L, 1e-15);
  EXPECT_NEAR(approximate_parameter(p.boundary, vertex(1, 1, -1)), (4 + std::numbers::pi / 8) / L, 1e-15);
  EXPECT_NEAR(approximate_parameter(p.boundary, vertex(0, -1, -1)), (12 + 7 * std::numbers::pi / 8) / L, 1e-15);
  EXPECT_EQ(approximate_parameter(p.boundary, test::param("1/4")), 0.25);
}

TEST_F(FingerPositions, AMixedGraspReadsBackFromItsJson) {
  const Grasp g{edge(0, "1/3"), test::param("1/7"), vertex(1, 1, -1), edge(3, "1")};
  const nlohmann::json j = grasp_to_json(g);
  EXPECT_EQ(j.dump(),
            R"([{"edge":0,"lambda":"1/3"},"1/7",{"direction":[1.0,-1.0],"vertex":1},{"edge":3,"lambda":1.0}])");
  const Grasp back = grasp_from_json(j, p.polygon, "g");
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(same_position(back[i], g[i])) << i;
}

}  // namespace
}  // namespace regrasp
