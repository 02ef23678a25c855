// The one interface both backends implement: is a grasp valid, is a regrasp valid (parallel, or
// sequential in one order or in any), and the validator of the body's motions among obstacles
// that the roadmap asks (motion_validator.hpp; docs/library.md).
// A checker is bound to one problem when it is made, as OMPL binds a state validity checker to
// its space: what it derives from the problem is built then, and nothing changes afterwards.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "regrasp/decide/answers.hpp"
#include "regrasp/decide/body_motion.hpp"
#include "regrasp/decide/grasp_quality.hpp"
#include "regrasp/decide/motion_validator.hpp"
#include "regrasp/decide/sequential_orders.hpp"
#include "regrasp/decide/state_report.hpp"
#include "regrasp/model/environment.hpp"
#include "regrasp/model/grasp.hpp"
#include "regrasp/model/placement.hpp"
#include "regrasp/model/problem.hpp"
#include "regrasp/model/regrasp_motion.hpp"

namespace regrasp {

/// What a backend works out once about a grasp and reuses in every regrasp from or to it (a
/// grasp graph decides each of its n grasps in n − 1 pairs): made by Checker::prepare, opaque
/// to everyone but the backend that made it.
class PreparedGrasp {
 public:
  virtual ~PreparedGrasp() = default;
};

/// The prepared forms of a regrasp's start and end grasps (either may be missing). `to` is the
/// end grasp as given, before the motion's mapping.
struct PreparedEnds {
  const PreparedGrasp* from = nullptr;
  const PreparedGrasp* to = nullptr;
};

/// A backend's decisions about one problem. The problem must outlive the checker. A checker is
/// immutable after construction, so it is safe to call from several threads at once (the grasp
/// graph does) without locks.
class Checker {
 public:
  explicit Checker(const Problem& problem) : problem_(problem) {}
  virtual ~Checker() = default;
  Checker(const Checker&) = delete;
  Checker& operator=(const Checker&) = delete;

  /// The problem every decision is about.
  const Problem& problem() const { return problem_; }
  /// "sampled" or "exact": the `backend` field of the program's output.
  virtual std::string name() const = 0;
  /// A static grasp; its fingers are parameters or exact contacts, in any mix (finger_position.hpp).
  virtual GraspAnswer check_grasp(const Grasp& grasp) const = 0;
  /// A regrasp (regrasp_motion.hpp: between parameters, or between exact contacts): parallel,
  /// sequential in one order, or sequential over all 24 orders.
  virtual RegraspAnswer check_parallel(const RegraspMotion& motion) const = 0;
  virtual RegraspAnswer check_sequential(const RegraspMotion& motion, const Order& order) const = 0;
  virtual SequentialAnswer check_all_orders(const RegraspMotion& motion) const = 0;
  /// The verdicts alone, as a grasp graph keeps them: what check_parallel and check_all_orders
  /// answer, without the witnesses and certificates, which a backend may then skip making.
  /// `ends`: the prepared start and end grasps of `motion`, if the caller has them (a backend
  /// checks that they are the motion's and ignores them otherwise); the verdicts are the same.
  virtual Verdict parallel_verdict(const RegraspMotion& motion, PreparedEnds ends = {}) const {
    (void)ends;
    return check_parallel(motion).verdict;
  }
  virtual OrderVerdicts all_orders_verdicts(const RegraspMotion& motion, PreparedEnds ends = {}) const;
  /// A grasp's prepared form for the verdicts above, or null when the backend has none to gain.
  virtual std::unique_ptr<const PreparedGrasp> prepare(const Grasp& grasp) const {
    (void)grasp;
    return nullptr;
  }
  /// The body's collision questions among obstacles (motion_validator.hpp), at the sample
  /// distance `sd` (InputError unless positive and finite); the validator must not outlive this
  /// checker.
  virtual std::unique_ptr<MotionValidator> motion_validator(double sd) const = 0;
  /// One state's quantities, for `regrasp explain`: in double, and — from a certified backend —
  /// as enclosures.
  virtual StateReport explain_state(const Grasp& grasp) const { return approximate_report(problem(), grasp); }
  /// The certified ε of a grasp (grasp_quality.hpp, docs/model.md §15), or none from a backend
  /// that does not certify it (the sampled one).
  virtual std::optional<GraspQuality> grasp_quality(const Grasp& grasp) const {
    (void)grasp;
    return std::nullopt;
  }
  /// The least ε over a regrasp's `stages` (regrasp_stages: the parallel stage, or one order's
  /// four), `lost` the answer's witness when it shows a loss of form closure; or none, as above.
  virtual std::optional<MotionQuality> motion_quality(const std::vector<Stage>& stages, const Witness* lost) const {
    (void)stages;
    (void)lost;
    return std::nullopt;
  }

 private:
  const Problem& problem_;
};

/// A checker that decides every regrasp stage by stage: a parallel regrasp is one stage, a
/// sequential one four (docs/model.md §6), all 24 orders sharing their 32 distinct stages.
class StagewiseChecker : public Checker {
 public:
  using Checker::Checker;
  /// One stage; a witness or certificate names stage 0.
  virtual RegraspAnswer check_stage_validity(const Stage& stage) const = 0;

  RegraspAnswer check_parallel(const RegraspMotion& motion) const override;
  RegraspAnswer check_sequential(const RegraspMotion& motion, const Order& order) const override;
  SequentialAnswer check_all_orders(const RegraspMotion& motion) const override;
};

/// A backend with its settings (the sampled overlap, the exact search's limits), before it
/// meets a problem: what the program and the oracle choose once and bind to every problem they
/// are asked about.
class Backend {
 public:
  virtual ~Backend() = default;
  /// The name its checkers give (Checker::name).
  virtual std::string name() const = 0;
  /// A checker bound to `problem`, which must outlive it.
  virtual std::unique_ptr<Checker> checker(const Problem& problem) const = 0;
};

}  // namespace regrasp
