#include "notch_state.hpp"

#include "certified_span.hpp"
#include "state_contacts.hpp"
#include "stage_conditions.hpp"
#include "regrasp/model/feasibility.hpp"

namespace regrasp::exact {
namespace {

// The six distances' verdict from the centres: an overlapping pair (certainly at most 2r apart)
// into `a`, and the first pair whose sign is open (or −1).
int settle_distances(const std::array<BallPoint, 4>& centre, const Ball& radius, slong prec, GraspAnswer& a) {
  const Ball four_r2 = mul(Ball(4), mul(radius, radius, prec), prec);
  int open_pair = -1;
  a.overlapping_pair = -1;
  for (int q = 0; q < 6; ++q) {
    const BallPoint &p = centre[kFingerPairs[q][0]], &r = centre[kFingerPairs[q][1]];
    const Ball dx = sub(p.x, r.x, prec), dy = sub(p.y, r.y, prec);
    const Ball d = sub(add(mul(dx, dx, prec), mul(dy, dy, prec), prec), four_r2, prec);
    if (!d.positive() && (d.negative() || d.exactly_zero()) && a.overlapping_pair < 0) a.overlapping_pair = q;
    if (d.sign() == Sign::undecided && open_pair < 0) open_pair = q;
  }
  a.feasible = a.overlapping_pair < 0 && open_pair < 0;
  a.feasible_decided = a.feasible || a.overlapping_pair >= 0;
  return open_pair;
}

}  // namespace

bool at_origin_notch(const ProblemGeometry& geometry, const Rational& s) {
  const CertifiedBoundary& b = geometry.source();
  return !b.convex() && b.features().front().notch && sgn(s) == 0;
}

GraspAnswer decide_notch_state(const ProblemGeometry& geometry, const std::array<Rational, 4>& s,
                               const ExactOptions& options) {
  Grasp grasp;
  for (int i = 0; i < 4; ++i) grasp[i] = FingerParameter::make(s[i], "state");
  return decide_notch_state(geometry, grasp, {}, options);
}

GraspAnswer decide_notch_state(const ProblemGeometry& geometry, const Grasp& grasp,
                               const std::array<std::optional<ContactPlace>, 4>& places, const ExactOptions& options) {
  GraspAnswer a;
  options.escalate([&](slong prec) {
    const StateContacts s = state_contacts(geometry, grasp, places, geometry.boundary(prec));
    std::vector<WrenchT<Ball>> wrenches;
    for (const FingerEnclosure& e : s.contacts) wrenches.push_back(wrench_of(e, prec));
    a = judge_contacts(wrenches, s.centre, geometry.boundary(prec).radius(), prec, s.known);
    a.wrenches.contacts = s.count;
    return a.verdict != Verdict::degenerate;
  });
  return a;
}

GraspAnswer judge_contacts(const std::vector<WrenchT<Ball>>& wrenches, const std::array<BallPoint, 4>& centre,
                           const Ball& radius, slong prec, bool known) {
  GraspAnswer a;
  const CertifiedSpan span = known ? certified_positive_span(wrenches, prec) : CertifiedSpan{};
  a.form_closure = span.verdict == CertifiedSpan::Verdict::spans;
  a.form_closure_decided = span.verdict != CertifiedSpan::Verdict::undecided;
  a.wrenches.separating_pair = span.pair;
  const int open_pair = settle_distances(centre, radius, prec, a);
  const bool invalid = (a.form_closure_decided && !a.form_closure) || (a.feasible_decided && !a.feasible);
  const bool settled = a.form_closure_decided && a.feasible_decided;
  a.verdict = invalid ? Verdict::invalid : settled ? Verdict::valid : Verdict::degenerate;
  if (a.verdict == Verdict::degenerate) {
    a.degeneracy = Degeneracy{};
    a.degeneracy->precision = static_cast<long>(prec);
    if (a.form_closure_decided)
      a.degeneracy->condition = pair_condition(open_pair);
    else
      a.degeneracy->at_notch = true;
  }
  return a;
}

Witness notch_witness(const Rational& t, const GraspAnswer& state) {
  Witness w;
  w.t = to_double(t);
  w.t_exact = t;
  w.wrenches = state.wrenches;
  if (state.form_closure_decided && !state.form_closure) {
    w.reason = FailureReason::form_closure;
  } else {
    w.reason = FailureReason::finger_overlap;
    w.fingers = kFingerPairs[state.overlapping_pair];
  }
  return w;
}

}  // namespace regrasp::exact
