// The body swept by a translation (docs/model.md §10, proofs/swept_translation.md): while θ stays
// constant and the fingers stand, every point of the body moves by t·D, so the body meets a
// target at some t ∈ [0, 1] iff the region it sweeps meets that target. Deciding the swept
// region against each target settles the whole motion at once, however close it passes (the
// conservative advancement needs a step per gap's worth of travel). Written once over the number
// type, as body_collision.hpp is.
#pragma once

#include <vector>

#include "regrasp/decide/body_collision.hpp"

namespace regrasp {

/// Each (part, target) pair's swept answer: `yes` when the part's swept region certainly meets
/// the target (the motion collides there at some t), `no` when it is certainly apart (free of it
/// for every t), `undecided` when the enclosures cannot tell. Indexed [target + 1][part + 1]:
/// target −1 the workspace's boundary, part −1 the polygon, 0–3 a finger's disc.
using SweptPairs = std::vector<std::array<Truth, 5>>;

/// The parts of `at0` swept to `at1`, the same body moved by one vector D (same θ, the same
/// finger positions), against the environment's bounds and obstacles. `parts` says which parts
/// to decide (index part + 1); the others are `undecided`.
template <class Num, class Arith>
requires CollisionArithmetic<Arith, Num> SweptPairs
swept_collision(const BodyGeometry<Num>& at0, const BodyGeometry<Num>& at1, const Environment& env, const Arith& a,
                const std::array<bool, 5>& parts = {true, true, true, true, true});

}  // namespace regrasp

#include "regrasp/decide/detail/swept_collision_impl.hpp"
