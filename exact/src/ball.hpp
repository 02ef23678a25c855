// Rigorous real enclosures (Arb balls) with the few operations the exact backend needs.
//
// Why Arb: it gives ball arithmetic on MPFR-style floats with rigorous sin, cos, atan2, sqrt
// and π at any precision, fast at low precision, and a ball is a cheap value type; MPFI offers
// the same guarantees but is slower and is kept for the independent re-checker in tests/.
#pragma once

#include <arb.h>

#include <array>
#include <string>

#include "regrasp/model/form_closure.hpp"
#include "regrasp/model/rational.hpp"

namespace regrasp::exact {

/// An Arb ball [m ± r]: the true value lies inside. RAII owner of an arb_t that also carries the
/// working precision it was computed at, so that the operators below know theirs (as an mpfr_t
/// carries its precision): a result of `op(a, b, prec)` has `prec`; an exact ball (a small
/// integer, an exact double) has none and takes its partner's.
class Ball {
 public:
  Ball() { arb_init(x_); }
  explicit Ball(long v) : Ball() { arb_set_si(x_, v); }
  Ball(const Ball& o) : Ball() {
    arb_set(x_, o.x_);
    prec_ = o.prec_;
  }
  Ball& operator=(const Ball& o) {
    arb_set(x_, o.x_);
    prec_ = o.prec_;
    return *this;
  }
  Ball(Ball&& o) noexcept : Ball() {
    arb_swap(x_, o.x_);
    prec_ = o.prec_;
  }
  Ball& operator=(Ball&& o) noexcept {
    arb_swap(x_, o.x_);
    prec_ = o.prec_;
    return *this;
  }
  ~Ball() { arb_clear(x_); }

  /// The precision it was computed at, in bits; 0 for an exact ball.
  slong precision() const { return prec_; }
  /// Records the precision of the arithmetic that made it.
  Ball& at_precision(slong prec) {
    prec_ = prec;
    return *this;
  }

  /// The enclosure of an exact rational at `prec` bits.
  static Ball of(const Rational& q, slong prec);
  /// The enclosure of the exact double `d`.
  static Ball of_double(double d);
  /// [lo, hi] for exact doubles lo ≤ hi.
  static Ball between(double lo, double hi);

  arb_ptr get() { return x_; }
  arb_srcptr get() const { return x_; }

  bool positive() const { return arb_is_positive(x_) != 0; }
  bool negative() const { return arb_is_negative(x_) != 0; }
  /// Exactly zero (radius 0): every input in the input balls gives zero.
  bool exactly_zero() const { return arb_is_zero(x_) != 0; }
  /// The certified sign: zero for an exact zero, `undecided` when the ball holds zero and more.
  Sign sign() const {
    return exactly_zero() ? Sign::zero : positive() ? Sign::positive : negative() ? Sign::negative : Sign::undecided;
  }
  /// Lower and upper bounds rounded outward to double.
  double lower() const;
  double upper() const;
  double mid() const;
  /// "[m +/- r]" with `digits` significant digits.
  std::string text(slong digits = 12) const;

 private:
  arb_t x_;
  slong prec_ = 0;
};

// Arithmetic at `prec` bits, each result enclosing the exact result of the enclosed inputs.
Ball add(const Ball& a, const Ball& b, slong prec);
Ball sub(const Ball& a, const Ball& b, slong prec);
Ball mul(const Ball& a, const Ball& b, slong prec);
Ball div(const Ball& a, const Ball& b, slong prec);
Ball neg(const Ball& a);
Ball sqrt(const Ball& a, slong prec);
Ball atan2(const Ball& y, const Ball& x, slong prec);
void sin_cos(Ball& s, Ball& c, const Ball& x, slong prec);
Ball pi(slong prec);
/// The smallest ball holding both.
Ball hull(const Ball& a, const Ball& b, slong prec);
/// a ∩ [lo, hi]; false when empty.
bool intersect(Ball& out, const Ball& a, const Ball& lo, const Ball& hi, slong prec);

/// The operators work at the higher of the operands' precisions (an exact operand takes the
/// other's; two exact ones work at kExactOperandsPrecision), so that an expression written once
/// over a number type (form_closure.hpp's cofactors, the collision predicates) runs on balls.
inline constexpr slong kExactOperandsPrecision = 64;
inline slong working_precision(const Ball& a, const Ball& b) {
  const slong p = a.precision() > b.precision() ? a.precision() : b.precision();
  return p > 0 ? p : kExactOperandsPrecision;
}
inline Ball operator+(const Ball& a, const Ball& b) { return add(a, b, working_precision(a, b)); }
inline Ball operator-(const Ball& a, const Ball& b) { return sub(a, b, working_precision(a, b)); }
inline Ball operator*(const Ball& a, const Ball& b) { return mul(a, b, working_precision(a, b)); }
inline Ball operator-(const Ball& a) { return neg(a); }

/// Balls at one working precision as the number type of the collision predicates
/// (decide/body_collision.hpp's CollisionArithmetic).
struct BallArith {
  slong prec;
  Ball of(const Rational& q) const { return Ball::of(q, prec); }
  Sign sign(const Ball& b) const { return b.sign(); }
  std::array<double, 2> bounds(const Ball& b) const { return {b.lower(), b.upper()}; }
};

}  // namespace regrasp::exact
