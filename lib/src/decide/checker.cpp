#include "regrasp/decide/checker.hpp"

namespace regrasp {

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
