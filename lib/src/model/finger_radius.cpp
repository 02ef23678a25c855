#include "regrasp/model/finger_radius.hpp"

#include <cmath>

#include "regrasp/model/input_error.hpp"
#include "regrasp/model/problem.hpp"

namespace regrasp {

FingerRadius FingerRadius::absolute(Rational r) {
  if (sgn(r) <= 0) throw InputError("radius: must be positive, got " + to_message_string(r));
  return FingerRadius(false, std::move(r));
}

FingerRadius FingerRadius::relative(Rational k) {
  if (sgn(k) <= 0) throw InputError("radius.factor: must be positive, got " + to_message_string(k));
  return FingerRadius(true, std::move(k));
}

double FingerRadius::resolve(const Polygon& polygon) const {
  if (!relative_) return to_double(value_);
  // r = √(d_P² / k²): one square root of an exact rational.
  return sqrt_to_double(polygon.squared_diameter() / (value_ * value_));
}

double Problem::checked_radius(const FingerRadius& spec, const Polygon& polygon) {
  const double r = spec.resolve(polygon);
  // r must be a positive normal double, and not so far from the polygon's size that the arcs
  // vanish in rounding or the boundary length overflows.
  if (!(r >= 1e-300) || !std::isfinite(r * 8) || !(r > polygon.diameter() * 1e-12))
    throw InputError(
        "radius: " +
        std::string(spec.is_relative() ? "d_P / " + to_message_string(spec.value()) : to_message_string(spec.value())) +
        " is outside what double precision can represent for this polygon (it must be at least 1e-300 and more than "
        "1e-12 d_P, and 8r finite)");
  return r;
}

}  // namespace regrasp
