// A sequential regrasp over its orders (docs/model.md §6): a stage depends on the order only
// through its moving finger and the set of fingers already moved, so the 24 orders share 32
// distinct stages. Each is decided at most once, and only when an order still needs it; the
// orders' answers are combined from the stages' here, once for every kind of decision.
#pragma once

#include <array>
#include <functional>
#include <optional>

#include <boost/container/static_vector.hpp>

#include "regrasp/decide/answers.hpp"
#include "regrasp/model/regrasp_motion.hpp"

namespace regrasp {

/// Answers per stage of one regrasp, each computed at most once: the parallel stage, or a
/// sequential stage named by its moving finger and the set already moved (bit i for finger i).
template <class Answer>
class StageAnswers {
 public:
  /// The answer for the sequential stage (finger, moved_mask), from `decide()` the first time.
  template <class Decide>
  const Answer& sequential(int finger, unsigned moved_mask, Decide&& decide) {
    return get(static_cast<std::size_t>(finger) * 16 + moved_mask, decide);
  }
  /// The answer for the parallel stage, from `decide()` the first time.
  template <class Decide>
  const Answer& parallel(Decide&& decide) {
    return get(kParallel, decide);
  }

 private:
  static constexpr std::size_t kParallel = 4 * 16;
  template <class Decide>
  const Answer& get(std::size_t slot, Decide& decide) {
    if (where_[slot] < 0) {
      answers_.push_back(decide());
      where_[slot] = static_cast<signed char>(answers_.size() - 1);
    }
    return answers_[static_cast<std::size_t>(where_[slot])];
  }
  // Where each slot's answer is in answers_ (−1: not decided). The answers are held in place,
  // in storage that is not cleared, and made only when decided: an array of 65 optional answers
  // was cleared for every regrasp, a sixth of a grasp graph's time. Room for every slot, so
  // answers_ never moves and the references handed out stay valid.
  std::array<signed char, kParallel + 1> where_ = filled_with_minus_one();
  boost::container::static_vector<Answer, kParallel + 1> answers_;
  static constexpr std::array<signed char, kParallel + 1> filled_with_minus_one() {
    std::array<signed char, kParallel + 1> out{};
    for (auto& w : out) w = -1;
    return out;
  }
};

/// A stage of a sequential regrasp named by its moving finger and the set already moved (bit i
/// for finger i): all 24 orders share these 32 stages.
using SequentialStageDecision = std::function<RegraspAnswer(int finger, unsigned moved_mask)>;
/// decide_all_orders and decide_order for any kind of motion, from a decision per named stage.
SequentialAnswer decide_all_orders(const SequentialStageDecision& decide);
RegraspAnswer decide_order(const Order& order, const SequentialStageDecision& decide);

/// Decides a sequential regrasp over all 24 orders from a decision per stage, deciding each of
/// the 32 distinct stages (moving finger × set already moved) at most once and only when an
/// order still needs it. `decide(stage)` returns the stage's answer with witness stage index 0.
SequentialAnswer decide_all_orders(const RegraspMotion& motion,
                                   const std::function<RegraspAnswer(const Stage&)>& decide);

/// Decides a sequential regrasp for one order from a decision per stage (stops at the first
/// stage that is not valid and numbers its witness).
RegraspAnswer decide_order(const RegraspMotion& motion, const Order& order,
                           const std::function<RegraspAnswer(const Stage&)>& decide);

}  // namespace regrasp
