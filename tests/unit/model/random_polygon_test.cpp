// Seeded random convex and simple polygons (lib/include/regrasp/model/random_polygon.hpp) and the shared
// deterministic work loop (parallel_for.hpp).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "regrasp/plan/parallel_for.hpp"
#include "regrasp/model/random_polygon.hpp"
#include "regrasp/model/simple_polygon.hpp"

namespace regrasp {
namespace {

TEST(RandomConvexPolygon, IsValidOnTheGridWithLongEnoughEdgesAndRepeatsForASeed) {
  int sizes_seen = 0;
  std::vector<bool> seen(11, false);
  for (std::uint64_t k = 0; k < 200; ++k) {
    Rng rng = Rng::stream(5, k), again = Rng::stream(5, k);
    const Polygon p = random_convex_polygon(rng);  // the constructor validated strict convexity
    EXPECT_EQ(p.exact_vertices(), random_convex_polygon(again).exact_vertices());
    ASSERT_GE(p.size(), 4u);
    ASSERT_LE(p.size(), 10u);
    if (!seen[p.size()]) seen[p.size()] = true, ++sizes_seen;
    for (std::size_t i = 0; i < p.size(); ++i) {
      for (const Rational& c : {p.exact_vertex(i).x, p.exact_vertex(i).y}) {
        // A multiple of 2^-10 inside the unit disc's bounding box (plus rounding).
        const Rational scaled = c * 1024;
        EXPECT_EQ(scaled.get_den(), 1) << to_string(c);
        EXPECT_LE(abs(c), Rational(1025, 1024));
      }
      const Vec2 e = p.vertex((i + 1) % p.size()) - p.vertex(i);
      EXPECT_GE(std::hypot(e.x, e.y), 0.05);
    }
  }
  EXPECT_EQ(sizes_seen, 7);  // every size from 4 to 10 occurs in 200 draws
}

TEST(RandomSimplePolygon, IsSimpleNotConvexOnTheGridAndRepeatsForASeed) {
  std::vector<bool> seen(13, false);
  for (std::uint64_t k = 0; k < 200; ++k) {
    Rng rng = Rng::stream(7, k), again = Rng::stream(7, k);
    const std::vector<RationalPoint> v = random_simple_polygon(rng);
    EXPECT_EQ(v, random_simple_polygon(again)) << k;
    EXPECT_NO_THROW(validate_simple_polygon(v, "drawn")) << k;
    ASSERT_GE(v.size(), 5u);
    ASSERT_LE(v.size(), 12u);
    seen[v.size()] = true;
    int reflex = 0;
    const std::size_t n = v.size();
    for (std::size_t i = 0; i < n; ++i) {
      reflex += orientation(v[(i + n - 1) % n], v[i], v[(i + 1) % n]) < 0;
      EXPECT_EQ(v[i].x * 1024, Rational(mpz_class(v[i].x * 1024))) << "on the 2^-10 grid";
      EXPECT_GE(std::hypot(to_double(v[(i + 1) % n].x - v[i].x), to_double(v[(i + 1) % n].y - v[i].y)), 0.05);
    }
    EXPECT_GE(reflex, 1) << k;
  }
  for (std::size_t n = 5; n <= 12; ++n) EXPECT_TRUE(seen[n]) << n << " vertices never drawn";
}

TEST(ParallelFor, VisitsEveryIndexOnceForAnyThreadCountAndReportsTheEnd) {
  for (int threads : {1, 2, 3, 8}) {
    std::vector<std::atomic<int>> hits(1000);
    std::int64_t last_done = -1, last_total = -1;
    parallel_for(
        1000, threads, [&](std::int64_t k) { ++hits[static_cast<std::size_t>(k)]; },
        [&](std::int64_t d, std::int64_t t) { last_done = d, last_total = t; }, 7);
    for (const auto& h : hits) ASSERT_EQ(h.load(), 1) << threads;
    EXPECT_EQ(last_done, 1000);
    EXPECT_EQ(last_total, 1000);
  }
  int calls = 0;
  parallel_for(0, 4, [&](std::int64_t) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(ParallelFor, RethrowsTheFirstFailureOnTheCallingThread) {
  EXPECT_THROW(parallel_for(500, 2,
                            [](std::int64_t k) {
                              if (k == 123) throw std::runtime_error("refused");
                            }),
               std::runtime_error);
}

}  // namespace
}  // namespace regrasp
