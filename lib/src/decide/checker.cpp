#include "regrasp/decide/checker.hpp"

#include "regrasp/decide/body_collision.hpp"

namespace regrasp {

RegraspAnswer StagewiseChecker::check_parallel(const Problem& problem, const RegraspMotion& motion) const {
  return check_stage_validity(problem, parallel_stage(motion));
}

RegraspAnswer StagewiseChecker::check_sequential(const Problem& problem, const RegraspMotion& motion,
                                                 const Order& order) const {
  return decide_order(motion, order, [&](const Stage& s) { return check_stage_validity(problem, s); });
}

SequentialAnswer StagewiseChecker::check_all_orders(const Problem& problem, const RegraspMotion& motion) const {
  return decide_all_orders(motion, [&](const Stage& s) { return check_stage_validity(problem, s); });
}

RegraspAnswer Checker::check_contact_regrasp(const Problem& problem, const ContactMotion& motion, Method method,
                                             const std::optional<Order>& order) const {
  const RegraspMotion approximate = approximate_motion(problem, motion);
  return method == Method::parallel ? check_parallel(problem, approximate)
                                    : check_sequential(problem, approximate, order.value_or(Order{0, 1, 2, 3}));
}

CollisionAnswer Checker::check_body(const Problem& problem, const Environment& environment, const Placement& placement,
                                   const std::array<double, 4>& fingers) const {
  return double_body_collision(problem, environment, placement, fingers);
}

SequentialAnswer Checker::check_contact_all_orders(const Problem& problem, const ContactMotion& motion) const {
  return check_all_orders(problem, approximate_motion(problem, motion));
}

}  // namespace regrasp
