// The certified decisions of grasps and regrasp stages (docs/model.md §8, docs/exact-backend.md).
// Longer than most files on purpose: a stage's decision is one algorithm — junction crossings,
// pieces decided by the rules of proofs/, subdivision at rising precision, the search for a
// certified witness — whose steps share the private types of this file (the enclosures of the
// ten conditions, their signs, a point's judgement); cut apart, those types would have to become
// an interface of their own. The regrasps between exact contacts are in contact_regrasp.cpp, the
// collision question in certified_collision.cpp.
#include "regrasp/exact/exact_checker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <memory>
#include <vector>

#include <CGAL/mpq_class.h>
#include <boost/container/small_vector.hpp>
#include <flint/flint.h>

#include "algebraic_separation.hpp"
#include "certified_boundary.hpp"
#include "interval_filter.hpp"
#include "problem_geometry.hpp"
#include "regrasp/model/feasibility.hpp"
#include "regrasp/model/form_closure.hpp"
#include "regrasp/model/input_error.hpp"

namespace regrasp::exact {
namespace {

// Held in place while small: most stages have a few spans and nothing left to subdivide, and a
// heap allocation per list was a tenth of a stage's time.
template <class T>
using Few = boost::container::small_vector<T, 16>;

// A finger's wrench (docs/model.md §3) in balls at working precision p; the cofactors are then
// form_closure.hpp's expression, the one every number type uses.
WrenchT<Ball> wrench_of(const FingerEnclosure& f, slong p) {
  std::array<Ball, 4> v{f.contact.x, f.contact.y, f.normal.x, f.normal.y};
  for (Ball& b : v) b.at_precision(p);
  return make_wrench(v[0], v[1], v[2], v[3]);
}

// The exact parameter range of one finger over t ∈ [t0, t1], as at most two ranges in [0, 1]
// (a moving finger may cross the origin).
std::vector<std::array<Rational, 2>> parameter_ranges(const StageFinger& f, const Rational& t0, const Rational& t1) {
  if (!f.moves()) return {{f.start().parameter().exact, f.start().parameter().exact}};
  const Rational& a = f.travel->start.parameter().exact;
  const Rational& d = f.travel->delta;
  Rational u0 = a + t0 * d, u1 = a + t1 * d;
  if (u0 > u1) std::swap(u0, u1);
  std::vector<std::array<Rational, 2>> out;
  const Rational zero(0), one(1);
  if (u0 < zero) {
    out.push_back({u0 + 1, (u1 < zero ? u1 : zero) + 1});
    if (u1 >= zero) out.push_back({zero, u1});
  } else if (u1 > one) {
    if (u0 <= one) out.push_back({u0, one});
    out.push_back({(u0 > one ? u0 : one) - 1, u1 - 1});
  } else {
    out.push_back({u0, u1});
  }
  return out;
}

// The conditions of docs/model.md §3–§4 enclosed over a t-range: 4 cofactors, 6 finger distances
// |c_i − c_j|² − 4r² (positive when the pair is apart).
struct Enclosures {
  std::array<Ball, 4> cofactor;
  std::array<Ball, 6> distance;
};

std::string condition_name(int index) {
  if (index < 4) return "cofactor " + std::to_string(index);
  const auto& pr = kFingerPairs[index - 4];
  return "fingers " + std::to_string(pr[0]) + "," + std::to_string(pr[1]);
}

}  // namespace


namespace {

// One finger's enclosures at one precision.
struct Finger {
  FingerEnclosure state;
  WrenchT<Ball> wrench;
  int segment = -1;  // the edge, when certainly on one segment over the range
};

// The conditions in `wanted` (bits 0–3 cofactors, 4–9 pairs) from four fingers' enclosures;
// the others are left indeterminate (they certify nothing).
Enclosures conditions_of(const std::array<const Finger*, 4>& f, const ProblemGeometry& geometry, const Ball& radius,
                         slong prec, unsigned wanted) {
  Enclosures out;
  Ball unknown;
  arb_indeterminate(unknown.get());
  for (int k = 0; k < 4; ++k) {
    if (!(wanted & (1u << k))) {
      out.cofactor[k] = unknown;
      continue;
    }
    std::array<int, 3> others{};
    for (int i = 0, m = 0; i < 4; ++i)
      if (i != k) others[m++] = f[i]->segment;
    const bool on_segments = others[0] >= 0 && others[1] >= 0 && others[2] >= 0;
    if (on_segments && geometry.parallel(others[0], others[1]) && geometry.parallel(others[0], others[2]))
      out.cofactor[k] = Ball(0);
    else
      out.cofactor[k] = cofactor(std::array{f[0]->wrench, f[1]->wrench, f[2]->wrench, f[3]->wrench}, k);
  }
  const Ball four_r2 = mul(Ball(4), mul(radius, radius, prec), prec);
  for (int q = 0; q < 6; ++q) {
    if (!(wanted & (1u << (4 + q)))) {
      out.distance[q] = unknown;
      continue;
    }
    const auto& pr = kFingerPairs[q];
    const Ball dx = sub(f[pr[0]]->state.centre.x, f[pr[1]]->state.centre.x, prec);
    const Ball dy = sub(f[pr[0]]->state.centre.y, f[pr[1]]->state.centre.y, prec);
    out.distance[q] = sub(add(mul(dx, dx, prec), mul(dy, dy, prec), prec), four_r2, prec);
  }
  return out;
}

// The report of a condition (0–3 cofactors, 4–9 pairs) that could not be settled on [t0, t1].
Degeneracy degeneracy_of(const Enclosures& e, int open, const Rational& t0, const Rational& t1, slong prec) {
  return Degeneracy{0, to_string(t0), to_string(t1), condition_name(open), static_cast<long>(prec),
                    open < 4 ? e.cofactor[open].text() : e.distance[open - 4].text(), std::nullopt};
}

// The text of a filter's enclosure [lo, hi], as a ball's (exact conversions of the ends); an
// enclosure the filter could not make reads as indeterminate.
std::string interval_text(double lo, double hi) {
  Ball b;
  if (std::isfinite(lo) && std::isfinite(hi) && lo <= hi)
    b = Ball::between(lo, hi);
  else
    arb_indeterminate(b.get());
  return b.text();
}

// The verdict on one state from its enclosures: certified failure, certified validity, or not
// settled (which conditions are open).
struct PointJudgement {
  bool failed = false, settled = false;
  int failing = -1;  // condition index: 0–3 cofactors, 4–9 pairs
  int sign = 0;      // the common cofactor sign when settled
};

// What the enclosures certify about the ten conditions' signs (Sign, form_closure.hpp).
using Signs = std::array<Sign, 10>;  // 0–3 cofactors, 4–9 pairs

Signs signs_of(const Enclosures& e) {
  Signs s;
  for (int k = 0; k < 4; ++k) s[k] = e.cofactor[k].sign();
  for (int q = 0; q < 6; ++q) s[4 + q] = e.distance[q].sign();
  return s;
}
Signs signs_of(const std::array<Interval, 10>& v) {
  Signs s;
  for (int c = 0; c < 10; ++c) s[c] = sign_of(v[c]);
  return s;
}

// The cofactors' signs, as form_closure_failure takes them.
std::array<Sign, 4> cofactor_signs(const Signs& s) { return {s[0], s[1], s[2], s[3]}; }

PointJudgement judge(const Signs& s) {
  PointJudgement j;
  int pos = -1, negc = -1;
  bool open = false;
  for (int k = 0; k < 4; ++k) {
    if (s[k] == Sign::zero) {
      // A certified zero cofactor: not form closure (docs/model.md §3).
      j.failed = true;
      j.failing = k;
      return j;
    }
    if (s[k] == Sign::positive && pos < 0) pos = k;
    if (s[k] == Sign::negative && negc < 0) negc = k;
    open |= s[k] == Sign::undecided;
  }
  for (int q = 4; q < 10; ++q) {
    if (s[q] == Sign::negative || s[q] == Sign::zero) {
      j.failed = true;
      j.failing = q;
      return j;
    }
    open |= s[q] == Sign::undecided;
  }
  if (pos >= 0 && negc >= 0) {
    // Two certified opposite signs: not form closure; the cofactor named by the one rule.
    j.failed = true;
    j.failing = form_closure_failure(cofactor_signs(s));
    return j;
  }
  j.settled = !open;
  j.sign = pos >= 0 ? 1 : -1;
  return j;
}

PointJudgement judge_point(const Enclosures& e) { return judge(signs_of(e)); }

}  // namespace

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
          const StageFinger standing{&motion_.fingers[i], (key >> i) & 1u ? StageFinger::Role::at_end : StageFinger::Role::at_start};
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

namespace {

// Evaluates the conditions of one stage over t-ranges, at a given precision.
class StageEvaluator {
 public:
  StageEvaluator(const ProblemGeometry& geometry, const Stage& stage) : geometry_(geometry), stage_(stage) {}

  /// The conditions in `wanted` (bits 0–3 cofactors, 4–9 pairs) over [t0, t1]; the others are
  /// left indeterminate (they certify nothing).
  Enclosures evaluate(const Rational& t0, const Rational& t1, slong prec, unsigned wanted = 0x3ffu) {
    const CertifiedBoundary& b = geometry_.boundary(prec);
    std::array<const Finger*, 4> f{};
    std::array<Finger, 4> moving;
    for (int i = 0; i < 4; ++i) {
      if (stage_.fingers[i].moves()) {
        moving[i] = enclose(b, i, t0, t1, prec);
        f[i] = &moving[i];
      } else {
        // A standing finger's state is the same over the whole stage: enclosed once per precision.
        auto& slot = standing_[i][prec];
        if (!slot) slot = enclose(b, i, t0, t1, prec);
        f[i] = &*slot;
      }
    }
    return conditions_of(f, geometry_, b.radius(), prec, wanted);
  }

 private:
  Finger enclose(const CertifiedBoundary& b, int i, const Rational& t0, const Rational& t1, slong prec) const {
    Finger out;
    bool first = true;
    const auto ranges = parameter_ranges(stage_.fingers[i], t0, t1);
    for (const auto& range : ranges) {
      FingerEnclosure e = b.enclose(range[0], range[1], &out.segment);
      if (first) {
        out.state = std::move(e);
        first = false;
      } else {
        FingerEnclosure& f = out.state;
        f.contact = {hull(f.contact.x, e.contact.x, prec), hull(f.contact.y, e.contact.y, prec)};
        f.normal = {hull(f.normal.x, e.normal.x, prec), hull(f.normal.y, e.normal.y, prec)};
        f.centre = {hull(f.centre.x, e.centre.x, prec), hull(f.centre.y, e.centre.y, prec)};
      }
    }
    if (ranges.size() > 1) out.segment = -1;
    out.wrench = wrench_of(out.state, prec);
    return out;
  }

 private:
  const ProblemGeometry& geometry_;
  const Stage& stage_;
  std::array<std::map<slong, std::optional<Finger>>, 4> standing_;
};

// The answer for a static state from what its enclosures certify; `settled` when both form
// closure and feasibility are known (the verdict may be known earlier, but the answer reports
// both). `open` is set to a condition left open.
GraspAnswer grasp_answer(const Signs& s, bool& settled, int& open) {
  int positive = 0, negative = 0, zero_cofactor = -1, open_cofactor = -1;
  for (int k = 0; k < 4; ++k) {
    if (s[k] == Sign::zero && zero_cofactor < 0) zero_cofactor = k;
    positive += s[k] == Sign::positive;
    negative += s[k] == Sign::negative;
    if (s[k] == Sign::undecided && open_cofactor < 0) open_cofactor = k;
  }
  int overlap = -1, open_pair = -1;
  for (int q = 0; q < 6; ++q) {
    const Sign d = s[4 + q];
    if ((d == Sign::negative || d == Sign::zero) && overlap < 0) overlap = q;
    if (d == Sign::undecided && open_pair < 0) open_pair = q;
  }
  GraspAnswer a;
  const bool mixed = positive > 0 && negative > 0;
  a.form_closure = positive == 4 || negative == 4;
  a.form_closure_decided = a.form_closure || zero_cofactor >= 0 || mixed;
  a.feasible = overlap < 0 && open_pair < 0;
  a.feasible_decided = a.feasible || overlap >= 0;
  if (a.form_closure_decided && !a.form_closure) a.failing_cofactor = form_closure_failure(cofactor_signs(s));
  if (overlap >= 0) a.overlapping_pair = overlap;
  const bool known_invalid = (a.form_closure_decided && !a.form_closure) || (a.feasible_decided && !a.feasible);
  // The failing cofactor is named by the one rule on all four signs, as the sampled backend
  // names it: a grasp that lacks form closure is settled only once every cofactor's sign is
  // (or precision runs out, and the rule names one from the signs that are known).
  const bool named = a.form_closure || open_cofactor < 0;
  settled = a.form_closure_decided && a.feasible_decided && named;
  a.verdict = known_invalid ? Verdict::invalid : settled ? Verdict::valid : Verdict::degenerate;
  open = !a.form_closure_decided || !named ? open_cofactor : 4 + open_pair;
  return a;
}

// The conditions in `open` that the filter's signs leave unsettled: a cofactor is settled by
// the stage's sign, a distance by a positive sign.
unsigned still_open(const FilteredSigns& fs, unsigned open, int sign) {
  for (int k = 0; k < 4; ++k)
    if (static_cast<int>(fs.sign[k]) == sign) open &= ~(1u << k);
  for (int q = 0; q < 6; ++q)
    if (fs.sign[4 + q] == Sign::positive) open &= ~(1u << (4 + q));
  return open;
}

// Whether the filter's values at one instant show it failing: a distance certainly at most
// 2r, or two cofactors certainly of opposite signs, or one exactly zero.
bool filter_fails(const std::array<Interval, 10>& v) {
  bool positive = false, negative = false;
  for (int k = 0; k < 4; ++k) {
    if (v[k].inf() == 0 && v[k].sup() == 0) return true;
    positive |= v[k].inf() > 0;
    negative |= v[k].sup() < 0;
  }
  for (int q = 4; q < 10; ++q)
    if (v[q].sup() <= 0) return true;
  return positive && negative;
}

std::string exact_text(const Rational& q) { return to_string(q); }

// The precision reported for what the double-interval filter settled.
constexpr slong kFilterPrecision = 53;
// Subdivision depth from which ranges the filter leaves open also get ball enclosures.
constexpr int kBallDepth = 4;
// The probe for a certain failure visits the 2^kProbeDepth − 1 dyadic instants of depth ≤ this.
constexpr int kProbeDepth = 3;

// A state's judgement, at the precision that settled it, with what a witness at it needs: the
// filter's values when the filter settled it (precision 53), else the balls.
struct SettledPoint {
  PointJudgement judgement;
  slong precision = 0;
  // The balls of the conditions when the filter did not settle the point (most points never
  // need them: ten balls to make and free per point were a tenth of a graph's time, and an
  // optional in place was cleared for every point).
  std::unique_ptr<Enclosures> balls;
  bool by_filter = false;  // settled by the filter: its values are `filtered`
  std::array<Interval, 10> filtered;
};

// `invalid` without a witness, for verdicts alone (no witness is made to be dropped).
RegraspAnswer invalid_verdict() {
  RegraspAnswer a;
  a.verdict = Verdict::invalid;
  return a;
}

Witness make_witness(const Rational& t, const SettledPoint& p) {
  const PointJudgement& j = p.judgement;
  Witness w;
  w.t = to_double(t);
  w.t_exact = exact_text(t);
  w.precision = p.precision;
  if (j.failing < 4) {
    w.reason = FailureReason::form_closure;
    w.cofactor = j.failing;
  } else {
    w.reason = FailureReason::finger_overlap;
    w.fingers = kFingerPairs[j.failing - 4];
  }
  if (p.by_filter)
    w.enclosure = EnclosureText(p.filtered[j.failing].inf(), p.filtered[j.failing].sup(), interval_text);
  else
    w.enclosure = (j.failing < 4 ? p.balls->cofactor[j.failing] : p.balls->distance[j.failing - 4]).text();
  return w;
}

}  // namespace

namespace {

// Arb keeps per-thread caches (π, for instance) that FLINT frees only when the thread calls
// flint_cleanup(); without it every worker thread of a grasp graph leaks them. A thread-local
// whose destructor runs at thread exit does it for every thread that made an exact decision.
struct FlintThreadCleanup {
  ~FlintThreadCleanup() { flint_cleanup(); }
};
thread_local FlintThreadCleanup flint_thread_cleanup;

}  // namespace

const ProblemGeometry& ExactChecker::geometry() const {
  // Every exact decision comes through here: make sure this thread's caches are released.
  (void)&flint_thread_cleanup;
  return *geometry_;
}

void ExactOptions::check() const {
  if (start_precision < 32 || max_precision < start_precision || max_depth < 1 || max_depth > 200)
    throw InputError("exact options: need 32 <= start precision <= max precision and 1 <= depth <= 200");
}

std::vector<long> ExactOptions::precisions() const {
  std::vector<long> out;
  for (long prec = start_precision; prec <= max_precision; prec *= 2) out.push_back(prec);
  if (out.back() != max_precision) out.push_back(max_precision);
  return out;
}

namespace {

const ExactOptions& checked(const ExactOptions& options) {
  options.check();
  return options;
}

}  // namespace

ExactChecker::ExactChecker(const Problem& problem, ExactOptions options)
    : StagewiseChecker(problem),
      options_(checked(options)),
      geometry_(std::make_unique<const ProblemGeometry>(problem, options_.precisions())) {}

ExactChecker::~ExactChecker() = default;

ExactBackend::ExactBackend(ExactOptions options) : options_(checked(options)) {}

std::unique_ptr<Checker> ExactBackend::checker(const Problem& problem) const {
  return std::make_unique<ExactChecker>(problem, options_);
}

namespace {

// How far the proximity proof moves one finger: the same 2^-40 as the narrowest t-range.
constexpr int kNearbyBits = 40;

// The certified sign of one condition (0–3 cofactors, 4–9 pairs) at a static configuration of
// exact parameters, at rising precision (`undecided` when not settled at the highest).
Sign certified_sign(const ProblemGeometry& geometry, const std::array<Rational, 4>& s, int condition,
                    const ExactOptions& options) {
  std::array<FingerTravel, 4> standing;
  Stage still;
  for (int i = 0; i < 4; ++i) {
    standing[i] = FingerTravel::standing(FingerParameter::make(s[i], "s"));
    still.fingers[i] = {&standing[i], StageFinger::Role::at_start};
  }
  StageEvaluator eval(geometry, still);
  const Rational zero(0);
  Sign sign = Sign::undecided;
  options.escalate([&](slong prec) {
    const Enclosures e = eval.evaluate(zero, zero, prec, 1u << condition);
    sign = (condition < 4 ? e.cofactor[condition] : e.distance[condition - 4]).sign();
    return sign != Sign::undecided;
  });
  return sign;
}

// docs/model.md §8's contract for a degenerate answer at the configuration `s`: a configuration where
// `condition` is exactly zero lies within 2^-40 in some finger's parameter. Proved by the
// intermediate value theorem: the condition is continuous in each parameter (docs/model.md §2: the
// wrench with unit normals and the centres are continuous along the boundary), so certified
// opposite signs at s_i − 2^-40 and s_i + 2^-40 enclose a zero.
void prove_nearby_zero(const ProblemGeometry& geometry, const std::array<Rational, 4>& s, int condition,
                       const ExactOptions& options, Degeneracy& d) {
  if (condition < 0 || condition > 9) return;
  const Rational step(mpq_class(1, mpz_class(1) << kNearbyBits));
  auto wrap = [](Rational q) {
    if (q < 0) q += 1;
    if (q >= 1) q -= 1;
    return q;
  };
  for (int i = 0; i < 4; ++i) {
    std::array<Rational, 4> below = s, above = s;
    below[i] = wrap(s[i] - step);
    above[i] = wrap(s[i] + step);
    const Sign lo = certified_sign(geometry, below, condition, options);
    const Sign hi = certified_sign(geometry, above, condition, options);
    if ((lo == Sign::positive && hi == Sign::negative) || (lo == Sign::negative && hi == Sign::positive) ||
        lo == Sign::zero || hi == Sign::zero) {
      d.nearby_finger = i;
      d.nearby_bits = kNearbyBits;
      return;
    }
  }
}

// The four exact parameters of a stage at t.
std::array<Rational, 4> parameters_at(const Stage& stage, const Rational& t) {
  std::array<Rational, 4> s;
  for (int i = 0; i < 4; ++i) {
    const StageFinger& f = stage.fingers[i];
    s[i] = f.moves() ? Rational(f.travel->start.parameter().exact + t * f.travel->delta) : f.start().parameter().exact;
    if (s[i] < 0) s[i] += 1;
    if (s[i] >= 1) s[i] -= 1;
  }
  return s;
}

// The index (0–9) of the condition a degeneracy names.
int condition_index(const Degeneracy& d) {
  for (int c = 0; c < 10; ++c)
    if (condition_name(c) == d.condition) return c;
  return -1;
}

// Settles a static state from its enclosures at rising precision, until both conditions are
// known or the highest precision.
GraspAnswer settle_grasp(const std::function<Enclosures(slong)>& at, const ExactOptions& options) {
  GraspAnswer a;
  options.escalate([&](slong prec) {
    const Enclosures e = at(prec);
    bool settled = false;
    int open = -1;
    a = grasp_answer(signs_of(e), settled, open);
    if (!settled && prec < options.max_precision) return false;
    if (a.verdict == Verdict::degenerate) a.degeneracy = degeneracy_of(e, open, Rational(0), Rational(0), prec);
    return true;
  });
  return a;
}

// One exact contact enclosed at `prec`: the contact point is rational; the unit normal and the
// centre involve |e_i| or |d|.
Finger exact_finger(const Problem& problem, const CertifiedBoundary& b, const FingerPosition& c, slong prec) {
  const RationalPoint q = exact_contact_point(problem.polygon, c);
  Finger f;
  f.state.contact = {Ball::of(q.x - b.origin().x, prec), Ball::of(q.y - b.origin().y, prec)};
  BallPoint outward;
  if (c.kind() == FingerPosition::Kind::edge) {
    outward = b.features()[2 * c.index()].outward;
    f.segment = static_cast<int>(c.index());
  } else {
    const Ball dx = Ball::of(c.dx(), prec), dy = Ball::of(c.dy(), prec);
    const Ball length = sqrt(add(mul(dx, dx, prec), mul(dy, dy, prec), prec), prec);
    outward = {div(dx, length, prec), div(dy, length, prec)};
  }
  f.state.normal = {neg(outward.x), neg(outward.y)};
  f.state.centre = {add(f.state.contact.x, mul(b.radius(), outward.x, prec), prec),
                    add(f.state.contact.y, mul(b.radius(), outward.y, prec), prec)};
  f.wrench = wrench_of(f.state, prec);
  return f;
}


}  // namespace

GraspAnswer ExactChecker::check_grasp(const Grasp& grasp) const {
  if (!all_parameters(grasp)) return check_contact_grasp(grasp);
  const ProblemGeometry* shared = &geometry();
  // The filter first (most grasps are settled in double intervals), balls for the rest.
  IntervalBoundary::Instant filtered;
  if (shared->fast().grasp(parameter_values(grasp), filtered)) {
    bool settled = false;
    int open = -1;
    GraspAnswer a = grasp_answer(signs_of(filtered.value), settled, open);
    if (settled) return a;
  }
  Stage still;
  std::array<FingerTravel, 4> standing;
  for (int i = 0; i < 4; ++i) {
    standing[i] = FingerTravel::standing(grasp[i]);
    still.fingers[i] = {&standing[i], StageFinger::Role::at_start};
  }
  StageEvaluator eval(*shared, still);
  const Rational zero(0);
  GraspAnswer a = settle_grasp([&](slong prec) { return eval.evaluate(zero, zero, prec); }, options_);
  if (a.degeneracy)
    prove_nearby_zero(*shared,
                      {grasp[0].parameter().exact, grasp[1].parameter().exact, grasp[2].parameter().exact,
                       grasp[3].parameter().exact},
                      condition_index(*a.degeneracy), options_, *a.degeneracy);
  return a;
}

GraspAnswer ExactChecker::check_contact_grasp(const Grasp& given) const {
  const Problem& problem = this->problem();
  const ProblemGeometry* shared = &geometry();
  Grasp contacts;
  for (int i = 0; i < 4; ++i) contacts[i] = canonical_contact(problem.polygon, given[i]);
  const bool all_exact = all_contacts(contacts);
  // With every contact exact, wrenches with unnormalised normals are rational (docs/model.md §3), so the
  // cofactors are exact rationals; so is the distance of two fingers on one edge,
  // (λ_i − λ_j)²|e|² − 4r². The remaining distances involve square roots: enclosed below.
  std::array<std::optional<Rational>, 4> exact_cofactor;
  std::array<std::optional<Rational>, 6> exact_distance;
  std::array<Sign, 4> filtered_sign{Sign::undecided, Sign::undecided, Sign::undecided, Sign::undecided};
  if (all_exact) {
    std::array<RationalPoint, 4> c, n;
    for (int i = 0; i < 4; ++i) {
      c[i] = exact_contact_point(problem.polygon, contacts[i]);
      n[i] = exact_inward_normal(problem.polygon, contacts[i]);
    }
    // The filter: the same wrenches in double intervals (CGAL's to_interval of each rational,
    // rounding upward); a cofactor whose interval excludes zero has a certified sign, and only
    // the others are computed in rationals (GMP).
    {
      CGAL::Protect_FPU_rounding<true> upward;
      auto iv = [](const Rational& q) { return Interval(CGAL::to_interval(q)); };
      std::array<WrenchT<Interval>, 4> wi;
      for (int i = 0; i < 4; ++i) wi[i] = make_wrench(iv(c[i].x), iv(c[i].y), iv(n[i].x), iv(n[i].y));
      for (int k = 0; k < 4; ++k) {
        const Interval v = cofactor(wi, k);
        filtered_sign[k] = strict_sign(v);
      }
    }
    std::array<WrenchT<Rational>, 4> w;
    for (int i = 0; i < 4; ++i) w[i] = make_wrench(c[i].x, c[i].y, n[i].x, n[i].y);
    for (int k = 0; k < 4; ++k)
      if (filtered_sign[k] == Sign::undecided) exact_cofactor[k] = cofactor(w, k);
    const Rational four_r2 = 4 * problem.squared_radius();
    for (int q = 0; q < 6; ++q) {
      const FingerPosition& a = contacts[kFingerPairs[q][0]];
      const FingerPosition& b = contacts[kFingerPairs[q][1]];
      if (a.kind() == FingerPosition::Kind::edge && b.kind() == FingerPosition::Kind::edge && a.index() == b.index()) {
        const auto& v0 = problem.polygon.exact_vertex(a.index());
        const auto& v1 = problem.polygon.exact_vertex((a.index() + 1) % problem.polygon.size());
        const Rational ex = v1.x - v0.x, ey = v1.y - v0.y, dl = a.lambda() - b.lambda();
        exact_distance[q] = dl * dl * (ex * ex + ey * ey) - four_r2;
      }
    }
  }
  GraspAnswer answer = settle_grasp(
      [&](slong prec) {
        const CertifiedBoundary& b = shared->boundary(prec);
        std::array<Finger, 4> f;
        for (int i = 0; i < 4; ++i) {
          if (contacts[i].is_contact()) {
            f[i] = exact_finger(problem, b, contacts[i], prec);
          } else {
            const Rational& s = contacts[i].parameter().exact;
            f[i].state = b.enclose(s, s, &f[i].segment);
            f[i].wrench = wrench_of(f[i].state, prec);
          }
        }
        Enclosures e = conditions_of({&f[0], &f[1], &f[2], &f[3]}, *shared, b.radius(), prec, 0x3ffu);
        for (int k = 0; k < 4; ++k)
          if (exact_cofactor[k])
            e.cofactor[k] = Ball::of(*exact_cofactor[k], prec);
          else if (filtered_sign[k] != Sign::undecided)
            e.cofactor[k] = Ball(static_cast<int>(filtered_sign[k]));  // a grasp's answer reports only the sign
        for (int q = 0; q < 6; ++q)
          if (exact_distance[q]) e.distance[q] = Ball::of(*exact_distance[q], prec);
        return e;
      },
      options_);
  if (answer.verdict != Verdict::degenerate || !all_exact) return answer;
  // Every contact exact, yet undecided: a separation the balls cannot see past (exactly 2r, with
  // square roots in the centres). Every sign is decided exactly instead: the cofactors are
  // rational, the separations algebraic.
  const std::array<Rational, 4> mu = exact_cofactors(problem, contacts);
  Signs s;
  for (int k = 0; k < 4; ++k) s[k] = static_cast<Sign>(sgn(mu[k]));
  for (int q = 0; q < 6; ++q) {
    const int i = kFingerPairs[q][0], j = kFingerPairs[q][1];
    s[4 + q] = exact_distance[q] ? static_cast<Sign>(sgn(*exact_distance[q]))
                                 : static_cast<Sign>(separation_sign(contact_centre(problem, contacts[i]),
                                                                     contact_centre(problem, contacts[j]),
                                                                     problem.squared_radius()));
  }
  bool settled = false;
  int open = -1;
  return grasp_answer(s, settled, open);
}

RegraspAnswer ExactChecker::check_stage_validity(const Stage& stage) const { return check_stage(stage, nullptr, true); }

RegraspAnswer ExactChecker::check_parallel(const RegraspMotion& motion) const {
  return check_stage(parallel_stage(motion), nullptr, true);
}

RegraspAnswer ExactChecker::check_sequential(const RegraspMotion& motion, const Order& order) const {
  const MotionEnds ends(geometry().fast(), motion);
  return decide_order(motion, order, [&](const Stage& s) { return check_stage(s, &ends, true); });
}

SequentialAnswer ExactChecker::check_all_orders(const RegraspMotion& motion) const {
  const MotionEnds ends(geometry().fast(), motion);
  return decide_all_orders(motion, [&](const Stage& s) { return check_stage(s, &ends, true); });
}

Verdict ExactChecker::parallel_verdict(const RegraspMotion& motion, PreparedEnds prepared) const {
  const MotionEnds ends(geometry().fast(), motion, prepared);
  return check_stage(parallel_stage(motion), &ends, false).verdict;
}

OrderVerdicts ExactChecker::all_orders_verdicts(const RegraspMotion& motion, PreparedEnds prepared) const {
  const MotionEnds ends(geometry().fast(), motion, prepared);
  SequentialAnswer a = decide_all_orders(motion, [&](const Stage& s) { return check_stage(s, &ends, false); });
  return OrderVerdicts{a.verdict, std::move(a.valid_orders)};
}

std::unique_ptr<const PreparedGrasp> ExactChecker::prepare(const Grasp& grasp) const {
  if (!all_parameters(grasp)) return nullptr;  // exact contacts: decided apart (contact_regrasp.cpp)
  return std::make_unique<const ExactPreparedGrasp>(geometry().fast(), grasp);
}

namespace {

// The search of one stage between parameters (docs/model.md §8, proofs/certified_subdivision.md):
// its ends settled first, then the pieces between junction crossings decided by their rules, then
// what stays open subdivided, with the double-interval filter first and balls where it does not
// suffice. A witness is a certified instant of failure; a sign change of a cofactor proves a loss
// by continuity; a range that cannot be settled makes the stage `degenerate`.
class StageSearch {
 public:
  // How the search goes. `witnesses_in_order`: with proofs, the spans in order, so that the
  // witness found first stays the same, and the probe of a few dyadic instants only before
  // giving up. `failures_first`: for verdicts alone, every span's far end first, coarse to fine
  // (an invalid stage most often fails at one of them), the probe before subdividing, and a sign
  // change decides at once; no witness or certificate is made.
  enum class Order { witnesses_in_order, failures_first };

  StageSearch(const ProblemGeometry& geometry, const ExactOptions& options, const Stage& stage, const MotionEnds* ends,
              Order order)
      : geometry_(geometry), options_(options), stage_(stage), ends_(ends), order_(order), eval_(geometry, stage),
        fast_(geometry.fast()), highest_(options.start_precision) {}

  RegraspAnswer run();

 private:
  // A stretch of t to settle. Range ends are doubles (exact dyadic rationals), so the filter
  // sees them exactly.
  struct Range {
    double t0, t1;
    int depth;
    unsigned open;  // bits 0–3 cofactors, 4–9 pairs still to certify on this range
    bool junction;  // around a junction crossing: no piece rule applies
  };

  bool proofs() const { return order_ == Order::witnesses_in_order; }
  // The instant at t (an exact double): the motion's shared state at a stage end where there is
  // one (no copy), else made in `buffer`; null when it could not be enclosed.
  const IntervalBoundary::Instant* instant_at(double t, IntervalBoundary::Instant& buffer) const;
  // A state settled by the double-interval filter when it can (precision 53), else by balls at
  // rising precision. Instants are exact doubles; a rational is made only for the balls.
  SettledPoint settle_point(double t) const;
  // An invalid answer, with its witness when proofs are wanted.
  RegraspAnswer invalid(const Witness& w) const { return proofs() ? RegraspAnswer::invalid(w) : invalid_verdict(); }
  RegraspAnswer invalid_at(double t, const SettledPoint& p) const {
    return proofs() ? RegraspAnswer::invalid(make_witness(Rational(t), p)) : invalid_verdict();
  }
  // An end that fails or cannot be settled decides the stage.
  RegraspAnswer end_answer(double t, const SettledPoint& p) const;
  // A loss proved by continuity: a cofactor certified of one sign at t = 0 and of the other at
  // a later instant (docs/model.md §8). Kept for when no instant of failure is found; made only
  // when found (most stages have none).
  void record_sign_change(int k, double t, EnclosureText enclosure, long precision);
  // For verdicts alone a sign change decides at once: it proves the loss as an instant does
  // (proofs/certified_subdivision.md), and the answer with proofs is then invalid too.
  bool decided_by_sign_change() const { return !proofs() && sign_change_; }
  // A few dyadic instants, coarse to fine, where the filter may show a certain failure at once.
  std::optional<RegraspAnswer> probe() const;
  // Pieces (docs/model.md §8): the stage cut where a moving finger passes a junction, the
  // short spans around the junctions apart.
  Few<Range> spans() const;
  // The filter on one range, given the instants at its ends; the open conditions it settles
  // are cleared. `opposite`: some cofactor certainly has the sign opposite to the stage's.
  // `candidate`: an instant where a distance probably fails.
  bool filter_range(Range& r, const IntervalBoundary::Instant* a, const IntervalBoundary::Instant* b, bool& opposite,
                    double& candidate);
  // A candidate instant becomes a witness only when certified (the answer in `failure_`).
  bool try_witness(double t);
  // The spans' far ends, coarse to fine, for verdicts alone (`far_end[k]` the instant at span
  // k's far end): a failure there decides the stage.
  std::optional<RegraspAnswer> far_ends_first(const Few<Range>& spans, Few<IntervalBoundary::Instant>& buffers,
                                              Few<const IntervalBoundary::Instant*>& far_end);
  // Each span by the filter and its piece rule: settled spans into ranges_, the others into
  // `residual`.
  std::optional<RegraspAnswer> pieces(Few<Range>& spans, Few<Range>& residual);
  // The end-based rules of the filter's pieces, with ball enclosures of the two ends at rising
  // precision from `prec`: a cofactor affine in t, or one sinusoid over less than π, keeps on the
  // piece the strict sign its ends share (proofs/affine_cofactors.md, proofs/arc_sinusoid.md).
  // This settles a cofactor constant or nearly zero at an end, which no range enclosure can.
  void settle_by_ends(Range& r, slong prec, const IntervalBoundary::Instant* a, const IntervalBoundary::Instant* b,
                      bool opposite);
  // Depth-first, left halves first, what the pieces left open.
  std::optional<RegraspAnswer> subdivide(const Few<Range>& residual);
  // The answer once the search is over: a sign change's loss, a probe's failure, `degenerate`
  // for a range left open, else valid with the ranges certified.
  RegraspAnswer conclusion();

  const ProblemGeometry& geometry_;
  const ExactOptions& options_;
  const Stage& stage_;
  const MotionEnds* ends_;
  const Order order_;
  // Its cache of the standing fingers' balls fills as points are settled.
  mutable StageEvaluator eval_;
  const IntervalBoundary& fast_;
  // The filter's standing fingers' states: those of t = 0.
  const IntervalBoundary::Instant* standing_ = nullptr;
  IntervalBoundary::Instant origin_buffer_, left_, right_;
  const IntervalBoundary::Instant* origin_ = nullptr;
  SettledPoint start_;
  int sign_ = 0;  // the cofactors' sign at t = 0
  slong highest_;
  std::unique_ptr<Witness> sign_change_;
  std::unique_ptr<RegraspAnswer> failure_;
  Few<std::array<double, 2>> ranges_;    // certified
  std::unique_ptr<Degeneracy> unsettled_;  // the first range left open (rare)
  bool flipped_ = false;                   // a range where a cofactor certainly changed sign
};

const IntervalBoundary::Instant* StageSearch::instant_at(double t, IntervalBoundary::Instant& buffer) const {
  if (ends_ && (t == 0 || t == 1))
    if (const IntervalBoundary::Instant* shared_end = ends_->instant(stage_, t == 1)) return shared_end;
  return fast_.instant(stage_, t, t, buffer, standing_) ? &buffer : nullptr;
}

SettledPoint StageSearch::settle_point(double t) const {
  SettledPoint p;
  IntervalBoundary::Instant buffer;
  const IntervalBoundary::Instant* filtered = t == 0 ? origin_ : instant_at(t, buffer);
  if (filtered) {
    p.judgement = judge(signs_of(filtered->value));
    if (p.judgement.failed || p.judgement.settled) {
      p.precision = kFilterPrecision;
      p.by_filter = true;
      p.filtered = filtered->value;
      return p;
    }
  }
  const Rational exact(t);
  options_.escalate([&](slong prec) {
    p.balls = std::make_unique<Enclosures>(eval_.evaluate(exact, exact, prec));
    p.judgement = judge_point(*p.balls);
    p.precision = prec;
    return p.judgement.failed || p.judgement.settled;
  });
  return p;
}

RegraspAnswer StageSearch::end_answer(double t, const SettledPoint& p) const {
  if (p.judgement.failed) return invalid_at(t, p);
  const Enclosures& e = *p.balls;  // a point the filter did not settle has its balls
  RegraspAnswer answer;
  answer.verdict = Verdict::degenerate;
  int open = 0;
  // The first cofactor not certified positive or negative.
  auto certain = [](Sign c) { return c == Sign::positive || c == Sign::negative; };
  while (open < 4 && certain(e.cofactor[open].sign())) ++open;
  if (open == 4)
    for (int q = 0; q < 6; ++q)
      if (!e.distance[q].positive()) {
        open = 4 + q;
        break;
      }
  const Rational exact(t);
  answer.degeneracy = degeneracy_of(e, open, exact, exact, p.precision);
  prove_nearby_zero(geometry_, parameters_at(stage_, exact), open, options_, *answer.degeneracy);
  return answer;
}

// The text of a settled point's cofactor k: the filter's interval or the ball.
EnclosureText cofactor_text(const SettledPoint& p, int k) {
  return p.by_filter ? EnclosureText(p.filtered[k].inf(), p.filtered[k].sup(), interval_text)
                     : EnclosureText(p.balls->cofactor[k].text());
}

void StageSearch::record_sign_change(int k, double t, EnclosureText enclosure, long precision) {
  if (sign_change_) return;
  sign_change_ = std::make_unique<Witness>();
  Witness& w = *sign_change_;
  w.t = t;
  w.t_exact = exact_text(Rational(t));
  w.reason = FailureReason::form_closure;
  w.cofactor = k;
  w.enclosure = std::move(enclosure);
  w.precision = precision;
  w.sign_change = SignChange{"0", sign_, cofactor_text(start_, k), static_cast<long>(start_.precision)};
}

std::optional<RegraspAnswer> StageSearch::probe() const {
  IntervalBoundary::Instant at;
  for (int depth = 1; depth <= kProbeDepth; ++depth)
    for (int k = 1; k < (1 << depth); k += 2) {
      const double t = std::ldexp(k, -depth);
      const IntervalBoundary::Instant* known = instant_at(t, at);
      if (!known || !filter_fails(known->value)) continue;
      SettledPoint p;
      p.judgement = judge(signs_of(known->value));
      p.precision = kFilterPrecision;
      p.by_filter = true;
      p.filtered = known->value;
      if (!p.judgement.failed) p = settle_point(t);
      if (p.judgement.failed) return invalid_at(t, p);
    }
  return std::nullopt;
}

Few<StageSearch::Range> StageSearch::spans() const {
  Few<Range> out;
  double at = 0;
  const IntervalBoundary::Brackets* shared_brackets = ends_ ? ends_->brackets(stage_) : nullptr;
  const IntervalBoundary::Brackets brackets = shared_brackets ? IntervalBoundary::Brackets() : fast_.junction_brackets(stage_);
  for (const auto& b : shared_brackets ? *shared_brackets : brackets) {
    if (b[0] > at) out.push_back({at, b[0], 0, 0x3ffu, false});
    if (b[1] > std::max(at, b[0])) out.push_back({std::max(at, b[0]), b[1], 0, 0x3ffu, true});
    at = std::max(at, b[1]);
  }
  if (at < 1) out.push_back({at, 1.0, 0, 0x3ffu, false});
  return out;
}

bool StageSearch::filter_range(Range& r, const IntervalBoundary::Instant* a, const IntervalBoundary::Instant* b,
                               bool& opposite, double& candidate) {
  FilteredSigns fs;
  candidate = std::nan("");
  bool known = !r.junction && a && b &&
               fast_.piece_signs(stage_, *a, *b, r.t0, r.t1, r.open, fs, candidate) != IntervalBoundary::PieceRule::none;
  if (!known) known = fast_.signs(stage_, r.t0, r.t1, r.open, fs, standing_);
  if (!known) return false;
  for (int k = 0; k < 4; ++k)
    if ((r.open & (1u << k)) && static_cast<int>(fs.sign[k]) == -sign_) {
      opposite = true;
      // The sign holds on all of [t0, t1], so at t0; the range's enclosure holds there too.
      record_sign_change(k, r.t0, EnclosureText(fs.value[k].inf(), fs.value[k].sup(), interval_text), kFilterPrecision);
    }
  r.open = still_open(fs, r.open, sign_);
  return true;
}

bool StageSearch::try_witness(double t) {
  const SettledPoint p = settle_point(t);
  highest_ = std::max(highest_, p.precision);
  if (p.judgement.failed) failure_ = std::make_unique<RegraspAnswer>(invalid_at(t, p));
  return p.judgement.failed;
}

std::optional<RegraspAnswer> StageSearch::far_ends_first(const Few<Range>& spans, Few<IntervalBoundary::Instant>& buffers,
                                                         Few<const IntervalBoundary::Instant*>& far_end) {
  // The middle span's first, then the middles of the halves, as the sampled backend visits its
  // samples, so that a failure inside a stage of many pieces is met early.
  Few<std::array<std::size_t, 2>> halves{{0, spans.size()}};
  for (std::size_t next = 0; next < halves.size(); ++next) {
    const auto [lo, hi] = halves[next];
    if (lo >= hi) continue;
    const std::size_t k = lo + (hi - lo) / 2;
    halves.push_back({lo, k});
    halves.push_back({k + 1, hi});
    const Range& span = spans[k];
    far_end[k] = instant_at(span.t1, buffers[k]);
    if (!far_end[k] || span.t1 == 1 || !filter_fails(far_end[k]->value)) continue;
    // The filter's own verdict at the instant when it settles it (no witness to report).
    if (judge(signs_of(far_end[k]->value)).failed) return invalid_verdict();
    if (try_witness(span.t1)) return *failure_;
  }
  return std::nullopt;
}

std::optional<RegraspAnswer> StageSearch::pieces(Few<Range>& spans, Few<Range>& residual) {
  // The instants at the current span's ends: the previous span's far end, or t = 0.
  const IntervalBoundary::Instant* left_end = origin_;
  const IntervalBoundary::Instant* right_end = nullptr;
  Few<IntervalBoundary::Instant> far_end_buffer(proofs() ? 0 : spans.size(), boost::container::default_init);
  Few<const IntervalBoundary::Instant*> far_end(proofs() ? 0 : spans.size(), nullptr);
  if (!proofs())
    if (auto failed = far_ends_first(spans, far_end_buffer, far_end)) return failed;
  for (std::size_t k = 0; k < spans.size(); ++k) {
    Range& span = spans[k];
    if (proofs()) {
      // Alternate between the two buffers: the far end of this span is the near end of the next.
      IntervalBoundary::Instant& out = left_end == &right_ ? left_ : right_;
      right_end = instant_at(span.t1, out);
      if (right_end && span.t1 < 1 && filter_fails(right_end->value) && try_witness(span.t1)) return *failure_;
    } else {
      right_end = far_end[k];
    }
    bool opposite = false;
    double candidate;
    filter_range(span, left_end, right_end, opposite, candidate);
    if (decided_by_sign_change()) return invalid_verdict();
    if (!std::isnan(candidate) && try_witness(candidate)) return *failure_;
    if (span.open == 0)
      ranges_.push_back({span.t0, span.t1});
    else
      residual.push_back(span);
    left_end = right_end;
  }
  return std::nullopt;
}

void StageSearch::settle_by_ends(Range& r, slong prec, const IntervalBoundary::Instant* a,
                                 const IntervalBoundary::Instant* b, bool opposite) {
  const unsigned open_cofactors = r.open & 0xfu;
  if (open_cofactors == 0 || opposite || r.junction || !a || !b) return;
  const auto rule = fast_.piece_rule(stage_, *a, *b);
  if (rule != IntervalBoundary::PieceRule::affine && rule != IntervalBoundary::PieceRule::sinusoid) return;
  const Rational t0(r.t0), t1(r.t1);
  std::array<Enclosures, 2> end;
  std::array<unsigned, 2> settled{0, 0};
  unsigned flips = 0;
  options_.escalate_from(prec, [&](slong p) {
    for (int side = 0; side < 2; ++side) {
      const Rational& t = side == 0 ? t0 : t1;
      end[side] = eval_.evaluate(t, t, p, open_cofactors & ~settled[side]);
      for (int k = 0; k < 4; ++k)
        if ((open_cofactors & ~settled[side] & (1u << k)) && end[side].cofactor[k].sign() != Sign::undecided &&
            end[side].cofactor[k].sign() != Sign::zero) {
          settled[side] |= 1u << k;
          // The opposite sign at an end proves a loss; the search goes on for an instant.
          if (static_cast<int>(end[side].cofactor[k].sign()) == -sign_) {
            flips |= 1u << k;
            record_sign_change(k, side == 0 ? r.t0 : r.t1, end[side].cofactor[k].text(), static_cast<long>(p));
          }
        }
    }
    highest_ = std::max(highest_, p);
    return (settled[0] & settled[1]) == open_cofactors;
  });
  r.open &= ~(settled[0] & settled[1] & ~flips);
}

std::optional<RegraspAnswer> StageSearch::subdivide(const Few<Range>& residual) {
  // A range that cannot be settled at the depth limit is recorded and skipped: a witness
  // elsewhere still makes the answer `invalid`. A range where some cofactor is certified to have
  // the sign opposite to t = 0 is not searched further: the motion is certainly not valid there
  // (a sign change means a zero in between), and the witness is to be found where the signs
  // disagree.
  Few<Range> todo(residual.rbegin(), residual.rend());
  std::int64_t evaluations = 0;
  while (!todo.empty()) {
    if (decided_by_sign_change()) return invalid_verdict();
    Range r = todo.back();
    todo.pop_back();
    // Precision grows with depth: narrow ranges need more bits to see their width.
    const slong prec = std::min<slong>(options_.max_precision, options_.start_precision << (r.depth / 24));
    highest_ = std::max(highest_, prec);
    ++evaluations;
    bool opposite = false;
    double candidate;
    const IntervalBoundary::Instant* a = instant_at(r.t0, left_);
    const IntervalBoundary::Instant* b = instant_at(r.t1, right_);
    const bool filtered = filter_range(r, a, b, opposite, candidate);
    if (!std::isnan(candidate) && try_witness(candidate)) return *failure_;
    // Balls only for what the filter leaves open once the range is narrow: on wide ranges the
    // enclosures' width comes from the range, not from the precision.
    Enclosures e;
    bool balls = false;
    const Rational t0(r.t0), t1(r.t1);
    if (r.open != 0 && !opposite && (!filtered || r.depth >= kBallDepth)) {
      e = eval_.evaluate(t0, t1, prec, r.open);
      balls = true;
      for (int k = 0; k < 4; ++k) {
        const int certified = static_cast<int>(e.cofactor[k].sign());  // ±1 only when certified so
        if ((r.open & (1u << k)) && certified == sign_) r.open &= ~(1u << k);
        if (certified == -sign_) {
          opposite = true;
          record_sign_change(k, r.t0, e.cofactor[k].text(), static_cast<long>(prec));
        }
      }
      for (int q = 0; q < 6; ++q)
        if ((r.open & (1u << (4 + q))) && e.distance[q].positive()) r.open &= ~(1u << (4 + q));
    }
    settle_by_ends(r, prec, a, b, opposite);
    if (r.open == 0) {
      ranges_.push_back({r.t0, r.t1});
      continue;
    }
    // The split point: a double strictly inside, near the middle.
    const double mid = r.t0 + (r.t1 - r.t0) / 2;
    const bool splittable = r.t0 < mid && mid < r.t1;
    if (splittable && try_witness(mid)) return *failure_;
    if (opposite) {
      flipped_ = true;
      continue;
    }
    if (!splittable || r.depth >= options_.max_depth || evaluations >= options_.max_evaluations) {
      if (!unsettled_) {
        int open = 0;
        while (!(r.open & (1u << open))) ++open;
        if (!balls) e = eval_.evaluate(t0, t1, prec, r.open);
        unsettled_ = std::make_unique<Degeneracy>(degeneracy_of(e, open, t0, t1, prec));
        prove_nearby_zero(geometry_, parameters_at(stage_, (t0 + t1) / 2), open, options_, *unsettled_);
      }
      if (evaluations >= options_.max_evaluations) break;
      continue;
    }
    todo.push_back({mid, r.t1, r.depth + 1, r.open, r.junction});
    todo.push_back({r.t0, mid, r.depth + 1, r.open, r.junction});
  }
  return std::nullopt;
}

RegraspAnswer StageSearch::conclusion() {
  // No instant of failure found: a sign change proves the loss all the same; else a few
  // instants the search did not visit may show one.
  if (sign_change_) return invalid(*sign_change_);
  if (proofs() && (unsettled_ || flipped_))
    if (auto failed = probe()) return *failed;
  RegraspAnswer answer;
  if (unsettled_ || flipped_) {
    answer.verdict = Verdict::degenerate;
    answer.degeneracy = unsettled_ ? *unsettled_
                                   : Degeneracy{0, "0", "1", "all four cofactors change sign at one instant",
                                                static_cast<long>(highest_), "", std::nullopt};
    return answer;
  }
  std::sort(ranges_.begin(), ranges_.end(), [](const auto& x, const auto& y) { return x[0] < y[0]; });
  CertifiedStage certified{0, sign_, {}, static_cast<long>(highest_)};
  certified.ranges.assign(ranges_.begin(), ranges_.end());
  answer.verdict = Verdict::valid;
  if (proofs()) answer.certificate = Certificate{{std::move(certified)}, std::nullopt};
  return answer;
}

RegraspAnswer StageSearch::run() {
  // The filter's instants: at the stage's ends from the motion's shared states where there are
  // any, else with the standing fingers' states of t = 0.
  origin_ = instant_at(0.0, origin_buffer_);
  standing_ = origin_;
  // Both ends first: a motion cannot be valid if its ends are not.
  start_ = settle_point(0.0);
  highest_ = std::max(highest_, start_.precision);
  if (start_.judgement.failed || !start_.judgement.settled) return end_answer(0.0, start_);
  sign_ = start_.judgement.sign;
  {
    const SettledPoint finish = settle_point(1.0);
    highest_ = std::max(highest_, finish.precision);
    if (finish.judgement.failed || !finish.judgement.settled) return end_answer(1.0, finish);
    // The ends may be in form closure with opposite signs: then every cofactor crosses zero in
    // between (a sign change), and the search looks for an instant where two disagree.
    if (finish.judgement.sign != sign_) record_sign_change(0, 1.0, cofactor_text(finish, 0), static_cast<long>(finish.precision));
  }
  if (decided_by_sign_change()) return invalid_verdict();
  // Pieces (docs/model.md §8): each decided from its two ends where a lemma covers it (affine
  // cofactors on segments, one arc sinusoid), else by derivative bounds; the short spans around
  // the junctions by enclosures over the whole span. What stays open is subdivided.
  Few<Range> all = spans(), residual;
  if (auto failed = pieces(all, residual)) return *failed;
  // For verdicts alone, a few dyadic instants before subdividing (most invalid stages show a
  // failure at an end, a piece's end or a sign change on the way); with proofs only before
  // giving up, so that the witnesses the search finds stay the same.
  if (!proofs() && !residual.empty())
    if (auto failed = probe()) return *failed;
  if (auto failed = subdivide(residual)) return *failed;
  return conclusion();
}

}  // namespace

RegraspAnswer ExactChecker::check_stage(const Stage& stage, const MotionEnds* ends, bool proofs) const {
  if (stage.between_contacts()) return check_contact_stage(stage);
  // For verdicts alone, the motion's shared end states decide a stage that fails at an end, or
  // whose ends the filter settles with opposite signs (a sign change), at once: as the ends'
  // settlement would, with each state judged once for all the stages it bounds.
  if (ends && !proofs) {
    const PointJudgement* const a = ends->judgement(stage, false);
    if (a && (a->failed || a->settled)) {
      const PointJudgement* const b = a->failed ? nullptr : ends->judgement(stage, true);
      if (a->failed || (b && (b->failed || (b->settled && b->sign != a->sign)))) return invalid_verdict();
    }
  }
  return StageSearch(geometry(), options_, stage, ends,
                     proofs ? StageSearch::Order::witnesses_in_order : StageSearch::Order::failures_first)
      .run();
}

}  // namespace regrasp::exact
