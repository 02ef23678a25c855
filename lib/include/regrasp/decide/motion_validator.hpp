// The body's collision questions among obstacles (docs/model.md §10), apart from the grasp and
// regrasp validity of checker.hpp, as OMPL keeps its MotionValidator apart from its
// StateValidityChecker: is the body at a placement clear, is a motion of it clear. A validator is
// bound to one problem and one sample distance `sd` when it is made, as a checker is bound to its
// problem and the sampled overlap.
#pragma once

#include <array>
#include <vector>

#include "regrasp/decide/answers.hpp"
#include "regrasp/decide/body_motion.hpp"
#include "regrasp/model/environment.hpp"
#include "regrasp/model/grasp.hpp"
#include "regrasp/model/placement.hpp"
#include "regrasp/model/problem.hpp"
#include "regrasp/model/regrasp_motion.hpp"

namespace regrasp {

/// A backend's collision decisions about one problem's body. Immutable after construction, so
/// safe to call from several threads at once. Made by Checker::motion_validator; it must not
/// outlive that checker (it may share what the checker derived from the problem).
class MotionValidator {
 public:
  /// InputError unless `sd` is positive and finite.
  MotionValidator(const Problem& problem, double sd);
  virtual ~MotionValidator() = default;
  MotionValidator(const MotionValidator&) = delete;
  MotionValidator& operator=(const MotionValidator&) = delete;

  const Problem& problem() const { return problem_; }
  /// The sample distance: the samples of a sampling validator, and the grid of
  /// MotionClearance::blocked for a continuous one.
  double sd() const { return sd_; }

  /// The roadmap's collision question (docs/model.md §10): is the body — the polygon and the
  /// four finger discs at offset-boundary parameters `fingers` — at `placement` clear of every
  /// obstacle and strictly inside the workspace?
  virtual CollisionAnswer check_body(const Environment& environment, const Placement& placement,
                                     const std::array<double, 4>& fingers) const = 0;
  /// A motion of the body (body_motion.hpp): collision-free over all of it? By default the
  /// thesis's samples at sd() (sampled_motion_clearance); a validator that decides every t of
  /// the continuum overrides it and fills `certificate` (if given) with the clearances a `free`
  /// answer rests on.
  virtual MotionClearance check_motion(const Environment& environment, const BodyMotion& motion,
                                       MotionCertificate* certificate = nullptr) const;
  /// A sequential regrasp at the placement `at` in each of `orders` (regrasp_stages): one
  /// check_motion answer per order, and its certificate in `certificates` (if given; one per
  /// order). By default each order is decided on its own; a validator may decide each part's
  /// sweep once for all of them, since at a fixed placement what a part sweeps does not depend on
  /// the order, only when it does (docs/model.md §10).
  virtual std::vector<MotionClearance> check_orders_motion(
      const Environment& environment, const Placement& at, const RegraspMotion& motion,
      const std::vector<Order>& orders, std::vector<MotionCertificate>* certificates = nullptr) const;
  /// Whether check_motion decides the continuum (true) or samples (false).
  virtual bool continuous() const { return false; }

 private:
  const Problem& problem_;
  double sd_;
};

}  // namespace regrasp
