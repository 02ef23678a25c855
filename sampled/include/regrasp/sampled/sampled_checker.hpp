// The thesis's sampled decisions (docs/model.md §7, thesis §3.6.1), in plain double precision.
#pragma once

#include <cstdint>

#include "regrasp/decide/checker.hpp"

namespace regrasp::sampled {

/// The largest N a stage may ask for: beyond it a check would run for hours, and N would come
/// near the range where an int64 sample index overflows.
inline constexpr std::int64_t kMaxSampleIntervals = 1000000000;

/// The number of sample intervals N for a stage whose largest finger travel is `travel_length`:
/// N = max(1, ⌈D / ((1 − o)·2r)⌉), computed in double as the thesis did (docs/model.md §7). Throws
/// InputError when N would exceed `max_intervals` (at most kMaxSampleIntervals; `check
/// --max-samples` lowers it so that a line is answered within seconds).
std::int64_t sample_intervals(double travel_length, double radius, double overlap,
                              std::int64_t max_intervals = kMaxSampleIntervals);

/// The sampled checker: a stage is valid iff each of its N + 1 samples t = k/N is in form
/// closure and feasible. Samples are visited coarse to fine (k with the largest power of two
/// first) and the check stops at the first failure; the verdict is that of all samples.
/// It never answers `degenerate`.
class SampledChecker final : public StagewiseChecker {
 public:
  /// Throws InputError unless 0 ≤ overlap < 1, and (checking) when a stage would ask for more
  /// than `max_intervals` sample intervals. `problem` must outlive the checker.
  SampledChecker(const Problem& problem, double overlap, std::int64_t max_intervals = kMaxSampleIntervals);

  double overlap() const { return overlap_; }
  std::string name() const override { return "sampled"; }
  /// Exact contacts are evaluated in double: contact, unit normal and centre from the exact data.
  GraspAnswer check_grasp(const Grasp& grasp) const override;

  /// One stage, sampled; a witness names stage 0. A stage between exact contacts is sampled at
  /// the contacts' approximate parameters (approximate_parameter), each finger moving the
  /// `shortest` way.
  RegraspAnswer check_stage_validity(const Stage& stage) const override;
  /// A SampledMotionValidator at `sd`.
  std::unique_ptr<MotionValidator> motion_validator(double sd) const override;

 private:
  double overlap_;
  std::int64_t max_intervals_;
};

/// The thesis's motions (docs/model.md §10): the body's collision question in double precision
/// (double_body_collision), and a motion by its samples at sd (sampled_motion_clearance).
class SampledMotionValidator final : public MotionValidator {
 public:
  using MotionValidator::MotionValidator;
  CollisionAnswer check_body(const Environment& environment, const Placement& placement,
                             const std::array<double, 4>& fingers) const override;
};

/// The sampled backend at one overlap: a SampledChecker for each problem.
class SampledBackend final : public Backend {
 public:
  /// Throws InputError unless 0 ≤ overlap < 1 and 1 ≤ max_intervals ≤ kMaxSampleIntervals.
  explicit SampledBackend(double overlap, std::int64_t max_intervals = kMaxSampleIntervals);
  double overlap() const { return overlap_; }
  std::string name() const override { return "sampled"; }
  std::unique_ptr<Checker> checker(const Problem& problem) const override;

 private:
  double overlap_;
  std::int64_t max_intervals_;
};

}  // namespace regrasp::sampled
