#include "regrasp/model/contact.hpp"

#include <string>

#include "regrasp/model/input_error.hpp"

namespace regrasp {
namespace {

RationalPoint edge_vector(const ConvexPolygon& p, std::size_t i) {
  const auto& a = p.exact_vertex(i);
  const auto& b = p.exact_vertex((i + 1) % p.size());
  return {b.x - a.x, b.y - a.y};
}

}  // namespace

Contact Contact::at_parameter(FingerParameter s) {
  Contact c;
  c.kind = Kind::parameter;
  c.parameter = std::move(s);
  return c;
}

Contact Contact::on_edge(const ConvexPolygon& p, long edge, Rational lambda, std::string_view what) {
  if (edge < 0 || static_cast<std::size_t>(edge) >= p.size())
    throw InputError(std::string(what) + ": edge " + std::to_string(edge) + " does not exist; the polygon has edges 0-" +
                     std::to_string(p.size() - 1));
  if (sgn(lambda) < 0 || lambda > 1)
    throw InputError(std::string(what) + ": lambda " + to_message_string(lambda) + " is outside [0, 1]");
  Contact c;
  c.kind = Kind::segment;
  c.index = static_cast<std::size_t>(edge);
  c.lambda = std::move(lambda);
  return c;
}

Contact Contact::at_vertex(const ConvexPolygon& p, long vertex, Rational dx, Rational dy, std::string_view what) {
  const std::size_t n = p.size();
  if (vertex < 0 || static_cast<std::size_t>(vertex) >= n)
    throw InputError(std::string(what) + ": vertex " + std::to_string(vertex) + " does not exist; the polygon has vertices 0-" +
                     std::to_string(n - 1));
  if (sgn(dx) == 0 && sgn(dy) == 0) throw InputError(std::string(what) + ": direction (0, 0) has no direction");
  const std::size_t j = static_cast<std::size_t>(vertex);
  // Outward normals of the edges before and after v_j, unnormalised: (e_y, −e_x).
  const RationalPoint before = edge_vector(p, (j + n - 1) % n), after = edge_vector(p, j);
  const RationalPoint o_before{before.y, -before.x}, o_after{after.y, -after.x};
  // d is in the cone turning counter-clockwise from o_{j−1} to o_j (an angle below π).
  const Rational c1 = o_before.x * dy - o_before.y * dx;  // cross(o_{j−1}, d) ≥ 0
  const Rational c2 = dx * o_after.y - dy * o_after.x;    // cross(d, o_j) ≥ 0
  if (sgn(c1) < 0 || sgn(c2) < 0)
    throw InputError(std::string(what) + ": direction (" + to_message_string(dx) + ", " + to_message_string(dy) +
                     ") is outside the normal cone of vertex " + std::to_string(j) +
                     " (between the outward normals of edges " + std::to_string((j + n - 1) % n) + " and " +
                     std::to_string(j) + ")");
  Contact c;
  c.kind = Kind::arc;
  c.index = j;
  c.dx = std::move(dx);
  c.dy = std::move(dy);
  return c;
}

RationalPoint exact_inward_normal(const ConvexPolygon& p, const Contact& c) {
  if (c.kind == Contact::Kind::segment) {
    const RationalPoint e = edge_vector(p, c.index);
    return {-e.y, e.x};
  }
  return {-c.dx, -c.dy};
}

Contact canonical_contact(const ConvexPolygon& p, const Contact& c) {
  if (c.kind != Contact::Kind::arc) return c;
  const std::size_t n = p.size(), j = c.index, before = (j + n - 1) % n;
  auto along = [&](std::size_t edge) {
    const RationalPoint e = edge_vector(p, edge);
    const RationalPoint o{e.y, -e.x};
    return sgn(o.x * c.dy - o.y * c.dx) == 0 && sgn(o.x * c.dx + o.y * c.dy) > 0;
  };
  if (along(before)) return Contact::on_edge(p, static_cast<long>(before), Rational(1), "contact");
  if (along(j)) return Contact::on_edge(p, static_cast<long>(j), Rational(0), "contact");
  return c;
}

RationalPoint exact_contact_point(const ConvexPolygon& p, const Contact& c) {
  const auto& v = p.exact_vertex(c.index);
  if (c.kind == Contact::Kind::segment) {
    const RationalPoint e = edge_vector(p, c.index);
    return {v.x + c.lambda * e.x, v.y + c.lambda * e.y};
  }
  return v;
}

}  // namespace regrasp
