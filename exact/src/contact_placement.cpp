// Exact contacts placed on Γ (contact_placement.hpp).
#include "contact_placement.hpp"

#include <string>
#include <vector>

#include <CGAL/CORE_Expr.h>

#include "certified_boundary.hpp"
#include "regrasp/model/input_error.hpp"

namespace regrasp::exact {
namespace {

using CORE::Expr;

Expr expr(const Rational& q) { return Expr(CORE::BigRat(q.get_mpq_t())); }

// A contact's position along its feature, compared with a piece's ends: certainly inside,
// certainly outside, or within the balls of the start or of the end.
enum class Along { inside, outside, at_start, at_end };

Along compare(const Ball& at, const Ball& from, const Ball& to, slong prec) {
  const Sign above = sub(at, from, prec).sign(), below = sub(to, at, prec).sign();
  if (above == Sign::negative || below == Sign::negative) return Along::outside;
  if (above == Sign::undecided) return Along::at_start;
  if (below == Sign::undecided) return Along::at_end;
  return Along::inside;  // an exact zero at an end is a smooth junction's λ = 0 or 1: on the piece
}

// The contact's position along its feature at `prec`: λ on an edge, the angle from o_{j−1} on
// an arc (the direction given).
Ball position_along(const Problem& problem, const FingerPosition& c, slong prec) {
  if (c.kind() == FingerPosition::Kind::edge) return Ball::of(c.lambda(), prec);
  const std::size_t n = problem.polygon.size();
  const RationalPoint o = exact_outward_normal(problem.polygon, (c.index() + n - 1) % n);
  return atan2(Ball::of(o.x * c.dy() - o.y * c.dx(), prec), Ball::of(o.x * c.dx() + o.y * c.dy(), prec), prec);
}

// The exact sign of the finger's clearance from feature `g` near a notch of its piece: positive
// when it is farther than r (the piece's side of the notch), zero at the notch, negative past it
// (the disc would overlap g). For an edge, the signed distance from its line less r (near a notch
// of two edges the nearest point of g is inside it); for a vertex, the squared distance less r².
int clearance_sign(const Problem& problem, const FingerPosition& c, const TouchFeature& g) {
  const Polygon& p = problem.polygon;
  const RationalPoint q = exact_contact_point(p, c), n = exact_inward_normal(p, c);
  const Expr r = CORE::sqrt(expr(problem.squared_radius()));
  const Expr k = r / CORE::sqrt(expr(n.x * n.x + n.y * n.y));
  // The centre q − r·n/|n|, relative to g's first vertex.
  const RationalPoint& v = p.exact_vertex(g.index);
  const Expr x = expr(q.x - v.x) - k * expr(n.x), y = expr(q.y - v.y) - k * expr(n.y);
  if (!g.edge) return (x * x + y * y - expr(problem.squared_radius())).sign();
  const RationalPoint o = exact_outward_normal(p, g.index);
  return (expr(o.x) * x + expr(o.y) * y - r * CORE::sqrt(expr(o.x * o.x + o.y * o.y))).sign();
}

TouchFeature touched(const CertifiedBoundary::Feature& f) { return {f.segment, f.vertex}; }

std::string feature_text(const TouchFeature& f) { return (f.edge ? "edge " : "vertex ") + std::to_string(f.index); }

// The double centre of an edge or vertex contact, for naming what it would overlap.
Vec2 approximate_centre(const Problem& problem, const FingerPosition& c) {
  const RationalPoint q = exact_contact_point(problem.polygon, c), n = exact_inward_normal(problem.polygon, c);
  const double nx = to_double(n.x), ny = to_double(n.y), length = std::hypot(nx, ny);
  return {to_double(q.x) - problem.radius * nx / length, to_double(q.y) - problem.radius * ny / length};
}

// A contact within the balls of the notch at the start (`at_start`) or end of feature m: decided
// by its exact clearance from the notch's other feature.
std::optional<ContactPlace> settle_at_notch(const Problem& problem, const CertifiedBoundary& b, const FingerPosition& c,
                                            std::size_t m, bool at_start, std::string_view what) {
  const std::size_t count = b.features().size();
  const std::size_t notch = at_start ? m : (m + 1) % count;
  const CertifiedBoundary::Feature& other = b.features()[at_start ? (m + count - 1) % count : notch];
  const int sign = clearance_sign(problem, c, touched(other));
  if (sign > 0) return ContactPlace{m, std::nullopt};
  if (sign == 0) return ContactPlace{m, notch};
  throw InputError(std::string(what) + ": the finger is not on the finger locus: its disc would overlap " +
                   feature_text(touched(other)) + " (just past the notch there)");
}

// One precision's attempt at an edge or vertex contact: its place, or none when some piece's end
// is still within the balls (then `near` names it).
std::optional<ContactPlace> try_place(const Problem& problem, const CertifiedBoundary& b, const FingerPosition& c,
                                      std::optional<std::pair<std::size_t, bool>>& near, bool& anywhere) {
  const slong prec = b.precision();
  const bool edge = c.kind() == FingerPosition::Kind::edge;
  const Ball at = position_along(problem, c, prec);
  const std::size_t count = b.features().size();
  near.reset();
  anywhere = false;
  for (std::size_t m = 0; m < count; ++m) {
    const CertifiedBoundary::Feature& f = b.features()[m];
    if (f.segment != edge || f.vertex != c.index()) continue;
    switch (compare(at, f.from, f.to, prec)) {
      case Along::inside:
        return ContactPlace{m, std::nullopt};
      case Along::outside:
        break;
      case Along::at_start:
        anywhere = true;
        if (f.notch) near = {m, true};
        break;
      case Along::at_end:
        anywhere = true;
        if (b.features()[(m + 1) % count].notch) near = {m, false};
        break;
    }
  }
  return std::nullopt;
}

}  // namespace

Ball locus_position(const Problem& problem, const CertifiedBoundary& b, const FingerPosition& given,
                    std::size_t feature) {
  const slong prec = b.precision();
  const FingerPosition c = canonical_contact(problem.polygon, given);
  const CertifiedBoundary::Feature& f = b.features()[feature];
  Ball scale = b.radius();
  if (f.segment) {
    const RationalPoint e = exact_edge_vector(problem.polygon, f.vertex);
    scale = sqrt(Ball::of(e.x * e.x + e.y * e.y, prec), prec);
  }
  return add(f.start, mul(sub(position_along(problem, c, prec), f.from, prec), scale, prec), prec);
}

FingerEnclosure contact_enclosure(const Problem& problem, const CertifiedBoundary& b, const FingerPosition& c) {
  const slong prec = b.precision();
  const RationalPoint q = exact_contact_point(problem.polygon, c);
  FingerEnclosure f;
  f.contact = {Ball::of(q.x - b.origin().x, prec), Ball::of(q.y - b.origin().y, prec)};
  BallPoint outward;
  if (b.convex() && c.kind() == FingerPosition::Kind::edge) {
    outward = b.features()[2 * c.index()].outward;
  } else {
    const RationalPoint n = exact_inward_normal(problem.polygon, c);
    const Ball dx = Ball::of(-n.x, prec), dy = Ball::of(-n.y, prec);
    const Ball length = sqrt(add(mul(dx, dx, prec), mul(dy, dy, prec), prec), prec);
    outward = {div(dx, length, prec), div(dy, length, prec)};
  }
  f.normal = {neg(outward.x), neg(outward.y)};
  f.centre = {add(f.contact.x, mul(b.radius(), outward.x, prec), prec),
              add(f.contact.y, mul(b.radius(), outward.y, prec), prec)};
  return f;
}

ContactPlace place_contact(const ProblemGeometry& geometry, const FingerPosition& given, std::string_view what,
                           const ExactOptions& options) {
  const Problem& problem = geometry.problem();
  const CertifiedBoundary& source = geometry.source();
  if (given.is_notch()) {
    const std::size_t piece = problem.boundary.locus().notches[locus_notch(problem.boundary.locus(), given, what)];
    return ContactPlace{piece, piece};
  }
  const FingerPosition c = canonical_contact(problem.polygon, given);
  std::optional<ContactPlace> place;
  std::optional<std::pair<std::size_t, bool>> near;
  bool anywhere = false;
  options.escalate([&](slong prec) {
    place = try_place(problem, geometry.boundary(prec), c, near, anywhere);
    return place || !anywhere;
  });
  if (!place && near) place = settle_at_notch(problem, source, c, near->first, near->second, what);
  if (!place && anywhere)
    throw InputError(std::string(what) + ": the finger's place on the finger locus could not be settled at " +
                     std::to_string(options.max_precision) + " bits");
  if (!place)
    throw InputError(std::string(what) + ": the finger is not on the finger locus: " +
                     locus_miss(problem.boundary.vertices(), problem.radius, approximate_centre(problem, c)));
  return *place;
}

}  // namespace regrasp::exact
