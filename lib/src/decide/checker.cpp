#include "regrasp/decide/checker.hpp"

namespace regrasp {

OrderVerdicts Checker::all_orders_verdicts(const RegraspMotion& motion, PreparedEnds ends) const {
  (void)ends;
  SequentialAnswer a = check_all_orders(motion);
  return OrderVerdicts{a.verdict, std::move(a.valid_orders)};
}

std::vector<MotionClearance> Checker::check_orders_motion(const Environment& environment, const Placement& at,
                                                          const RegraspMotion& motion, const std::vector<Order>& orders,
                                                          double sd, std::vector<MotionCertificate>* certificates) const {
  std::vector<MotionClearance> out;
  if (certificates) certificates->assign(orders.size(), {});
  for (std::size_t k = 0; k < orders.size(); ++k) {
    const BodyMotion m = BodyMotion::regrasp(at, regrasp_stages(motion, Method::sequential, orders[k]));
    out.push_back(check_motion(environment, m, sd, certificates ? &(*certificates)[k] : nullptr));
  }
  return out;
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
