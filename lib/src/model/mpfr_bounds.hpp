// Rigorous enclosures in MPFR (directed rounding): the exact contacts' arc lengths
// (contact_route.cpp) and the shorter rotation's whole turns (placement_turn.cpp). Internal to
// regrasp::core.
#pragma once

#include <mpfr.h>

#include <optional>

#include "regrasp/model/rational.hpp"
#include "regrasp/model/polygon.hpp"

namespace regrasp::model_detail {

// Rigorous bounds [lo, hi] in MPFR at one precision (directed rounding throughout).
class Bounds {
 public:
  explicit Bounds(mpfr_prec_t prec) {
    mpfr_init2(lo_, prec);
    mpfr_init2(hi_, prec);
    mpfr_set_zero(lo_, 1);
    mpfr_set_zero(hi_, 1);
  }
  Bounds(Bounds&& other) noexcept {
    mpfr_init2(lo_, mpfr_get_prec(other.lo_));
    mpfr_init2(hi_, mpfr_get_prec(other.hi_));
    mpfr_swap(lo_, other.lo_);
    mpfr_swap(hi_, other.hi_);
  }
  Bounds(const Bounds&) = delete;
  Bounds& operator=(const Bounds&) = delete;
  ~Bounds() {
    mpfr_clear(lo_);
    mpfr_clear(hi_);
  }
  void set(const Rational& q) {
    mpfr_set_q(lo_, q.get_mpq_t(), MPFR_RNDD);
    mpfr_set_q(hi_, q.get_mpq_t(), MPFR_RNDU);
  }
  void set_pi() {
    mpfr_const_pi(lo_, MPFR_RNDD);
    mpfr_const_pi(hi_, MPFR_RNDU);
  }
  // √q, q ≥ 0.
  void set_sqrt(const Rational& q) {
    set(q);
    mpfr_sqrt(lo_, lo_, MPFR_RNDD);
    mpfr_sqrt(hi_, hi_, MPFR_RNDU);
  }
  // The angle in (0, π) from a to b counter-clockwise, cross(a, b) > 0: π/2 − atan(a·b / a×b).
  void set_angle(const RationalPoint& a, const RationalPoint& b, const Bounds& pi) {
    Bounds t(mpfr_get_prec(lo_));
    t.set((a.x * b.x + a.y * b.y) / (a.x * b.y - a.y * b.x));
    mpfr_atan(t.lo_, t.lo_, MPFR_RNDD);
    mpfr_atan(t.hi_, t.hi_, MPFR_RNDU);
    mpfr_div_2ui(lo_, pi.lo_, 1, MPFR_RNDD);
    mpfr_sub(lo_, lo_, t.hi_, MPFR_RNDD);
    mpfr_div_2ui(hi_, pi.hi_, 1, MPFR_RNDU);
    mpfr_sub(hi_, hi_, t.lo_, MPFR_RNDU);
  }
  void add(const Bounds& x) {
    mpfr_add(lo_, lo_, x.lo_, MPFR_RNDD);
    mpfr_add(hi_, hi_, x.hi_, MPFR_RNDU);
  }
  void subtract(const Bounds& x) {
    mpfr_sub(lo_, lo_, x.hi_, MPFR_RNDD);
    mpfr_sub(hi_, hi_, x.lo_, MPFR_RNDU);
  }
  // this += u·v, any signs: the least and greatest of the four end products, each rounded
  // outward.
  void add_product(const Bounds& u, const Bounds& v) {
    const mpfr_prec_t prec = mpfr_get_prec(lo_);
    Bounds t(prec), low(prec), high(prec);
    bool first = true;
    for (const mpfr_t* x : {&u.lo_, &u.hi_})
      for (const mpfr_t* y : {&v.lo_, &v.hi_}) {
        mpfr_mul(t.lo_, *x, *y, MPFR_RNDD);
        mpfr_mul(t.hi_, *x, *y, MPFR_RNDU);
        if (first || mpfr_less_p(t.lo_, low.lo_)) mpfr_set(low.lo_, t.lo_, MPFR_RNDD);
        if (first || mpfr_greater_p(t.hi_, high.hi_)) mpfr_set(high.hi_, t.hi_, MPFR_RNDU);
        first = false;
      }
    mpfr_add(lo_, lo_, low.lo_, MPFR_RNDD);
    mpfr_add(hi_, hi_, high.hi_, MPFR_RNDU);
  }
  // num / den, den certainly positive.
  void set_quotient(const Rational& num, const Bounds& den) {
    set(num);
    const bool negative = sgn(num) < 0;
    mpfr_div(lo_, lo_, negative ? den.lo_ : den.hi_, MPFR_RNDD);
    mpfr_div(hi_, hi_, negative ? den.hi_ : den.lo_, MPFR_RNDU);
  }
  // this · k for a whole k.
  void scale(const mpz_class& k) {
    if (sgn(k) < 0) mpfr_swap(lo_, hi_);
    mpfr_mul_z(lo_, lo_, k.get_mpz_t(), MPFR_RNDD);
    mpfr_mul_z(hi_, hi_, k.get_mpz_t(), MPFR_RNDU);
  }
  // this + 1/2.
  void add_half() {
    mpfr_add_d(lo_, lo_, 0.5, MPFR_RNDD);
    mpfr_add_d(hi_, hi_, 0.5, MPFR_RNDU);
  }
  // ⌊x⌋ for every x in [lo, hi] when that is one whole number.
  std::optional<mpz_class> floor() const {
    mpz_class a, b;
    mpfr_get_z(a.get_mpz_t(), lo_, MPFR_RNDD);
    mpfr_get_z(b.get_mpz_t(), hi_, MPFR_RNDD);
    if (a != b) return std::nullopt;
    return a;
  }
  // The ends rounded outward to doubles, and the midpoint rounded to nearest.
  double lower() const { return mpfr_get_d(lo_, MPFR_RNDD); }
  double upper() const { return mpfr_get_d(hi_, MPFR_RNDU); }
  double nearest() const {
    Bounds mid(mpfr_get_prec(lo_) + 1);
    mpfr_add(mid.lo_, lo_, hi_, MPFR_RNDN);
    mpfr_div_2ui(mid.lo_, mid.lo_, 1, MPFR_RNDN);
    return mpfr_get_d(mid.lo_, MPFR_RNDN);
  }
  // +1 or −1 when the sign is certain, else 0.
  int sign() const {
    if (mpfr_sgn(lo_) > 0) return 1;
    if (mpfr_sgn(hi_) < 0) return -1;
    return 0;
  }

 private:
  mpfr_t lo_, hi_;
};

}  // namespace regrasp::model_detail
