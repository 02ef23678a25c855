// The exact checker (docs/model.md §8, docs/exact-backend.md): its options, its problem's shared
// geometry, and the regrasp decisions stage by stage. The pieces are apart: the ten conditions
// of a state (stage_conditions.cpp), the shared end states (motion_ends.cpp), the stage search
// (stage_search.cpp), the grasp decision (grasp_decision.cpp); the regrasps between exact
// contacts are in contact_regrasp.cpp, the collision question in certified_collision.cpp.
#include "regrasp/exact/exact_checker.hpp"

#include <memory>
#include <vector>

#include <flint/flint.h>

#include "motion_ends.hpp"
#include "notch_crossing.hpp"
#include "problem_geometry.hpp"
#include "stage_search.hpp"
#include "regrasp/model/input_error.hpp"

namespace regrasp::exact {

namespace {

// Arb keeps per-thread caches (π, for instance) that FLINT frees only when the thread calls
// flint_cleanup(); without it every worker thread of a grasp graph leaks them. A thread-local
// whose destructor runs at thread exit does it for every thread that made an exact decision.
struct FlintThreadCleanup {
  ~FlintThreadCleanup() { flint_cleanup(); }
};
thread_local FlintThreadCleanup flint_thread_cleanup;

}  // namespace

const ProblemGeometry& ExactChecker::geometry() const {
  // Every exact decision comes through here: make sure this thread's caches are released.
  (void)&flint_thread_cleanup;
  return *geometry_;
}

void ExactOptions::check() const {
  if (start_precision < 32 || max_precision < start_precision || max_depth < 1 || max_depth > 200)
    throw InputError("exact options: need 32 <= start precision <= max precision and 1 <= depth <= 200");
}

std::vector<long> ExactOptions::precisions() const {
  std::vector<long> out;
  for (long prec = start_precision; prec <= max_precision; prec *= 2) out.push_back(prec);
  if (out.back() != max_precision) out.push_back(max_precision);
  return out;
}

namespace {

const ExactOptions& checked(const ExactOptions& options) {
  options.check();
  return options;
}

}  // namespace

ExactChecker::ExactChecker(const Problem& problem, ExactOptions options)
    : StagewiseChecker(problem),
      options_(checked(options)),
      geometry_(std::make_unique<const ProblemGeometry>(problem, options_.precisions())) {}

ExactChecker::~ExactChecker() = default;

ExactBackend::ExactBackend(ExactOptions options) : options_(checked(options)) {}

std::unique_ptr<Checker> ExactBackend::checker(const Problem& problem) const {
  return std::make_unique<ExactChecker>(problem, options_);
}

RegraspAnswer ExactChecker::check_stage_validity(const Stage& stage) const { return check_stage(stage, nullptr, true); }

RegraspAnswer ExactChecker::check_parallel(const RegraspMotion& motion) const {
  return check_stage(parallel_stage(motion), nullptr, true);
}

RegraspAnswer ExactChecker::check_sequential(const RegraspMotion& motion, const Order& order) const {
  const MotionEnds ends(geometry().fast(), motion);
  return decide_order(motion, order, [&](const Stage& s) { return check_stage(s, &ends, true); });
}

SequentialAnswer ExactChecker::check_all_orders(const RegraspMotion& motion) const {
  const MotionEnds ends(geometry().fast(), motion);
  // A state that fails fails every stage it starts (MotionEnds): when the start grasp fails,
  // every order fails in its first stage, and the answer shows the first order's witness (order
  // 0-1-2-3, its finger 0's stage). Only that stage needs its proof; the other first stages'
  // verdicts come from the shared judgement at once, not from searches of their own (a motion
  // between parameters: exact contacts are decided apart, contact_regrasp.cpp).
  return decide_all_orders([&](int finger, unsigned moved) {
    const Stage stage = sequential_stage(motion, finger, moved);
    const bool other_first = moved == 0 && finger != 0 && !motion.between_contacts();
    const PointJudgement* const start = other_first ? ends.judgement(stage, false) : nullptr;
    return check_stage(stage, &ends, !(start && start->failed));
  });
}

Verdict ExactChecker::parallel_verdict(const RegraspMotion& motion, PreparedEnds prepared) const {
  const MotionEnds ends(geometry().fast(), motion, prepared);
  return check_stage(parallel_stage(motion), &ends, false).verdict;
}

OrderVerdicts ExactChecker::all_orders_verdicts(const RegraspMotion& motion, PreparedEnds prepared) const {
  const MotionEnds ends(geometry().fast(), motion, prepared);
  SequentialAnswer a = decide_all_orders(motion, [&](const Stage& s) { return check_stage(s, &ends, false); });
  return OrderVerdicts{a.verdict, std::move(a.valid_orders)};
}

std::unique_ptr<const PreparedGrasp> ExactChecker::prepare(const Grasp& grasp) const {
  if (!all_parameters(grasp)) return nullptr;  // exact contacts: decided apart (contact_regrasp.cpp)
  return std::make_unique<const ExactPreparedGrasp>(geometry().fast(), grasp);
}

RegraspAnswer ExactChecker::check_stage(const Stage& stage, const MotionEnds* ends, bool proofs) const {
  if (stage.between_contacts()) return check_contact_stage(stage);
  // For verdicts alone, the motion's shared end states decide a stage that fails at an end, or
  // whose ends the filter settles with opposite signs (a sign change), at once: as the ends'
  // settlement would, with each state judged once for all the stages it bounds.
  if (ends && !proofs) {
    const PointJudgement* const a = ends->judgement(stage, false);
    if (a && (a->failed || a->settled)) {
      const PointJudgement* const b = a->failed ? nullptr : ends->judgement(stage, true);
      if (a->failed || (b && (b->failed || (b->settled && b->sign != a->sign)))) return invalid_verdict();
    }
  }
  const StageSearch::Order order = proofs ? StageSearch::Order::witnesses_in_order : StageSearch::Order::failures_first;
  // A simple polygon's stage whose fingers may pass or stand at notches of Γ: cut there, since
  // the conditions jump at a notch (docs/model.md §8).
  if (!geometry().source().convex())
    if (const NotchCuts cuts = notch_cuts(geometry(), stage); !cuts.empty())
      return decide_across_notches(geometry(), options_, stage, cuts, order);
  return StageSearch(geometry(), options_, stage, ends, order).run();
}

}  // namespace regrasp::exact
