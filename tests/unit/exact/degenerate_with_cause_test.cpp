// docs/model.md §8's guarantee: the exact backend answers `degenerate` only where the truth
// hinges on an exact zero it cannot name. Each case here once came back degenerate (or took
// seconds) although its truth is clear; each answer is re-checked independently
// (tests/recheck/), and the verdict-only path a grasp graph takes agrees with the full one.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <random>
#include <string>

#include "algebraic_separation.hpp"
#include "model_fixtures.hpp"
#include "recheck.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/io/answer_json.hpp"
#include "regrasp/io/builtin_data.hpp"
#include "regrasp/io/oracle.hpp"
#include "regrasp/model/finger_mapping.hpp"
#include "regrasp/plan/random_grasps.hpp"

namespace regrasp {
namespace {

using nlohmann::json;

const json kRectangle = json::parse(R"([[0, 0], [4, 0], [4, 2], [0, 2]])");

json exact_answer(const json& query) {
  const exact::ExactBackend backend;
  Oracle oracle(backend);
  return oracle.answer(query);
}

json regrasp_query(const json& polygon, const json& radius, const json& from, const json& to) {
  return {{"query", "regrasp"},   {"polygon", polygon}, {"radius", radius},
          {"method", "parallel"}, {"from", from},       {"to", to}};
}

// One finger per edge of the rectangle [0,4]×[0,2] with r = 1/10, by arc length (docs/model.md §2).
json one_per_edge(double xb, double yr, double xt, double yl) {
  const double q = std::numbers::pi / 20, L = 12 + 4 * q;
  return {xb / L, (4 + q + yr) / L, (6 + 2 * q + 4 - xt) / L, (10 + 3 * q + 2 - yl) / L};
}

void expect_rechecks(const json& query, const json& answer) {
  EXPECT_EQ(recheck::check_answer(recheck::read_query(query), answer), "") << answer.dump();
}

// Exact contacts, r = d/25 = 2√5/25 irrational: fingers 1–3 stand, so every separation of a
// standing pair is constant, its change exactly zero (balls for it would only shrink to zero).
TEST(DegenerateWithCause, ContactRegraspsWithConstantSeparationsAreValid) {
  const json from = json::parse(
      R"([{"edge":0,"lambda":"1/4"},{"edge":1,"lambda":"3/4"},{"edge":2,"lambda":"1/4"},{"edge":3,"lambda":"3/4"}])");
  const json to = json::parse(
      R"([{"edge":0,"lambda":"1/3"},{"edge":1,"lambda":"3/4"},{"edge":2,"lambda":"1/4"},{"edge":3,"lambda":"3/4"}])");
  const json q = regrasp_query(kRectangle, {{"factor", 25}}, from, to);
  const json a = exact_answer(q);
  EXPECT_EQ(a["verdict"], "valid");
  expect_rechecks(q, a);
}

// Exact contacts whose centres are exactly 2r apart on different edges: c_0 = (3.98, −0.1) and
// c_1 = (4.1, 0.06), |c_0 − c_1|² = 0.12² + 0.16² = 0.04 = 4r². Touching: infeasible, decided in
// the algebraic numbers the centres are (balls would shrink around zero for ever). The regrasp
// ending there fails at t = 1 with the same pair: the two paths agree.
TEST(DegenerateWithCause, ExactContactsExactlyTwoRApartOverlap) {
  const json grasp = json::parse(
      R"([{"edge":0,"lambda":"199/200"},{"edge":1,"lambda":"3/100"},{"edge":2,"lambda":"3/4"},{"edge":3,"lambda":"1/2"}])");
  const json a = exact_answer({{"query", "grasp"}, {"polygon", kRectangle}, {"radius", "1/10"}, {"grasp", grasp}});
  EXPECT_EQ(a["verdict"], "invalid");
  EXPECT_EQ(a["feasible"], false);
  EXPECT_EQ(a["form_closure"], true);
  EXPECT_EQ(a["overlapping_fingers"], json({0, 1}));
  json from = grasp;
  from[0]["lambda"] = "3/4";
  const json q = regrasp_query(kRectangle, "1/10", from, grasp);
  const json r = exact_answer(q);
  ASSERT_EQ(r["verdict"], "invalid");
  EXPECT_EQ(r["witness"]["t_exact"], "1");
  EXPECT_EQ(r["witness"]["fingers"], json({0, 1}));
  expect_rechecks(q, r);
}

// The square [0,4]²: fingers at x = a (bottom), y = b (right), x = c (top), y = d (left) push
// along the lines x = a, y = b, x = c, y = d, which meet in one point when a = c and b = d. From
// (1, 3, 3, 1) to (2.35, 1.65, 1.65, 2.35) both differences reach zero at t = 20/27 (up to the
// doubles' rounding), and the cofactors go from (2, 2, 2, 2) to −0.7: they change sign within a
// window far narrower than any subdivision, so no instant with two certified opposite signs is
// found — but the two certified signs at the ends prove a zero in between: invalid.
TEST(DegenerateWithCause, ASignChangeProvesInvalidity) {
  const double r = 0.1, L = 16 + 2 * std::numbers::pi * r, arc = std::numbers::pi * r / 2;
  auto s = [&](int edge, double lambda) { return (4 * edge + 4 * lambda + edge * arc) / L; };
  auto grasp = [&](double a, double b, double c, double d) {
    return json{s(0, a / 4), s(1, b / 4), s(2, (4 - c) / 4), s(3, (4 - d) / 4)};
  };
  const json square = json::parse(R"([[0, 0], [4, 0], [4, 4], [0, 4]])");
  const json q = regrasp_query(square, "1/10", grasp(1, 3, 3, 1), grasp(2.35, 1.65, 1.65, 2.35));
  const json a = exact_answer(q);
  ASSERT_EQ(a["verdict"], "invalid") << a.dump();
  const json& w = a["witness"];
  ASSERT_TRUE(w.contains("sign_change")) << a.dump();
  EXPECT_EQ(w["reason"], "form_closure");
  EXPECT_EQ(w["sign_change"]["t_exact"], "0");
  EXPECT_EQ(w["sign_change"]["sign"], 1);
  expect_rechecks(q, a);
  // The re-checker refuses the proof with the wrong sign, or with the later instant at the start.
  json wrong_sign = a;
  wrong_sign["witness"]["sign_change"]["sign"] = -1;
  EXPECT_NE(recheck::check_answer(recheck::read_query(q), wrong_sign), "");
  json wrong_instant = a;
  wrong_instant["witness"]["t_exact"] = "1/1000";
  EXPECT_NE(recheck::check_answer(recheck::read_query(q), wrong_instant), "");
}

// Fingers 1 and 3 move in exact lockstep with their normal lines 1e-15 apart: cofactor 0 stays
// within about 1e-15 of zero all along. No range enclosure certifies its sign; the ends do, in
// balls, and with every moving finger on a segment the cofactor is affine in t
// (proofs/affine_cofactors.md): their common sign holds throughout. It was degenerate after
// 200 000 range enclosures (seconds); now both directions are valid.
TEST(DegenerateWithCause, ConstantCofactorsAreDecidedByTheirEnds) {
  const json c = one_per_edge(1, 1.0, 3, 1.0 - 1e-15), d = one_per_edge(1.3, 1.3, 2.6, 1.3 - 1e-15);
  for (const auto& [from, to] : {std::pair{c, d}, std::pair{d, c}}) {
    const json q = regrasp_query(kRectangle, "1/10", from, to);
    const json a = exact_answer(q);
    EXPECT_EQ(a["verdict"], "valid") << a.dump();
    expect_rechecks(q, a);
  }
}

// An end about 1e-13 from losing form closure: the same verdict forwards and backwards. (The
// issue's own case, degenerate one way and valid the other, was not reproduced by this
// construction, which was valid both ways before the end rule in balls too; it guards the
// symmetry, ConstantCofactorsAreDecidedByTheirEnds the mechanism.)
TEST(DegenerateWithCause, AnEndNearAZeroGivesOneVerdictBothWays) {
  const json a = one_per_edge(1, 1.2, 3, 1.0), b = one_per_edge(1.2, 1.1, 2.8, 1.1 - 1e-13);
  const json forwards = exact_answer(regrasp_query(kRectangle, "1/10", a, b));
  const json backwards = exact_answer(regrasp_query(kRectangle, "1/10", b, a));
  EXPECT_EQ(forwards["verdict"], "valid");
  EXPECT_EQ(backwards["verdict"], forwards["verdict"]);
}

// The algebra of exact separations (algebraic_separation.hpp) on hand-made centres: the same
// contact with opposite outward directions (1, 1) and (−1, −1), |u| = √2: the centres are
// r√2 · (1, 1) apart, exactly 2r, with irrational coordinates.
TEST(DegenerateWithCause, AlgebraicSeparationsAreExact) {
  using exact::ContactCentre;
  using exact::StageSeparation;
  const Rational r2(1, 100);
  const ContactCentre a{{0, 0}, {1, 1}}, b{{0, 0}, {-1, -1}};
  EXPECT_EQ(exact::separation_sign(a, b, r2), 0);
  const ContactCentre far{{1, 0}, {-1, -1}};
  EXPECT_EQ(exact::separation_sign(a, far, r2), 1);
  // a moves from (−1, 1) to (1, −1), along (1, −1) ⟂ (1, 1): |Δ(t)|² − 4r² = 2(2t − 1)², a touch
  // at t = 1/2 only; from (−1, 1) to (2, −2) the touch is at t = 1/3.
  const ContactCentre a0{{-1, 1}, {1, 1}}, a1{{1, -1}, {1, 1}}, a2{{2, -2}, {1, 1}};
  const StageSeparation half = exact::stage_separation(a0, b, a1, b, r2);
  EXPECT_EQ(half.outcome, exact::PairSeparation::fails);
  EXPECT_EQ(half.t, Rational(1, 2));
  EXPECT_EQ(half.value, "0");
  const StageSeparation third = exact::stage_separation(a0, b, a2, b, r2);
  EXPECT_EQ(third.outcome, exact::PairSeparation::fails);
  EXPECT_EQ(third.t, Rational(1, 3));
  // Passing by at distance 0.3 > 2r: apart.
  const ContactCentre c0{{-1, Rational(13, 10)}, {0, 1}}, c1{{1, Rational(13, 10)}, {0, 1}}, o{{0, 0}, {0, -1}};
  EXPECT_EQ(exact::stage_separation(c0, o, c1, o, r2).outcome, exact::PairSeparation::apart);
}

// Two fingers within their edges whose separation dips below 2r by 2^-9000 at t* = 1/3 (a
// finger passing one that stands, its contact 2^-9000 below the other's line): the stretch
// within 2r is about 2^-4500 wide, far narrower than the bisection's 2^-64, and t* is no halving
// point; a rational close enough to t* (CORE's approximation of it) names the loss.
TEST(DegenerateWithCause, ALossNarrowerThanTheBisectionIsNamed) {
  using exact::ContactCentre;
  using exact::StageSeparation;
  const Rational e = Rational(1) / Rational(mpz_class(1) << 9000);
  const ContactCentre a0{{-1, -e}, {0, 1}}, a1{{2, -e}, {0, 1}}, b{{0, 0}, {0, -1}};
  const StageSeparation loss = exact::stage_separation(a0, b, a1, b, Rational(1, 100));
  ASSERT_EQ(loss.outcome, exact::PairSeparation::fails);
  EXPECT_LT(std::fabs(to_double(loss.t) - 1.0 / 3), 1e-9);
  const Rational& t = loss.t;
  const ContactCentre at{{-1 + 3 * t, -e}, {0, 1}};
  EXPECT_LT(exact::separation_sign(at, b, Rational(1, 100)), 0);
}

// A finger turning at the vertex (0, 0), its outward direction from (0, −1) to d1, against a
// finger moving on a line (moving_separation): the separation is an algebraic function of s.
// With the mover's outward direction (1, −1), the centres differ by the mover's contact c where
// the turning direction is (1, −1) too; there c = (1/5, −1/5) is 2r from the vertex for
// r² = 1/50, and both c' and the turning centre's velocity are along (1, 1) ⟂ c, so q' = 0: a
// touch, the least separation (checked numerically).
TEST(DegenerateWithCause, SeparationsOfATurningFingerFromAMovingOneAreExact) {
  using exact::MovingSeparation;
  using exact::PieceCentre;
  const Rational r2(1, 50);
  const RationalPoint vertex{0, 0};
  // d1 = (1, 0): the direction is (1, −1) at s = 1/2; the contact (1/5, −1/5) + (s − 1/2)(1, 1).
  auto expect_touch = [&](const PieceCentre& turning, const PieceCentre& mover, const Rational& at) {
    const MovingSeparation touch = exact::moving_separation(turning, mover, r2);
    EXPECT_EQ(touch.outcome, exact::PairSeparation::fails);
    EXPECT_EQ(touch.t, at);
    EXPECT_EQ(touch.value, "0");
  };
  expect_touch({vertex, vertex, {0, -1}, {1, 0}},
               {{Rational(-3, 10), Rational(-7, 10)}, {Rational(7, 10), Rational(3, 10)}, {1, -1}, {1, -1}},
               Rational(1, 2));
  // d1 = (2, 0): (1, −1) at s = 1/3, not dyadic; the touch is named as the simplest rational of
  // the narrowest range.
  const PieceCentre turning_third{vertex, vertex, {0, -1}, {2, 0}};
  const PieceCentre mover_third{
      {Rational(-2, 15), Rational(-8, 15)}, {Rational(13, 15), Rational(7, 15)}, {1, -1}, {1, -1}};
  expect_touch(turning_third, mover_third, Rational(1, 3));
  // The same path moved out by 2^-30 along (1, −1): apart by about 7.5e-10 in q at the least.
  const Rational e = Rational(1) / Rational(mpz_class(1) << 30);
  const PieceCentre mover_near{
      {mover_third.c0.x + e, mover_third.c0.y - e}, {mover_third.c1.x + e, mover_third.c1.y - e}, {1, -1}, {1, -1}};
  EXPECT_EQ(exact::moving_separation(turning_third, mover_near, r2).outcome, exact::PairSeparation::apart);
  // Moved in by 2^-30: overlapping about the same instant.
  const PieceCentre mover_in{
      {mover_third.c0.x - e, mover_third.c0.y + e}, {mover_third.c1.x - e, mover_third.c1.y + e}, {1, -1}, {1, -1}};
  const MovingSeparation in = exact::moving_separation(turning_third, mover_in, r2);
  ASSERT_EQ(in.outcome, exact::PairSeparation::fails);
  EXPECT_LT(std::fabs(to_double(in.t) - 1.0 / 3), 1e-3);
  // r = 1/10 and a mover on the line x = 3/20 (centre x = 1/4) from y = −3/10 to 3/10: both
  // ends apart (q ≈ 0.064 and 0.072), within 2r in between (q ≈ −0.003 near s = 0.47).
  const PieceCentre turning{vertex, vertex, {0, -1}, {1, 0}};
  const PieceCentre line{{Rational(3, 20), Rational(-3, 10)}, {Rational(3, 20), Rational(3, 10)}, {1, 0}, {1, 0}};
  const MovingSeparation through = exact::moving_separation(turning, line, Rational(1, 100));
  ASSERT_EQ(through.outcome, exact::PairSeparation::fails);
  EXPECT_GT(through.t, 0);
  EXPECT_LT(through.t, 1);
  EXPECT_LT(std::stod(through.value.substr(through.value.find_first_of("-0123456789"))), 0);
  // Far from the vertex (the mover's centre at x = 1): apart at once.
  const PieceCentre far{{Rational(9, 10), Rational(-3, 10)}, {Rational(9, 10), Rational(3, 10)}, {1, 0}, {1, 0}};
  EXPECT_EQ(exact::moving_separation(turning, far, Rational(1, 100)).outcome, exact::PairSeparation::apart);
}

// The same pairs decided algebraically (proofs/contact_routes.md, claim 6): the separation
// squared out to a polynomial, its zeros isolated, q's sign at each decided exactly. The touches
// at 1/2 and 1/3 are named, the near miss 2^-30 outside is apart, the one 2^-30 inside and the
// line through fail just after q's first zero, where q < 0.
TEST(DegenerateWithCause, TurningAgainstMovingSeparationsAreDecidedAlgebraically) {
  using exact::MovingSeparation;
  using exact::PieceCentre;
  const RationalPoint vertex{0, 0};
  auto decide = [](const PieceCentre& turning, const PieceCentre& mover, const Rational& r2) {
    return exact::algebraic_moving_separation(turning, mover, r2);
  };
  const Rational r2(1, 50);
  const PieceCentre half{vertex, vertex, {0, -1}, {1, 0}};
  const MovingSeparation at_half =
      decide(half, {{Rational(-3, 10), Rational(-7, 10)}, {Rational(7, 10), Rational(3, 10)}, {1, -1}, {1, -1}}, r2);
  EXPECT_EQ(at_half.outcome, exact::PairSeparation::fails);
  EXPECT_EQ(at_half.t, Rational(1, 2));
  EXPECT_EQ(at_half.value, "0");
  const PieceCentre turning_third{vertex, vertex, {0, -1}, {2, 0}};
  const PieceCentre mover_third{
      {Rational(-2, 15), Rational(-8, 15)}, {Rational(13, 15), Rational(7, 15)}, {1, -1}, {1, -1}};
  const MovingSeparation at_third = decide(turning_third, mover_third, r2);
  EXPECT_EQ(at_third.outcome, exact::PairSeparation::fails);
  EXPECT_EQ(at_third.t, Rational(1, 3));
  EXPECT_EQ(at_third.value, "0");
  const Rational e = Rational(1) / Rational(mpz_class(1) << 30);
  auto shifted = [&](const Rational& k) {
    return PieceCentre{
        {mover_third.c0.x + k, mover_third.c0.y - k}, {mover_third.c1.x + k, mover_third.c1.y - k}, {1, -1}, {1, -1}};
  };
  EXPECT_EQ(decide(turning_third, shifted(e), r2).outcome, exact::PairSeparation::apart);
  // 2^-70 off: q, about 2^-70 at its least, is within a first enclosure's width of 0 near
  // zeros of the squared-out polynomial, as the mirror factor is; narrower ranges settle it.
  const Rational tiny = Rational(1) / Rational(mpz_class(1) << 70);
  EXPECT_EQ(decide(turning_third, shifted(tiny), r2).outcome, exact::PairSeparation::apart);
  const MovingSeparation tiny_in = decide(turning_third, shifted(-tiny), r2);
  ASSERT_EQ(tiny_in.outcome, exact::PairSeparation::fails);
  EXPECT_LT(exact::separation_sign(turning_third.at(tiny_in.t), shifted(-tiny).at(tiny_in.t), r2), 0);
  const MovingSeparation in = decide(turning_third, shifted(-e), r2);
  ASSERT_EQ(in.outcome, exact::PairSeparation::fails);
  EXPECT_LT(std::fabs(to_double(in.t) - 1.0 / 3), 1e-3);
  EXPECT_LT(exact::separation_sign(turning_third.at(in.t), shifted(-e).at(in.t), r2), 0);
  const PieceCentre turning{vertex, vertex, {0, -1}, {1, 0}};
  const PieceCentre line{{Rational(3, 20), Rational(-3, 10)}, {Rational(3, 20), Rational(3, 10)}, {1, 0}, {1, 0}};
  const MovingSeparation through = decide(turning, line, Rational(1, 100));
  ASSERT_EQ(through.outcome, exact::PairSeparation::fails);
  EXPECT_LT(exact::separation_sign(turning.at(through.t), line.at(through.t), Rational(1, 100)), 0);
  const PieceCentre far{{Rational(9, 10), Rational(-3, 10)}, {Rational(9, 10), Rational(3, 10)}, {1, 0}, {1, 0}};
  EXPECT_EQ(decide(turning, far, Rational(1, 100)).outcome, exact::PairSeparation::apart);
  // A touch at the dyadic s* = 5/2^22, finer than the zeros' first ranges (2^-20): the direction
  // (s·λ, s − 1) is along (1, −1) at s* for λ = (2^22 − 5)/5, the contact passes (1/5, −1/5)
  // along (1, 1) then; a halving point lands on it.
  const Rational fine(5, 1 << 22), lambda = (1 - fine) / fine;
  const PieceCentre turning_fast{vertex, vertex, {0, -1}, {lambda, 0}};
  const PieceCentre mover_fine{{Rational(1, 5) - fine, Rational(-1, 5) - fine},
                               {Rational(6, 5) - fine, Rational(4, 5) - fine},
                               {1, -1},
                               {1, -1}};
  const MovingSeparation at_fine = decide(turning_fast, mover_fine, r2);
  ASSERT_EQ(at_fine.outcome, exact::PairSeparation::fails);
  EXPECT_LE(exact::separation_sign(turning_fast.at(at_fine.t), mover_fine.at(at_fine.t), r2), 0);
  EXPECT_EQ(at_fine.t, fine);
  EXPECT_EQ(at_fine.value, "0");
  // The same touch at s* = 1/p and 2/p for the prime p = 2^32 + 15, and at 3/2^70 + 1/3: a
  // rational zero of any denominator is named as itself (docs/model.md §8), where a 2^-64 range
  // about 1/p holds simpler rationals.
  const mpz_class p("4294967311");
  for (const Rational& at : {Rational(mpz_class(1), p), Rational(mpz_class(2), p),
                             Rational(Rational(3) / Rational(mpz_class(1) << 70) + Rational(1, 3))}) {
    const PieceCentre turning_at{vertex, vertex, {0, -1}, {(1 - at) / at, 0}};
    const PieceCentre mover_at{
        {Rational(1, 5) - at, Rational(-1, 5) - at}, {Rational(6, 5) - at, Rational(4, 5) - at}, {1, -1}, {1, -1}};
    const MovingSeparation touch = decide(turning_at, mover_at, r2);
    ASSERT_EQ(touch.outcome, exact::PairSeparation::fails) << at;
    EXPECT_EQ(touch.t, at);
    EXPECT_EQ(touch.value, "0");
    EXPECT_FALSE(touch.instant.has_value());
  }
  // The subdivision hands a stalled pair to the algebraic decision: cut short at depth 3 or
  // after 4 ranges, the touch at 1/3 is still named, and the near miss still apart.
  for (const auto& [depth, ranges] : {std::pair{3, 20000}, std::pair{120, 4}}) {
    const MovingSeparation stalled = exact::moving_separation(turning_third, mover_third, r2, depth, ranges);
    EXPECT_EQ(stalled.outcome, exact::PairSeparation::fails);
    EXPECT_EQ(stalled.t, Rational(1, 3));
    EXPECT_EQ(exact::moving_separation(turning_third, shifted(e), r2, depth, ranges).outcome,
              exact::PairSeparation::apart);
  }
  // Two fingers turning at once, at corners 1 apart (r = √2/10): apart, whether the
  // subdivision decides it or, stopped before its first range, the algebra; at corners 2/5
  // apart their centres, 0.4 apart at the start, come within 2r before the end.
  const PieceCentre other_corner{{1, 0}, {1, 0}, {0, -1}, {-1, 0}};
  EXPECT_EQ(exact::moving_separation(half, other_corner, r2, 120, 0).outcome, exact::PairSeparation::apart);
  EXPECT_EQ(exact::moving_separation(half, other_corner, r2).outcome, exact::PairSeparation::apart);
  const PieceCentre near_corner{{Rational(2, 5), 0}, {Rational(2, 5), 0}, {0, -1}, {-1, 0}};
  const MovingSeparation closing = decide(half, near_corner, r2);
  ASSERT_EQ(closing.outcome, exact::PairSeparation::fails);
  EXPECT_LE(exact::separation_sign(half.at(closing.t), near_corner.at(closing.t), r2), 0);
  EXPECT_GT(exact::separation_sign(half.at(closing.t / 2), near_corner.at(closing.t / 2), r2), 0);
  // Two turning fingers with |u_a|² = |u_b|² at every s (the second turning from (−1, 0) to
  // (0, −1)): α = β, one root, not two. At (2/5, 0) they come within 2r mid-piece (q ≈ −0.04)
  // with q ≈ 0.007 at both ends; at (1, 0) they stay apart.
  const PieceCentre mirrored{{Rational(2, 5), 0}, {Rational(2, 5), 0}, {-1, 0}, {0, -1}};
  const MovingSeparation through_mirrored = exact::moving_separation(half, mirrored, r2, 120, 0);
  ASSERT_EQ(through_mirrored.outcome, exact::PairSeparation::fails);
  EXPECT_LT(exact::separation_sign(half.at(through_mirrored.t), mirrored.at(through_mirrored.t), r2), 0);
  const PieceCentre mirrored_far{{1, 0}, {1, 0}, {-1, 0}, {0, -1}};
  EXPECT_EQ(exact::moving_separation(half, mirrored_far, r2, 120, 0).outcome, exact::PairSeparation::apart);
}

// On random pairs (a turning finger at the origin, a finger moving along a line with a fixed
// outward direction or turning at a vertex of its own, r² rational, r/|u| mostly irrational,
// both ends apart), the
// algebraic decision and the subdivision in balls agree on apart or not, and every failing
// instant either names is one where the fingers are at most 2r apart, decided exactly.
TEST(DegenerateWithCause, AlgebraicAndBallSeparationsAgreeOnRandomPairs) {
  using exact::MovingSeparation;
  using exact::PieceCentre;
  std::mt19937 random(20261222);
  auto small = [&](long range) {
    return ratio(static_cast<long>(random() % static_cast<unsigned long>(2 * range + 1)) - range, range);
  };
  const std::array<Rational, 4> radii{Rational(1, 100), Rational(1, 50), Rational(1, 30), Rational(2, 75)};
  int apart = 0, failing = 0, both_turning = 0;
  for (int k = 0; k < 600; ++k) {
    const RationalPoint d0{small(4), small(4)}, d1{small(4), small(4)};
    if (sgn(d0.x * d1.y - d0.y * d1.x) == 0) continue;  // turning through the origin or not at all
    const PieceCentre turning{{0, 0}, {0, 0}, d0, d1};
    const RationalPoint u{small(3), small(3)};
    if (sgn(u.x) == 0 && sgn(u.y) == 0) continue;
    const Rational scale(1, 4);
    // Every third pair: the other finger turns too, at a vertex of its own.
    const RationalPoint c{scale * small(8), scale * small(8)}, e0{small(3), small(3)}, e1{small(3), small(3)};
    const bool both_turn = k % 3 == 2;
    if (both_turn && sgn(e0.x * e1.y - e0.y * e1.x) == 0) continue;
    const PieceCentre mover =
        both_turn ? PieceCentre{c, c, e0, e1} : PieceCentre{c, {scale * small(8), scale * small(8)}, u, u};
    const Rational& r2 = radii[static_cast<std::size_t>(k % 4)];
    if (exact::separation_sign(turning.at(0), mover.at(0), r2) <= 0 ||
        exact::separation_sign(turning.at(1), mover.at(1), r2) <= 0)
      continue;
    const MovingSeparation balls = exact::moving_separation(turning, mover, r2);
    const MovingSeparation algebra = exact::algebraic_moving_separation(turning, mover, r2);
    ASSERT_NE(balls.outcome, exact::PairSeparation::undecided);
    ASSERT_NE(algebra.outcome, exact::PairSeparation::undecided);
    EXPECT_EQ(balls.outcome == exact::PairSeparation::apart, algebra.outcome == exact::PairSeparation::apart)
        << "case " << k;
    for (const MovingSeparation* m : {&balls, &algebra}) {
      if (m->outcome != exact::PairSeparation::fails) continue;
      EXPECT_LE(exact::separation_sign(turning.at(m->t), mover.at(m->t), r2), 0) << "case " << k;
    }
    ++(algebra.outcome == exact::PairSeparation::apart ? apart : failing);
    both_turning += both_turn;
  }
  // Both kinds drawn, and pairs of turning fingers among them.
  EXPECT_GE(apart, 20);
  EXPECT_GE(failing, 20);
  EXPECT_GE(both_turning, 20);
}

// Where the separation of two fingers of a piece, the middle third [1/3, 2/3] of a stage, first
// crosses 2r (apart just before, within 2r just after): the zero of the squared-out polynomial
// there, in the stage's t = (1 + s)/3, and a range holding it.
struct Crossing {
  bool found = false;
  exact::RationalPolynomial phi;
  Rational lo, hi;
};
Crossing crossing_in_middle_third(const exact::PieceCentre& a, const exact::PieceCentre& b, const Rational& r2) {
  const exact::RationalPolynomial n = exact::squarefree_part(exact::separation_polynomial(a, b, r2));
  for (const exact::ZeroRange& z : exact::isolated_zeros(n, Rational(0), Rational(1), Rational(1, 1 << 30)))
    if (exact::sign_at(n, z.hi) != 0 && exact::separation_sign(a.at(z.lo), b.at(z.lo), r2) > 0 &&
        exact::separation_sign(a.at(z.hi), b.at(z.hi), r2) < 0)
      return {true, n.of_affine(Rational(3), Rational(-1)), (1 + z.lo) / 3, (1 + z.hi) / 3};
  return {};
}

// An invalid answer whose witness is fingers 0 and 1 exactly 2r apart at the zero of p in (lo, hi].
json root_of_answer(const json& mapping, const exact::RationalPolynomial& p, const Rational& lo, const Rational& hi) {
  json coefficients = json::array();
  for (int k = 0; k <= p.degree(); ++k) coefficients.push_back(to_string(p.coefficient(k)));
  json w{{"stage", 0},
         {"t", to_double(hi)},
         {"t_exact", to_string(hi)},
         {"reason", "finger_overlap"},
         {"fingers", {0, 1}},
         {"root_of", {{"polynomial", coefficients}, {"interval", {to_string(lo), to_string(hi)}}}}};
  return json{{"verdict", "invalid"}, {"mapping", mapping}, {"witness", w}};
}

// A `root_of` witness (docs/model.md §8) re-checked by the independent checker, which builds
// the pair's squared-out separation itself. On the square [0, 4]² with r = 1/10, finger 0 goes
// from the bottom edge round the corner (4, 0) to the right edge (three legs, the arc for
// t ∈ [1/3, 2/3]) while finger 1 comes down the right edge: during the arc their centres come
// within 2r, crossing it at an irrational instant. That instant, given as the zero of the
// library's separation polynomial, re-checks; the same polynomial shifted, or a range that holds
// no zero, does not.
TEST(DegenerateWithCause, ATouchAtAnIrrationalInstantRechecks) {
  const json query = json::parse(R"({"query":"regrasp","polygon":[[0,0],[4,0],[4,4],[0,4]],"radius":"1/10",
    "method":"parallel","from":[{"edge":0,"lambda":"9/10"},{"edge":1,"lambda":"9/80"},{"edge":2,"lambda":"1/2"},
    {"edge":3,"lambda":"1/2"}],"to":[{"edge":1,"lambda":"1/10"},{"edge":1,"lambda":"3/400"},{"edge":2,"lambda":"1/2"},
    {"edge":3,"lambda":"1/2"}]})");
  const exact::ExactBackend backend;
  Oracle oracle(backend);
  const json answer = oracle.answer(query);
  ASSERT_EQ(answer["mapping"], json::parse("[0,1,2,3]"));
  // The arc leg as one piece: finger 0 at the corner, its outward direction from the bottom
  // edge's (0, −4) to the right edge's (4, 0); finger 1 at y = 9/20 − 21t/50 on x = 4.
  const Rational r2(1, 100);
  const exact::PieceCentre turning{{4, 0}, {4, 0}, {0, -4}, {4, 0}};
  auto y = [](const Rational& t) -> Rational { return Rational(9, 20) - Rational(21, 50) * t; };
  const exact::PieceCentre mover{{4, y(Rational(1, 3))}, {4, y(Rational(2, 3))}, {4, 0}, {4, 0}};
  const Crossing crossing = crossing_in_middle_third(turning, mover, r2);
  ASSERT_TRUE(crossing.found);
  const exact::RationalPolynomial& phi = crossing.phi;
  const Rational &lo = crossing.lo, &hi = crossing.hi;
  auto witness_answer = [&](const exact::RationalPolynomial& p, const Rational& a, const Rational& b) {
    return root_of_answer(answer["mapping"], p, a, b);
  };
  const recheck::Query q = recheck::read_query(query);
  EXPECT_EQ(recheck::check_answer(q, witness_answer(phi, lo, hi)), "");
  const exact::RationalPolynomial shifted = phi + exact::RationalPolynomial(Rational(1) / Rational(mpz_class(1) << 40));
  auto refused_for = [&](const json& a, const std::string& why) {
    const std::string message = recheck::check_answer(q, a);
    EXPECT_NE(message.find(why), std::string::npos) << message;
  };
  refused_for(witness_answer(shifted, lo, hi), "not one of the pair's");
  refused_for(witness_answer(phi, hi, hi + (hi - lo)), "no sign change");
  // The other pair (fingers 0 and 2) is far apart: refused.
  json other = witness_answer(phi, lo, hi);
  other["witness"]["fingers"] = {0, 2};
  refused_for(other, "not one of the pair's");
  // As the oracle writes such a witness (docs/model.md §8 answer fields).
  Witness touch;
  touch.reason = FailureReason::finger_overlap, touch.fingers = {0, 1};
  touch.t_exact = hi, touch.t = to_double(hi);
  touch.root_of = AlgebraicInstant{{Rational(-1), Rational(0), Rational(2)}, Rational(181, 256), Rational(91, 128)};
  const json written = witness_to_json(touch);
  EXPECT_EQ(written["root_of"], json::parse(R"({"polynomial":["-1","0","2"],"interval":["181/256","91/128"]})"));
  EXPECT_EQ(written["fingers"], json::parse("[0,1]"));
}

// The same for two fingers turning at once, at the ends of a short edge: on
// [[0,0],[4,0],[4,3/20],[0,2]] with r = 1/10, finger 0 goes round (4, 0) from the bottom onto the
// short edge while finger 1 comes round (4, 3/20) from the top edge onto it (both arcs for
// t ∈ [1/3, 2/3], counter-clockwise and clockwise), their centres 0.34 apart at the arcs'
// start and 0.15 at their end.
TEST(DegenerateWithCause, ATouchOfTwoTurningFingersRechecks) {
  const json query = json::parse(R"({"query":"regrasp","polygon":[[0,0],[4,0],[4,"3/20"],[0,2]],"radius":"1/10",
    "method":"parallel","mapping":"given","from":[{"edge":0,"lambda":"19/20"},{"edge":2,"lambda":"1/50"},
    {"edge":2,"lambda":"1/2"},{"edge":3,"lambda":"1/2"}],"to":[{"edge":1,"lambda":"1/2"},{"edge":1,"lambda":"9/10"},
    {"edge":2,"lambda":"1/2"},{"edge":3,"lambda":"1/2"}]})");
  const exact::ExactBackend backend;
  Oracle oracle(backend);
  const json answer = oracle.answer(query);
  ASSERT_EQ(answer["mapping"], json::parse("[0,1,2,3]"));
  const Rational r2(1, 100);
  const exact::PieceCentre first{{4, 0}, {4, 0}, {0, -4}, {Rational(3, 20), 0}};
  const exact::PieceCentre second{
      {4, Rational(3, 20)}, {4, Rational(3, 20)}, {Rational(37, 20), 4}, {Rational(3, 20), 0}};
  const Crossing crossing = crossing_in_middle_third(first, second, r2);
  ASSERT_TRUE(crossing.found);
  const recheck::Query q = recheck::read_query(query);
  EXPECT_EQ(recheck::check_answer(q, root_of_answer(answer["mapping"], crossing.phi, crossing.lo, crossing.hi)), "");
  const exact::RationalPolynomial shifted = crossing.phi + exact::RationalPolynomial(Rational(1, 1 << 30));
  EXPECT_NE(recheck::check_answer(q, root_of_answer(answer["mapping"], shifted, crossing.lo, crossing.hi)), "");
}

// The verdicts without proofs (Checker::parallel_verdict, all_orders_verdicts), which a grasp
// graph uses and the exact backend finds by probing for a certain failure first, are those of
// the full answers, on random grasps of every built-in polygon: without prepared grasps, with
// the motion's own (the thesis mapping permutes the end grasp's fingers), and with prepared
// grasps that are not the motion's (they must be ignored, not trusted).
TEST(DegenerateWithCause, VerdictsWithoutProofsAreTheFullAnswersVerdicts) {
  for (const char* name : {"P1", "P2", "P3", "P4"}) {
    const Problem p(*builtin_polygon(name), FingerRadius::relative(Rational(25)));
    const exact::ExactChecker checker(p);
    Rng rng(7);
    const std::vector<Grasp> grasps = generate_valid_grasps(checker, 12, rng, 100000).grasps;
    std::vector<std::unique_ptr<const PreparedGrasp>> prepared;
    for (const Grasp& g : grasps) prepared.push_back(checker.prepare(g));
    ASSERT_NE(prepared.front(), nullptr);
    int permuted = 0;
    for (std::size_t i = 0; i < grasps.size(); ++i)
      for (std::size_t j = i + 1; j < grasps.size(); ++j)
        for (Method method : {Method::parallel, Method::sequential}) {
          const Permutation mapping =
              choose_mapping(grasps[i], grasps[j], Interpolation::shortest, method, MappingRule::thesis);
          permuted += mapping != Permutation{0, 1, 2, 3};
          const RegraspMotion m = RegraspMotion::make(grasps[i], grasps[j], mapping, Interpolation::shortest);
          const std::string what = std::string(name) + " " + std::to_string(i) + "," + std::to_string(j);
          const PreparedEnds own{prepared[i].get(), prepared[j].get()};
          const PreparedEnds wrong{prepared[j].get(), prepared[(j + 1) % grasps.size()].get()};
          if (method == Method::parallel) {
            const Verdict full = checker.check_parallel(m).verdict;
            EXPECT_EQ(checker.parallel_verdict(m), full) << what;
            EXPECT_EQ(checker.parallel_verdict(m, own), full) << what;
            EXPECT_EQ(checker.parallel_verdict(m, wrong), full) << what;
            continue;
          }
          const SequentialAnswer full = checker.check_all_orders(m);
          for (const PreparedEnds ends : {PreparedEnds{}, own, wrong}) {
            const OrderVerdicts fast = checker.all_orders_verdicts(m, ends);
            EXPECT_EQ(fast.verdict, full.verdict) << what;
            EXPECT_EQ(fast.valid_orders, full.valid_orders) << what;
          }
        }
    EXPECT_GT(permuted, 0) << name << ": no pair tried a mapping that permutes the fingers";
  }
}

}  // namespace
}  // namespace regrasp
