// Regrasps between exact contacts (ExactChecker::check_contact_stage): the whole stage is
// decided from its two ends, in rational arithmetic wherever the data are rational.
#include <algorithm>
#include <functional>
#include <optional>
#include <string>

#include <gmpxx.h>

#include "algebraic_separation.hpp"
#include "certified_boundary.hpp"
#include "contact_placement.hpp"
#include "locus_route_check.hpp"
#include "notch_route_stage.hpp"
#include "problem_geometry.hpp"
#include "rational_polynomial.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/model/feasibility.hpp"
#include "regrasp/model/contact_route.hpp"
#include "regrasp/model/form_closure.hpp"
#include "regrasp/model/input_error.hpp"

namespace regrasp::exact {
namespace {

Rational dot(const RationalPoint& a, const RationalPoint& b) { return a.x * b.x + a.y * b.y; }
RationalPoint minus(const RationalPoint& a, const RationalPoint& b) { return {a.x - b.x, a.y - b.y}; }

// A finger centre c + r·u/|u| (u the unnormalised outward direction) of an exact contact:
// exactly when r and |u| are rational, else as balls.
struct Centre {
  RationalPoint contact, outward;
  Rational outward_squared;
  std::optional<RationalPoint> exact;
};

Centre centre_of(const Problem& p, const FingerPosition& c, const std::optional<Rational>& radius) {
  Centre out;
  out.contact = exact_contact_point(p.polygon, c);
  const RationalPoint n = exact_inward_normal(p.polygon, c);
  out.outward = {-n.x, -n.y};
  out.outward_squared = dot(out.outward, out.outward);
  if (radius)
    if (const auto length = rational_sqrt(out.outward_squared)) {
      const Rational k = *radius / *length;
      out.exact = RationalPoint{out.contact.x + k * out.outward.x, out.contact.y + k * out.outward.y};
    }
  return out;
}

BallPoint centre_ball(const Centre& c, const Ball& radius, slong prec) {
  const Ball length = sqrt(Ball::of(c.outward_squared, prec), prec);
  const Ball k = div(radius, length, prec);
  return {add(Ball::of(c.contact.x, prec), mul(k, Ball::of(c.outward.x, prec), prec), prec),
          add(Ball::of(c.contact.y, prec), mul(k, Ball::of(c.outward.y, prec), prec), prec)};
}

// One certain failure of a condition at an exact instant.
struct Failure {
  Rational t;
  Condition condition;
  std::string enclosure;
  long precision;  // 0: exact rational arithmetic
  // A loss of form closure by continuity: the cofactor is of the sign `before_sign` at
  // `before` (its value `before_value`) and of the other at t.
  std::optional<Rational> before{};
  int before_sign = 0;
  std::string before_value{};
  // Two fingers exactly 2r apart at an irrational instant, the one zero of `root` in its
  // range (algebraic_moving_separation); t is then the range's lower end.
  std::optional<IrrationalZero> root{};
};

// The failing cofactor of a state whose cofactors are not all of one non-zero sign, or −1, by
// the rule every backend applies (form_closure_failure).
int failing_cofactor(const std::array<Rational, 4>& mu) {
  auto sign = [](const Rational& q) { return static_cast<Sign>(sgn(q)); };
  return form_closure_failure({sign(mu[0]), sign(mu[1]), sign(mu[2]), sign(mu[3])});
}

// The distance condition of one pair over t ∈ [0, 1]: Δ(t) = Δ_0 + t(Δ_1 − Δ_0), and
// q(t) = |Δ(t)|² − 4r² is a convex quadratic (proofs/affine_cofactors.md).
PairSeparation exact_distance(const RationalPoint& d0, const RationalPoint& d1, const Rational& four_r2,
                              Failure& failure) {
  const RationalPoint d = minus(d1, d0);
  const Rational dd = dot(d, d);
  Rational t = 0;
  if (sgn(dd) > 0) t = std::clamp(Rational(-dot(d0, d) / dd), Rational(0), Rational(1));
  const RationalPoint at{d0.x + t * d.x, d0.y + t * d.y};
  const Rational q = dot(at, at) - four_r2;
  if (sgn(q) > 0) return PairSeparation::apart;
  failure.t = t;
  failure.enclosure = to_string(q);
  failure.precision = 0;
  return PairSeparation::fails;
}

// `change` is Δ_1 − Δ_0 exactly: each finger keeps its edge's normal, so the centres' offsets
// cancel and only the contact points' rational motion is left. Where it is zero the distance is
// constant and its start decides (balls for Δ_1 − Δ_0 would only shrink towards zero).
PairSeparation ball_distance(const BallPoint& d0, const BallPoint& d1, const RationalPoint& change, const Ball& four_r2,
                             slong prec, Failure& failure) {
  auto dot_b = [&](const BallPoint& a, const BallPoint& b) {
    return add(mul(a.x, b.x, prec), mul(a.y, b.y, prec), prec);
  };
  const BallPoint d{Ball::of(change.x, prec), Ball::of(change.y, prec)};
  const Ball q0 = sub(dot_b(d0, d0), four_r2, prec), q1 = sub(dot_b(d1, d1), four_r2, prec);
  for (const auto& [q, t] : {std::pair<const Ball&, int>{q0, 0}, {q1, 1}}) {
    if (q.negative() || q.exactly_zero()) {
      failure = {Rational(t), failure.condition, q.text(), static_cast<long>(prec)};
      return PairSeparation::fails;
    }
  }
  if (!q0.positive() || !q1.positive()) return PairSeparation::undecided;
  if (sgn(change.x) == 0 && sgn(change.y) == 0) return PairSeparation::apart;
  const Ball along0 = dot_b(d0, d), along1 = dot_b(d1, d), dd = dot_b(d, d);
  // Δ_0·D ≥ 0 or Δ_1·D ≤ 0: |Δ|² is monotone on [0, 1], the nearest point is an end.
  if (along0.positive() || along0.exactly_zero() || along1.negative() || along1.exactly_zero())
    return PairSeparation::apart;
  if (!dd.positive()) return PairSeparation::undecided;
  const Ball cross = sub(mul(d0.x, d.y, prec), mul(d0.y, d.x, prec), prec);
  const Ball perpendicular = sub(div(mul(cross, cross, prec), dd, prec), four_r2, prec);
  if (perpendicular.positive()) return PairSeparation::apart;
  if (!perpendicular.negative()) return PairSeparation::undecided;
  // Certainly closer than 2r somewhere inside: test the dyadic nearest the foot.
  const Rational t(std::clamp(neg(div(along0, dd, prec)).mid(), 0.0, 1.0));
  const Ball tb = Ball::of(t, prec);
  const BallPoint at{add(d0.x, mul(tb, d.x, prec), prec), add(d0.y, mul(tb, d.y, prec), prec)};
  const Ball q = sub(dot_b(at, at), four_r2, prec);
  if (!q.negative()) return PairSeparation::undecided;
  failure = {t, failure.condition, q.text(), static_cast<long>(prec)};
  return PairSeparation::fails;
}

// Every finger over one piece (piece time s ∈ [0, 1]): its contact and unnormalised outward
// direction, each affine in s (PieceCentre). `turns`: the direction changes (an arc leg).
struct PieceFinger {
  PieceCentre centre;
  bool moves = false, turns = false;
};

// The cofactors over a piece on which a finger turns while another moves: each wrench
// (−u, c × −u) is affine in s (c or u fixed), so each cofactor is a cubic in rationals
// (proofs/contact_routes.md, claim 5); its first zero inside is a loss of form closure, named
// exactly where it is rational (a repeated zero always is), else by the sign change about it.
void polynomial_cofactors(const std::array<PieceFinger, 4>& fingers,
                          const std::function<void(const Failure&)>& consider) {
  std::array<WrenchT<RationalPolynomial>, 4> w;
  for (int i = 0; i < 4; ++i) {
    const PieceCentre& f = fingers[i].centre;
    auto lin = [](const Rational& v0, const Rational& v1) { return RationalPolynomial::affine(v0, v1); };
    w[i] = make_wrench(lin(f.c0.x, f.c1.x), lin(f.c0.y, f.c1.y), lin(-f.u0.x, -f.u1.x), lin(-f.u0.y, -f.u1.y));
  }
  const std::array<RationalPolynomial, 4> mu = cofactors(w);
  auto values_at = [&](const Rational& s) {
    return std::array<Rational, 4>{mu[0].at(s), mu[1].at(s), mu[2].at(s), mu[3].at(s)};
  };
  std::optional<Failure> first;
  for (int k = 0; k < 4; ++k) {
    const FirstZero z = first_zero(mu[k]);
    if (z.kind == FirstZero::Kind::none || (first && first->t <= z.t)) continue;
    if (z.kind == FirstZero::Kind::exact) {
      const std::array<Rational, 4> v = values_at(z.t);
      const int j = failing_cofactor(v);
      first = Failure{z.t, cofactor_condition(j), to_string(v[j]), 0};
    } else {
      const Rational before = mu[k].at(z.before);
      first =
          Failure{z.t, cofactor_condition(k), to_string(mu[k].at(z.t)), 0, z.before, sgn(before), to_string(before)};
    }
  }
  if (first) consider(*first);
}

// What one piece of a stage proves: its earliest certain failure (local instant), or a pair it
// could not settle, and the cofactors' common sign at its start.
struct Piece {
  std::optional<Failure> first;
  std::optional<Degeneracy> open;
  long highest = 0;
  int sign = 0;
};

// A piece between two exact contact states (`start`, `end`) in which every moving finger stays
// on one edge, or one finger turns at a vertex alone: the cofactors are affine in the piece's
// time either way (proofs/affine_cofactors.md; on the arc the wrench is linear in d), so the
// ends decide them; the separations by the rules for a segment, or for the arc
// (arc_separation). With a finger turning while another moves (a parallel regrasp passing a
// vertex), the cofactors are cubics (polynomial_cofactors) and the turning finger's separations
// from moving fingers are decided by moving_separation.
Piece decide_piece(const Problem& problem, const ExactOptions& options, const Grasp& start, const Grasp& end,
                   const std::array<PieceFinger, 4>& fingers) {
  Piece piece;
  std::optional<Failure>& first = piece.first;
  auto consider = [&](const Failure& f) {
    if (!first || f.t < first->t) first = f;
  };
  const std::array<Rational, 4> mu0 = exact_cofactors(problem, start), mu1 = exact_cofactors(problem, end);
  for (const auto& [mu, t] : {std::pair<const std::array<Rational, 4>&, int>{mu0, 0}, {mu1, 1}}) {
    const int k = failing_cofactor(mu);
    if (k >= 0) consider({Rational(t), cofactor_condition(k), to_string(mu[k]), 0});
  }
  int moving = 0;
  bool turning = false;
  for (const PieceFinger& f : fingers) moving += f.moves, turning = turning || f.turns;
  const bool cubic = turning && moving > 1;
  if (cubic && failing_cofactor(mu0) < 0 && failing_cofactor(mu1) < 0) {
    polynomial_cofactors(fingers, consider);
  } else if (failing_cofactor(mu0) < 0 && failing_cofactor(mu1) < 0 && sgn(mu0[0]) != sgn(mu1[0])) {
    // Both ends in form closure with opposite signs: every cofactor crosses zero; cofactor 0
    // is exactly zero at its crossing.
    consider({mu0[0] / (mu0[0] - mu1[0]), Condition::cofactor0, "0", 0});
  }
  piece.sign = sgn(mu0[0]);
  // Distances: in rationals where the centres are, else by balls at rising precision.
  const Rational r2 = problem.squared_radius();
  const std::optional<Rational> r = rational_sqrt(r2);
  std::array<Centre, 4> c0, c1;
  for (int i = 0; i < 4; ++i) c0[i] = centre_of(problem, start[i], r), c1[i] = centre_of(problem, end[i], r);
  for (int q = 0; q < 6; ++q) {
    const int i = kFingerPairs[q][0], j = kFingerPairs[q][1];
    Failure f{Rational(0), pair_condition(q), "", 0};
    PairSeparation outcome = PairSeparation::undecided;
    if ((fingers[i].turns || fingers[j].turns) && fingers[i].moves && fingers[j].moves) {
      const MovingSeparation m = moving_separation(fingers[i].centre, fingers[j].centre, r2);
      piece.highest = std::max(piece.highest, m.precision);
      if (m.outcome == PairSeparation::apart) outcome = PairSeparation::apart;
      if (m.outcome == PairSeparation::fails)
        outcome = PairSeparation::fails, f = {m.t, pair_condition(q), m.value, m.precision};
      if (m.outcome == PairSeparation::touches) {
        outcome = PairSeparation::fails;
        f = {m.t, pair_condition(q), m.value, m.precision};
        f.root = m.instant;
      }
    } else if (fingers[i].turns || fingers[j].turns) {
      // A finger turning at its vertex (centre v + r·u/|u|) against one that stands.
      const int turner = fingers[i].turns ? i : j, other = turner == i ? j : i;
      const PieceCentre& arc = fingers[turner].centre;
      const ArcSeparation exact = arc_separation(arc.c0, arc.u0, arc.u1, contact_centre(problem, start[other]), r2);
      outcome = exact.outcome == PairSeparation::apart ? PairSeparation::apart : PairSeparation::fails;
      if (outcome == PairSeparation::fails) f = {exact.t, pair_condition(q), exact.value, 0};
    } else if (c0[i].exact && c0[j].exact && c1[i].exact && c1[j].exact) {
      outcome = exact_distance(minus(*c0[i].exact, *c0[j].exact), minus(*c1[i].exact, *c1[j].exact), 4 * r2, f);
    } else {
      const RationalPoint change = minus(minus(c1[i].contact, c0[i].contact), minus(c1[j].contact, c0[j].contact));
      options.escalate([&](slong prec) {
        piece.highest = std::max(piece.highest, static_cast<long>(prec));
        const Ball radius = sqrt(Ball::of(r2, prec), prec), four_r2 = mul(Ball(4), Ball::of(r2, prec), prec);
        const BallPoint a0 = centre_ball(c0[i], radius, prec), b0 = centre_ball(c0[j], radius, prec);
        const BallPoint a1 = centre_ball(c1[i], radius, prec), b1 = centre_ball(c1[j], radius, prec);
        outcome = ball_distance({sub(a0.x, b0.x, prec), sub(a0.y, b0.y, prec)},
                                {sub(a1.x, b1.x, prec), sub(a1.y, b1.y, prec)}, change, four_r2, prec, f);
        return outcome != PairSeparation::undecided;
      });
      if (outcome == PairSeparation::undecided) {
        // Square roots the balls cannot see past (exactly 2r apart, say): decided exactly.
        const StageSeparation exact =
            stage_separation(contact_centre(problem, start[i]), contact_centre(problem, start[j]),
                             contact_centre(problem, end[i]), contact_centre(problem, end[j]), r2);
        if (exact.outcome == PairSeparation::apart) outcome = PairSeparation::apart;
        if (exact.outcome == PairSeparation::fails) {
          outcome = PairSeparation::fails;
          f = {exact.t, pair_condition(q), exact.value, 0};
        }
      }
    }
    if (outcome == PairSeparation::fails) consider(f);
    if (outcome == PairSeparation::undecided && !piece.open)
      piece.open = Degeneracy{0, Rational(0), Rational(1), pair_condition(q), piece.highest, "", std::nullopt};
  }
  return piece;
}

Grasp canonical(const Problem& problem, Grasp g) {
  for (FingerPosition& f : g) f = canonical_contact(problem.polygon, f);
  return g;
}

}  // namespace

RegraspAnswer ExactChecker::check_contact_stage(const Stage& stage) const {
  const Problem& problem = this->problem();
  if (!problem.polygon.is_convex()) {
    require_on_locus(geometry(), stage, options_);
    if (stage.meets_notch()) return decide_notch_route_stage(geometry(), stage, options_);
  }
  // The pieces between the routed movers' leg ends: on each every finger stays on one feature
  // (any other stage is one piece).
  const std::vector<Rational> cuts = stage.leg_cuts();
  // Each finger over [t0, t1] as a PieceCentre: for a route, from its leg's own affine terms
  // (so that the piece's ends interpolate it exactly); otherwise the contact moves on one edge
  // and the direction stays.
  auto piece_finger = [&](const StageFinger& f, const Rational& t0, const Rational& t1) {
    PieceFinger out;
    out.moves = f.moves();
    if (out.moves && f.travel->route) {
      const ContactRoute& route = *f.travel->route;
      Rational tau0, tau1, mid_tau;
      const std::size_t k = route.leg_of((t0 + t1) / 2, mid_tau);
      const long m = static_cast<long>(route.legs.size());
      tau0 = t0 * m - static_cast<long>(k), tau1 = t1 * m - static_cast<long>(k);
      const ContactLeg& leg = route.legs[k];
      if (leg.arc) {
        const RationalPoint& v = problem.polygon.exact_vertex(leg.index);
        auto d = [&](const Rational& tau) {
          return RationalPoint{(1 - tau) * leg.d0.x + tau * leg.d1.x, (1 - tau) * leg.d0.y + tau * leg.d1.y};
        };
        out.centre = {v, v, d(tau0), d(tau1)};
        out.turns = true;
      } else {
        const RationalPoint u = exact_outward_normal(problem.polygon, leg.index);
        out.centre = {exact_contact_point(problem.polygon, leg.at(problem.polygon, tau0)),
                      exact_contact_point(problem.polygon, leg.at(problem.polygon, tau1)), u, u};
      }
      return out;
    }
    const ContactCentre a = contact_centre(problem, f.at(t0));
    out.centre = {a.contact, exact_contact_point(problem.polygon, f.at(t1)), a.outward, a.outward};
    return out;
  };
  // One description per point (a junction as its segment's end): see canonical_contact.
  std::optional<Failure> first;
  std::optional<Degeneracy> open;
  long highest = 0;
  int sign = 0;
  for (std::size_t k = 0; k + 1 < cuts.size() && !first; ++k) {
    const Rational &t0 = cuts[k], &t1 = cuts[k + 1];
    std::array<PieceFinger, 4> fingers;
    for (int i = 0; i < 4; ++i) fingers[i] = piece_finger(stage.fingers[i], t0, t1);
    Piece piece =
        decide_piece(problem, options_, canonical(problem, stage.at(t0)), canonical(problem, stage.at(t1)), fingers);
    highest = std::max(highest, piece.highest);
    if (k == 0) sign = piece.sign;
    if (piece.first) {
      // The piece's local instants on the stage.
      first = piece.first;
      first->t = t0 + first->t * (t1 - t0);
      if (first->before) first->before = t0 + *first->before * (t1 - t0);
      if (first->root) {
        // p(s) with s = (t − t0)/(t1 − t0): the same zero in the stage's time.
        IrrationalZero& z = *first->root;
        z.polynomial = z.polynomial.of_affine(1 / (t1 - t0), -t0 / (t1 - t0));
        z.lo = t0 + z.lo * (t1 - t0), z.hi = t0 + z.hi * (t1 - t0);
      }
    }
    if (piece.open && !open) {
      open = piece.open;
      open->t0 = t0;
      open->t1 = t1;
    }
  }
  if (first) {
    Witness w;
    w.t = to_double(first->t);
    w.t_exact = first->t;
    if (first->root) {
      AlgebraicInstant& at = w.root_of.emplace();
      for (int k = 0; k <= first->root->polynomial.degree(); ++k)
        at.polynomial.push_back(first->root->polynomial.coefficient(k));
      at.lo = first->root->lo, at.hi = first->root->hi;
      w.t = to_double(first->root->hi), w.t_exact = at.hi;
    }
    w.precision = first->precision;
    w.enclosure = first->enclosure;
    if (first->before) w.sign_change = SignChange{*first->before, first->before_sign, first->before_value, 0};
    if (is_cofactor(first->condition)) {
      w.reason = FailureReason::form_closure;
      w.cofactor = cofactor_of(first->condition);
    } else {
      w.reason = FailureReason::finger_overlap;
      w.fingers = fingers_of(first->condition);
    }
    return RegraspAnswer::invalid(w);
  }
  RegraspAnswer answer;
  if (open) {
    answer.verdict = Verdict::degenerate;
    answer.degeneracy = open;
    return answer;
  }
  answer.verdict = Verdict::valid;
  answer.certificate = Certificate{{CertifiedStage{0, sign, {{0.0, 1.0}}, highest}}, std::nullopt};
  return answer;
}

}  // namespace regrasp::exact
