// Collision checking of the roadmap's motions (docs/model.md §10): moving the grasped body,
// regrasping at a fixed placement, and both at once (`C`), each built as a BodyMotion and asked of
// the motion validator: the sampled backend's answers by the thesis's `sd` rule (its validator's
// sd), the exact one's for the whole continuum.
#pragma once

#include <cstdint>
#include <optional>

#include "regrasp/decide/body_motion.hpp"
#include "regrasp/decide/motion_validator.hpp"

namespace regrasp {

/// Moving the body with fixed fingers from `a` to `b` (linear in x, y, θ).
MotionClearance move_clearance(const MotionValidator& validator, const Environment& environment, const Placement& a,
                               const Placement& b, const std::array<double, 4>& fingers,
                               Interpolation rotation = Interpolation::direct);

/// One stage of a regrasp at a fixed placement (sampled: every finger centre moves at most `sd`
/// between samples).
MotionClearance stage_clearance_at(const MotionValidator& validator, const Environment& environment,
                                   const Placement& at, const Stage& stage);

/// Regrasping at a fixed placement: parallel, or sequential in `order` (sampled: each stage so
/// that every finger centre moves at most `sd` between samples, its travel length over sd).
MotionClearance regrasp_clearance_at(const MotionValidator& validator, const Environment& environment,
                                     const Placement& at, const RegraspMotion& motion, Method method,
                                     const std::optional<Order>& order);

/// Moving and regrasping together over one t (`C`): the placement goes from `a` to `b` while
/// the fingers follow the regrasp, a sequential one taking equal quarters of t (zero-travel
/// stages included). Sampled: N is the larger of the move's count and the regrasp's, where a
/// sequential regrasp counts 4 × its largest stage count (so every quarter gets that many) and N
/// is then rounded up to a multiple of 4 so that the quarters' ends are samples.
/// With `backwards`, the fingers follow the regrasp from its end to its start (the motion from
/// the higher-numbered grasp of a grasp-graph edge to the lower one).
MotionClearance combined_clearance(const MotionValidator& validator, const Environment& environment, const Placement& a,
                                   const Placement& b, const RegraspMotion& motion, Method method,
                                   const std::optional<Order>& order, Interpolation rotation = Interpolation::direct,
                                   bool backwards = false);

}  // namespace regrasp
