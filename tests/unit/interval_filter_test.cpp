// The exact backend's double-interval filter (exact/src/interval_filter.cpp) must enclose the
// true finger states: checked against Arb at 256 bits on ranges of every width, on every kind
// of feature, including arcs past a quarter turn (where sin is not monotone) and the origin.
#include <gtest/gtest.h>

#include <fstream>

#include "interval_filter.hpp"
#include "model_fixtures.hpp"
#include "certified_boundary.hpp"
#include "regrasp/io/json_format.hpp"
#include "regrasp/model/random.hpp"

namespace regrasp {
namespace {

using exact::CertifiedBoundary;
using exact::IntervalBoundary;

void expect_inside(const exact::Interval& iv, const exact::Ball& truth, const char* what, double s) {
  EXPECT_LE(iv.inf(), truth.mid()) << what << " at s = " << s;
  EXPECT_GE(iv.sup(), truth.mid()) << what << " at s = " << s;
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
    IntervalBoundary::Finger f;
    if (!filter.enclose_parameters(lo, hi, f)) continue;
    ++enclosed;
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
  }
  EXPECT_GT(enclosed, 2900);
}

TEST(IntervalFilter, EnclosesTheStatesOfTheBuiltInPolygons) {
  for (const char* name : {"P1", "P2", "P3", "P4"}) {
    std::ifstream in(std::string(REGRASP_DATA_DIR) + "/polygons/" + name + ".json");
    check_problem(Problem(ConvexPolygon(polygon_file_from_json(nlohmann::json::parse(in), name)),
                          FingerRadius::relative(Rational(25))),
                  name[1]);
  }
}

TEST(IntervalFilter, EnclosesArcsWiderThanAQuarterTurn) {
  // A triangle with a sharp vertex: exterior angles up to ~170°, and a large radius so that the
  // arcs are a large share of the boundary.
  const Problem p(ConvexPolygon(test::points({{"0", "0"}, {"10", "0"}, {"5", "1"}})), FingerRadius::absolute(Rational(2)));
  check_problem(p, 42);
}

}  // namespace
}  // namespace regrasp
