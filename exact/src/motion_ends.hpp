// The filter's states of a regrasp's fingers at the ends of their travels, shared by the stages
// of one decision, and a grasp's states prepared once for every regrasp from or to it
// (Checker::prepare).
#pragma once

#include <array>
#include <optional>

#include <boost/container/small_vector.hpp>

#include "interval_filter.hpp"
#include "stage_conditions.hpp"
#include "regrasp/decide/checker.hpp"

namespace regrasp::exact {

// The filter's states of a regrasp's fingers at the ends of their travels, shared by the stages
// of one decision: a sequential regrasp's 32 distinct stages start and end at eight positions.
// Each state is enclosed when first asked for, by the call IntervalBoundary::instant makes for
// that stage finger, so sharing changes no enclosure. It lives for one decision only.
// A grasp's filter states, made once and reused by every regrasp from or to it (a grasp graph's
// pairs): each finger's state and feature as a standing finger's, and the four completed in
// order, the instant at t = 0 of every regrasp that starts from it.
class ExactPreparedGrasp final : public PreparedGrasp {
 public:
  ExactPreparedGrasp(const IntervalBoundary& fast, const Grasp& grasp) : grasp_(grasp) {
    all_known_ = true;
    for (int i = 0; i < 4; ++i) {
      const FingerTravel standing = FingerTravel::standing(grasp[i]);
      known_[i] = fast.stage_finger_at(StageFinger{&standing, StageFinger::Role::at_start}, false, instant_.finger[i],
                                       instant_.feature[i]);
      all_known_ = all_known_ && known_[i];
    }
    if (all_known_) fast.complete(instant_);
  }
  /// Finger i's state if it is at `position`.
  const IntervalBoundary::Finger* finger_at(int i, const FingerPosition& position, int& feature) const {
    if (!known_[i] || !same_position(grasp_[i], position)) return nullptr;
    feature = instant_.feature[i];
    return &instant_.finger[i];
  }
  /// The completed instant of the four fingers in order (null if one could not be enclosed):
  /// the caller has checked, finger by finger (finger_at), that it is the state it wants.
  const IntervalBoundary::Instant* instant() const { return all_known_ ? &instant_ : nullptr; }
  /// The completed instant of the four fingers reordered: finger i of `out` is finger
  /// mapping[i] here (a regrasp's end, RegraspMotion::make). Nothing is computed again: the
  /// states and distances are copied, and cofactor k is cofactor mapping[k] times the sign the
  /// reordering of the wrench rows gives, exactly. Cofactor k is (−1)^k det of the rows other
  /// than k in order (form_closure.hpp); the reordered rows other than k are the original rows
  /// other than mapping[k] in the order (mapping[j])_{j≠k}, whose determinant is the parity of
  /// that order times the one in ascending order. False if a finger could not be enclosed.
  bool reordered(const Permutation& mapping, IntervalBoundary::Instant& out) const {
    if (!all_known_) return false;
    for (int i = 0; i < 4; ++i) {
      out.finger[i] = instant_.finger[mapping[i]];
      out.feature[i] = instant_.feature[mapping[i]];
    }
    for (int k = 0; k < 4; ++k) {
      int inversions = 0;
      for (int a = 0; a < 4; ++a)
        for (int b = a + 1; b < 4; ++b)
          if (a != k && b != k && mapping[a] > mapping[b]) ++inversions;
      const bool negate = (k + mapping[k] + inversions) % 2 != 0;
      const Interval& v = instant_.value[mapping[k]];
      out.value[k] = negate ? -v : v;
    }
    for (int q = 0; q < 6; ++q) {
      const int a = mapping[kFingerPairs[q][0]], b = mapping[kFingerPairs[q][1]];
      int original = 0;
      while (kFingerPairs[original] != std::array<int, 2>{std::min(a, b), std::max(a, b)}) ++original;
      out.value[4 + q] = instant_.value[4 + original];
    }
    return true;
  }

 private:
  Grasp grasp_;
  std::array<bool, 4> known_{};
  bool all_known_ = false;
  IntervalBoundary::Instant instant_;
};

class MotionEnds {
 public:
  MotionEnds(const IntervalBoundary& fast, const RegraspMotion& motion) : fast_(fast), motion_(motion) {}
  /// With the states of prepared start and end grasps, where they are the motion's.
  MotionEnds(const IntervalBoundary& fast, const RegraspMotion& motion, PreparedEnds prepared);

  /// The stage's instant at t = 0 or t = 1 (`at_end`), kept here; null when a finger could not
  /// be enclosed or does not follow one of the motion's travels.
  /// A finger is then at its travel's start or end, moving or not (a moving finger's parameter
  /// at t = 0 is the start's exactly, at t = 1 the end's, the travel's δ being their exact
  /// difference), so every stage end of the motion is one of the 16 states "these travels at
  /// their ends, the others at their starts": each is enclosed and completed once, and stays
  /// where it is while others are made.
  const IntervalBoundary::Instant* instant(const Stage& stage, bool at_end) const {
    const State* s = state(stage, at_end);
    return s ? &s->instant : nullptr;
  }
  /// The filter's judgement of that instant, made once per state: a sequential regrasp's 32
  /// stages end in 16 shared states, and a state that fails fails every stage that starts or
  /// ends in it. Null where `instant` is.
  const PointJudgement* judgement(const Stage& stage, bool at_end) const {
    const State* s = state(stage, at_end);
    if (!s) return nullptr;
    if (!s->judgement) s->judgement = judge(signs_of(s->instant.value));
    return &*s->judgement;
  }

  /// The junction brackets of a stage in which one of the motion's travels moves alone (every
  /// stage of a sequential regrasp), made once per travel: a travel's brackets depend on it
  /// alone. Null for other stages.
  const IntervalBoundary::Brackets* brackets(const Stage& stage) const {
    int mover = -1;
    for (int i = 0; i < 4; ++i) {
      const StageFinger& f = stage.fingers[i];
      if (&motion_.fingers[i] != f.travel) return nullptr;
      if (!f.moves()) continue;
      if (mover >= 0) return nullptr;
      mover = i;
    }
    if (mover < 0) return nullptr;
    if (!bracketed_[mover]) {
      bracketed_[mover] = true;
      brackets_[mover] = fast_.junction_brackets(stage);
    }
    return &brackets_[mover];
  }

 private:
  // Members are set where they are made: the storage of a decision's ends is not cleared first
  // (clearing it cost more than using it).
  struct Slot {
    Slot() {}
    bool tried = false, known = false;
    IntervalBoundary::Finger finger;
    int feature = -1;
  };
  struct State {
    State() {}
    bool known = false;
    IntervalBoundary::Instant instant;
    mutable std::optional<PointJudgement> judgement;
  };

  // The state of the stage at t = 0 or 1, made on first use; null as for `instant`.
  const State* state(const Stage& stage, bool at_end) const {
    unsigned key = 0;
    for (int i = 0; i < 4; ++i) {
      const StageFinger& f = stage.fingers[i];
      if (&motion_.fingers[i] != f.travel) return nullptr;
      const bool ended = f.role == StageFinger::Role::at_end || (f.role == StageFinger::Role::moving && at_end);
      if (ended) key |= 1u << i;
    }
    State* state = where_[key] < 0 ? nullptr : &states_[where_[key]];
    if (!state) {
      where_[key] = static_cast<signed char>(states_.size());
      state = &states_.emplace_back();
      state->known = true;
      for (int i = 0; i < 4 && state->known; ++i) {
        Slot& slot = slots_[i][(key >> i) & 1u];
        if (!slot.tried) {
          slot.tried = true;
          const StageFinger standing{&motion_.fingers[i],
                                     (key >> i) & 1u ? StageFinger::Role::at_end : StageFinger::Role::at_start};
          slot.known = fast_.stage_finger_at(standing, false, slot.finger, slot.feature);
        }
        state->known = slot.known;
        state->instant.finger[i] = slot.finger;
        state->instant.feature[i] = slot.feature;
      }
      if (state->known) fast_.complete(state->instant);
    }
    return state->known ? state : nullptr;
  }

  const IntervalBoundary& fast_;
  const RegraspMotion& motion_;
  mutable std::array<std::array<Slot, 2>, 4> slots_;  // [travel][at its end]
  // The states made so far, a few of the 16 for most motions, held in place (an array of all 16
  // cost more to clear than to use); at most 16, so the storage never moves. `where_` finds
  // each by its key (bit i: travel i at its end), −1 where none is made yet.
  mutable boost::container::small_vector<State, 16> states_;
  mutable std::array<signed char, 16> where_{-1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1};
  // The brackets of each travel moving alone, once made.
  mutable std::array<IntervalBoundary::Brackets, 4> brackets_;
  mutable std::array<bool, 4> bracketed_{};
};

}  // namespace regrasp::exact
