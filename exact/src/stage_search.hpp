// The certified search of one stage between parameters (docs/model.md §8,
// proofs/certified_subdivision.md).
#pragma once

#include <memory>
#include <optional>

#include "interval_filter.hpp"
#include "motion_ends.hpp"
#include "problem_geometry.hpp"
#include "stage_conditions.hpp"

namespace regrasp::exact {

// The search of one stage between parameters (docs/model.md §8, proofs/certified_subdivision.md):
// its ends settled first, then the pieces between junction crossings decided by their rules, then
// what stays open subdivided, with the double-interval filter first and balls where it does not
// suffice. A witness is a certified instant of failure; a sign change of a cofactor proves a loss
// by continuity; a range that cannot be settled makes the stage `degenerate`.
class StageSearch {
 public:
  // How the search goes. `witnesses_in_order`: with proofs, the spans in order, so that the
  // witness found first stays the same, and the probe of a few dyadic instants only before
  // giving up. `failures_first`: for verdicts alone, every span's far end first, coarse to fine
  // (an invalid stage most often fails at one of them), the probe before subdividing, and a sign
  // change decides at once; no witness or certificate is made.
  enum class Order { witnesses_in_order, failures_first };

  /// The search of the stage's t ∈ [begin, end] (exact doubles; a part between notch crossings,
  /// notch_crossing.hpp, or the whole stage), every condition continuous there: its ends are
  /// settled as a stage's, and a sign change is one within it.
  StageSearch(const ProblemGeometry& geometry, const ExactOptions& options, const Stage& stage, const MotionEnds* ends,
              Order order, double begin = 0, double end = 1)
      : begin_(begin),
        end_(end),
        geometry_(geometry),
        options_(options),
        stage_(stage),
        ends_(ends),
        order_(order),
        eval_(geometry, stage),
        fast_(geometry.fast()),
        highest_(options.start_precision) {}

  RegraspAnswer run();

 private:
  // A stretch of t to settle. Range ends are doubles (exact dyadic rationals), so the filter
  // sees them exactly.
  struct Range {
    double t0, t1;
    int depth;
    ConditionSet open;  // the conditions still to certify on this range
    bool junction;      // around a junction crossing: no piece rule applies
  };

  bool proofs() const { return order_ == Order::witnesses_in_order; }
  // The instant at t (an exact double): the motion's shared state at a stage end where there is
  // one (no copy), else made in `buffer`; null when it could not be enclosed.
  const IntervalBoundary::Instant* instant_at(double t, IntervalBoundary::Instant& buffer) const;
  // A state settled by the double-interval filter when it can (precision 53), else by balls at
  // rising precision. Instants are exact doubles; a rational is made only for the balls.
  SettledPoint settle_point(double t) const;
  // An invalid answer, with its witness when proofs are wanted.
  RegraspAnswer invalid(const Witness& w) const { return proofs() ? RegraspAnswer::invalid(w) : invalid_verdict(); }
  RegraspAnswer invalid_at(double t, const SettledPoint& p) const {
    return proofs() ? RegraspAnswer::invalid(make_witness(Rational(t), p)) : invalid_verdict();
  }
  // An end that fails or cannot be settled decides the stage.
  RegraspAnswer end_answer(double t, const SettledPoint& p) const;
  // A loss proved by continuity: a cofactor certified of one sign at t = 0 and of the other at
  // a later instant (docs/model.md §8). Kept for when no instant of failure is found; made only
  // when found (most stages have none).
  void record_sign_change(int k, double t, EnclosureText enclosure, long precision);
  // For verdicts alone a sign change decides at once: it proves the loss as an instant does
  // (proofs/certified_subdivision.md), and the answer with proofs is then invalid too.
  bool decided_by_sign_change() const { return !proofs() && sign_change_; }
  // A few dyadic instants, coarse to fine, where the filter may show a certain failure at once.
  std::optional<RegraspAnswer> probe() const;
  // Pieces (docs/model.md §8): the stage cut where a moving finger passes a junction, the
  // short spans around the junctions apart.
  Few<Range> spans() const;
  // The filter on one range, given the instants at its ends; the open conditions it settles
  // are cleared. `opposite`: some cofactor certainly has the sign opposite to the stage's.
  // `candidate`: an instant where a distance probably fails.
  bool filter_range(Range& r, const IntervalBoundary::Instant* a, const IntervalBoundary::Instant* b, bool& opposite,
                    double& candidate);
  // A candidate instant becomes a witness only when certified (the answer in `failure_`).
  bool try_witness(double t);
  // The spans' far ends, coarse to fine, for verdicts alone (`far_end[k]` the instant at span
  // k's far end): a failure there decides the stage.
  std::optional<RegraspAnswer> far_ends_first(const Few<Range>& spans, Few<IntervalBoundary::Instant>& buffers,
                                              Few<const IntervalBoundary::Instant*>& far_end);
  // Each span by the filter and its piece rule: settled spans into ranges_, the others into
  // `residual`.
  std::optional<RegraspAnswer> pieces(Few<Range>& spans, Few<Range>& residual);
  // The end-based rules of the filter's pieces, with ball enclosures of the two ends at rising
  // precision from `prec`: a cofactor affine in t, or one sinusoid over less than π, keeps on the
  // piece the strict sign its ends share (proofs/affine_cofactors.md, proofs/arc_sinusoid.md).
  // This settles a cofactor constant or nearly zero at an end, which no range enclosure can.
  void settle_by_ends(Range& r, slong prec, const IntervalBoundary::Instant* a, const IntervalBoundary::Instant* b,
                      bool opposite);
  // Depth-first, left halves first, what the pieces left open.
  std::optional<RegraspAnswer> subdivide(const Few<Range>& residual);
  // The answer once the search is over: a sign change's loss, a probe's failure, `degenerate`
  // for a range left open, else valid with the ranges certified.
  RegraspAnswer conclusion();

  const double begin_, end_;
  const ProblemGeometry& geometry_;
  const ExactOptions& options_;
  const Stage& stage_;
  const MotionEnds* ends_;
  const Order order_;
  // Its cache of the standing fingers' balls fills as points are settled.
  mutable StageEvaluator eval_;
  const IntervalBoundary& fast_;
  // The filter's standing fingers' states: those of t = 0.
  const IntervalBoundary::Instant* standing_ = nullptr;
  IntervalBoundary::Instant origin_buffer_, left_, right_;
  const IntervalBoundary::Instant* origin_ = nullptr;
  SettledPoint start_;
  int sign_ = 0;  // the cofactors' sign at t = 0
  slong highest_;
  std::unique_ptr<Witness> sign_change_;
  std::unique_ptr<RegraspAnswer> failure_;
  Few<std::array<double, 2>> ranges_;      // certified
  std::unique_ptr<Degeneracy> unsettled_;  // the first range left open (rare)
  bool flipped_ = false;                   // a range where a cofactor certainly changed sign
};

}  // namespace regrasp::exact
