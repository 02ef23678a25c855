#include "regrasp/model/finger_travel.hpp"

#include <cmath>
#include <optional>
#include <string>

#include "regrasp/model/finger_state.hpp"
#include "regrasp/model/problem.hpp"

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

namespace {

// Where a contact of feature `arc ? A_j : S_i` lies along it, as arc length from its start (the
// measure OffsetBoundary::feature_of takes): λ|e_i| on an edge, r times the angle from o_{j−1}
// on an arc (whose direction there is `d`).
double along_feature(const Problem& problem, bool arc, std::size_t index, const FingerPosition& c,
                     const RationalPoint& d) {
  const OffsetBoundary& b = problem.boundary;
  if (!arc) return to_double(c.lambda()) * b.edge_length(index);
  const std::size_t n = problem.polygon.size();
  const Vec2 o = b.outward_normal((index + n - 1) % n);
  const double dx = to_double(d.x), dy = to_double(d.y);
  return b.radius() * std::atan2(o.x * dy - o.y * dx, o.x * dx + o.y * dy);
}

// The outward direction of a contact seen on vertex j's arc: its own, or an edge end's normal
// (λ = 1 on edge j − 1, λ = 0 on edge j: the arc's ends); none when it is not on that arc.
std::optional<RationalPoint> direction_on_arc(const Polygon& p, std::size_t j, const FingerPosition& c) {
  const std::size_t n = p.size();
  if (c.kind() == FingerPosition::Kind::vertex) {
    if (c.index() == j) return RationalPoint{c.dx(), c.dy()};
    return std::nullopt;
  }
  if (c.index() == (j + n - 1) % n && c.lambda() == 1) return exact_outward_normal(p, c.index());
  if (c.index() == j && sgn(c.lambda()) == 0) return exact_outward_normal(p, j);
  return std::nullopt;
}

}  // namespace

FingerTravel FingerTravel::on_locus(const FingerPosition& a, const FingerPosition& b, std::string_view what,
                                    const Problem& problem) {
  const std::string w(what);
  if (notch_at(problem, a) || notch_at(problem, b))
    throw InputError(w +
                     ": a finger at a notch in a regrasp between exact contacts is not decided yet; give the "
                     "regrasp by parameters");
  const Polygon& p = problem.polygon;
  const FingerPosition ca = canonical_contact(p, a), cb = canonical_contact(p, b);
  if (same_position(ca, cb)) return {a, b, Rational(0), 0.0, nullptr};
  // The one feature both lie on: their edge, or the arc of a vertex contact.
  bool arc = false;
  std::size_t index = 0;
  std::optional<RationalPoint> da, db;
  if (ca.kind() == FingerPosition::Kind::edge && cb.kind() == FingerPosition::Kind::edge && ca.index() == cb.index()) {
    index = ca.index();
  } else {
    arc = true;
    index = (ca.kind() == FingerPosition::Kind::vertex ? ca : cb).index();
    da = direction_on_arc(p, index, ca), db = direction_on_arc(p, index, cb);
  }
  const std::string apart = w +
                            ": between exact contacts on a polygon that is not convex a finger stands or moves "
                            "within one piece of the finger locus (routes through junctions and notches are not "
                            "decided yet); give the regrasp by parameters";
  if (arc && (!da || !db)) throw InputError(apart);
  const BoundaryFeature::Kind kind = arc ? BoundaryFeature::Kind::arc : BoundaryFeature::Kind::segment;
  std::size_t piece_a = 0, piece_b = 0;
  try {
    piece_a =
        problem.boundary.feature_of(kind, index, along_feature(problem, arc, index, ca, da.value_or(RationalPoint{})));
    piece_b =
        problem.boundary.feature_of(kind, index, along_feature(problem, arc, index, cb, db.value_or(RationalPoint{})));
  } catch (const InputError& e) {
    throw InputError(w + ": " + e.what());
  }
  if (piece_a != piece_b) throw InputError(apart);
  if (!arc) return between(ca, cb, Interpolation::shortest, what);
  // One arc leg, the way the direction turns by less than π (the piece's own).
  auto route = std::make_shared<ContactRoute>();
  route->polygon = &p;
  route->counter_clockwise = sgn(da->x * db->y - da->y * db->x) > 0;
  route->legs.push_back({true, index, Rational(0), Rational(0), *da, *db});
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
