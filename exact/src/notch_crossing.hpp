// A stage of a simple polygon's regrasp whose fingers pass notches of Γ (docs/model.md §8,
// proofs/notch_continuity.md): a finger's contact normal jumps at a notch, so the stage is cut
// there. Each part between crossings is searched as a stage of its own (its conditions are
// continuous, so a sign change within it proves a loss); each short span around a crossing is
// certified side by side — every choice of side for each finger that may be at a notch in
// form closure and feasible — or shows an instant of failure, or is left open (`degenerate`).
#pragma once

#include "interval_filter.hpp"
#include "problem_geometry.hpp"
#include "stage_search.hpp"

namespace regrasp::exact {

/// Where a stage meets notches: the spans of t around its moving fingers' crossings (sorted,
/// disjoint; every other instant certainly away from every notch), and whether a standing
/// finger may stand at one (then the whole stage is such a span).
struct NotchCuts {
  IntervalBoundary::Brackets spans;
  bool standing_at_notch = false;
  bool empty() const { return spans.empty() && !standing_at_notch; }
};
NotchCuts notch_cuts(const ProblemGeometry& geometry, const Stage& stage);

/// The stage decided part by part (the order of the search as StageSearch's `order`); witnesses
/// and certificate ranges in the stage's own t.
RegraspAnswer decide_across_notches(const ProblemGeometry& geometry, const ExactOptions& options, const Stage& stage,
                                    const NotchCuts& cuts, StageSearch::Order order);

}  // namespace regrasp::exact
