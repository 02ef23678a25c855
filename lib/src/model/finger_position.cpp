#include "regrasp/model/finger_position.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "regrasp/model/input_error.hpp"

namespace regrasp {

std::string to_string(const TouchFeature& f) { return (f.edge ? "edge " : "arc ") + std::to_string(f.index); }

RationalPoint exact_edge_vector(const Polygon& p, std::size_t i) {
  const auto& a = p.exact_vertex(i);
  const auto& b = p.exact_vertex((i + 1) % p.size());
  return {b.x - a.x, b.y - a.y};
}

RationalPoint exact_outward_normal(const Polygon& p, std::size_t i) {
  const RationalPoint e = exact_edge_vector(p, i);
  return {e.y, -e.x};
}

FingerParameter FingerParameter::make(Rational s, std::string_view what) {
  if (sgn(s) < 0 || s >= 1)
    throw InputError(std::string(what) + ": finger parameter " + to_message_string(s) +
                     " is outside [0, 1); parameters are not wrapped");
  double d = to_double(s);
  // The nearest double of a value just below 1 can be 1.0; keep the double inside [0,1) too.
  if (d >= 1.0) d = std::nextafter(1.0, 0.0);
  return {std::move(s), d};
}

FingerParameter FingerParameter::make(double s, std::string_view what) {
  if (!std::isfinite(s)) throw InputError(std::string(what) + ": finger parameter is not a finite number");
  // The double is its own nearest (−0 read as 0, as the exact value gives it).
  if (s >= 0 && s < 1) return {exact_rational(s), s == 0 ? 0.0 : s};
  return make(exact_rational(s), what);
}

FingerPosition FingerPosition::on_edge(const Polygon& p, long edge, Rational lambda, std::string_view what) {
  if (edge < 0 || static_cast<std::size_t>(edge) >= p.size())
    throw InputError(std::string(what) + ": edge " + std::to_string(edge) +
                     " does not exist; the polygon has edges 0-" + std::to_string(p.size() - 1));
  if (sgn(lambda) < 0 || lambda > 1)
    throw InputError(std::string(what) + ": lambda " + to_message_string(lambda) + " is outside [0, 1]");
  FingerPosition c;
  c.data_ = Edge{static_cast<std::size_t>(edge), std::move(lambda)};
  return c;
}

FingerPosition FingerPosition::at_vertex(const Polygon& p, long vertex, Rational dx, Rational dy,
                                         std::string_view what) {
  const std::size_t n = p.size();
  if (vertex < 0 || static_cast<std::size_t>(vertex) >= n)
    throw InputError(std::string(what) + ": vertex " + std::to_string(vertex) +
                     " does not exist; the polygon has vertices 0-" + std::to_string(n - 1));
  if (sgn(dx) == 0 && sgn(dy) == 0) throw InputError(std::string(what) + ": direction (0, 0) has no direction");
  const std::size_t j = static_cast<std::size_t>(vertex);
  if (!p.is_convex() &&
      orientation(p.exact_vertex((j + n - 1) % n), p.exact_vertex(j), p.exact_vertex((j + 1) % n)) < 0)
    throw InputError(std::string(what) + ": vertex " + std::to_string(j) +
                     " is reflex; a finger never touches a reflex vertex alone (give the notch there, or an edge)");
  // Outward normals of the edges before and after v_j, unnormalised: (e_y, −e_x).
  const RationalPoint before = exact_edge_vector(p, (j + n - 1) % n), after = exact_edge_vector(p, j);
  const RationalPoint o_before{before.y, -before.x}, o_after{after.y, -after.x};
  // d is in the cone turning counter-clockwise from o_{j−1} to o_j (an angle below π).
  const Rational c1 = o_before.x * dy - o_before.y * dx;  // cross(o_{j−1}, d) ≥ 0
  const Rational c2 = dx * o_after.y - dy * o_after.x;    // cross(d, o_j) ≥ 0
  if (sgn(c1) < 0 || sgn(c2) < 0)
    throw InputError(std::string(what) + ": direction (" + to_message_string(dx) + ", " + to_message_string(dy) +
                     ") is outside the normal cone of vertex " + std::to_string(j) +
                     " (between the outward normals of edges " + std::to_string((j + n - 1) % n) + " and " +
                     std::to_string(j) + ")");
  FingerPosition c;
  c.data_ = Vertex{j, std::move(dx), std::move(dy)};
  return c;
}

FingerPosition FingerPosition::at_notch(const Polygon& p, TouchFeature a, TouchFeature b, std::string_view what) {
  const std::string w(what);
  if (p.is_convex())
    throw InputError(w + ": a convex polygon's finger locus has no notch; give an edge or vertex contact");
  const std::size_t n = p.size();
  for (const TouchFeature& f : {a, b}) {
    if (f.index >= n)
      throw InputError(w + ": " + to_string(f) + " does not exist; the polygon has " + (f.edge ? "edges" : "vertices") +
                       " 0-" + std::to_string(n - 1));
    if (!f.edge && orientation(p.exact_vertex((f.index + n - 1) % n), p.exact_vertex(f.index),
                               p.exact_vertex((f.index + 1) % n)) < 0)
      throw InputError(w + ": vertex " + std::to_string(f.index) + " is reflex and has no arc on the finger locus");
  }
  if (a == b) throw InputError(w + ": a notch joins two different features, not " + to_string(a) + " twice");
  FingerPosition c;
  c.data_ = Notch{{a, b}};
  return c;
}

RationalPoint exact_inward_normal(const Polygon& p, const FingerPosition& c) {
  if (c.is_notch()) throw std::logic_error("exact_inward_normal: a notch has a normal per contact");
  if (c.kind() == FingerPosition::Kind::edge) {
    const RationalPoint e = exact_edge_vector(p, c.index());
    return {-e.y, e.x};
  }
  return {-c.dx(), -c.dy()};
}

FingerPosition canonical_contact(const Polygon& p, const FingerPosition& c) {
  if (c.kind() != FingerPosition::Kind::vertex) return c;
  const std::size_t n = p.size(), j = c.index(), before = (j + n - 1) % n;
  auto along = [&](std::size_t edge) {
    const RationalPoint o = exact_outward_normal(p, edge);
    return sgn(o.x * c.dy() - o.y * c.dx()) == 0 && sgn(o.x * c.dx() + o.y * c.dy()) > 0;
  };
  if (along(before)) return FingerPosition::on_edge(p, static_cast<long>(before), Rational(1), "contact");
  if (along(j)) return FingerPosition::on_edge(p, static_cast<long>(j), Rational(0), "contact");
  return c;
}

RationalPoint exact_contact_point(const Polygon& p, const FingerPosition& c) {
  if (c.is_notch()) throw std::logic_error("exact_contact_point: a notch has more than one contact");
  const auto& v = p.exact_vertex(c.index());
  if (c.kind() == FingerPosition::Kind::edge) {
    const RationalPoint e = exact_edge_vector(p, c.index());
    return {v.x + c.lambda() * e.x, v.y + c.lambda() * e.y};
  }
  return v;
}

FingerPosition FingerPosition::with_lambda(Rational lambda) const {
  FingerPosition c;
  c.data_ = Edge{index(), std::move(lambda)};
  return c;
}

bool same_position(const FingerPosition& a, const FingerPosition& b) {
  if (a.kind() != b.kind()) return false;
  switch (a.kind()) {
    case FingerPosition::Kind::parameter:
      return a.parameter().exact == b.parameter().exact;
    case FingerPosition::Kind::edge:
      return a.index() == b.index() && a.lambda() == b.lambda();
    case FingerPosition::Kind::vertex:
      // Directions are equal as directions: parallel and pointing the same way.
      return a.index() == b.index() && a.dx() * b.dy() == a.dy() * b.dx() && sgn(a.dx() * b.dx() + a.dy() * b.dy()) > 0;
    case FingerPosition::Kind::notch: {
      const auto &x = a.notch_features(), &y = b.notch_features();
      return (x[0] == y[0] && x[1] == y[1]) || (x[0] == y[1] && x[1] == y[0]);
    }
  }
  return false;
}

std::size_t locus_notch(const FingerLocus& locus, const FingerPosition& notch, std::string_view what) {
  const auto& f = notch.notch_features();
  auto feature_of = [&](std::size_t piece) {
    const LocusPiece& p = locus.pieces[piece];
    return TouchFeature{p.kind == LocusPiece::Kind::segment, p.feature};
  };
  const std::size_t m = locus.pieces.size();
  for (const auto& [before, after] : {std::pair{f[0], f[1]}, std::pair{f[1], f[0]}}) {
    std::vector<std::size_t> found;
    for (std::size_t k = 0; k < locus.notches.size(); ++k) {
      const std::size_t piece = locus.notches[k];
      if (feature_of((piece + m - 1) % m) == before && feature_of(piece) == after) found.push_back(k);
    }
    if (found.size() == 1) return found.front();
    if (found.size() > 1)
      throw InputError(std::string(what) + ": Γ has " + std::to_string(found.size()) + " notches from " +
                       to_string(before) + " to " + to_string(after) + "; give the finger by an edge contact");
  }
  std::string listed;
  for (std::size_t k = 0; k < locus.notches.size() && k < 6; ++k) {
    const std::size_t piece = locus.notches[k];
    listed += (k ? ", " : "") + to_string(feature_of((piece + m - 1) % m)) + " / " + to_string(feature_of(piece));
  }
  if (locus.notches.size() > 6) listed += ", …";
  throw InputError(std::string(what) + ": the finger locus has no notch between " + to_string(f[0]) + " and " +
                   to_string(f[1]) + " at this radius" +
                   (listed.empty() ? std::string(" (it has none)") : " (its notches: " + listed + ")"));
}

double approximate_parameter(const OffsetBoundary& b, const FingerPosition& c) {
  if (c.is_parameter()) return c.parameter().value;
  if (c.is_notch()) return notch_parameters(b.locus())[locus_notch(b.locus(), c, "notch")];
  const std::size_t n = b.vertices().size();
  double along;  // arc length from the start of S_i or A_j
  BoundaryFeature::Kind kind;
  if (c.kind() == FingerPosition::Kind::edge) {
    kind = BoundaryFeature::Kind::segment;
    along = to_double(c.lambda()) * b.edge_length(c.index());
  } else {
    kind = BoundaryFeature::Kind::arc;  // A_j starts at o_{j−1}
    const Vec2 o = b.outward_normal((c.index() + n - 1) % n);
    const double dx = to_double(c.dx()), dy = to_double(c.dy());
    along = b.radius() * std::atan2(o.x * dy - o.y * dx, o.x * dx + o.y * dy);
  }
  const std::size_t m = b.feature_of(kind, c.index(), along);
  const double s = (b.features()[m].start + (along - b.features()[m].offset)) / b.length();
  return s >= 1.0 ? 0.0 : std::max(0.0, s);
}

}  // namespace regrasp
