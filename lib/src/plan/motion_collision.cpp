#include "regrasp/plan/motion_collision.hpp"

#include <vector>

namespace regrasp {

MotionClearance move_clearance(const MotionValidator& validator, const Environment& environment, const Placement& a,
                               const Placement& b, const std::array<double, 4>& fingers, Interpolation rotation) {
  return validator.check_motion(environment, BodyMotion::move(a, b, fingers, rotation));
}

MotionClearance stage_clearance_at(const MotionValidator& validator, const Environment& environment,
                                   const Placement& at, const Stage& stage) {
  return validator.check_motion(environment, BodyMotion::regrasp(at, {stage}));
}

MotionClearance regrasp_clearance_at(const MotionValidator& validator, const Environment& environment,
                                     const Placement& at, const RegraspMotion& motion, Method method,
                                     const std::optional<Order>& order) {
  return validator.check_motion(environment, BodyMotion::regrasp(at, regrasp_stages(motion, method, order)));
}

MotionClearance combined_clearance(const MotionValidator& validator, const Environment& environment, const Placement& a,
                                   const Placement& b, const RegraspMotion& motion, Method method,
                                   const std::optional<Order>& order, Interpolation rotation, bool backwards) {
  return validator.check_motion(environment,
                                BodyMotion::combined(a, b, regrasp_stages(motion, method, order), rotation, backwards));
}

}  // namespace regrasp
