// The index over ordered enclosures (exact/src/span_index.hpp) must never leave out an
// enclosure that meets the query, however much rounding made neighbours overlap or step back:
// checked against a scan of every enclosure, with a hand-made case first.
#include <gtest/gtest.h>

#include <random>

#include "span_index.hpp"

namespace regrasp {
namespace {

using exact::SpanIndex;
using Spans = std::vector<std::pair<double, double>>;

// Spans 1 and 2 step back (span 2 starts and ends before span 1 does): a search on the raw
// upper ends would see them out of order.
TEST(SpanIndex, KeepsEveryCandidateWhenEnclosuresStepBack) {
  const SpanIndex index(Spans{{0, 1}, {1, 2.5}, {0.9, 2}, {2, 3}, {3, 4}});
  EXPECT_EQ(index.candidates(2.2, 2.2), (std::pair<std::size_t, std::size_t>{1, 4}));
  EXPECT_EQ(index.candidates(0.95, 0.95), (std::pair<std::size_t, std::size_t>{0, 3}));
  EXPECT_EQ(index.candidates(3.5, 3.6), (std::pair<std::size_t, std::size_t>{4, 5}));
  // Outside every span: an empty range.
  const auto [first, last] = index.candidates(5, 6);
  EXPECT_EQ(first, last);
}

TEST(SpanIndex, NeverLeavesOutAnEnclosureThatMeetsTheQuery) {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int trial = 0; trial < 200; ++trial) {
    // Increasing true values with enclosures of random widths, some wider than the gaps.
    Spans spans;
    double value = 0;
    for (int k = 0; k < 50; ++k) {
      value += unit(rng) < 0.2 ? 1e-6 * unit(rng) : unit(rng);
      const double below = unit(rng) < 0.3 ? unit(rng) : 1e-9, above = unit(rng) < 0.3 ? unit(rng) : 1e-9;
      spans.emplace_back(value - below, value + above);
    }
    const SpanIndex index(spans);
    for (int q = 0; q < 50; ++q) {
      const double a = unit(rng) * (value + 1) - 0.5, b = a + (q % 2 ? 0.0 : unit(rng));
      const auto [first, last] = index.candidates(a, b);
      ASSERT_LE(first, last);
      ASSERT_LE(last, spans.size());
      for (std::size_t k = 0; k < spans.size(); ++k) {
        const bool meets = spans[k].second >= a && spans[k].first <= b;
        if (meets) {
          EXPECT_TRUE(k >= first && k < last) << "span " << k << " left out of [" << a << ", " << b << "]";
        }
      }
    }
  }
}

}  // namespace
}  // namespace regrasp
