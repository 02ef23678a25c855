#include "motion_ends.hpp"

namespace regrasp::exact {

MotionEnds::MotionEnds(const IntervalBoundary& fast, const RegraspMotion& motion, PreparedEnds prepared)
    : MotionEnds(fast, motion) {
  const auto* from = dynamic_cast<const ExactPreparedGrasp*>(prepared.from);
  const auto* to = dynamic_cast<const ExactPreparedGrasp*>(prepared.to);
  int starts_matched = 0, ends_matched = 0;
  for (int i = 0; i < 4; ++i) {
    const FingerTravel& travel = motion.fingers[i];
    // Travel i starts at the start grasp's finger i and ends at the end grasp's finger
    // mapping[i] (RegraspMotion::make); each is checked, not assumed.
    const std::array<const ExactPreparedGrasp*, 2> grasp{from, to};
    const std::array<int, 2> index{i, motion.mapping[i]};
    const std::array<const FingerPosition*, 2> position{&travel.start, &travel.end};
    for (int end = 0; end < 2; ++end) {
      if (!grasp[end]) continue;
      int feature = -1;
      if (const IntervalBoundary::Finger* f = grasp[end]->finger_at(index[end], *position[end], feature)) {
        Slot& slot = slots_[i][end];
        slot.tried = slot.known = true;
        slot.finger = *f;
        slot.feature = feature;
        (end == 0 ? starts_matched : ends_matched) += 1;
      }
    }
  }
  if (from && starts_matched == 4)
    if (const IntervalBoundary::Instant* start = from->instant()) {
      where_[0] = static_cast<signed char>(states_.size());
      State& state = states_.emplace_back();
      state.known = true;
      state.instant = *start;
    }
  // Every travel at its end: the end grasp's instant with its fingers in the motion's order.
  if (to && ends_matched == 4) {
    State& finished = states_.emplace_back();
    finished.known = true;
    if (to->reordered(motion.mapping, finished.instant))
      where_[15] = static_cast<signed char>(states_.size() - 1);
    else
      states_.pop_back();
  }
}

}  // namespace regrasp::exact
