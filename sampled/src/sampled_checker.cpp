#include "regrasp/sampled/sampled_checker.hpp"

#include <cmath>
#include <string>

#include "regrasp/feasibility.hpp"
#include "regrasp/form_closure.hpp"
#include "regrasp/input_error.hpp"

namespace regrasp::sampled {
namespace {

struct StateCheck {
  bool form_closure;
  bool feasible;
  int cofactor;  // a failing cofactor, or −1
  int pair;      // a failing pair (index into kFingerPairs), or −1
};

StateCheck check_state(const std::array<FingerState, 4>& fingers, double radius) {
  const std::array<Wrench, 4> w{wrench(fingers[0]), wrench(fingers[1]), wrench(fingers[2]), wrench(fingers[3])};
  const int cofactor = form_closure_failure(signs_of(cofactors(w)));
  const int pair = overlapping_pair({fingers[0].centre, fingers[1].centre, fingers[2].centre, fingers[3].centre}, radius);
  return {cofactor < 0, pair < 0, cofactor, pair};
}

}  // namespace

std::int64_t sample_intervals(double travel_length, double radius, double overlap) {
  const double n = std::ceil(travel_length / ((1.0 - overlap) * 2.0 * radius));
  return n < 1 ? 1 : static_cast<std::int64_t>(n);
}

SampledChecker::SampledChecker(double overlap) : overlap_(overlap) {
  if (!(overlap >= 0 && overlap < 1))
    throw InputError("overlap: must be in [0, 1), got " + std::to_string(overlap));
}

GraspAnswer SampledChecker::check_grasp(const Problem& problem, const Grasp& grasp) const {
  std::array<FingerState, 4> f;
  for (int i = 0; i < 4; ++i) f[i] = problem.boundary.state(grasp[i].value);
  const StateCheck c = check_state(f, problem.radius);
  return {c.form_closure && c.feasible ? Verdict::valid : Verdict::invalid, c.form_closure, c.feasible, c.cofactor, c.pair};
}

RegraspAnswer SampledChecker::check_stage(const Problem& problem, const Stage& stage) const {
  const OffsetBoundary& b = problem.boundary;
  const std::int64_t n = sample_intervals(stage.travel_length(b), problem.radius, overlap_);
  std::array<FingerState, 4> f;
  for (int i = 0; i < 4; ++i) f[i] = b.state(stage.fingers[i].start.value);

  auto failure_at = [&](std::int64_t k) -> std::optional<Witness> {
    const double t = static_cast<double>(k) / static_cast<double>(n);
    for (int i = 0; i < 4; ++i)
      if (stage.fingers[i].moves()) f[i] = b.state(stage.parameter(i, t));
    const StateCheck c = check_state(f, problem.radius);
    if (c.form_closure && c.feasible) return std::nullopt;
    Witness w;
    w.t = t;
    w.t_exact = std::to_string(k) + "/" + std::to_string(n);
    if (!c.form_closure) {
      w.reason = FailureReason::form_closure;
      w.cofactor = c.cofactor;
    } else {
      w.reason = FailureReason::finger_overlap;
      w.fingers = kFingerPairs[c.pair];
    }
    return w;
  };

  // Coarse to fine: both ends, then the k whose lowest set bit is the largest power of two.
  if (auto w = failure_at(0)) return {Verdict::invalid, w};
  if (auto w = failure_at(n)) return {Verdict::invalid, w};
  std::int64_t step = 1;
  while (step * 2 < n) step *= 2;
  for (; step >= 1; step /= 2)
    for (std::int64_t k = step; k < n; k += 2 * step)
      if (auto w = failure_at(k)) return {Verdict::invalid, w};
  return {Verdict::valid, std::nullopt};
}

RegraspAnswer SampledChecker::check_parallel(const Problem& problem, const RegraspMotion& motion) const {
  return check_stage(problem, parallel_stage(motion));
}

RegraspAnswer SampledChecker::check_sequential(const Problem& problem, const RegraspMotion& motion,
                                               const Order& order) const {
  return decide_order(motion, order, [&](const Stage& s) { return check_stage(problem, s); });
}

SequentialAnswer SampledChecker::check_all_orders(const Problem& problem, const RegraspMotion& motion) const {
  return decide_all_orders(motion, [&](const Stage& s) { return check_stage(problem, s); });
}

}  // namespace regrasp::sampled
