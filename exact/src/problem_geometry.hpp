// What the exact decisions of one problem share (private to exact/).
#pragma once

#include <algorithm>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include <CGAL/mpq_class.h>

#include "interval_filter.hpp"
#include "static_grasp_filter.hpp"
#include "certified_boundary.hpp"
#include "regrasp/model/input_error.hpp"
#include "regrasp/model/problem.hpp"

namespace regrasp::exact {

// What the exact decisions of one problem share, never changed once built: the boundary at each
// precision the options allow (the filter's source when the checker is made, each other on its
// first use: most problems never need more than 64 bits, and a boundary of 10^4 vertices at
// 1024 bits costs more than a line's decision), and which edges are parallel.
//
// Exact zeros: a ball that is exactly zero (radius 0) certifies a zero, since every input in
// the input balls gives it. And three fingers on segments whose edges are pairwise parallel
// push along one direction: their three wrenches lie in a plane and the cofactor without them
// is zero for every contact position (proofs/parallel_contacts.md). Edge directions are exact
// rationals, so parallelism is decided exactly; balls alone would only shrink towards zero.
class ProblemGeometry {
 public:
  /// `problem` must outlive the geometry; `precisions` are all the precisions boundary() is
  /// asked for (ExactOptions::precisions).
  ProblemGeometry(const Problem& problem, const std::vector<slong>& precisions)
      : problem_(problem),
        slots_(slots(precisions)),
        fast_(boundary(kFilterSourcePrecision)),
        direction_class_(direction_classes(problem.polygon)),
        static_grasp_(boundary(kFilterSourcePrecision), direction_class_),
        normal_class_(normal_classes(problem.polygon, direction_class_)),
        placement_(placement_data(problem, boundary(kFilterSourcePrecision))) {}
  /// The certified boundary at `prec`, one of the precisions given at construction; built on
  /// the first call (safe from any number of threads at once).
  const CertifiedBoundary& boundary(slong prec) const {
    for (const auto& slot : slots_) {
      if (slot->prec != prec) continue;
      std::call_once(slot->once, [&] { slot->boundary = std::make_unique<const CertifiedBoundary>(problem_, prec); });
      return *slot->boundary;
    }
    throw std::logic_error("exact: no boundary at precision " + std::to_string(prec));
  }
  const Problem& problem() const { return problem_; }
  /// The boundary at the filter's source precision (always built).
  const CertifiedBoundary& source() const { return boundary(kFilterSourcePrecision); }
  bool parallel(int i, int j) const { return direction_class_[i] == direction_class_[j]; }
  /// Equal for edges i and j exactly when their unit normals are: parallel and pointing the same way.
  int normal_class(int i) const { return normal_class_[static_cast<std::size_t>(i)]; }
  const IntervalBoundary& fast() const { return fast_; }
  /// The static grasp filter in plain double, in front of fast() (a convex polygon's only).
  const StaticGraspFilter& static_grasp() const { return static_grasp_; }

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
  // One precision's boundary, made on first use.
  struct Slot {
    slong prec;
    mutable std::once_flag once;
    mutable std::unique_ptr<const CertifiedBoundary> boundary;
  };
  // A slot per precision asked for and for the filter's source.
  static std::vector<std::unique_ptr<Slot>> slots(std::vector<slong> precisions) {
    precisions.push_back(kFilterSourcePrecision);
    std::sort(precisions.begin(), precisions.end());
    precisions.erase(std::unique(precisions.begin(), precisions.end()), precisions.end());
    std::vector<std::unique_ptr<Slot>> out;
    for (slong prec : precisions) {
      out.push_back(std::make_unique<Slot>());
      out.back()->prec = prec;
    }
    return out;
  }

  // Edges i and j are parallel (exactly; either way round) iff their classes are equal. Linear
  // storage and n log n to build: a pairwise table would be quadratic in both.
  static std::vector<int> direction_classes(const Polygon& poly) {
    const std::size_t n = poly.size();
    struct Direction {
      Rational x, y;
      Interval ix, iy;  // enclosures of x and y: most comparisons are settled by them
      std::size_t edge;
    };
    CGAL::Protect_FPU_rounding<true> upward;
    std::vector<Direction> d;
    d.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto& a = poly.exact_vertex(i);
      const auto& b = poly.exact_vertex((i + 1) % n);
      Direction e{b.x - a.x, b.y - a.y, {}, {}, i};
      // Folded into the half-turn [0, π): an edge and its antiparallel partner meet there.
      if (sgn(e.y) < 0 || (sgn(e.y) == 0 && sgn(e.x) < 0)) e.x = -e.x, e.y = -e.y;
      e.ix = Interval(CGAL::to_interval(e.x));
      e.iy = Interval(CGAL::to_interval(e.y));
      d.push_back(std::move(e));
    }
    // Within [0, π) the angle order is the sign of the cross product: its enclosure when that
    // excludes zero, else the exact product.
    const auto cross_sign = [](const Direction& a, const Direction& b) {
      const Interval c = a.ix * b.iy - a.iy * b.ix;
      if (c.inf() > 0) return 1;
      if (c.sup() < 0) return -1;
      return sgn(a.x * b.y - a.y * b.x);
    };
    std::sort(d.begin(), d.end(), [&](const Direction& a, const Direction& b) { return cross_sign(a, b) > 0; });
    std::vector<int> cls(n);
    int current = 0;
    for (std::size_t k = 0; k < n; ++k) {
      if (k > 0 && cross_sign(d[k - 1], d[k]) != 0) ++current;
      cls[d[k].edge] = current;
    }
    return cls;
  }

  // The parallel class of each edge, doubled, plus one where the edge points into the half-turn
  // [π, 2π) that direction_classes folds.
  static std::vector<int> normal_classes(const Polygon& poly, const std::vector<int>& parallel) {
    const std::size_t n = poly.size();
    std::vector<int> out(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto& a = poly.exact_vertex(i);
      const auto& b = poly.exact_vertex((i + 1) % n);
      const int dy = sgn(b.y - a.y), dx = sgn(b.x - a.x);
      out[i] = 2 * parallel[i] + ((dy < 0 || (dy == 0 && dx < 0)) ? 1 : 0);
    }
    return out;
  }
  static PlacementData placement_data(const Problem& problem, const CertifiedBoundary& boundary);

  const Problem& problem_;
  std::vector<std::unique_ptr<Slot>> slots_;
  IntervalBoundary fast_;  // after slots_: built from boundary(64)
  std::vector<int> direction_class_;
  StaticGraspFilter static_grasp_;  // after direction_class_
  std::vector<int> normal_class_;
  PlacementData placement_;
};

}  // namespace regrasp::exact
