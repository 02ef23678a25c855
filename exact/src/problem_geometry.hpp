// What the exact decisions of one problem share (private to exact/).
#pragma once

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "interval_filter.hpp"
#include "certified_boundary.hpp"
#include "regrasp/model/problem.hpp"

namespace regrasp::exact {

// What the exact decisions of one problem share, built when the checker is made and never
// changed: the boundary at each precision the options allow, and which edges are parallel.
//
// Exact zeros: a ball that is exactly zero (radius 0) certifies a zero, since every input in
// the input balls gives it. And three fingers on segments whose edges are pairwise parallel
// push along one direction: their three wrenches lie in a plane and the cofactor without them
// is zero for every contact position (proofs/parallel_contacts.md). Edge directions are exact
// rationals, so parallelism is decided exactly; balls alone would only shrink towards zero.
class ProblemGeometry {
 public:
  /// `problem` must outlive the geometry; `precisions` are all the precisions boundary() is
  /// asked for (ExactOptions::precisions), each built here.
  ProblemGeometry(const Problem& problem, const std::vector<slong>& precisions)
      : fast_(built(problem, precisions)) {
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
  /// The certified boundary at `prec`, one of the precisions given at construction.
  const CertifiedBoundary& boundary(slong prec) const {
    const auto it = boundaries_.find(prec);
    if (it == boundaries_.end()) throw std::logic_error("exact: no boundary built at precision " + std::to_string(prec));
    return *it->second;
  }
  bool parallel(int i, int j) const { return parallel_[i][j]; }
  const IntervalBoundary& fast() const { return fast_; }

 private:
  static constexpr slong kFilterSourcePrecision = 64;
  // Builds every boundary (the filter's source precision too) and returns the filter's source.
  const CertifiedBoundary& built(const Problem& problem, std::vector<slong> precisions) {
    precisions.push_back(kFilterSourcePrecision);
    for (slong prec : precisions)
      if (!boundaries_.count(prec)) boundaries_.emplace(prec, std::make_unique<CertifiedBoundary>(problem, prec));
    return *boundaries_.at(kFilterSourcePrecision);
  }

  std::vector<std::vector<bool>> parallel_;  // edges i and j are parallel (exactly)
  std::map<slong, std::unique_ptr<CertifiedBoundary>> boundaries_;
  IntervalBoundary fast_;  // after boundaries_: built from boundary(64)
};

}  // namespace regrasp::exact
