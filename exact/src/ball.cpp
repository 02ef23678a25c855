#include "ball.hpp"

#include <flint/fmpq.h>

#include <cstdlib>

namespace regrasp::exact {

Ball Ball::of(const Rational& q, slong prec) {
  fmpq_t f;
  fmpq_init(f);
  fmpq_set_mpq(f, q.get_mpq_t());
  Ball b;
  arb_set_fmpq(b.x_, f, prec);
  fmpq_clear(f);
  b.prec_ = prec;
  return b;
}

Ball Ball::of_double(double d) {
  Ball b;
  arb_set_d(b.x_, d);
  return b;
}

Ball Ball::between(double lo, double hi) {
  Ball b;
  arf_t a, c;
  arf_init(a);
  arf_init(c);
  arf_set_d(a, lo);
  arf_set_d(c, hi);
  arb_set_interval_arf(b.x_, a, c, 64);
  arf_clear(a);
  arf_clear(c);
  return b;
}

namespace {

// A bound of the ball (arb_get_lbound_arf or arb_get_ubound_arf), rounded outward to double.
double bound(void (*get)(arf_t, const arb_t, slong), arf_rnd_t outward, arb_srcptr x) {
  arf_t a;
  arf_init(a);
  get(a, x, 64);
  const double d = arf_get_d(a, outward);
  arf_clear(a);
  return d;
}

}  // namespace

double Ball::lower() const { return bound(arb_get_lbound_arf, ARF_RND_FLOOR, x_); }
double Ball::upper() const { return bound(arb_get_ubound_arf, ARF_RND_CEIL, x_); }

double Ball::mid() const { return arf_get_d(arb_midref(x_), ARF_RND_NEAR); }

std::string Ball::text(slong digits) const {
  char* s = arb_get_str(x_, digits, 0);
  std::string out(s);
  flint_free(s);
  return out;
}

namespace {

// One Arb operation of two balls into a fresh ball.
Ball binary(void (*op)(arb_ptr, arb_srcptr, arb_srcptr, slong), const Ball& a, const Ball& b, slong prec) {
  Ball r;
  op(r.get(), a.get(), b.get(), prec);
  r.at_precision(prec);
  return r;
}

}  // namespace

Ball add(const Ball& a, const Ball& b, slong prec) { return binary(arb_add, a, b, prec); }
Ball sub(const Ball& a, const Ball& b, slong prec) { return binary(arb_sub, a, b, prec); }
Ball mul(const Ball& a, const Ball& b, slong prec) { return binary(arb_mul, a, b, prec); }
Ball div(const Ball& a, const Ball& b, slong prec) { return binary(arb_div, a, b, prec); }
Ball neg(const Ball& a) {
  Ball r;
  arb_neg(r.get(), a.get());
  r.at_precision(a.precision());
  return r;
}
Ball sqrt(const Ball& a, slong prec) {
  Ball r;
  arb_sqrt(r.get(), a.get(), prec);
  r.at_precision(prec);
  return r;
}
Ball atan2(const Ball& y, const Ball& x, slong prec) {
  Ball r;
  arb_atan2(r.get(), y.get(), x.get(), prec);
  r.at_precision(prec);
  return r;
}
void sin_cos(Ball& s, Ball& c, const Ball& x, slong prec) {
  arb_sin_cos(s.get(), c.get(), x.get(), prec);
  s.at_precision(prec);
  c.at_precision(prec);
}
Ball pi(slong prec) {
  Ball r;
  arb_const_pi(r.get(), prec);
  r.at_precision(prec);
  return r;
}
Ball hull(const Ball& a, const Ball& b, slong prec) {
  Ball r;
  arb_union(r.get(), a.get(), b.get(), prec);
  r.at_precision(prec);
  return r;
}
bool intersect(Ball& out, const Ball& a, const Ball& lo, const Ball& hi, slong prec) {
  // [max(lo_a, lo), min(hi_a, hi)] from outward bounds.
  arf_t al, ah, bl, bh;
  arf_init(al), arf_init(ah), arf_init(bl), arf_init(bh);
  arb_get_lbound_arf(al, a.get(), prec);
  arb_get_ubound_arf(ah, a.get(), prec);
  arb_get_lbound_arf(bl, lo.get(), prec);
  arb_get_ubound_arf(bh, hi.get(), prec);
  // The interval's own lower end may use lo's lower bound: a ∩ [lo, hi] ⊆ [max(al, lo_lower), min(ah, hi_upper)].
  if (arf_cmp(bl, al) > 0) arf_set(al, bl);
  if (arf_cmp(bh, ah) < 0) arf_set(ah, bh);
  const bool nonempty = arf_cmp(al, ah) <= 0;
  if (nonempty) {
    arb_set_interval_arf(out.get(), al, ah, prec);
    out.at_precision(prec);
  }
  arf_clear(al), arf_clear(ah), arf_clear(bl), arf_clear(bh);
  return nonempty;
}

}  // namespace regrasp::exact
