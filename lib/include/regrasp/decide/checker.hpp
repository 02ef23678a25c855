// The one interface both backends implement: is a grasp valid, is a regrasp valid (parallel, or
// sequential in one order or in any), and the roadmap's collision question (docs/library.md).
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "regrasp/decide/answers.hpp"
#include "regrasp/decide/sequential_orders.hpp"
#include "regrasp/model/environment.hpp"
#include "regrasp/model/placement.hpp"
#include "regrasp/model/grasp.hpp"
#include "regrasp/model/problem.hpp"
#include "regrasp/model/regrasp_motion.hpp"

namespace regrasp {

/// A backend's decisions. Implementations are immutable after construction and safe to call
/// from several threads at once (the grasp graph does).
class Checker {
 public:
  virtual ~Checker() = default;
  /// "sampled" or "exact": the `backend` field of the program's output.
  virtual std::string name() const = 0;
  /// A static grasp; its fingers are parameters or exact contacts, in any mix (finger_position.hpp).
  virtual GraspAnswer check_grasp(const Problem& problem, const Grasp& grasp) const = 0;
  /// A regrasp (regrasp_motion.hpp: between parameters, or between exact contacts): parallel,
  /// sequential in one order, or sequential over all 24 orders.
  virtual RegraspAnswer check_parallel(const Problem& problem, const RegraspMotion& motion) const = 0;
  virtual RegraspAnswer check_sequential(const Problem& problem, const RegraspMotion& motion,
                                         const Order& order) const = 0;
  virtual SequentialAnswer check_all_orders(const Problem& problem, const RegraspMotion& motion) const = 0;
  /// The roadmap's collision question (docs/model.md §10): is the body — the polygon and the four finger
  /// discs at offset-boundary parameters `fingers` — at `placement` clear of every obstacle and
  /// strictly inside the workspace?
  virtual CollisionAnswer check_body(const Problem& problem, const Environment& environment,
                                     const Placement& placement, const std::array<double, 4>& fingers) const = 0;
};

/// A checker that decides every regrasp stage by stage: a parallel regrasp is one stage, a
/// sequential one four (docs/model.md §6), all 24 orders sharing their 32 distinct stages.
class StagewiseChecker : public Checker {
 public:
  /// One stage; a witness or certificate names stage 0.
  virtual RegraspAnswer check_stage_validity(const Problem& problem, const Stage& stage) const = 0;

  RegraspAnswer check_parallel(const Problem& problem, const RegraspMotion& motion) const override;
  RegraspAnswer check_sequential(const Problem& problem, const RegraspMotion& motion,
                                 const Order& order) const override;
  SequentialAnswer check_all_orders(const Problem& problem, const RegraspMotion& motion) const override;
};

}  // namespace regrasp
