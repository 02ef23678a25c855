// A certified grasp quality (docs/model.md §15): Ferrari–Canny's ε of a state — the radius of the
// largest ball about the origin inside the convex hull of its contacts' unit-force wrenches, torque
// about the vertex mean scaled by the largest vertex distance — and, of a regrasp, the least ε over
// its motion with an instant where it is reached.
#pragma once

#include <cstdint>

#include "regrasp/model/rational.hpp"

namespace regrasp {

/// Certified bounds: lower ≤ the true value ≤ upper (doubles rounded outward).
struct EpsilonBounds {
  double lower = 0, upper = 0;
  /// The middle of the bounds, for a reader who wants one number.
  double value() const { return lower + (upper - lower) / 2; }
};

/// The ε of one grasp: 0 exactly when the grasp is not in form closure (feasibility does not enter).
struct GraspQuality {
  EpsilonBounds epsilon;
  long precision = 0;  ///< bits of the enclosures; 0 for a grasp decided not in form closure (ε = 0 exactly)
};

/// The least ε over a regrasp's motion: `least.lower` ≤ inf ε(t) over every instant of every stage
/// ≤ ε at (`stage`, `t_exact`) ≤ `least.upper`. The infimum may be approached, not reached, where
/// a finger passes a notch (docs/model.md §15); the instant is then one within the bounds.
struct MotionQuality {
  EpsilonBounds least;
  int stage = 0;
  Rational t_exact;
  double t = 0;
  /// The regrasp's witness shows a loss of form closure: the least ε is 0, at the witness's
  /// instant (a sign change's loss lies between its two instants).
  bool form_closure_lost = false;
  /// The bounds met the tolerance (upper − lower ≤ 10⁻⁶ upper); false when the search stopped at its
  /// limit of enclosures first — the bounds still hold, only wider.
  bool converged = true;
  std::int64_t enclosures = 0;  ///< t-ranges and instants enclosed
};

}  // namespace regrasp
