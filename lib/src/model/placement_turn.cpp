// The turn of a motion between placements (docs/model.md §10), its whole turns decided exactly.
//
// Under the shorter rotation Δθ = θ_b − θ_a − 2πk for the whole k that brings it into [−π, π],
// that is k = ⌊(θ_b − θ_a)/(2π) + 1/2⌋. θ_b − θ_a is rational (the doubles' exact values) and π
// is irrational, so the quotient plus 1/2 is never whole: k is unique (no tie at ±π) and an
// enclosure of π fine enough always settles it. A double filter settles it first where the
// quotient is far from a half-integer; MPFR's π at rising precision settles the rest (the
// reduction in double alone, std::remainder on the rounded difference, took the wrong k for
// θ_a = −1.5707963267948966, θ_b = 1.5707963267948968: the exact difference is π + 9.96e-17).
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "mpfr_bounds.hpp"
#include "regrasp/model/placement.hpp"

namespace regrasp {
namespace {

using model_detail::Bounds;

constexpr double kTwoPi = 2 * std::numbers::pi;  // 2·fl(π), exactly

// k in double where the double quotient settles it, else nothing. With hi + lo = θ_b − θ_a
// exactly (TwoSum) and x = fl(hi / kTwoPi): |x − (θ_b − θ_a)/(2π)| ≤ |hi|·|1/kTwoPi − 1/(2π)|
// + |x|·2^-53 + |lo|/(2π) < |hi|·2^-55 + |x|·2^-51 + |lo|, and the half-integer's distance
// from x is computed within 2^-50; k is certain when that distance exceeds their sum.
std::optional<double> filtered_wraps(double theta_a, double theta_b) {
  const double hi = theta_b - theta_a;
  if (!(std::fabs(hi) <= 0x1p40)) return std::nullopt;
  const double b_part = hi + theta_a, a_part = hi - b_part;
  const double lo = (theta_b - b_part) + (-theta_a - a_part);
  const double x = hi / kTwoPi, whole = std::floor(x);
  const double error = std::fabs(hi) * 0x1p-55 + std::fabs(x) * 0x1p-51 + std::fabs(lo) + 0x1p-50;
  if (std::fabs(x - (whole + 0.5)) <= error) return std::nullopt;
  return x - whole > 0.5 ? whole + 1 : whole;
}

// k from π enclosed at rising precision. It ends (the quotient plus 1/2 is never whole); the
// bound only guards against a broken MPFR.
mpz_class exact_wraps(const Rational& difference) {
  const auto bits = static_cast<mpfr_prec_t>(mpz_sizeinbase(difference.get_num().get_mpz_t(), 2));
  for (mpfr_prec_t prec = 128 + bits; prec <= (mpfr_prec_t{1} << 24); prec *= 2) {
    Bounds two_pi(prec), quotient(prec);
    two_pi.set_pi();
    two_pi.scale(2);
    quotient.set_quotient(difference, two_pi);
    quotient.add_half();
    if (const std::optional<mpz_class> k = quotient.floor()) return *k;
  }
  throw std::logic_error("turn: the whole turns were not settled with π at 2^24 bits");
}

mpz_class wraps(const Placement& a, const Placement& b, const Rational& difference) {
  if (const std::optional<double> k = filtered_wraps(a.theta, b.theta)) return mpz_class(*k);
  return exact_wraps(difference);
}

// θ_b − θ_a − 2πk, rigorously.
Bounds turn_bounds(const Rational& difference, const mpz_class& k) {
  const mpfr_prec_t prec = 128 + static_cast<mpfr_prec_t>(mpz_sizeinbase(k.get_mpz_t(), 2));
  Bounds turn(prec);
  turn.set(difference);
  if (sgn(k) != 0) {
    Bounds whole_turns(prec);
    whole_turns.set_pi();
    whole_turns.scale(2 * k);
    turn.subtract(whole_turns);
  }
  return turn;
}

Rational difference_of(const Placement& a, const Placement& b) {
  return exact_rational(b.theta) - exact_rational(a.theta);
}

}  // namespace

double turn_value(const Placement& a, const Placement& b, Interpolation rotation) {
  const double d = b.theta - a.theta;
  if (rotation == Interpolation::direct) return d;
  // Where the filter settles k, x and the exact quotient lie on one side of every
  // half-integer, and so does hi / kTwoPi (within |x|·2^-53 of x): std::remainder's whole number,
  // the one nearest hi / kTwoPi, is k. Its result is then the samples' turn as it was before k
  // was decided exactly; elsewhere Δθ is rounded from its enclosure.
  if (filtered_wraps(a.theta, b.theta)) return std::remainder(d, kTwoPi);
  const Rational difference = difference_of(a, b);
  return turn_bounds(difference, wraps(a, b, difference)).nearest();
}

Turn turn_between(const Placement& a, const Placement& b, Interpolation rotation) {
  const Rational difference = difference_of(a, b);
  const Bounds turn =
      turn_bounds(difference, rotation == Interpolation::shortest ? wraps(a, b, difference) : mpz_class(0));
  return {turn_value(a, b, rotation), {turn.lower(), turn.upper()}};
}

}  // namespace regrasp
