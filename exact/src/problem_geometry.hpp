// What the exact decisions of one problem share (private to exact/).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "interval_filter.hpp"
#include "certified_boundary.hpp"
#include "regrasp/model/problem.hpp"

namespace regrasp::exact {

// What the exact decisions of one problem share, built once and kept by the checker: the
// boundary at each precision used, and which edges are parallel.
//
// Exact zeros: a ball that is exactly zero (radius 0) certifies a zero, since every input in
// the input balls gives it. And three fingers on segments whose edges are pairwise parallel
// push along one direction: their three wrenches lie in a plane and the cofactor without them
// is zero for every contact position (proofs/parallel_contacts.md). Edge directions are exact
// rationals, so parallelism is decided exactly; balls alone would only shrink towards zero.
class ProblemGeometry {
 public:
  explicit ProblemGeometry(const Problem& problem)
      : problem_(problem), fast_(boundary(kFilterSourcePrecision)) {
    const auto& poly = problem.polygon;
    const std::size_t n = poly.size();
    parallel_.assign(n, std::vector<bool>(n, false));
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) {
        const auto& a0 = poly.exact_vertex(i);
        const auto& a1 = poly.exact_vertex((i + 1) % n);
        const auto& b0 = poly.exact_vertex(j);
        const auto& b1 = poly.exact_vertex((j + 1) % n);
        parallel_[i][j] = (a1.x - a0.x) * (b1.y - b0.y) == (a1.y - a0.y) * (b1.x - b0.x);
      }
  }
  /// Whether this geometry was built from a problem equal to `p` (exact vertices and radius).
  bool describes(const Problem& p) const {
    const std::uint64_t id = p.polygon.identity();
    const bool same_polygon = (id != 0 && id == problem_.polygon.identity()) ||
                              p.polygon.exact_vertices() == problem_.polygon.exact_vertices();
    return same_polygon &&
           p.radius_spec.is_relative() == problem_.radius_spec.is_relative() &&
           p.radius_spec.value() == problem_.radius_spec.value();
  }
  const CertifiedBoundary& boundary(slong prec) const {
    std::lock_guard lock(mutex_);
    auto& slot = boundaries_[prec];
    if (!slot) slot = std::make_unique<CertifiedBoundary>(problem_, prec);
    return *slot;
  }
  bool parallel(int i, int j) const { return parallel_[i][j]; }
  const IntervalBoundary& fast() const { return fast_; }

 private:
  static constexpr slong kFilterSourcePrecision = 64;
  Problem problem_;
  std::vector<std::vector<bool>> parallel_;  // edges i and j are parallel (exactly)
  mutable std::mutex mutex_;
  mutable std::map<slong, std::unique_ptr<CertifiedBoundary>> boundaries_;
  IntervalBoundary fast_;  // after boundaries_: built from boundary(64)
};

}  // namespace regrasp::exact
