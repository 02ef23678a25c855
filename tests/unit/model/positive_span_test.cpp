// Positive span of any number of wrenches (positive_span.hpp, proofs/positive_span.md): the
// cofactor rule on four, an independent brute force on up to eight, hand cases, and every
// separating direction checked to separate.
#include "regrasp/model/positive_span.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "regrasp/model/form_closure.hpp"
#include "regrasp/model/rational.hpp"

namespace regrasp {
namespace {

using W = WrenchT<Rational>;

W wrench(long a, long b, long c) { return {Rational(a), Rational(b), Rational(c)}; }

Rational dot(const WrenchDirection<Rational>& y, const W& v) { return y[0] * v.fx + y[1] * v.fy + y[2] * v.torque; }

// The direction separates every wrench and is not zero.
bool separates(const WrenchDirection<Rational>& y, const std::vector<W>& w) {
  if (sgn(y[0]) == 0 && sgn(y[1]) == 0 && sgn(y[2]) == 0) return false;
  for (const W& v : w)
    if (sgn(dot(y, v)) > 0) return false;
  return true;
}

// x in the cone of the wrenches, by conic Carathéodory: x is a non-negative combination of one,
// two or three linearly independent wrenches, each case solved exactly.
bool in_cone(const W& x, const std::vector<W>& w) {
  const std::size_t m = w.size();
  auto is_zero = [](const W& v) { return sgn(v.fx) == 0 && sgn(v.fy) == 0 && sgn(v.torque) == 0; };
  if (is_zero(x)) return true;
  for (std::size_t i = 0; i < m; ++i) {
    // x = a w_i, a ≥ 0: parallel and pointing the same way.
    const Rational c0 = w[i].fy * x.torque - w[i].torque * x.fy, c1 = w[i].torque * x.fx - w[i].fx * x.torque,
                   c2 = w[i].fx * x.fy - w[i].fy * x.fx;
    if (sgn(c0) == 0 && sgn(c1) == 0 && sgn(c2) == 0 &&
        sgn(w[i].fx * x.fx + w[i].fy * x.fy + w[i].torque * x.torque) > 0)
      return true;
    for (std::size_t j = i + 1; j < m; ++j) {
      // x = a w_i + b w_j: solved on the 2x2 minor that is not zero, then checked in full.
      const std::array<std::array<Rational, 2>, 3> rows{
          {{w[i].fx, w[j].fx}, {w[i].fy, w[j].fy}, {w[i].torque, w[j].torque}}};
      const std::array<Rational, 3> rhs{x.fx, x.fy, x.torque};
      for (int p = 0; p < 3; ++p)
        for (int q = p + 1; q < 3; ++q) {
          const Rational det = rows[p][0] * rows[q][1] - rows[p][1] * rows[q][0];
          if (sgn(det) == 0) continue;
          const Rational a = (rhs[p] * rows[q][1] - rows[p][1] * rhs[q]) / det;
          const Rational b = (rows[p][0] * rhs[q] - rhs[p] * rows[q][0]) / det;
          bool fits = sgn(a) >= 0 && sgn(b) >= 0;
          for (int r = 0; r < 3 && fits; ++r) fits = rows[r][0] * a + rows[r][1] * b == rhs[r];
          if (fits) return true;
        }
      for (std::size_t k = j + 1; k < m; ++k) {
        const Rational d = det3(w[i], w[j], w[k]);
        if (sgn(d) == 0) continue;
        // Cramer: each coefficient a determinant with x in its column.
        const Rational a = det3(x, w[j], w[k]) / d, b = det3(w[i], x, w[k]) / d, c = det3(w[i], w[j], x) / d;
        if (sgn(a) >= 0 && sgn(b) >= 0 && sgn(c) >= 0) return true;
      }
    }
  }
  return false;
}

// Positive span by the brute force: each of ±e1, ±e2, ±e3 in the cone.
bool spans_by_brute_force(const std::vector<W>& w) {
  for (const W& e :
       {wrench(1, 0, 0), wrench(-1, 0, 0), wrench(0, 1, 0), wrench(0, -1, 0), wrench(0, 0, 1), wrench(0, 0, -1)})
    if (!in_cone(e, w)) return false;
  return true;
}

TEST(PositiveSpan, TheSixAxesSpanAndNoFiveOfThemDo) {
  const std::vector<W> axes{wrench(1, 0, 0),  wrench(-1, 0, 0), wrench(0, 1, 0),
                            wrench(0, -1, 0), wrench(0, 0, 1),  wrench(0, 0, -1)};
  EXPECT_TRUE(positive_span(axes).spans);
  for (std::size_t k = 0; k < axes.size(); ++k) {
    std::vector<W> five = axes;
    five.erase(five.begin() + static_cast<long>(k));
    const auto p = positive_span(five);
    EXPECT_FALSE(p.spans) << k;
    ASSERT_TRUE(p.separating) << k;
    EXPECT_TRUE(separates(*p.separating, five)) << k;
  }
}

TEST(PositiveSpan, FewerThanFourOrDegenerateWrenchesNeverSpan) {
  for (const std::vector<W>& w :
       {std::vector<W>{}, std::vector<W>{wrench(0, 0, 0)}, std::vector<W>{wrench(1, 0, 0), wrench(-1, 0, 0)},
        std::vector<W>{wrench(1, 0, 0), wrench(0, 1, 0), wrench(-1, -1, 0), wrench(2, 3, 0)},  // rank 2
        std::vector<W>{wrench(1, 0, 0), wrench(0, 1, 0), wrench(0, 0, 1)}}) {
    const auto p = positive_span(w);
    EXPECT_FALSE(p.spans) << w.size();
    ASSERT_TRUE(p.separating);
    EXPECT_TRUE(separates(*p.separating, w)) << w.size();
  }
}

RC_GTEST_PROP(PositiveSpan, FourWrenchesAgreeWithTheCofactorRule, ()) {
  const auto entry = rc::gen::inRange<long>(-3, 4);
  std::array<W, 4> four;
  for (W& v : four) v = wrench(*entry, *entry, *entry);
  std::array<Sign, 4> signs;
  for (int k = 0; k < 4; ++k) signs[k] = static_cast<Sign>(sgn(cofactor(four, k)));
  const auto p = positive_span(std::vector<W>(four.begin(), four.end()));
  RC_ASSERT(p.spans == in_form_closure(signs));
  if (!p.spans) RC_ASSERT(separates(*p.separating, std::vector<W>(four.begin(), four.end())));
}

RC_GTEST_PROP(PositiveSpan, AgreesWithTheBruteForceOnUpToEightWrenches, ()) {
  const auto m = *rc::gen::inRange<std::size_t>(0, 9);
  const auto entry = rc::gen::inRange<long>(-2, 3);
  std::vector<W> w;
  for (std::size_t k = 0; k < m; ++k) w.push_back(wrench(*entry, *entry, *entry));
  const auto p = positive_span(w);
  RC_TAG(p.spans);
  RC_ASSERT(p.spans == spans_by_brute_force(w));
  if (!p.spans) RC_ASSERT(p.separating && separates(*p.separating, w));
}

TEST(PositiveSpan, DoublesAreReadByTheSignsOfTheirDeterminants) {
  const std::vector<WrenchT<double>> w{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0.5}, {0, -1, 0.5}, {0, 0, -1}};
  EXPECT_TRUE(positive_span(w).spans);
}

}  // namespace
}  // namespace regrasp
