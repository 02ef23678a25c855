#include "regrasp/decide/motion_validator.hpp"

#include <cmath>

#include "regrasp/model/input_error.hpp"

namespace regrasp {

MotionValidator::MotionValidator(const Problem& problem, double sd) : problem_(problem), sd_(sd) {
  if (!(sd > 0 && std::isfinite(sd))) throw InputError("sd: the sample distance must be a positive finite number");
}

MotionClearance MotionValidator::check_motion(const Environment& environment, const BodyMotion& motion,
                                              MotionCertificate* certificate) const {
  (void)certificate;
  return sampled_motion_clearance(*this, environment, motion);
}

std::vector<MotionClearance> MotionValidator::check_orders_motion(const Environment& environment, const Placement& at,
                                                                  const RegraspMotion& motion,
                                                                  const std::vector<Order>& orders,
                                                                  std::vector<MotionCertificate>* certificates) const {
  std::vector<MotionClearance> out;
  if (certificates) certificates->assign(orders.size(), {});
  for (std::size_t k = 0; k < orders.size(); ++k) {
    const BodyMotion m = BodyMotion::regrasp(at, regrasp_stages(motion, Method::sequential, orders[k]));
    out.push_back(check_motion(environment, m, certificates ? &(*certificates)[k] : nullptr));
  }
  return out;
}

}  // namespace regrasp
