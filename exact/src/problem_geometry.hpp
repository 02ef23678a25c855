// What the exact decisions of one problem share (private to exact/).
#pragma once

#include <algorithm>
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
      : fast_(built(problem, precisions)), direction_class_(direction_classes(problem.polygon)),
        placement_(placement_data(problem, boundary(kFilterSourcePrecision))) {}
  /// The certified boundary at `prec`, one of the precisions given at construction.
  const CertifiedBoundary& boundary(slong prec) const {
    const auto it = boundaries_.find(prec);
    if (it == boundaries_.end()) throw std::logic_error("exact: no boundary built at precision " + std::to_string(prec));
    return *it->second;
  }
  bool parallel(int i, int j) const { return direction_class_[i] == direction_class_[j]; }
  const IntervalBoundary& fast() const { return fast_; }

  /// What placing the body in double intervals needs (certified_motion.cpp): each vertex less
  /// the vertex mean, the boundary's origin less the mean, an upper bound of the largest vertex
  /// distance from the mean, r and an upper bound of L.
  struct PlacementData {
    std::vector<std::array<Interval, 2>> offsets;
    std::array<Interval, 2> origin;
    double rho = 0, length = 0;
    Interval radius;
  };
  const PlacementData& placement_data() const { return placement_; }

 private:
  static constexpr slong kFilterSourcePrecision = 64;
  // Builds every boundary (the filter's source precision too) and returns the filter's source.
  const CertifiedBoundary& built(const Problem& problem, std::vector<slong> precisions) {
    precisions.push_back(kFilterSourcePrecision);
    for (slong prec : precisions)
      if (!boundaries_.count(prec)) boundaries_.emplace(prec, std::make_unique<CertifiedBoundary>(problem, prec));
    return *boundaries_.at(kFilterSourcePrecision);
  }

  // Edges i and j are parallel (exactly; either way round) iff their classes are equal. Linear
  // storage and n log n to build: a pairwise table would be quadratic in both.
  static std::vector<int> direction_classes(const ConvexPolygon& poly) {
    const std::size_t n = poly.size();
    struct Direction {
      Rational x, y;
      std::size_t edge;
    };
    std::vector<Direction> d;
    for (std::size_t i = 0; i < n; ++i) {
      const auto& a = poly.exact_vertex(i);
      const auto& b = poly.exact_vertex((i + 1) % n);
      Direction e{b.x - a.x, b.y - a.y, i};
      // Folded into the half-turn [0, π): an edge and its antiparallel partner meet there.
      if (sgn(e.y) < 0 || (sgn(e.y) == 0 && sgn(e.x) < 0)) e.x = -e.x, e.y = -e.y;
      d.push_back(std::move(e));
    }
    // Within [0, π) the angle order is the sign of the cross product.
    std::sort(d.begin(), d.end(), [](const Direction& a, const Direction& b) { return a.x * b.y > a.y * b.x; });
    std::vector<int> cls(n);
    int current = 0;
    for (std::size_t k = 0; k < n; ++k) {
      if (k > 0 && d[k - 1].x * d[k].y != d[k - 1].y * d[k].x) ++current;
      cls[d[k].edge] = current;
    }
    return cls;
  }

  static PlacementData placement_data(const Problem& problem, const CertifiedBoundary& boundary);

  std::map<slong, std::unique_ptr<CertifiedBoundary>> boundaries_;
  IntervalBoundary fast_;  // after boundaries_: built from boundary(64)
  std::vector<int> direction_class_;
  PlacementData placement_;
};

}  // namespace regrasp::exact
