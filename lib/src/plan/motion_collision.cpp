#include "regrasp/plan/motion_collision.hpp"

#include <vector>

namespace regrasp {

MotionClearance move_clearance(const Checker& checker, const Environment& environment,
                           const Placement& a, const Placement& b, const std::array<double, 4>& fingers, double sd,
                           Rotation rotation) {
  return checker.check_motion(environment, BodyMotion::move(a, b, fingers, rotation), sd);
}

MotionClearance stage_clearance_at(const Checker& checker, const Environment& environment,
                               const Placement& at, const Stage& stage, double sd) {
  return checker.check_motion(environment, BodyMotion::regrasp(at, {stage}), sd);
}

MotionClearance regrasp_clearance_at(const Checker& checker, const Environment& environment,
                                 const Placement& at, const RegraspMotion& motion, Method method,
                                 const std::optional<Order>& order, double sd) {
  return checker.check_motion(environment, BodyMotion::regrasp(at, regrasp_stages(motion, method, order)), sd);
}

MotionClearance combined_clearance(const Checker& checker, const Environment& environment,
                               const Placement& a, const Placement& b, const RegraspMotion& motion, Method method,
                               const std::optional<Order>& order, double sd, Rotation rotation, bool backwards) {
  return checker.check_motion(environment,
                              BodyMotion::combined(a, b, regrasp_stages(motion, method, order), rotation, backwards), sd);
}

}  // namespace regrasp
