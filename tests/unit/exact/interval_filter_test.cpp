// The exact backend's double-interval filter (exact/src/interval_filter.cpp) must enclose the
// true finger states: checked against Arb at 256 bits on ranges of every width, on every kind
// of feature, including arcs past a quarter turn (where sin is not monotone) and the origin.
#include <gtest/gtest.h>

#include <fstream>
#include <numbers>

#include "interval_filter.hpp"
#include "model_fixtures.hpp"
#include "certified_boundary.hpp"
#include "regrasp/io/json_format.hpp"
#include "regrasp/model/random.hpp"
#include "regrasp/model/regrasp_motion.hpp"

namespace regrasp {
namespace {

using exact::CertifiedBoundary;
using exact::IntervalBoundary;

// A finger moving backwards through the origin crosses, after wrapping, the junctions at σ_m − 1
// (σ_m near 1): every crossing must be bracketed, or a piece between brackets could span two
// features. The rectangle [0,4]×[0,2] with r = 1/10: L = 12 + π/5 and A_0, the last feature,
// starts at σ = 1 − (π/20)/L. From s = 1/100 to 96/100 (δ = −1/20) the finger passes the origin
// at t = 1/5 and the start of A_0 at t = (σ − 1 − 1/100)/(−1/20).
TEST(JunctionBrackets, CoverTheCrossingsAfterAFingerWrapsBackwards) {
  const Problem p = test::problem_with_radius(test::rectangle_4x2(), "1/10");
  const CertifiedBoundary b64(p, 64);
  const IntervalBoundary filter(b64);
  const Grasp from{test::param("1/100"), test::param("3/10"), test::param("1/2"), test::param("7/10")};
  const Grasp to{test::param("96/100"), test::param("3/10"), test::param("1/2"), test::param("7/10")};
  const RegraspMotion m = RegraspMotion::make(from, to, {0, 1, 2, 3}, Interpolation::shortest);
  ASSERT_EQ(m.fingers[0].delta, Rational(-1, 20));
  const double L = 12 + std::numbers::pi / 5, sigma = 1 - (std::numbers::pi / 20) / L;
  const double origin = 0.2, arc_start = (sigma - 1 - 0.01) / -0.05;
  auto bracketed = [&](double t) {
    for (const auto& b : filter.junction_brackets(parallel_stage(m)))
      if (b[0] <= t && t <= b[1]) return true;
    return false;
  };
  EXPECT_TRUE(bracketed(origin));
  EXPECT_TRUE(bracketed(arc_start)) << arc_start;
  EXPECT_FALSE(bracketed(0.3));
  EXPECT_FALSE(bracketed(0.7));
}

void expect_inside(const exact::Interval& iv, const exact::Ball& truth, const char* what, double s) {
  EXPECT_LE(iv.inf(), truth.mid()) << what << " at s = " << s;
  EXPECT_GE(iv.sup(), truth.mid()) << what << " at s = " << s;
}

// The filter's enclosure of the parameters [lo, hi] holds the 256-bit state at five of them;
// false when the filter could not enclose the range.
bool expect_encloses(const IntervalBoundary& filter, const CertifiedBoundary& b256, double lo, double hi) {
  IntervalBoundary::Finger f;
  if (!filter.enclose_parameters(lo, hi, f)) return false;
  for (int j = 0; j <= 4; ++j) {
    const double s = lo + (hi - lo) * j / 4;
    const exact::FingerEnclosure t = b256.enclose(exact_rational(s), exact_rational(s));
    expect_inside(f.contact.x, t.contact.x, "contact.x", s);
    expect_inside(f.contact.y, t.contact.y, "contact.y", s);
    expect_inside(f.normal.x, t.normal.x, "normal.x", s);
    expect_inside(f.normal.y, t.normal.y, "normal.y", s);
    expect_inside(f.centre.x, t.centre.x, "centre.x", s);
    expect_inside(f.centre.y, t.centre.y, "centre.y", s);
  }
  return true;
}

void check_problem(const Problem& p, std::uint64_t seed) {
  const CertifiedBoundary b64(p, 64), b256(p, 256);
  const IntervalBoundary filter(b64);
  Rng rng(seed);
  int enclosed = 0;
  for (int k = 0; k < 3000; ++k) {
    const double widths[] = {0.0, 1e-9, 1e-5, 1e-3, 0.02};
    const double w = widths[k % 5];
    double lo = rng.uniform01(), hi = std::min(1.0, lo + w);
    if (k % 97 == 0) lo = 0.0, hi = w;  // at the origin
    if (expect_encloses(filter, b256, lo, hi)) ++enclosed;
  }
  EXPECT_GT(enclosed, 2900);
}

// Ranges at and around every junction σ_m = start_m / L, of widths from none to a few ulps up:
// where a lookup must find the feature before and the one after.
void check_junctions(const Problem& p) {
  const CertifiedBoundary b64(p, 64), b256(p, 256);
  const IntervalBoundary filter(b64);
  int enclosed = 0, asked = 0;
  for (const auto& feature : b64.features()) {
    const double sigma = feature.start.mid() / b64.length().mid();
    for (double w : {0.0, 1e-17, 1e-12}) {
      ++asked;
      if (expect_encloses(filter, b256, std::max(0.0, sigma - w), std::min(1.0, sigma + w))) ++enclosed;
    }
  }
  EXPECT_EQ(enclosed, asked);
}

TEST(IntervalFilter, EnclosesTheStatesOfTheBuiltInPolygons) {
  for (const char* name : {"P1", "P2", "P3", "P4"}) {
    std::ifstream in(std::string(REGRASP_DATA_DIR) + "/polygons/" + name + ".json");
    check_problem(
        Problem(Polygon(polygon_from_json(nlohmann::json::parse(in), name)), FingerRadius::relative(Rational(25))),
        name[1]);
  }
}

TEST(IntervalFilter, EnclosesArcsWiderThanAQuarterTurn) {
  // A triangle with a sharp vertex: exterior angles up to ~170°, and a large radius so that the
  // arcs are a large share of the boundary.
  const Problem p(Polygon(test::points({{"0", "0"}, {"10", "0"}, {"5", "1"}})), FingerRadius::absolute(Rational(2)));
  check_problem(p, 42);
}

// A polygon of 2000 vertices: lookups go by the index, not by every feature (span_index.hpp).
TEST(IntervalFilter, EnclosesTheStatesOfAPolygonOfTwoThousandVertices) {
  std::vector<RationalPoint> round;
  for (int i = 0; i < 2000; ++i) {
    const double a = 2 * std::numbers::pi * i / 2000;
    round.push_back({Rational(std::round(1e9 * std::cos(a))), Rational(std::round(1e9 * std::sin(a)))});
  }
  const Problem p(Polygon(round), FingerRadius::relative(Rational(25)));
  check_problem(p, 7);
  check_junctions(p);
}

// An edge of length √2·2⁻⁵⁰ (an ulp of 4) next to edges of length 2: the filter's double bounds
// of the features around it are about as wide as the edge, so they overlap, and their ends need
// not even ascend. Every junction must still be found.
TEST(IntervalFilter, FindsTheFeaturesAroundAnEdgeShorterThanTheEnclosures) {
  const Rational tiny = Rational(1) / Rational(mpz_class(1) << 50);
  const Problem p(Polygon({{Rational(0), Rational(0)},
                           {Rational(4), Rational(0)},
                           {Rational(4), Rational(2)},
                           {Rational(4) - tiny, Rational(2) + tiny},
                           {Rational(0), Rational(2)}}),
                  FingerRadius::absolute(Rational(1, 10)));
  check_problem(p, 11);
  check_junctions(p);
}

}  // namespace
}  // namespace regrasp
