// The fast filter in front of the ball arithmetic: the same enclosures in double-precision
// interval arithmetic (CGAL::Interval_nt, rounding upward), which settle most signs at a
// fraction of the cost. What it cannot settle goes to Arb (CGAL's Filtered_predicate pattern).
#pragma once

#include <CGAL/Interval_nt.h>

#include <array>
#include <cstddef>
#include <vector>

#include <boost/container/small_vector.hpp>

#include "certified_boundary.hpp"
#include "span_index.hpp"
#include "regrasp/model/condition.hpp"
#include "regrasp/model/form_closure.hpp"
#include "regrasp/model/regrasp_motion.hpp"

namespace regrasp::exact {

using Interval = CGAL::Interval_nt<false>;

/// The sign an interval certifies. [0, 0] certifies a zero as a zero-radius ball does: every
/// input in the input intervals gives zero.
inline Sign sign_of(const Interval& v) {
  return v.inf() > 0                    ? Sign::positive
         : v.sup() < 0                  ? Sign::negative
         : v.inf() == 0 && v.sup() == 0 ? Sign::zero
                                        : Sign::undecided;
}

/// The sign an interval certifies strictly: positive, negative, or `undecided` (it holds zero).
inline Sign strict_sign(const Interval& v) {
  return v.inf() > 0 ? Sign::positive : v.sup() < 0 ? Sign::negative : Sign::undecided;
}

/// What the filter certified for one t-range or instant about the ten conditions (indexed by
/// index_of(Condition): the cofactors, then the finger pairs' |c_i − c_j|² − 4r²): a strict sign, or `undecided` (never
/// `zero`: an interval holding zero settles nothing here).
struct FilteredSigns {
  std::array<Sign, 10> sign{Sign::undecided, Sign::undecided, Sign::undecided, Sign::undecided, Sign::undecided,
                            Sign::undecided, Sign::undecided, Sign::undecided, Sign::undecided, Sign::undecided};
  std::array<Interval, 10> value;  ///< the enclosures, for witnesses
};

/// The offset boundary in double intervals, taken outward from a 64-bit CertifiedBoundary.
class IntervalBoundary {
 public:
  explicit IntervalBoundary(const CertifiedBoundary& boundary);
  struct Instant;

  /// The signs over t ∈ [t0, t1] (exact doubles) of the stage's conditions in `wanted`. Sets
  /// and restores the rounding mode itself; false when some finger's enclosure failed (an arc
  /// angle outside [0, π], say) and nothing was certified.
  /// `standing`, if given, is an instant of the stage whose standing fingers' states are reused.
  bool signs(const Stage& stage, double t0, double t1, ConditionSet wanted, FilteredSigns& out,
             const Instant* standing = nullptr) const;

  struct Point {
    Interval x, y;
  };
  /// `at_notch`: the enclosure may hold a notch of Γ (FingerEnclosure::at_notch).
  struct Finger {
    Point contact, normal, centre;
    bool at_notch = false;
  };
  /// The state of every parameter in [lo, hi] ⊂ [0, 1]; false when it could not be enclosed.
  /// Sets and restores the rounding mode itself.
  bool enclose_parameters(double lo, double hi, Finger& out) const;
  /// The states of the positions of `parameter` side by side: one enclosure per run of features
  /// between notches (as CertifiedBoundary::enclose_sides), appended to `out`; false when some
  /// could not be enclosed or none holds them. Upward rounding required.
  using Sides = boost::container::small_vector<Finger, 4>;
  bool enclose_sides(Interval parameter, Sides& out) const;
  /// notch_crossing.cpp's side-by-side test over t ∈ [t0, t1] in double intervals, tried before
  /// its balls: every choice of side for every finger has its four cofactors of one strict sign
  /// and every distance above 2r. False when it cannot tell. Sets and restores the rounding mode.
  bool every_side_valid(const Stage& stage, double t0, double t1) const;

  /// One instant of a stage: every finger's state, the feature it is certainly on (an index
  /// into the boundary's 2n features; −1 when it may be at or beyond a junction) and the ten
  /// conditions (indexed by index_of(Condition)).
  struct Instant {
    std::array<Finger, 4> finger;
    std::array<int, 4> feature{-1, -1, -1, -1};
    std::array<Interval, 10> value;
  };
  /// The stage at an instant t ∈ [t_lo, t_hi] ⊂ [0, 1] (exact doubles; equal when t is one):
  /// states and values enclose those of every such t. False when it could not be enclosed.
  /// Sets and restores the rounding mode itself.
  /// `standing`, if given, is an instant of the same stage whose standing fingers' states are
  /// reused (a standing finger's state is the same at every t).
  bool instant(const Stage& stage, double t_lo, double t_hi, Instant& out, const Instant* standing = nullptr) const;

  /// One finger of a stage at t = 0 or t = 1 (`at_end`), enclosed as `instant` encloses it, and
  /// the feature it is certainly on (−1 if none). False when it could not be enclosed.
  bool stage_finger_at(const StageFinger& f, bool at_end, Finger& out, int& feature) const;
  /// The ten conditions of an instant whose fingers' states are set, as `instant` computes them.
  void complete(Instant& out) const;

  /// A static grasp (four parameters, each within an ulp of its double), as `instant` does.
  bool grasp(const std::array<double, 4>& parameters, Instant& out) const;

  /// Where the stage's moving fingers pass from one feature to the next (the origin included):
  /// disjoint, sorted t-ranges ⊂ [0, 1], each holding one or more crossings, with every t outside
  /// them certainly away from every crossing. Between two brackets every finger stays on one
  /// feature (a piece, docs/model.md §8).
  /// Held in place up to eight (a stage rarely crosses more), so most stages allocate nothing.
  using Brackets = boost::container::small_vector<std::array<double, 2>, 8>;
  Brackets junction_brackets(const Stage& stage) const;
  /// The same for the notches of Γ alone (none for a convex polygon): between two of these
  /// brackets no moving finger passes a notch, so every condition is continuous in t.
  Brackets notch_brackets(const Stage& stage) const;
  /// Whether the polygon's boundary has notches (a simple, non-convex polygon's Γ may).
  bool has_notches() const { return has_notches_; }

  /// Which rule settled a piece: a lemma (proofs/affine_cofactors.md, proofs/arc_sinusoid.md)
  /// or the derivative bound (proofs/certified_subdivision.md).
  enum class PieceRule { none, affine, sinusoid, derivative };
  /// The signs over the piece [t0, t1] from its two ends alone, where docs/model.md §8's structure
  /// allows: when every moving finger is on a segment, each cofactor is affine in t (the ends'
  /// signs decide) and each distance quadratic (decided by its ends and its vertex); when one
  /// finger moves, on an arc, each cofactor is A cos φ + B sin φ over an angle range shorter than
  /// π (the ends' signs decide) and its distances to the standing fingers are decided by the
  /// nearest point of the arc. Otherwise (several fingers move, one on an arc) each condition's
  /// derivative is enclosed over the piece: where its sign is certain the ends decide, else the
  /// mean-value bounds from both ends do. `none` when some moving finger is not certainly on one
  /// feature over the piece (nothing is set then). `candidate` is set
  /// to an instant where a distance probably falls below 2r inside the piece, else to NaN.
  /// The rule that covers the piece between instants a and b (`none` when some moving finger is
  /// not certainly on one feature over it), without deciding anything.
  PieceRule piece_rule(const Stage& stage, const Instant& a, const Instant& b) const;
  PieceRule piece_signs(const Stage& stage, const Instant& a, const Instant& b, double t0, double t1,
                        ConditionSet wanted, FilteredSigns& out, double& candidate) const;

 private:
  struct Feature {
    bool segment;
    Point vertex, direction, outward, tangent;  // vertex: the base (CertifiedBoundary); tangent: e_i / |e_i|
    Interval start, length;
    double start_lower, end_upper;
    bool notch = false;  // a notch at its start
  };
  enum class On { no, yes, failed };
  // Finger state `here` on feature m for `position`, if that feature may hold it.
  On state_on(std::size_t m, const Interval& position, Finger& here) const;
  // Calls visit(m, state) for each feature m that may hold `position`; false when some state
  // could not be enclosed.
  template <class Visit>
  bool each_state(const Interval& position, Visit&& visit) const;
  bool enclose(Interval parameter, Finger& out, int* feature = nullptr) const;
  // A finger's parameters over t ∈ [t0, t1] as one or two intervals in [0, 1] (split at the
  // origin); how many.
  int parameter_intervals(const StageFinger& f, double t0, double t1, std::array<Interval, 2>& out) const;
  bool finger(const StageFinger& f, double t0, double t1, Finger& out, int* feature = nullptr) const;
  Brackets brackets(const Stage& stage, bool notches_only) const;
  bool derivative_signs(const Stage& stage, const Instant& a, const Instant& b, double t0, double t1,
                        ConditionSet wanted, FilteredSigns& out) const;

  std::vector<Feature> features_;
  SpanIndex extents_;            // the features' [start_lower, end_upper]: where a lookup starts and stops
  std::vector<Interval> sigma_;  // features_[m].start / L, the junctions' parameters
  SpanIndex junctions_;          // sigma_ as spans: the junctions a travel may cross
  Interval radius_, length_, inverse_radius_;
  bool has_notches_ = false;
};

}  // namespace regrasp::exact
