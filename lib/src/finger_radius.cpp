#include "regrasp/finger_radius.hpp"

#include <mpfr.h>

#include "regrasp/input_error.hpp"

namespace regrasp {

FingerRadius FingerRadius::absolute(Rational r) {
  if (sgn(r) <= 0) throw InputError("radius: must be positive, got " + to_string(r));
  return FingerRadius(false, std::move(r));
}

FingerRadius FingerRadius::relative(Rational k) {
  if (sgn(k) <= 0) throw InputError("radius.factor: must be positive, got " + to_string(k));
  return FingerRadius(true, std::move(k));
}

double FingerRadius::resolve(const ConvexPolygon& polygon) const {
  if (!relative_) return to_double(value_);
  // r = sqrt(d_P^2 / k^2), one correctly rounded square root of an exact rational.
  Rational q = polygon.squared_diameter() / (value_ * value_);
  mpfr_t x;
  mpfr_init2(x, 200);
  mpfr_set_q(x, q.get_mpq_t(), MPFR_RNDN);
  mpfr_sqrt(x, x, MPFR_RNDN);
  double r = mpfr_get_d(x, MPFR_RNDN);
  mpfr_clear(x);
  return r;
}

}  // namespace regrasp
