#include "regrasp/decide/sequential_orders.hpp"

namespace regrasp {

namespace {

// Combines stage answers along one order: the first stage that is not valid decides.
template <class StageAnswer>
RegraspAnswer along_order(const Order& order, StageAnswer&& stage_answer) {
  unsigned moved = 0;
  RegraspAnswer result = RegraspAnswer::valid();
  for (int k = 0; k < 4; ++k) {
    const RegraspAnswer& a = stage_answer(order[k], moved);
    if (a.verdict == Verdict::invalid) {
      RegraspAnswer out = a;
      // A stage decided for its verdict alone (Checker::all_orders_verdicts) has no witness.
      if (out.witness) {
        out.witness->stage = k;
        out.witness->order = order;
      }
      return out;
    }
    if (a.verdict == Verdict::degenerate && !result.degeneracy) {
      result.verdict = Verdict::degenerate;
      result.degeneracy = a.degeneracy;
      if (result.degeneracy) {
        result.degeneracy->stage = k;
        result.degeneracy->order = order;
      }
    }
    if (a.certificate)
      for (CertifiedStage s : a.certificate->stages) {
        if (!result.certificate) result.certificate = Certificate{{}, order};
        s.stage = k;
        result.certificate->stages.push_back(std::move(s));
      }
    moved |= 1u << order[k];
  }
  if (result.verdict != Verdict::valid) result.certificate.reset();
  return result;
}

}  // namespace

RegraspAnswer decide_order(const Order& order, const SequentialStageDecision& decide) {
  RegraspAnswer scratch;
  return along_order(order, [&](int finger, unsigned moved) -> const RegraspAnswer& {
    scratch = decide(finger, moved);
    return scratch;
  });
}

SequentialAnswer decide_all_orders(const SequentialStageDecision& decide) {
  StageAnswers<RegraspAnswer> memo;
  auto stage_answer = [&](int finger, unsigned moved) -> const RegraspAnswer& {
    return memo.sequential(finger, moved, [&] { return decide(finger, moved); });
  };
  SequentialAnswer out;
  for (const Order& order : all_permutations()) {
    RegraspAnswer a = along_order(order, stage_answer);
    if (a.verdict == Verdict::valid) {
      out.valid_orders.push_back(order);
      if (!out.certificate) out.certificate = std::move(a.certificate);
    } else if (a.verdict == Verdict::degenerate) {
      if (!out.degeneracy) out.degeneracy = std::move(a.degeneracy);
      // An order undecided without a degeneracy of its own: somewhere in its stages.
      if (!out.degeneracy) out.degeneracy.emplace().t1 = 1;
    } else if (!out.witness) {
      out.witness = a.witness;
    }
  }
  // Valid if some order is certified valid; otherwise degenerate if some order could not be
  // settled (it might be valid); otherwise invalid.
  out.verdict = !out.valid_orders.empty() ? Verdict::valid : out.degeneracy ? Verdict::degenerate : Verdict::invalid;
  if (out.verdict != Verdict::invalid) out.witness.reset();
  if (out.verdict != Verdict::degenerate) out.degeneracy.reset();
  return out;
}

RegraspAnswer decide_order(const RegraspMotion& motion, const Order& order,
                           const std::function<RegraspAnswer(const Stage&)>& decide) {
  return decide_order(order,
                      [&](int finger, unsigned moved) { return decide(sequential_stage(motion, finger, moved)); });
}

SequentialAnswer decide_all_orders(const RegraspMotion& motion,
                                   const std::function<RegraspAnswer(const Stage&)>& decide) {
  return decide_all_orders([&](int finger, unsigned moved) { return decide(sequential_stage(motion, finger, moved)); });
}

}  // namespace regrasp
