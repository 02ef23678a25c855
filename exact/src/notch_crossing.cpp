#include "notch_crossing.hpp"

#include <algorithm>
#include <memory>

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

// Whether every choice of side for every finger has its four cofactors of one strict sign and
// every distance above 2r, over [t0, t1] at `prec` bits.
bool every_side_valid(const ProblemGeometry& geometry, const Stage& stage, const Rational& t0, const Rational& t1,
                      slong prec) {
  const CertifiedBoundary& b = geometry.boundary(prec);
  std::array<CertifiedBoundary::Sides, 4> sides;
  for (int i = 0; i < 4; ++i) sides[i] = sides_of(b, stage.fingers[i], t0, t1);
  std::array<std::vector<Finger>, 4> fingers;
  for (int i = 0; i < 4; ++i)
    for (const FingerEnclosure& e : sides[i]) fingers[i].push_back(Finger{e, wrench_of(e, prec), -1});
  std::array<std::size_t, 4> pick{};
  for (;;) {
    const Enclosures e =
        conditions_of({&fingers[0][pick[0]], &fingers[1][pick[1]], &fingers[2][pick[2]], &fingers[3][pick[3]]},
                      geometry, b.radius(), prec, ConditionSet::all());
    const PointJudgement j = judge_point(e);
    if (!j.settled || j.failed) return false;
    int i = 0;
    while (i < 4 && ++pick[i] == fingers[i].size()) pick[i++] = 0;
    if (i == 4) return true;
  }
}

// One span around crossings, subdivided: certified ranges into `certified`, an instant of
// failure returned as the answer, a range left open into `open` (the first).
std::optional<RegraspAnswer> settle_span(const ProblemGeometry& geometry, const ExactOptions& options,
                                         const Stage& stage, std::array<double, 2> span, bool proofs,
                                         CertifiedStage& certified, std::unique_ptr<Degeneracy>& open) {
  struct Part {
    double t0, t1;
    int depth;
  };
  std::vector<Part> todo{{span[0], span[1], 0}};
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
  while (!todo.empty()) {
    poll_interrupt_every(polled);
    const Part part = todo.back();
    todo.pop_back();
    if (++evaluations > options.max_evaluations) {
      todo.push_back(part);
      break;
    }
    const Rational t0(part.t0), t1(part.t1);
    bool valid = false;
    options.escalate([&](slong prec) {
      valid = every_side_valid(geometry, stage, t0, t1, prec);
      certified.precision = std::max<long>(certified.precision, static_cast<long>(prec));
      return valid || part.depth < kSpanDepth;  // the highest precisions only at the deepest level
    });
    if (valid) {
      certified.ranges.push_back({part.t0, part.t1});
      continue;
    }
    const double mid = part.t0 + (part.t1 - part.t0) / 2;
    if (part.t0 < mid && mid < part.t1) {
      // An instant of failure: its enclosures forget a form-closure failure wherever a finger may
      // be at a notch, so what fails here fails for the true state.
      SettledPoint p;
      const Rational at(mid);
      options.escalate([&](slong prec) {
        p.balls = std::make_unique<Enclosures>(eval.evaluate(at, at, prec));
        p.judgement = judge_point(*p.balls);
        p.precision = prec;
        return p.judgement.failed || p.judgement.settled;
      });
      if (p.judgement.failed) return proofs ? RegraspAnswer::invalid(make_witness(at, p)) : invalid_verdict();
      if (part.depth < kSpanDepth) {
        todo.push_back({mid, part.t1, part.depth + 1});
        todo.push_back({part.t0, mid, part.depth + 1});
        continue;
      }
    }
    if (!open) record_open(part.t0, part.t1);
  }
  if (!todo.empty() && !open) record_open(todo.back().t0, todo.back().t1);
  return std::nullopt;
}

}  // namespace

NotchCuts notch_cuts(const ProblemGeometry& geometry, const Stage& stage) {
  NotchCuts out;
  if (geometry.source().notches().empty()) return out;
  out.spans = geometry.fast().notch_brackets(stage);
  for (const StageFinger& f : stage.fingers) {
    if (f.moves()) continue;
    const Rational& s = f.start().parameter().exact;
    out.standing_at_notch = out.standing_at_notch || geometry.source().enclose(s, s).at_notch;
  }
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
