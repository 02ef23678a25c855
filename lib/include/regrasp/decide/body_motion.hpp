// A motion of the grasped body in the workspace (docs/model.md §10) and its collision answer:
// moving with fixed fingers, regrasping at a fixed placement, or both at once (the roadmap's C).
// The thesis's `sd` rule is written here once, over Checker::check_body, as the answer of any
// backend that decides motions by samples; a backend that decides the continuum (the exact one)
// answers Checker::check_motion itself.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "regrasp/decide/answers.hpp"
#include "regrasp/model/environment.hpp"
#include "regrasp/model/placement.hpp"
#include "regrasp/model/regrasp_motion.hpp"

namespace regrasp {

class MotionValidator;

/// What a motion of the grasped body does: move with its fingers standing, regrasp at a
/// placement, or both at once (the roadmap's C). A path's steps are of the same kinds.
enum class MotionKind { move, regrasp, combined };
/// "move", "regrasp" or "combined".
std::string_view to_string(MotionKind kind);

/// A motion over t ∈ [0, 1]. The placement goes linearly from `from` to `to` in x, y and θ
/// (θ directly, or the shorter way round); the fingers stand at `fingers` (a move), or follow
/// `stages` one after another, stage k over t ∈ [k/n, (k+1)/n] of the n stages (a regrasp at a
/// placement, from = to, or a combined motion). Stages are views of their RegraspMotion, which
/// must outlive the motion; they must be between parameters.
struct BodyMotion {
  using Kind = MotionKind;
  Kind kind = Kind::move;
  Placement from, to;
  Interpolation rotation = Interpolation::direct;
  std::array<double, 4> fingers{};
  std::vector<Stage> stages;
  /// The fingers follow the stages from their end to their start (the last stage first, each
  /// backwards): a regrasp walked against its RegraspMotion's direction.
  bool backwards = false;

  static BodyMotion move(const Placement& from, const Placement& to, const std::array<double, 4>& fingers,
                         Interpolation rotation = Interpolation::direct);
  static BodyMotion regrasp(const Placement& at, std::vector<Stage> stages, bool backwards = false);
  static BodyMotion combined(const Placement& from, const Placement& to, std::vector<Stage> stages,
                             Interpolation rotation = Interpolation::direct, bool backwards = false);

  /// The placement at t (in double, as the samples take it).
  Placement placement(double t) const { return interpolate(from, to, t, rotation); }
  /// The stage that holds t (the later one at a stage boundary) and t within it, taking
  /// `backwards` into account: stage index into `stages` and its local time.
  std::pair<int, double> stage_at(double t) const;
  /// The fingers' parameters at t, in double.
  std::array<double, 4> fingers_at(double t) const;
};

/// Why a continuous decision left a motion undecided (docs/model.md §10).
enum class Unsettled {
  none,
  evaluations,       ///< more than the motion's budget of clearance evaluations (`limit`)
  pair_evaluations,  ///< more than `limit` evaluations of one part against one target
  tangency,          ///< a part comes closer to a target than the enclosures can tell
  touch_at_start,    ///< the body touches a target at t = 0 to within the enclosures
};

/// What a decision for every t of the continuum adds to its answer: the body is certainly free
/// for every t in [0, free_until) (the enclosure of the first contact time starts there; it ends
/// at the witness's t), and an undecided answer's open t-range and why.
struct ContinuousExtent {
  double free_until = 0;
  double open_from = 0, open_to = 0;
  Unsettled why = Unsettled::none;
  std::int64_t limit = 0;  ///< the evaluation limit passed (Unsettled::evaluations, pair_evaluations)
};

/// A motion's collision answer. `free` when the body is certainly collision-free over the whole
/// motion (at every sample, for the sampled rule; at every t, for a continuous decision);
/// `collides` with an instant where it certainly collides; `undecided` when neither could be
/// shown (then it is not taken as free).
struct MotionClearance {
  Clearance clearance = Clearance::free;
  /// Sampled: the samples checked. Continuous: the clearance evaluations made.
  std::int64_t samples = 0;
  /// The first sample of the motion's sd grid not certainly free (−1: every one is): for a
  /// sampled decision the first colliding or undecided sample; for a continuous one the first
  /// grid point at or after `free_until` (a move's grid, N = move_intervals(d, sd)).
  std::int64_t blocked = -1;
  /// Where the motion is not certainly free (collides or undecided): its t (of the sample, or of
  /// the witness), the stage holding it and t within it (regrasp and combined motions; −1 for a
  /// move), and the body's answer there.
  double t = 0;
  int stage = -1;
  double stage_t = 0;
  CollisionAnswer answer;
  std::int64_t at = -1;  ///< sampled: that sample, 0-based
  /// A continuous decision's witness instant when it is a rational no double is (a touch
  /// without crossing, decided exactly); `t` is then the double just after it.
  std::optional<Rational> t_exact;
  /// A continuous decision's extent; none for the sampled rule.
  std::optional<ContinuousExtent> continuous;
};

/// The verdict a motion's clearance gives: free valid, collides invalid, undecided degenerate.
Verdict motion_verdict(const MotionClearance& m);

/// One clearance a continuous decision certified: at `t` the part `part` (−1: the polygon, 0–3
/// a finger's disc) is at least `clearance` away from `target` (−1: the workspace's boundary,
/// else an obstacle), and so stays free of it until `until`, moving at most `speed` per unit of t.
struct ClearanceCheck {
  double t = 0, until = 0;
  int target = -1, part = -1;
  double clearance = 0, speed = 0;
};

/// A stretch [t, until] over which a part moves by a translation (the whole body in a move whose
/// placements share θ; a finger sliding along one edge at a placement, or while the body
/// translates) and the region it sweeps is certainly apart from `target` (swept_collision.hpp):
/// free of it there, without clearance checks. `gap` is a certified lower bound of their distance
/// (0 when the double intervals could not show one: the region is then only shown disjoint, at a
/// higher precision).
struct SweptCheck {
  double t = 0, until = 1;
  int target = -1, part = -1;
  double gap = 0;
};

/// A direction separating a part from an obstacle: at `t` the obstacle lies at least `gap`
/// beyond the part along `n` (a vector, not unit: min n·q over the obstacle less max n·p over the
/// part), and the part's extent along n moves at most `speed` per unit of t (|n·ΔX| plus |n|
/// times what turning and sliding add), so they stay apart until `until`.
struct SeparationCheck {
  double t = 0, until = 0;
  int target = -1, part = -1;
  double gap = 0, speed = 0;
  std::array<double, 2> n{};
};

/// What a continuous decision needs to be re-checked: every clearance and separating direction
/// it used, and the stretches settled by their swept regions. For each (part, target) pair, the
/// [t, until] ranges of its checks, separations and swept stretches cover [0, 1] — but for the
/// `out_of_reach` targets, each wholly apart from the box of the capsule of radius `reach` (at
/// least ρ + 2r: every body point lies within it of the vertex mean) about the mean's segment.
struct MotionCertificate {
  std::vector<ClearanceCheck> checks;
  std::vector<SweptCheck> swept;
  std::vector<SeparationCheck> separations;
  double reach = 0;
  int out_of_reach = 0;
};

/// Sample intervals of a move over `distance`: N = max(1, ⌈distance / sd⌉) (N + 1 samples).
/// Throws InputError for sd ≤ 0 or more than 10^8 intervals.
std::int64_t move_intervals(double distance, double sd);
/// Sample intervals of a stage whose largest finger travel is `travel_length`, by the same rule.
std::int64_t regrasp_intervals(double travel_length, double sd);

/// The motion decided by the thesis's samples at validator.sd() (docs/model.md §10), each sample
/// one validator.check_body question. A move has N = move_intervals(d, sd) intervals; a regrasp at a
/// placement samples each stage so that every finger centre moves at most sd between samples
/// (its own count per stage); a combined motion takes the larger of the move's count and n × the
/// stages' largest count, rounded up to a multiple of n so that the stages' ends are samples.
/// Samples are checked in the motion's order and the check stops at the first collision.
MotionClearance sampled_motion_clearance(const MotionValidator& validator, const Environment& environment,
                                         const BodyMotion& motion);

}  // namespace regrasp
