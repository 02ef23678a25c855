// Collision checking of the roadmap's motions by samples (docs/model.md §10, the thesis's `sd` rule):
// moving the grasped body, regrasping at a fixed placement, and both at once (`C`). Each sample
// is one body question to a checker, so both backends serve it.
#pragma once

#include <cstdint>
#include <optional>

#include "regrasp/decide/body_collision.hpp"
#include "regrasp/decide/checker.hpp"

namespace regrasp {

/// A sampled motion's answer: `free` when every sample is certainly collision-free; `collides`
/// with the first colliding sample (in the motion's order); `undecided` when no sample collides
/// but some could not be decided (then it is not taken as free).
struct MotionClearance {
  Clearance clearance = Clearance::free;
  std::int64_t samples = 0;   ///< samples checked
  std::int64_t at = -1;       ///< the first colliding (or undecided) sample, 0-based
  std::int64_t blocked = -1;  ///< the first sample not certainly free (colliding or undecided)
  double t = 0;               ///< its parameter along the motion, in [0, 1]
  CollisionAnswer answer;     ///< the body's answer there
};

/// Samples of a move over `distance`: N = max(1, ⌈distance / sd⌉) intervals (N + 1 samples).
std::int64_t move_intervals(double distance, double sd);

/// Moving the body with fixed fingers from `a` to `b` (linear in x, y, θ).
MotionClearance move_clearance(const Checker& checker, const Environment& environment,
                           const Placement& a, const Placement& b, const std::array<double, 4>& fingers, double sd,
                           Rotation rotation = Rotation::direct);

/// One stage of a regrasp at a fixed placement, sampled so that every finger centre moves at
/// most `sd` between samples.
MotionClearance stage_clearance_at(const Checker& checker, const Environment& environment,
                               const Placement& at, const Stage& stage, double sd);

/// Regrasping at a fixed placement: parallel, or sequential in `order`; each stage is sampled
/// so that every finger centre moves at most `sd` between samples (its travel length over sd).
MotionClearance regrasp_clearance_at(const Checker& checker, const Environment& environment,
                                 const Placement& at, const RegraspMotion& motion, Method method,
                                 const std::optional<Order>& order, double sd);

/// Moving and regrasping together over one t (`C`): the placement goes from `a` to `b` while
/// the fingers follow the regrasp, a sequential one taking equal quarters of t (zero-travel
/// stages included). N is the larger of the move's count and the regrasp's, where a sequential
/// regrasp counts 4 × its largest stage count (so every quarter gets that many) and N is then
/// rounded up to a multiple of 4 so that the quarters' ends are samples.
/// With `backwards`, the fingers follow the regrasp from its end to its start (the motion from
/// the higher-numbered grasp of a grasp-graph edge to the lower one).
MotionClearance combined_clearance(const Checker& checker, const Environment& environment,
                               const Placement& a, const Placement& b, const RegraspMotion& motion, Method method,
                               const std::optional<Order>& order, double sd, Rotation rotation = Rotation::direct,
                               bool backwards = false);

}  // namespace regrasp
