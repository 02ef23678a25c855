#include "stage_search.hpp"

#include <algorithm>
#include <cmath>
#include "regrasp/model/interruption.hpp"

namespace regrasp::exact {
namespace {

// The conditions in `open` that the filter's signs leave unsettled: a cofactor is settled by
// the stage's sign, a distance by a positive sign.
ConditionSet still_open(const FilteredSigns& fs, ConditionSet open, int sign) {
  for (int k = 0; k < 4; ++k)
    if (static_cast<int>(fs.sign[k]) == sign) open.erase(cofactor_condition(k));
  for (int q = 0; q < 6; ++q)
    if (fs.sign[4 + q] == Sign::positive) open.erase(pair_condition(q));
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

// Subdivision depth from which ranges the filter leaves open also get ball enclosures.
constexpr int kBallDepth = 4;
// The probe for a certain failure visits the 2^kProbeDepth − 1 dyadic instants of depth ≤ this.
constexpr int kProbeDepth = 3;

// The text of a settled point's cofactor k: the filter's interval or the ball.
EnclosureText cofactor_text(const SettledPoint& p, int k) {
  return p.by_filter ? EnclosureText(p.filtered[k].inf(), p.filtered[k].sup(), interval_text)
                     : EnclosureText(p.balls->cofactor[k].text());
}

}  // namespace

const IntervalBoundary::Instant* StageSearch::instant_at(double t, IntervalBoundary::Instant& buffer) const {
  if (ends_ && (t == 0 || t == 1))
    if (const IntervalBoundary::Instant* shared_end = ends_->instant(stage_, t == 1)) return shared_end;
  return fast_.instant(stage_, t, t, buffer, standing_) ? &buffer : nullptr;
}

SettledPoint StageSearch::settle_point(double t) const {
  SettledPoint p;
  IntervalBoundary::Instant buffer;
  const IntervalBoundary::Instant* filtered = t == begin_ ? origin_ : instant_at(t, buffer);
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
  answer.degeneracy = degeneracy_of(e, condition_at(open), exact, exact, p.precision);
  prove_nearby_zero(geometry_, parameters_at(stage_, exact), options_, *answer.degeneracy);
  return answer;
}

void StageSearch::record_sign_change(int k, double t, EnclosureText enclosure, long precision) {
  if (sign_change_) return;
  sign_change_ = std::make_unique<Witness>();
  Witness& w = *sign_change_;
  w.t = t;
  w.t_exact = Rational(t);
  w.reason = FailureReason::form_closure;
  w.cofactor = k;
  w.enclosure = std::move(enclosure);
  w.precision = precision;
  w.sign_change = SignChange{Rational(begin_), sign_, cofactor_text(start_, k), static_cast<long>(start_.precision)};
}

std::optional<RegraspAnswer> StageSearch::probe() const {
  IntervalBoundary::Instant at;
  for (int depth = 1; depth <= kProbeDepth; ++depth)
    for (int k = 1; k < (1 << depth); k += 2) {
      const double t = begin_ + std::ldexp(k, -depth) * (end_ - begin_);
      if (!(begin_ < t && t < end_)) continue;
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
  double at = begin_;
  const IntervalBoundary::Brackets* shared_brackets = ends_ ? ends_->brackets(stage_) : nullptr;
  const IntervalBoundary::Brackets brackets =
      shared_brackets ? IntervalBoundary::Brackets() : fast_.junction_brackets(stage_);
  for (const auto& b : shared_brackets ? *shared_brackets : brackets) {
    // Clipped to the searched range [begin, end] (all of [0, 1] but for a stage cut at notches).
    const double lo = std::max(b[0], begin_), hi = std::min(b[1], end_);
    if (lo >= end_) break;
    if (lo > at) out.push_back({at, lo, 0, ConditionSet::all(), false});
    if (hi > std::max(at, lo)) out.push_back({std::max(at, lo), hi, 0, ConditionSet::all(), true});
    at = std::max(at, hi);
  }
  if (at < end_) out.push_back({at, end_, 0, ConditionSet::all(), false});
  return out;
}

bool StageSearch::filter_range(Range& r, const IntervalBoundary::Instant* a, const IntervalBoundary::Instant* b,
                               bool& opposite, double& candidate) {
  FilteredSigns fs;
  candidate = std::nan("");
  bool known =
      !r.junction && a && b &&
      fast_.piece_signs(stage_, *a, *b, r.t0, r.t1, r.open, fs, candidate) != IntervalBoundary::PieceRule::none;
  // What the piece's rule leaves undecided the range's own enclosures may settle: a pair at a
  // constant distance (two fingers on one edge at one speed) has no vertex for the quadratic rule
  // to find, yet its distance is plainly above 2r on the whole range.
  ConditionSet left;
  for (int k = 0; k < kConditionCount; ++k)
    if (r.open.contains(condition_at(k)) && (!known || fs.sign[static_cast<std::size_t>(k)] == Sign::undecided))
      left.insert(condition_at(k));
  if (FilteredSigns over; !left.empty() && fast_.signs(stage_, r.t0, r.t1, left, over, standing_)) {
    for (int k = 0; k < kConditionCount; ++k)
      if (left.contains(condition_at(k))) {
        fs.sign[static_cast<std::size_t>(k)] = over.sign[static_cast<std::size_t>(k)];
        fs.value[static_cast<std::size_t>(k)] = over.value[static_cast<std::size_t>(k)];
      }
    known = true;
  }
  if (!known) return false;
  for (int k = 0; k < 4; ++k)
    if (r.open.contains(cofactor_condition(k)) && static_cast<int>(fs.sign[k]) == -sign_) {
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

std::optional<RegraspAnswer> StageSearch::far_ends_first(const Few<Range>& spans,
                                                         Few<IntervalBoundary::Instant>& buffers,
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
    if (!far_end[k] || span.t1 == end_ || !filter_fails(far_end[k]->value)) continue;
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
      if (right_end && span.t1 < end_ && filter_fails(right_end->value) && try_witness(span.t1)) return *failure_;
    } else {
      right_end = far_end[k];
    }
    bool opposite = false;
    double candidate;
    filter_range(span, left_end, right_end, opposite, candidate);
    if (decided_by_sign_change()) return invalid_verdict();
    if (!std::isnan(candidate) && try_witness(candidate)) return *failure_;
    if (span.open.empty())
      ranges_.push_back({span.t0, span.t1});
    else
      residual.push_back(span);
    left_end = right_end;
  }
  return std::nullopt;
}

void StageSearch::settle_by_ends(Range& r, slong prec, const IntervalBoundary::Instant* a,
                                 const IntervalBoundary::Instant* b, bool opposite) {
  const ConditionSet open_cofactors = r.open & ConditionSet::cofactors();
  if (open_cofactors.empty() || opposite || r.junction || !a || !b) return;
  const auto rule = fast_.piece_rule(stage_, *a, *b);
  if (rule != IntervalBoundary::PieceRule::affine && rule != IntervalBoundary::PieceRule::sinusoid) return;
  const Rational t0(r.t0), t1(r.t1);
  std::array<Enclosures, 2> end;
  std::array<ConditionSet, 2> settled{};
  ConditionSet flips;
  options_.escalate_from(prec, [&](slong p) {
    for (int side = 0; side < 2; ++side) {
      const Rational& t = side == 0 ? t0 : t1;
      end[side] = eval_.evaluate(t, t, p, open_cofactors - settled[side]);
      for (int k = 0; k < 4; ++k)
        if ((open_cofactors - settled[side]).contains(cofactor_condition(k)) &&
            end[side].cofactor[k].sign() != Sign::undecided && end[side].cofactor[k].sign() != Sign::zero) {
          settled[side].insert(cofactor_condition(k));
          // The opposite sign at an end proves a loss; the search goes on for an instant.
          if (static_cast<int>(end[side].cofactor[k].sign()) == -sign_) {
            flips.insert(cofactor_condition(k));
            record_sign_change(k, side == 0 ? r.t0 : r.t1, end[side].cofactor[k].text(), static_cast<long>(p));
          }
        }
    }
    highest_ = std::max(highest_, p);
    return (settled[0] & settled[1]) == open_cofactors;
  });
  r.open.erase((settled[0] & settled[1]) - flips);
}

std::optional<RegraspAnswer> StageSearch::subdivide(const Few<Range>& residual) {
  // A range that cannot be settled at the depth limit is recorded and skipped: a witness
  // elsewhere still makes the answer `invalid`. A range where some cofactor is certified to have
  // the sign opposite to t = 0 is not searched further: the motion is certainly not valid there
  // (a sign change means a zero in between), and the witness is to be found where the signs
  // disagree.
  Few<Range> todo(residual.rbegin(), residual.rend());
  std::int64_t evaluations = 0;
  long polled = 0;
  while (!todo.empty()) {
    poll_interrupt_every(polled);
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
    if (!r.open.empty() && !opposite && (!filtered || r.depth >= kBallDepth)) {
      e = eval_.evaluate(t0, t1, prec, r.open);
      balls = true;
      for (int k = 0; k < 4; ++k) {
        const int certified = static_cast<int>(e.cofactor[k].sign());  // ±1 only when certified so
        if (r.open.contains(cofactor_condition(k)) && certified == sign_) r.open.erase(cofactor_condition(k));
        if (certified == -sign_) {
          opposite = true;
          record_sign_change(k, r.t0, e.cofactor[k].text(), static_cast<long>(prec));
        }
      }
      for (int q = 0; q < 6; ++q)
        if (r.open.contains(pair_condition(q)) && e.distance[q].positive()) r.open.erase(pair_condition(q));
    }
    settle_by_ends(r, prec, a, b, opposite);
    if (r.open.empty()) {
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
        if (!balls) e = eval_.evaluate(t0, t1, prec, r.open);
        unsettled_ = std::make_unique<Degeneracy>(degeneracy_of(e, r.open.first(), t0, t1, prec));
        prove_nearby_zero(geometry_, parameters_at(stage_, (t0 + t1) / 2), options_, *unsettled_);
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
    if (unsettled_) {
      answer.degeneracy = *unsettled_;
    } else {
      answer.degeneracy =
          Degeneracy{0, Rational(begin_), Rational(end_), std::nullopt, static_cast<long>(highest_), "", std::nullopt};
      answer.degeneracy->all_cofactors_flip = true;
    }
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
  origin_ = instant_at(begin_, origin_buffer_);
  standing_ = origin_;
  // Both ends first: a motion cannot be valid if its ends are not.
  start_ = settle_point(begin_);
  highest_ = std::max(highest_, start_.precision);
  if (start_.judgement.failed || !start_.judgement.settled) return end_answer(begin_, start_);
  sign_ = start_.judgement.sign;
  {
    const SettledPoint finish = settle_point(end_);
    highest_ = std::max(highest_, finish.precision);
    if (finish.judgement.failed || !finish.judgement.settled) return end_answer(end_, finish);
    // The ends may be in form closure with opposite signs: then every cofactor crosses zero in
    // between (a sign change), and the search looks for an instant where two disagree.
    if (finish.judgement.sign != sign_)
      record_sign_change(0, end_, cofactor_text(finish, 0), static_cast<long>(finish.precision));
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

}  // namespace regrasp::exact
