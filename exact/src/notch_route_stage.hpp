// A stage between exact contacts on a simple polygon in which a routed finger passes a notch of
// the finger locus Γ, or a finger stands at one (docs/model.md §6, "on a simple polygon"; private
// to exact/). Its legs are
// passed in equal shares, so every notch is crossed at a rational instant k/m: a state of its own,
// decided with both of the crossing finger's contacts (two fingers may cross at one instant).
// Between those instants each finger stays on one piece of Γ and the conditions are continuous
// there (proofs/notch_continuity.md); a leg that ends at a notch has an algebraic end, so its
// states are enclosed in balls, not computed in rationals.
#pragma once

#include "problem_geometry.hpp"
#include "regrasp/decide/answers.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/model/regrasp_motion.hpp"

namespace regrasp::exact {

/// Decides such a stage at rising precision: every cut instant (the legs' ends) as a state, at a
/// notch with every contact (the certified pair and hull tests); each open piece between cuts by
/// bisection in balls — certainly valid ranges with one common cofactor sign, or a certain
/// failure at a rational instant, or two certain opposite signs within one piece (a loss by
/// continuity, named with its earlier instant). A sign that differs from one piece to the next
/// proves nothing: the notch instant between them is decided as a state. `degenerate` where a
/// range narrower than 2^-40 of the stage stays open at the highest precision. With a finger
/// standing at a notch every state has its two contacts: each piece is then searched by the
/// certified positive span of every contact's wrench (no cofactor sign), its parts `across_notch`.
RegraspAnswer decide_notch_route_stage(const ProblemGeometry& geometry, const Stage& stage,
                                       const ExactOptions& options);

}  // namespace regrasp::exact
