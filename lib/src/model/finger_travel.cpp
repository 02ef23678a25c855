#include "regrasp/model/finger_travel.hpp"

#include <string>

#include "regrasp/model/input_error.hpp"

namespace regrasp {

std::string_view to_string(Interpolation i) { return i == Interpolation::shortest ? "shortest" : "direct"; }

Interpolation parse_interpolation(std::string_view text, std::string_view what) {
  if (text == "shortest") return Interpolation::shortest;
  if (text == "direct") return Interpolation::direct;
  throw InputError(std::string(what) + ": \"" + std::string(text) + "\" is not an interpolation; use \"shortest\" or \"direct\"");
}

Rational signed_travel(const Rational& a, const Rational& b, Interpolation interpolation) {
  Rational d = b - a;
  if (interpolation == Interpolation::shortest) {
    static const Rational half(1, 2);
    if (d > half)
      d -= 1;
    else if (d <= -half)
      d += 1;
  }
  return d;
}

FingerTravel FingerTravel::between(const FingerParameter& a, const FingerParameter& b, Interpolation interpolation) {
  Rational d = signed_travel(a.exact, b.exact, interpolation);
  const double dv = to_double(d);
  return {a, b, std::move(d), dv};
}

double FingerTravel::at(double t) const {
  if (t >= 1.0) return end.value;
  double s = start.value + t * delta_value;
  if (s < 0) s += 1;
  if (s >= 1) s -= 1;
  // Rounding can land exactly on 1 after wrapping a tiny negative value: that is the origin.
  return s >= 1 ? 0.0 : s;
}

}  // namespace regrasp
