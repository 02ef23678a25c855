#include "regrasp/model/finger_travel.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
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

namespace {

// q = p / 2^k with k ≤ 61 and |q| < 1 — every parameter a double gives but the smallest (below
// about 2^-9) — or nullopt.
struct SmallDyadic {
  std::int64_t p;
  int k;
};
std::optional<SmallDyadic> small_dyadic(const Rational& q) {
  const mpz_srcptr num = q.get_num_mpz_t(), den = q.get_den_mpz_t();
  if (mpz_size(den) != 1 || mpz_size(num) > 1) return std::nullopt;
  const mp_limb_t d = mpz_getlimbn(den, 0), n = mpz_getlimbn(num, 0);
  if ((d & (d - 1)) != 0 || d > (mp_limb_t{1} << 61) || n >= d) return std::nullopt;
  const auto magnitude = static_cast<std::int64_t>(n);
  return SmallDyadic{mpz_sgn(num) < 0 ? -magnitude : magnitude, std::countr_zero(d)};
}

// b − a, wrapped as signed_travel wraps it, for small dyadic ends: in 64-bit integers over 2^K,
// exactly (each term below 2^K ≤ 2^61 in magnitude, so 2n below 2^63), then in lowest terms —
// without GMP's gcds.
Rational small_dyadic_travel(const SmallDyadic& a, const SmallDyadic& b, Interpolation interpolation) {
  int k = std::max(a.k, b.k);
  std::int64_t n = b.p * (std::int64_t{1} << (k - b.k)) - a.p * (std::int64_t{1} << (k - a.k));
  if (interpolation == Interpolation::shortest) {
    // d > 1/2 ⇔ 2n > 2^K; d ≤ −1/2 ⇔ 2n ≤ −2^K.
    const std::int64_t turn = std::int64_t{1} << k;
    if (2 * n > turn)
      n -= turn;
    else if (2 * n <= -turn)
      n += turn;
  }
  if (n == 0) return Rational(0);
  const int twos = std::min(std::countr_zero(static_cast<std::uint64_t>(n < 0 ? -n : n)), k);
  n /= std::int64_t{1} << twos;
  k -= twos;
  Rational d;
  mpz_set_si(d.get_num_mpz_t(), n);
  mpz_set_ui(d.get_den_mpz_t(), 1ul << k);
  return d;
}

}  // namespace

Rational signed_travel(const Rational& a, const Rational& b, Interpolation interpolation) {
  if (const auto x = small_dyadic(a), y = small_dyadic(b); x && y) return small_dyadic_travel(*x, *y, interpolation);
  Rational d = b - a;
  if (interpolation == Interpolation::shortest) {
    // Compared with ±1/2 by GMP's small-fraction comparisons (no products of big numbers).
    if (mpq_cmp_ui(d.get_mpq_t(), 1, 2) > 0)
      d -= 1;
    else if (mpq_cmp_si(d.get_mpq_t(), -1, 2) <= 0)
      d += 1;
  }
  return d;
}

FingerTravel FingerTravel::between(FingerPosition a, FingerPosition b, Interpolation interpolation,
                                   std::string_view what) {
  if (a.is_parameter() && b.is_parameter()) {
    Rational d = signed_travel(a.parameter().exact, b.parameter().exact, interpolation);
    const double dv = to_double(d);
    return {std::move(a), std::move(b), std::move(d), dv, nullptr};
  }
  if (a.is_parameter() || b.is_parameter())
    throw InputError(std::string(what) +
                     ": a regrasp between exact contacts needs every finger given exactly (or every "
                     "finger by parameter)");
  if (same_position(a, b)) return {std::move(a), std::move(b), Rational(0), 0.0, nullptr};
  if (a.kind() != FingerPosition::Kind::edge || b.kind() != FingerPosition::Kind::edge || a.index() != b.index())
    throw InputError(std::string(what) +
                     ": between exact contacts a finger stands or moves within one edge (both "
                     "contacts on the same edge); give the regrasp by parameters to pass a vertex");
  Rational d = b.lambda() - a.lambda();
  const double dv = to_double(d);
  return {std::move(a), std::move(b), std::move(d), dv, nullptr};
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

// A finger whose contacts are on one piece of Γ: along its edge (λ affine) or one leg turning on
// its vertex's arc, the way the direction turns by less than π (the piece's own); none when they
// are on no common piece.
std::optional<FingerTravel> within_one_piece(const Problem& problem, const FingerPosition& a, const FingerPosition& b,
                                             const FingerPosition& ca, const FingerPosition& cb,
                                             std::string_view what) {
  const Polygon& p = problem.polygon;
  // The one feature both lie on: their edge, or the arc of a vertex contact.
  bool arc = false;
  std::size_t index = 0;
  std::optional<RationalPoint> da, db;
  if (ca.kind() == FingerPosition::Kind::edge && cb.kind() == FingerPosition::Kind::edge) {
    if (ca.index() != cb.index()) return std::nullopt;
    index = ca.index();
  } else {
    arc = true;
    index = (ca.kind() == FingerPosition::Kind::vertex ? ca : cb).index();
    da = direction_on_arc(p, index, ca), db = direction_on_arc(p, index, cb);
    if (!da || !db) return std::nullopt;
  }
  const BoundaryFeature::Kind kind = arc ? BoundaryFeature::Kind::arc : BoundaryFeature::Kind::segment;
  std::size_t piece_a = 0, piece_b = 0;
  try {
    piece_a =
        problem.boundary.feature_of(kind, index, along_feature(problem, arc, index, ca, da.value_or(RationalPoint{})));
    piece_b =
        problem.boundary.feature_of(kind, index, along_feature(problem, arc, index, cb, db.value_or(RationalPoint{})));
  } catch (const InputError& e) {
    throw InputError(std::string(what) + ": " + e.what());
  }
  if (piece_a != piece_b) return std::nullopt;
  if (!arc) return FingerTravel::between(ca, cb, Interpolation::shortest, what);
  auto route = std::make_shared<ContactRoute>();
  route->polygon = &p;
  route->counter_clockwise = sgn(da->x * db->y - da->y * db->x) > 0;
  route->legs.push_back({true, index, Rational(0), Rational(0), *da, *db});
  route->legs.back().piece = piece_a;
  const int sign = route->counter_clockwise ? 1 : -1;
  return FingerTravel{a, b, Rational(sign), static_cast<double>(sign), std::move(route)};
}

// One end of a leg on a piece of Γ: a contact's own λ or direction, or the piece's end — a smooth
// junction's exact λ (0 or 1) or edge normal, or a notch's, its doubles' nearest rationals.
struct LegEnd {
  Rational lambda;
  RationalPoint d;
  bool notch = false;
};

LegEnd piece_end(const Problem& problem, std::size_t m, bool at_start) {
  const FingerLocus& locus = problem.boundary.locus();
  const LocusPiece& piece = locus.pieces[m];
  const std::size_t count = locus.pieces.size(), n = problem.polygon.size();
  const bool notch = problem.boundary.features()[at_start ? m : (m + 1) % count].notch;
  const double x = at_start ? piece.from : piece.to;
  if (piece.kind == LocusPiece::Kind::segment)
    return {notch ? exact_rational(x) : Rational(at_start ? 0 : 1), {}, notch};
  const std::size_t j = piece.feature;
  if (!notch) return {Rational(0), exact_outward_normal(problem.polygon, at_start ? (j + n - 1) % n : j), false};
  // The unit direction at the piece's end (its angle x is measured from the x-axis).
  return {Rational(0), {exact_rational(std::cos(x)), exact_rational(std::sin(x))}, true};
}

// Contact c's end of the leg on piece m of Γ (at its start or end): its own λ or direction, or
// the piece's end when c is given as the notch there.
LegEnd contact_end(const Problem& problem, std::size_t m, const FingerPosition& c, bool at_start) {
  if (c.is_notch()) return piece_end(problem, m, at_start);
  const LocusPiece& piece = problem.boundary.locus().pieces[m];
  if (piece.kind == LocusPiece::Kind::segment) return {c.lambda(), {}, false};
  return {Rational(0), *direction_on_arc(problem.polygon, piece.feature, c), false};
}

// The legs counter-clockwise along Γ from a (on piece pa) to b (on piece pb): one per piece
// passed, zero-length ones left out.
std::vector<ContactLeg> locus_legs(const Problem& problem, const FingerPosition& a, const FingerPosition& b,
                                   std::size_t pa, std::size_t pb) {
  const FingerLocus& locus = problem.boundary.locus();
  std::vector<ContactLeg> legs;
  for (std::size_t m = pa;; m = (m + 1) % locus.pieces.size()) {
    const LocusPiece& piece = locus.pieces[m];
    const LegEnd from = m == pa ? contact_end(problem, m, a, true) : piece_end(problem, m, true);
    const LegEnd to = m == pb ? contact_end(problem, m, b, false) : piece_end(problem, m, false);
    ContactLeg leg{piece.kind == LocusPiece::Kind::arc, piece.feature, from.lambda, to.lambda, from.d, to.d};
    leg.piece = m, leg.notch0 = from.notch, leg.notch1 = to.notch;
    const bool moves =
        leg.arc ? !(sgn(from.d.x * to.d.y - from.d.y * to.d.x) == 0 && sgn(from.d.x * to.d.x + from.d.y * to.d.y) > 0)
                : from.lambda != to.lambda;
    if (moves) legs.push_back(std::move(leg));
    if (m == pb) break;
  }
  return legs;
}

// A finger whose contacts are on two pieces of Γ: the shorter way round Γ (its double lengths,
// refused within 10^-9 of a tie), one leg on each piece it passes (docs/model.md §6).
FingerTravel around_locus(const Problem& problem, const FingerPosition& a, const FingerPosition& b,
                          std::string_view what) {
  const std::string w(what);
  const OffsetBoundary& boundary = problem.boundary;
  double sa = 0, sb = 0;
  try {
    sa = approximate_parameter(boundary, a), sb = approximate_parameter(boundary, b);
  } catch (const InputError& e) {
    throw InputError(w + ": " + e.what());
  }
  double d = sb - sa;
  if (d < 0) d += 1;
  if (std::fabs(d - 0.5) <= 1e-9)
    throw InputError(w +
                     ": the two ways round the finger locus between these contacts are too close in length to "
                     "choose the shorter");
  const bool ccw = d < 0.5;
  const FingerPosition ca = canonical_contact(problem.polygon, a), cb = canonical_contact(problem.polygon, b);
  // Each contact's piece by its own kind (an edge's end is its segment piece's end); a notch
  // starts the piece after it and ends the one before.
  auto piece_of = [&](const FingerPosition& c, bool first) {
    if (c.is_notch()) {
      const std::size_t m = boundary.locus().notches[locus_notch(boundary.locus(), c, w)];
      return first ? m : (m + boundary.features().size() - 1) % boundary.features().size();
    }
    const bool arc = c.kind() == FingerPosition::Kind::vertex;
    const RationalPoint dir = arc ? RationalPoint{c.dx(), c.dy()} : RationalPoint{};
    return boundary.feature_of(arc ? BoundaryFeature::Kind::arc : BoundaryFeature::Kind::segment, c.index(),
                               along_feature(problem, arc, c.index(), c, dir));
  };
  const FingerPosition& first = ccw ? ca : cb;
  const FingerPosition& last = ccw ? cb : ca;
  auto route = std::make_shared<ContactRoute>();
  route->polygon = &problem.polygon;
  route->counter_clockwise = ccw;
  route->legs = locus_legs(problem, first, last, piece_of(first, true), piece_of(last, false));
  if (!ccw) {
    std::reverse(route->legs.begin(), route->legs.end());
    for (ContactLeg& l : route->legs) {
      std::swap(l.lambda0, l.lambda1);
      std::swap(l.d0, l.d1);
      std::swap(l.notch0, l.notch1);
    }
  }
  const int sign = ccw ? 1 : -1;
  return {a, b, Rational(sign), static_cast<double>(sign), std::move(route)};
}

}  // namespace

FingerTravel FingerTravel::on_locus(const FingerPosition& a, const FingerPosition& b, std::string_view what,
                                    const Problem& problem) {
  const FingerPosition ca = canonical_contact(problem.polygon, a), cb = canonical_contact(problem.polygon, b);
  const auto na = notch_at(problem, a), nb = notch_at(problem, b);
  if (same_position(ca, cb) || (na && na == nb)) {
    // Standing at a notch, it touches both features in every state; only the notch form says
    // the finger is at the notch rather than beside it.
    if (na && !(a.is_notch() && b.is_notch()))
      throw InputError(std::string(what) +
                       ": a finger standing at or within 10^-12 of a notch of the finger locus is given in its "
                       "notch form ({\"notch\": [feature, feature]})");
    return {a, b, Rational(0), 0.0, nullptr};
  }
  // A contact within 10^-12 of a notch may be at it or beside it: only its notch form says which.
  if ((na && !a.is_notch()) || (nb && !b.is_notch()))
    throw InputError(std::string(what) +
                     ": a contact at or within 10^-12 of a notch of the finger locus starts or ends a move only "
                     "in its notch form ({\"notch\": [feature, feature]})");
  if (!na && !nb)
    if (auto within = within_one_piece(problem, a, b, ca, cb, what)) return *within;
  return around_locus(problem, a, b, what);
}

FingerPosition FingerTravel::at(const Rational& t) const {
  if (!moves()) return start;
  if (route) {
    // A notch end is the contact as given (its leg holds the nearest rationals of its doubles).
    if (sgn(t) == 0 && route->legs.front().notch0) return start;
    if (t == 1 && route->legs.back().notch1) return end;
    return route->at(t);
  }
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
