#include "regrasp/decide/checker.hpp"

namespace regrasp {

OrderVerdicts Checker::all_orders_verdicts(const RegraspMotion& motion, PreparedEnds ends) const {
  (void)ends;
  SequentialAnswer a = check_all_orders(motion);
  return OrderVerdicts{a.verdict, std::move(a.valid_orders)};
}

RegraspAnswer StagewiseChecker::check_parallel(const RegraspMotion& motion) const {
  return check_stage_validity(parallel_stage(motion));
}

RegraspAnswer StagewiseChecker::check_sequential(const RegraspMotion& motion, const Order& order) const {
  return decide_order(motion, order, [&](const Stage& s) { return check_stage_validity(s); });
}

SequentialAnswer StagewiseChecker::check_all_orders(const RegraspMotion& motion) const {
  return decide_all_orders(motion, [&](const Stage& s) { return check_stage_validity(s); });
}

}  // namespace regrasp
