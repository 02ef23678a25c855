#include "regrasp/model/finger_travel.hpp"

#include <string>

#include "regrasp/model/input_error.hpp"

namespace regrasp {

std::string_view to_string(Interpolation i) { return i == Interpolation::shortest ? "shortest" : "direct"; }

Interpolation parse_interpolation(std::string_view text, std::string_view what) {
  if (text == "shortest") return Interpolation::shortest;
  if (text == "direct") return Interpolation::direct;
  throw InputError(std::string(what) + ": \"" + std::string(text) +
                   "\" is not an interpolation; use \"shortest\" or \"direct\"");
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

FingerTravel FingerTravel::between(const FingerPosition& a, const FingerPosition& b, Interpolation interpolation,
                                   std::string_view what) {
  if (a.is_parameter() && b.is_parameter()) {
    Rational d = signed_travel(a.parameter().exact, b.parameter().exact, interpolation);
    const double dv = to_double(d);
    return {a, b, std::move(d), dv, nullptr};
  }
  if (a.is_parameter() || b.is_parameter())
    throw InputError(std::string(what) +
                     ": a regrasp between exact contacts needs every finger given exactly (or every "
                     "finger by parameter)");
  if (same_position(a, b)) return {a, b, Rational(0), 0.0, nullptr};
  if (a.kind() != FingerPosition::Kind::edge || b.kind() != FingerPosition::Kind::edge || a.index() != b.index())
    throw InputError(std::string(what) +
                     ": between exact contacts a finger stands or moves within one edge (both "
                     "contacts on the same edge); give the regrasp by parameters to pass a vertex");
  Rational d = b.lambda() - a.lambda();
  const double dv = to_double(d);
  return {a, b, std::move(d), dv, nullptr};
}

FingerTravel FingerTravel::between(const FingerPosition& a, const FingerPosition& b, Interpolation interpolation,
                                   std::string_view what, const Polygon& polygon, const Rational& squared_radius) {
  if (a.is_parameter() || b.is_parameter() || same_position(a, b)) return between(a, b, interpolation, what);
  // Two descriptions of one junction (a segment's end, the arc's end direction) stand; a vertex
  // contact at an end of its cone moves within the edge it ends, as that edge's contact.
  const FingerPosition ca = canonical_contact(polygon, a), cb = canonical_contact(polygon, b);
  if (same_position(ca, cb)) return {a, b, Rational(0), 0.0, nullptr};
  if (ca.kind() == FingerPosition::Kind::edge && cb.kind() == FingerPosition::Kind::edge && ca.index() == cb.index())
    return between(ca, cb, interpolation, what);
  auto route = std::make_shared<const ContactRoute>(contact_route(polygon, squared_radius, a, b, what));
  const int sign = route->counter_clockwise ? 1 : -1;
  return {a, b, Rational(sign), static_cast<double>(sign), std::move(route)};
}

FingerPosition FingerTravel::at(const Rational& t) const {
  if (!moves()) return start;
  if (route) return route->at(t);
  if (between_contacts()) return start.with_lambda(start.lambda() + t * delta);
  Rational s = start.parameter().exact + t * delta;
  if (sgn(s) < 0) s += 1;
  if (s >= 1) s -= 1;
  return FingerParameter::make(std::move(s), "travel");
}

double FingerTravel::at(double t) const {
  if (t >= 1.0) return end.parameter().value;
  double s = start.parameter().value + t * delta_value;
  if (s < 0) s += 1;
  if (s >= 1) s -= 1;
  // Rounding can land exactly on 1 after wrapping a tiny negative value: that is the origin.
  return s >= 1 ? 0.0 : s;
}

}  // namespace regrasp
