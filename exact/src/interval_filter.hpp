// The fast filter in front of the ball arithmetic: the same enclosures in double-precision
// interval arithmetic (CGAL::Interval_nt, rounding upward), which settle most signs at a
// fraction of the cost. What it cannot settle goes to Arb (CGAL's Filtered_predicate pattern).
#pragma once

#include <CGAL/Interval_nt.h>

#include <array>
#include <vector>

#include "regrasp/exact/certified_boundary.hpp"
#include "regrasp/regrasp_motion.hpp"

namespace regrasp::exact {

using Interval = CGAL::Interval_nt<false>;

/// The signs the filter certified for one t-range or instant: +1, −1, or 0 (not settled).
/// Conditions: 0–3 the cofactors, 4–9 the finger pairs' |c_i − c_j|² − 4r².
struct FilteredSigns {
  std::array<int, 10> sign{};
  std::array<Interval, 10> value;  ///< the enclosures, for witnesses
};

/// The offset boundary in double intervals, taken outward from a 64-bit CertifiedBoundary.
class IntervalBoundary {
 public:
  explicit IntervalBoundary(const CertifiedBoundary& boundary);

  /// The signs over t ∈ [t0, t1] (exact doubles) of the stage's conditions in `wanted`. Sets
  /// and restores the rounding mode itself; false when some finger's enclosure failed (an arc
  /// angle outside [0, π], say) and nothing was certified.
  bool signs(const Stage& stage, double t0, double t1, unsigned wanted, FilteredSigns& out) const;

  struct Point {
    Interval x, y;
  };
  struct Finger {
    Point contact, normal, centre;
  };
  /// The state of every parameter in [lo, hi] ⊂ [0, 1]; false when it could not be enclosed.
  /// Sets and restores the rounding mode itself.
  bool enclose_parameters(double lo, double hi, Finger& out) const;

 private:
  struct Feature {
    bool segment;
    Point vertex, direction, outward;
    Interval start, length;
    double start_lower, end_upper;
  };
  bool enclose(Interval parameter, Finger& out) const;
  bool finger(const StageFinger& f, double t0, double t1, Finger& out) const;

  std::vector<Feature> features_;
  Interval radius_, length_;
};

}  // namespace regrasp::exact
