// Stages between exact contacts whose routes pass notches of Γ (notch_route_stage.hpp).
#include "notch_route_stage.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "certified_boundary.hpp"
#include "contact_placement.hpp"
#include "notch_state.hpp"
#include "stage_conditions.hpp"
#include "regrasp/model/feasibility.hpp"
#include "regrasp/model/form_closure.hpp"
#include "regrasp/model/wrench.hpp"

namespace regrasp::exact {
namespace {

constexpr int kMaxDepth = 40;

// The finger on edge i at λ (a ball), in b's frame: contact v_i + λe_i, the unit inward normal,
// the centre r outward.
FingerEnclosure on_segment(const Problem& problem, const CertifiedBoundary& b, std::size_t i, const Ball& lambda) {
  const slong prec = b.precision();
  const RationalPoint& v = problem.polygon.exact_vertex(i);
  const RationalPoint e = exact_edge_vector(problem.polygon, i);
  const Ball ex = Ball::of(e.x, prec), ey = Ball::of(e.y, prec);
  const Ball length = sqrt(add(mul(ex, ex, prec), mul(ey, ey, prec), prec), prec);
  const BallPoint outward{div(ey, length, prec), div(neg(ex), length, prec)};
  FingerEnclosure f;
  f.contact = {add(Ball::of(v.x - b.origin().x, prec), mul(lambda, ex, prec), prec),
               add(Ball::of(v.y - b.origin().y, prec), mul(lambda, ey, prec), prec)};
  f.normal = {neg(outward.x), neg(outward.y)};
  f.centre = {add(f.contact.x, mul(b.radius(), outward.x, prec), prec),
              add(f.contact.y, mul(b.radius(), outward.y, prec), prec)};
  return f;
}

// The finger on vertex j's arc with outward direction d (balls, not unit), in b's frame.
FingerEnclosure on_arc(const Problem& problem, const CertifiedBoundary& b, std::size_t j, const BallPoint& d) {
  const slong prec = b.precision();
  const RationalPoint& v = problem.polygon.exact_vertex(j);
  const Ball length = sqrt(add(mul(d.x, d.x, prec), mul(d.y, d.y, prec), prec), prec);
  const BallPoint u{div(d.x, length, prec), div(d.y, length, prec)};
  FingerEnclosure f;
  f.contact = {Ball::of(v.x - b.origin().x, prec), Ball::of(v.y - b.origin().y, prec)};
  f.normal = {neg(u.x), neg(u.y)};
  f.centre = {add(f.contact.x, mul(b.radius(), u.x, prec), prec), add(f.contact.y, mul(b.radius(), u.y, prec), prec)};
  return f;
}

// A leg's end: its rational λ or direction, or — at a notch — the certified piece's end there (a
// counter-clockwise leg starts at its piece's start; a clockwise one at its end). On an arc the
// notch's direction is the unit one at that angle from o_{j−1}, as the route defines it.
struct LegEnds {
  Ball lambda0, lambda1;
  BallPoint d0, d1;
};

LegEnds leg_ends(const Problem& problem, const CertifiedBoundary& b, const ContactLeg& leg, bool ccw) {
  const slong prec = b.precision();
  const CertifiedBoundary::Feature& f = b.features()[leg.piece];
  const Ball& at0 = ccw ? f.from : f.to;
  const Ball& at1 = ccw ? f.to : f.from;
  LegEnds out;
  if (!leg.arc) {
    out.lambda0 = leg.notch0 ? at0 : Ball::of(leg.lambda0, prec);
    out.lambda1 = leg.notch1 ? at1 : Ball::of(leg.lambda1, prec);
    return out;
  }
  const std::size_t n = problem.polygon.size();
  const RationalPoint o = exact_outward_normal(problem.polygon, (leg.index + n - 1) % n);
  const Ball ox = Ball::of(o.x, prec), oy = Ball::of(o.y, prec);
  const Ball length = sqrt(add(mul(ox, ox, prec), mul(oy, oy, prec), prec), prec);
  auto unit_at = [&](const Ball& angle) {
    Ball s, c;
    sin_cos(s, c, angle, prec);
    return BallPoint{div(sub(mul(c, ox, prec), mul(s, oy, prec), prec), length, prec),
                     div(add(mul(s, ox, prec), mul(c, oy, prec), prec), length, prec)};
  };
  auto of = [&](const RationalPoint& d) { return BallPoint{Ball::of(d.x, prec), Ball::of(d.y, prec)}; };
  out.d0 = leg.notch0 ? unit_at(at0) : of(leg.d0);
  out.d1 = leg.notch1 ? unit_at(at1) : of(leg.d1);
  return out;
}

// The stage's fingers over t-ranges inside one piece between cuts, and its cut instants.
class RouteStage {
 public:
  RouteStage(const ProblemGeometry& geometry, const Stage& stage, const ExactOptions& options)
      : geometry_(geometry), stage_(stage) {
    // A finger standing at a notch (in its notch form): the certified piece that starts there.
    for (int i = 0; i < 4; ++i) {
      const StageFinger& f = stage.fingers[i];
      if (!f.moves() && f.start().is_notch())
        standing_[i] = place_contact(geometry, f.start(), "finger " + std::to_string(i), options).notch;
    }
  }
  const Problem& problem() const { return geometry_.problem(); }
  const Stage& stage() const { return stage_; }
  bool stands_at_notch() const {
    return std::any_of(standing_.begin(), standing_.end(), [](const auto& p) { return p.has_value(); });
  }

  // Finger i over [t0, t1] (within one leg of its route).
  Finger finger(const CertifiedBoundary& b, int i, const Rational& t0, const Rational& t1) const {
    const Problem& problem = geometry_.problem();
    const slong prec = b.precision();
    const StageFinger& f = stage_.fingers[i];
    const Ball t = t0 == t1 ? Ball::of(t0, prec) : hull(Ball::of(t0, prec), Ball::of(t1, prec), prec);
    Finger out;
    if (!f.moves()) {
      const FingerPosition c = canonical_contact(problem.polygon, f.start());
      out.state = contact_enclosure(problem, b, c);
      if (c.kind() == FingerPosition::Kind::edge) out.segment = static_cast<int>(c.index());
    } else if (!f.travel->route) {
      const Ball lambda =
          add(Ball::of(f.travel->start.lambda(), prec), mul(t, Ball::of(f.travel->delta, prec), prec), prec);
      out.state = on_segment(problem, b, f.travel->start.index(), lambda);
      out.segment = static_cast<int>(f.travel->start.index());
    } else {
      const ContactRoute& route = *f.travel->route;
      Rational mid_tau;
      const std::size_t k = route.leg_of((t0 + t1) / 2, mid_tau);
      const long m = static_cast<long>(route.legs.size());
      const Rational tau0 = t0 * m - static_cast<long>(k), tau1 = t1 * m - static_cast<long>(k);
      const Ball tau = tau0 == tau1 ? Ball::of(tau0, prec) : hull(Ball::of(tau0, prec), Ball::of(tau1, prec), prec);
      const ContactLeg& leg = route.legs[k];
      const LegEnds e = leg_ends(problem, b, leg, route.counter_clockwise);
      if (leg.arc) {
        const BallPoint d{add(e.d0.x, mul(tau, sub(e.d1.x, e.d0.x, prec), prec), prec),
                          add(e.d0.y, mul(tau, sub(e.d1.y, e.d0.y, prec), prec), prec)};
        out.state = on_arc(problem, b, leg.index, d);
      } else {
        out.state =
            on_segment(problem, b, leg.index, add(e.lambda0, mul(tau, sub(e.lambda1, e.lambda0, prec), prec), prec));
        out.segment = static_cast<int>(leg.index);
      }
    }
    out.wrench = wrench_of(out.state, prec);
    return out;
  }

  // The conditions over [t0, t1].
  Enclosures over(const CertifiedBoundary& b, const Rational& t0, const Rational& t1) const {
    std::array<Finger, 4> f;
    for (int i = 0; i < 4; ++i) f[i] = finger(b, i, t0, t1);
    return conditions_of({&f[0], &f[1], &f[2], &f[3]}, geometry_, b.radius(), b.precision(), ConditionSet::all());
  }

  // Whether a routed finger crosses a notch at instant c.
  bool notch_instant(const Rational& c) const {
    for (int i = 0; i < 4; ++i)
      if (notch_at(i, c)) return true;
    return false;
  }

  // The states over [t0, t1] with every contact: a finger standing at a notch, or a routed one
  // whose legs meet at a notch at the instant t0 = t1, touches both features; the others touch
  // once each.
  GraspAnswer contacts_over(const CertifiedBoundary& b, const Rational& t0, const Rational& t1) const {
    std::vector<WrenchT<Ball>> wrenches;
    std::array<BallPoint, 4> centre;
    std::array<int, 4> contacts{1, 1, 1, 1};
    for (int i = 0; i < 4; ++i) {
      if (const auto piece = t0 == t1 ? notch_at(i, t0) : standing_[i]) {
        const auto both = b.notch_contacts(*piece);
        for (const FingerEnclosure& e : both) wrenches.push_back(wrench_of(e, b.precision()));
        centre[i] = both[1].centre;
        contacts[i] = 2;
        continue;
      }
      const Finger f = finger(b, i, t0, t1);
      wrenches.push_back(f.wrench);
      centre[i] = f.state.centre;
    }
    GraspAnswer a = judge_contacts(wrenches, centre, b.radius(), b.precision(), true);
    a.wrenches.contacts = contacts;
    return a;
  }

 private:
  // The feature that starts at the notch finger i is at at instant c: the one it stands at, one
  // its legs meet at (k/m), or one it starts from or ends at (0, 1), if any. The piece after a
  // notch counter-clockwise.
  std::optional<std::size_t> notch_at(int i, const Rational& c) const {
    const StageFinger& f = stage_.fingers[i];
    if (standing_[i]) return standing_[i];
    if (!f.moves() || !f.travel->route) return std::nullopt;
    const ContactRoute& route = *f.travel->route;
    const long m = static_cast<long>(route.legs.size());
    const Rational scaled = c * m;
    if (scaled.get_den() != 1) return std::nullopt;
    const long k = scaled.get_num().get_si();
    // The legs before and after the instant (one of them missing at an end).
    const ContactLeg* before = k > 0 ? &route.legs[k - 1] : nullptr;
    const ContactLeg* after = k < m ? &route.legs[k] : nullptr;
    if (!(before ? before->notch1 : after->notch0)) return std::nullopt;
    const std::size_t count = geometry_.source().features().size();
    if (route.counter_clockwise) return after ? after->piece : (before->piece + 1) % count;
    return before ? before->piece : (after->piece + 1) % count;
  }

  const ProblemGeometry& geometry_;
  const Stage& stage_;
  std::array<std::optional<std::size_t>, 4> standing_;
};

// One precision's search of one piece (t_a, t_b) between cuts.
class PieceSearch {
 public:
  PieceSearch(const RouteStage& stage, const CertifiedBoundary& b) : stage_(stage), b_(b) {}

  std::optional<Witness> witness;
  std::optional<Degeneracy> open;  // the first range left open: its condition and enclosure
  int sign = 0;

  // Searches [t0, t1]; a range left open (about a zero of a condition) does not stop the search,
  // since a failure beside it is a witness all the same.
  void run(const Rational& t0, const Rational& t1, int depth) {
    if (stage_.stands_at_notch()) return run_spans(t0, t1, depth);
    if (witness) return;
    const Enclosures e = stage_.over(b_, t0, t1);
    const PointJudgement j = judge_point(e);
    if (j.settled && !j.failed) return agree(j.sign, t0, t1);
    const Rational mid = (t0 + t1) / 2;
    if (j.failed) {
      // Every state of the range fails; its midpoint is inside the piece.
      witness = point_witness(mid);
      if (witness) return;
    }
    if (depth == kMaxDepth) {
      if (!open) open = left_open(e, t0, t1);
      return;
    }
    run(t0, mid, depth + 1);
    run(mid, t1, depth + 1);
  }

 private:
  // The range [t0, t1] at the depth limit: the first condition its enclosures leave unsettled.
  Degeneracy left_open(const Enclosures& e, const Rational& t0, const Rational& t1) const {
    Degeneracy d;
    d.t0 = t0, d.t1 = t1;
    d.precision = static_cast<long>(b_.precision());
    const Signs s = signs_of(e);
    for (int k = 0; k < kConditionCount; ++k)
      if (s[static_cast<std::size_t>(k)] == Sign::undecided) {
        d.condition = condition_at(k);
        d.enclosure = e.of(condition_at(k)).text();
        break;
      }
    return d;
  }

  // The same with a finger standing at a notch: every state has five wrenches or more, so no
  // cofactor sign; a range is valid when every contact's wrench positively spans and the pairs
  // are apart throughout, and a certain failure is named at the range's midpoint, its state with
  // every contact.
  void run_spans(const Rational& t0, const Rational& t1, int depth) {
    if (witness) return;
    const GraspAnswer a = stage_.contacts_over(b_, t0, t1);
    if (a.verdict == Verdict::valid) return;
    const Rational mid = (t0 + t1) / 2;
    if (a.verdict == Verdict::invalid) {
      const GraspAnswer at = stage_.contacts_over(b_, mid, mid);
      if (at.verdict == Verdict::invalid) {
        witness = notch_witness(mid, at);
        return;
      }
    }
    if (depth == kMaxDepth) {
      if (!open) {
        open = a.degeneracy.value_or(Degeneracy{});
        open->t0 = t0, open->t1 = t1, open->precision = static_cast<long>(b_.precision());
        if (!open->condition) open->at_notch = true;
      }
      return;
    }
    run_spans(t0, mid, depth + 1);
    run_spans(mid, t1, depth + 1);
  }

  // A range certainly valid with cofactor sign s: the piece's sign, or a loss by continuity
  // between an earlier range of the other sign and this one (both within one piece).
  void agree(int s, const Rational& t0, const Rational& t1) {
    if (sign == 0) {
      sign = s, first_valid_ = (t0 + t1) / 2;
      return;
    }
    if (s == sign) return;
    const Rational later = (t0 + t1) / 2;
    const Enclosures before = stage_.over(b_, first_valid_, first_valid_), after = stage_.over(b_, later, later);
    Witness w;
    w.t = to_double(later);
    w.t_exact = later;
    w.reason = FailureReason::form_closure;
    w.cofactor = 0;
    w.precision = static_cast<long>(b_.precision());
    w.enclosure = after.cofactor[0].text();
    w.sign_change = SignChange{first_valid_, sign, before.cofactor[0].text(), static_cast<long>(b_.precision())};
    witness = w;
  }

  // The witness at t when its state certainly fails there.
  std::optional<Witness> point_witness(const Rational& t) const {
    SettledPoint p;
    p.balls = std::make_unique<Enclosures>(stage_.over(b_, t, t));
    p.judgement = judge_point(*p.balls);
    p.precision = b_.precision();
    if (!p.judgement.failed) return std::nullopt;
    return make_witness(t, p);
  }

  const RouteStage& stage_;
  const CertifiedBoundary& b_;
  Rational first_valid_;
};

// At an end of the stage away from notches every finger is at its exact contact: the four
// wrenches with unnormalised normals are rational, and so are the cofactors (docs/model.md §3).
// The witness of a cofactor that fails there, exactly (precision 0), if one does.
std::optional<Witness> rational_end_failure(const Problem& problem, const Stage& stage, const Rational& t) {
  std::array<WrenchT<Rational>, 4> w;
  for (int i = 0; i < 4; ++i) {
    const FingerPosition c = canonical_contact(problem.polygon, stage.fingers[i].at(t));
    const RationalPoint p = exact_contact_point(problem.polygon, c), n = exact_inward_normal(problem.polygon, c);
    w[i] = make_wrench(p.x, p.y, n.x, n.y);
  }
  std::array<Rational, 4> mu;
  std::array<Sign, 4> signs;
  for (int k = 0; k < 4; ++k) mu[k] = cofactor(w, k), signs[k] = static_cast<Sign>(sgn(mu[k]));
  const int k = form_closure_failure(signs);
  if (k < 0) return std::nullopt;
  Witness out;
  out.t = to_double(t);
  out.t_exact = t;
  out.reason = FailureReason::form_closure;
  out.cofactor = k;
  out.enclosure = to_string(mu[k]);
  out.precision = 0;
  return out;
}

// The verdict on the state at a cut: at a notch instant with every contact (judge_contacts),
// elsewhere by the cofactor rule on its four wrenches — exactly first at the stage's ends.
RegraspAnswer decide_cut(const RouteStage& route, const CertifiedBoundary& b, const Rational& c) {
  RegraspAnswer out = RegraspAnswer::valid();
  Degeneracy open;
  open.t0 = open.t1 = c;
  open.precision = static_cast<long>(b.precision());
  if (route.notch_instant(c)) {
    const GraspAnswer state = route.contacts_over(b, c, c);
    if (state.verdict == Verdict::invalid) return RegraspAnswer::invalid(notch_witness(c, state));
    if (state.verdict == Verdict::degenerate) {
      out.verdict = Verdict::degenerate;
      out.degeneracy = state.degeneracy;
      out.degeneracy->t0 = out.degeneracy->t1 = c;
    }
    return out;
  }
  if (sgn(c) == 0 || c == 1)
    if (auto w = rational_end_failure(route.problem(), route.stage(), c)) return RegraspAnswer::invalid(std::move(*w));
  SettledPoint p;
  p.balls = std::make_unique<Enclosures>(route.over(b, c, c));
  p.judgement = judge_point(*p.balls);
  p.precision = b.precision();
  if (p.judgement.failed) return RegraspAnswer::invalid(make_witness(c, p));
  if (!p.judgement.settled) {
    out.verdict = Verdict::degenerate;
    out.degeneracy = open;
  }
  return out;
}

// A certificate's part over [t0, t1], its ends exactly (a cut k/m need not be a double).
CertifiedStage part(const Rational& t0, const Rational& t1, int sign, slong prec, bool across) {
  return {0, sign, {{to_double(t0), to_double(t1)}}, static_cast<long>(prec), across, {{t0, t1}}};
}

}  // namespace

RegraspAnswer decide_notch_route_stage(const ProblemGeometry& geometry, const Stage& stage,
                                       const ExactOptions& options) {
  const RouteStage route(geometry, stage, options);
  const std::vector<Rational> cuts = stage.leg_cuts();
  RegraspAnswer answer;
  options.escalate([&](slong prec) {
    const CertifiedBoundary& b = geometry.boundary(prec);
    answer = RegraspAnswer::valid();
    Certificate certificate;
    // Left to right, cut state and piece in turn. What stays open does not stop the search: a
    // failure found later is a witness all the same, so `degenerate` only where none is found.
    std::optional<RegraspAnswer> open;
    for (std::size_t k = 0; k < cuts.size(); ++k) {
      const RegraspAnswer state = decide_cut(route, b, cuts[k]);
      if (state.verdict == Verdict::invalid) {
        answer = state;
        return true;
      }
      if (state.verdict == Verdict::degenerate && !open) open = state;
      // A notch instant is a part of its own: the state with both of the crossing finger's
      // contacts positively spans (no common sign); the pieces either side have theirs.
      if (route.notch_instant(cuts[k])) certificate.stages.push_back(part(cuts[k], cuts[k], 0, prec, true));
      if (k + 1 == cuts.size()) break;
      PieceSearch search(route, b);
      search.run(cuts[k], cuts[k + 1], 0);
      if (search.witness) {
        answer = RegraspAnswer::invalid(*search.witness);
        return true;
      }
      if (search.open && !open) {
        open = RegraspAnswer::valid();
        open->verdict = Verdict::degenerate;
        open->degeneracy = search.open;
      }
      // With a finger standing at a notch every part is one across it (no common sign).
      certificate.stages.push_back(part(cuts[k], cuts[k + 1], search.sign, prec, route.stands_at_notch()));
    }
    if (open) {
      answer = *open;
      return false;
    }
    answer.certificate = certificate;
    return true;
  });
  return answer;
}

}  // namespace regrasp::exact
