// The certified decision of a static grasp (docs/model.md §3–§4, §8): its ten conditions at
// rising precision, between parameters or at exact contacts.
#include <functional>

#include <CGAL/mpq_class.h>

#include "algebraic_separation.hpp"
#include "contact_placement.hpp"
#include "notch_state.hpp"
#include "state_contacts.hpp"
#include "stage_conditions.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/model/feasibility.hpp"
#include "regrasp/model/input_error.hpp"

namespace regrasp::exact {
namespace {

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
    // Undecided, some condition is open (a cofactor, or a pair once form closure is named).
    if (a.verdict == Verdict::degenerate && open >= 0)
      a.degeneracy = degeneracy_of(e, condition_at(open), Rational(0), Rational(0), prec);
    return true;
  });
  return a;
}

// One exact contact enclosed at `prec` (contact_enclosure), with its wrench and, on a convex
// polygon's edge, the segment it is certainly on.
Finger exact_finger(const Problem& problem, const CertifiedBoundary& b, const FingerPosition& c) {
  Finger f;
  f.state = contact_enclosure(problem, b, c);
  if (c.kind() == FingerPosition::Kind::edge) f.segment = static_cast<int>(c.index());
  f.wrench = wrench_of(f.state, b.precision());
  return f;
}

// On a polygon that is not convex: each exact contact placed on Γ first (an input error when it
// is not on it); a finger at a notch, placed there or at the origin's, makes a state of more than
// four wrenches, decided here. None when no finger is at a notch.
std::optional<GraspAnswer> placed_at_notch(const ProblemGeometry& geometry, const Grasp& given,
                                           const ExactOptions& options) {
  const ContactPlaces places = place_contacts(geometry, given, "grasp", options);
  bool notch = false;
  for (int i = 0; i < 4; ++i)
    notch = notch || (places[i] ? places[i]->notch.has_value() : at_origin_notch(geometry, given[i].parameter().exact));
  if (!notch) return std::nullopt;
  return decide_notch_state(geometry, given, places, options);
}

}  // namespace

GraspAnswer ExactChecker::check_grasp(const Grasp& grasp) const {
  if (!all_parameters(grasp)) return check_contact_grasp(grasp);
  const ProblemGeometry* shared = &geometry();
  for (int i = 0; i < 4; ++i)
    if (at_origin_notch(*shared, grasp[i].parameter().exact))
      return decide_notch_state(*shared,
                                {grasp[0].parameter().exact, grasp[1].parameter().exact, grasp[2].parameter().exact,
                                 grasp[3].parameter().exact},
                                options_);
  // The static filter first (plain double with a proved bound, proofs/static_grasp_filter.md),
  // then double intervals, balls for the rest: most grasps are settled by the first.
  if (Signs quick; shared->static_grasp().signs(parameter_values(grasp), quick)) {
    bool settled = false;
    int open = -1;
    GraspAnswer a = grasp_answer(quick, settled, open);
    if (settled) return a;
  }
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
                      options_, *a.degeneracy);
  return a;
}

GraspAnswer ExactChecker::check_contact_grasp(const Grasp& given) const {
  const Problem& problem = this->problem();
  const ProblemGeometry* shared = &geometry();
  if (!problem.polygon.is_convex())
    if (auto at_notch = placed_at_notch(*shared, given, options_)) return *at_notch;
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
            f[i] = exact_finger(problem, b, contacts[i]);
          } else {
            const Rational& s = contacts[i].parameter().exact;
            f[i].state = b.enclose(s, s, &f[i].segment);
            f[i].wrench = wrench_of(f[i].state, prec);
          }
        }
        Enclosures e = conditions_of({&f[0], &f[1], &f[2], &f[3]}, *shared, b.radius(), prec, ConditionSet::all());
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
    s[4 + q] = exact_distance[q]
                   ? static_cast<Sign>(sgn(*exact_distance[q]))
                   : static_cast<Sign>(separation_sign(contact_centre(problem, contacts[i]),
                                                       contact_centre(problem, contacts[j]), problem.squared_radius()));
  }
  bool settled = false;
  int open = -1;
  return grasp_answer(s, settled, open);
}

}  // namespace regrasp::exact
