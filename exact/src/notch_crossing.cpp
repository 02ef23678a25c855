#include "notch_crossing.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "certified_span.hpp"
#include "notch_state.hpp"
#include "regrasp/model/interruption.hpp"

namespace regrasp::exact {
namespace {

// Subdivision depth of a span around a crossing: the spans are some 10^-12 of the stage wide,
// and a side's state is settled once the span no longer reaches where its conditions vanish.
constexpr int kSpanDepth = 30;

// The states of finger i over [t0, t1], side by side (CertifiedBoundary::enclose_sides): one
// per run of pieces between notches, over each of its parameter ranges.
CertifiedBoundary::Sides sides_of(const CertifiedBoundary& b, const StageFinger& f, const Rational& t0,
                                  const Rational& t1) {
  CertifiedBoundary::Sides out;
  for (const auto& range : parameter_ranges(f, t0, t1))
    for (FingerEnclosure& e : b.enclose_sides(range[0], range[1])) out.push_back(std::move(e));
  return out;
}

// Whether finger f stands exactly at the origin's notch through the stage (both contacts).
bool standing_at_origin_notch(const ProblemGeometry& geometry, const StageFinger& f) {
  return !f.moves() && at_origin_notch(geometry, f.start().parameter().exact);
}

// One choice of side for each finger, valid at `prec`: the four cofactors of one strict sign
// and every distance above 2r; with fingers standing at the origin's notch (`notch_wrenches`,
// both their contacts' wrenches; their entry in `f` gives the centre) positive span by the
// pair test instead (proofs/positive_span.md: a finger of the others at a notch has one
// side's contact among its contacts, and spanning with fewer wrenches spans with more).
bool side_valid(const std::array<const Finger*, 4>& f, const std::vector<WrenchT<Ball>>& notch_wrenches,
                const std::array<bool, 4>& at_notch, const ProblemGeometry& geometry, const Ball& radius, slong prec) {
  if (notch_wrenches.empty()) {
    const PointJudgement j = judge_point(conditions_of(f, geometry, radius, prec, ConditionSet::all()));
    return j.settled && !j.failed;
  }
  const Signs s = signs_of(conditions_of(f, geometry, radius, prec, ConditionSet::pairs()));
  for (int q = 0; q < 6; ++q)
    if (s[4 + q] != Sign::positive) return false;
  std::vector<WrenchT<Ball>> w = notch_wrenches;
  for (int i = 0; i < 4; ++i)
    if (!at_notch[i]) w.push_back(f[i]->wrench);
  return certified_positive_span(w, prec).verdict == CertifiedSpan::Verdict::spans;
}

// Whether every choice of side for every finger is valid over [t0, t1] at `prec` bits.
bool every_side_valid(const ProblemGeometry& geometry, const Stage& stage, const Rational& t0, const Rational& t1,
                      slong prec) {
  const CertifiedBoundary& b = geometry.boundary(prec);
  std::array<std::vector<Finger>, 4> fingers;
  std::vector<WrenchT<Ball>> notch_wrenches;
  std::array<bool, 4> at_notch{};
  for (int i = 0; i < 4; ++i) {
    if ((at_notch[i] = standing_at_origin_notch(geometry, stage.fingers[i]))) {
      const auto both = b.notch_contacts(0);
      for (const FingerEnclosure& e : both) notch_wrenches.push_back(wrench_of(e, prec));
      fingers[i].push_back(Finger{both[1], wrench_of(both[1], prec), -1});
      continue;
    }
    for (FingerEnclosure& e : sides_of(b, stage.fingers[i], t0, t1))
      fingers[i].push_back(Finger{e, wrench_of(e, prec), -1});
  }
  std::array<std::size_t, 4> pick{};
  for (;;) {
    if (!side_valid({&fingers[0][pick[0]], &fingers[1][pick[1]], &fingers[2][pick[2]], &fingers[3][pick[3]]},
                    notch_wrenches, at_notch, geometry, b.radius(), prec))
      return false;
    int i = 0;
    while (i < 4 && ++pick[i] == fingers[i].size()) pick[i++] = 0;
    if (i == 4) return true;
  }
}

// A failure at the instant `at`, if one is certain there: the state with every contact when a
// finger stands at the origin's notch (decide_notch_state), else the conditions' balls (their
// enclosures forget a form-closure failure wherever a finger may be at a notch, so what fails
// here fails for the true state).
std::optional<Witness> failure_at(const ProblemGeometry& geometry, const ExactOptions& options, const Stage& stage,
                                  StageEvaluator& eval, const Rational& at) {
  for (const StageFinger& f : stage.fingers)
    if (standing_at_origin_notch(geometry, f)) {
      const GraspAnswer state = decide_notch_state(geometry, parameters_at(stage, at), options);
      if (state.verdict != Verdict::invalid) return std::nullopt;
      return notch_witness(at, state);
    }
  SettledPoint p;
  options.escalate([&](slong prec) {
    p.balls = std::make_unique<Enclosures>(eval.evaluate(at, at, prec));
    p.judgement = judge_point(*p.balls);
    p.precision = prec;
    return p.judgement.failed || p.judgement.settled;
  });
  if (!p.judgement.failed) return std::nullopt;
  return make_witness(at, p);
}

// A failure at the instant t certain from the double-interval filter alone, if there is one
// (its enclosures forget form-closure failures where a finger may be at a notch, as the balls').
std::optional<Witness> filtered_failure(const ProblemGeometry& geometry, const Stage& stage, double t) {
  FilteredSigns fs;
  if (!geometry.fast().signs(stage, t, t, ConditionSet::all(), fs)) return std::nullopt;
  SettledPoint p;
  p.judgement = judge(fs.sign);
  if (!p.judgement.failed) return std::nullopt;
  p.precision = kFilterPrecision;
  p.by_filter = true;
  p.filtered = fs.value;
  return make_witness(Rational(t), p);
}

struct SpanPart {
  double t0, t1;
  int depth;
};

// What one part of a span comes to: certified side by side (into `certified`), an instant of
// failure at its midpoint, split in two, or left open at the deepest level. Each test in double
// intervals first, in balls where they cannot tell; a failure is tried before balls certify,
// since a part with a failing instant cannot be certified.
struct PartOutcome {
  enum class Kind { certified, failed, split, open } kind;
  std::optional<Witness> witness;
};
PartOutcome settle_part(const ProblemGeometry& geometry, const ExactOptions& options, const Stage& stage,
                        StageEvaluator& eval, const SpanPart& part, bool standing_notch, CertifiedStage& certified) {
  using Kind = PartOutcome::Kind;
  if (!standing_notch && geometry.fast().every_side_valid(stage, part.t0, part.t1)) {
    certified.ranges.push_back({part.t0, part.t1});
    certified.precision = std::max<long>(certified.precision, kFilterPrecision);
    return {Kind::certified, std::nullopt};
  }
  const double mid = part.t0 + (part.t1 - part.t0) / 2;
  const bool splits = part.t0 < mid && mid < part.t1;
  if (splits && !standing_notch)
    if (auto w = filtered_failure(geometry, stage, mid)) return {Kind::failed, std::move(w)};
  const Rational t0(part.t0), t1(part.t1);
  bool valid = false;
  options.escalate([&](slong prec) {
    valid = every_side_valid(geometry, stage, t0, t1, prec);
    certified.precision = std::max<long>(certified.precision, static_cast<long>(prec));
    return valid || part.depth < kSpanDepth;  // the highest precisions only at the deepest level
  });
  if (valid) {
    certified.ranges.push_back({part.t0, part.t1});
    return {Kind::certified, std::nullopt};
  }
  if (!splits) return {Kind::open, std::nullopt};
  if (auto w = failure_at(geometry, options, stage, eval, Rational(mid))) return {Kind::failed, std::move(w)};
  return {part.depth < kSpanDepth ? Kind::split : Kind::open, std::nullopt};
}

// One span around crossings, subdivided: certified ranges into `certified`, an instant of
// failure returned as the answer, a range left open into `open` (the first).
std::optional<RegraspAnswer> settle_span(const ProblemGeometry& geometry, const ExactOptions& options,
                                         const Stage& stage, std::array<double, 2> span, bool proofs,
                                         CertifiedStage& certified, std::unique_ptr<Degeneracy>& open) {
  std::vector<SpanPart> todo{{span[0], span[1], 0}};
  StageEvaluator eval(geometry, stage);
  long polled = 0;
  auto record_open = [&](double t0, double t1) {
    open = std::make_unique<Degeneracy>();
    open->t0 = Rational(t0);
    open->t1 = Rational(t1);
    open->precision = static_cast<long>(options.max_precision);
    open->at_notch = true;
  };
  std::int64_t evaluations = 0;  // bounded as the stage search's (ExactOptions::max_evaluations)
  bool standing_notch = false;   // a finger stands at the origin's notch: five wrenches, no filter
  for (const StageFinger& f : stage.fingers) standing_notch = standing_notch || standing_at_origin_notch(geometry, f);
  // The span's ends are certainly away from every notch, so a failure there shows at once; the
  // subdivision would otherwise descend to its deepest level about the crossing before reaching
  // the side that fails.
  if (!standing_notch)
    for (const double end : span)
      if (auto w = filtered_failure(geometry, stage, end))
        return proofs ? RegraspAnswer::invalid(std::move(*w)) : invalid_verdict();
  while (!todo.empty()) {
    poll_interrupt_every(polled);
    const SpanPart part = todo.back();
    todo.pop_back();
    if (++evaluations > options.max_evaluations) {
      todo.push_back(part);
      break;
    }
    PartOutcome out = settle_part(geometry, options, stage, eval, part, standing_notch, certified);
    if (out.kind == PartOutcome::Kind::failed)
      return proofs ? RegraspAnswer::invalid(std::move(*out.witness)) : invalid_verdict();
    if (out.kind == PartOutcome::Kind::split) {
      const double mid = part.t0 + (part.t1 - part.t0) / 2;
      todo.push_back({mid, part.t1, part.depth + 1});
      todo.push_back({part.t0, mid, part.depth + 1});
    }
    if (out.kind == PartOutcome::Kind::open && !open) record_open(part.t0, part.t1);
  }
  if (!todo.empty() && !open) record_open(todo.back().t0, todo.back().t1);
  return std::nullopt;
}

// Whether a standing finger may be at a notch: the double filter first (an enclosure of its
// parameter's ulp that holds no notch settles it), the certified boundary for the rest.
bool may_stand_at_notch(const ProblemGeometry& geometry, const StageFinger& f) {
  const Rational& s = f.start().parameter().exact;
  const double v = f.start().parameter().value;  // within half an ulp of s
  IntervalBoundary::Finger state;
  if (geometry.fast().enclose_parameters(std::max(0.0, std::nextafter(v, 0.0)), std::min(1.0, std::nextafter(v, 1.0)),
                                         state) &&
      !state.at_notch)
    return false;
  return geometry.source().enclose(s, s).at_notch;
}

}  // namespace

NotchCuts notch_cuts(const ProblemGeometry& geometry, const Stage& stage) {
  NotchCuts out;
  if (geometry.source().notches().empty()) return out;
  out.spans = geometry.fast().notch_brackets(stage);
  for (const StageFinger& f : stage.fingers)
    if (!f.moves()) out.standing_at_notch = out.standing_at_notch || may_stand_at_notch(geometry, f);
  return out;
}

RegraspAnswer decide_across_notches(const ProblemGeometry& geometry, const ExactOptions& options, const Stage& stage,
                                    const NotchCuts& cuts, StageSearch::Order order) {
  const bool proofs = order == StageSearch::Order::witnesses_in_order;
  IntervalBoundary::Brackets spans = cuts.spans;
  if (cuts.standing_at_notch) spans = {{0.0, 1.0}};
  Certificate certificate{{}, std::nullopt};
  std::unique_ptr<Degeneracy> open;
  auto part = [&](double t0, double t1) -> std::optional<RegraspAnswer> {
    if (!(t0 < t1)) return std::nullopt;
    RegraspAnswer a = StageSearch(geometry, options, stage, nullptr, order, t0, t1).run();
    if (a.verdict == Verdict::invalid) return a;
    if (a.verdict == Verdict::degenerate && !open && a.degeneracy) open = std::make_unique<Degeneracy>(*a.degeneracy);
    if (a.certificate)
      for (CertifiedStage& s : a.certificate->stages) certificate.stages.push_back(std::move(s));
    return std::nullopt;
  };
  double at = 0;
  for (const auto& span : spans) {
    if (auto failed = part(at, span[0])) return *failed;
    CertifiedStage across{0, 0, {}, 0, true};
    if (auto failed = settle_span(geometry, options, stage, span, proofs, across, open)) return *failed;
    if (!across.ranges.empty()) certificate.stages.push_back(std::move(across));
    at = span[1];
  }
  if (auto failed = part(at, 1.0)) return *failed;
  RegraspAnswer answer;
  if (open) {
    answer.verdict = Verdict::degenerate;
    answer.degeneracy = *open;
    return answer;
  }
  answer.verdict = Verdict::valid;
  if (proofs) answer.certificate = std::move(certificate);
  return answer;
}

}  // namespace regrasp::exact
