// Small, hand-checkable inputs shared by the tests: exact polygons, grasps, problems.
#pragma once

#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "regrasp/decide/checker.hpp"
#include "regrasp/model/input_error.hpp"
#include "regrasp/model/problem.hpp"

namespace regrasp::test {

/// A polygon from integer or "p/q" coordinates.
inline std::vector<RationalPoint> points(std::initializer_list<std::pair<const char*, const char*>> xy) {
  std::vector<RationalPoint> out;
  for (const auto& [x, y] : xy) out.push_back({parse_rational(x, "x"), parse_rational(y, "y")});
  return out;
}

/// The rectangle [0,4] × [0,2]: edges 4, 2, 4, 2; perimeter 12.
inline Polygon rectangle_4x2() { return Polygon(points({{"0", "0"}, {"4", "0"}, {"4", "2"}, {"0", "2"}})); }

/// A problem with an absolute radius given exactly.
inline Problem problem_with_radius(Polygon polygon, const char* r) {
  return Problem(std::move(polygon), FingerRadius::absolute(parse_rational(r, "r")));
}

/// Exact contacts: on edge i at λ (integer or "p/q"), at vertex j with direction (dx, dy).
inline FingerPosition edge_contact(const Polygon& p, long i, const char* lambda) {
  return FingerPosition::on_edge(p, i, parse_rational(lambda, "lambda"), "c");
}
inline FingerPosition vertex_contact(const Polygon& p, long j, long dx, long dy) {
  return FingerPosition::at_vertex(p, j, Rational(dx), Rational(dy), "c");
}

inline FingerParameter param(const char* exact) { return FingerParameter::make(parse_rational(exact, "s"), "s"); }
inline FingerParameter param(double s) { return FingerParameter::make(s, "s"); }

inline Grasp grasp(const char* a, const char* b, const char* c, const char* d) {
  return {param(a), param(b), param(c), param(d)};
}
inline Grasp grasp(double a, double b, double c, double d) { return {param(a), param(b), param(c), param(d)}; }

/// The parameter of the point at arc length `length` from the origin.
inline double at_length(const Problem& p, double length) { return length / p.boundary.length(); }

}  // namespace regrasp::test
