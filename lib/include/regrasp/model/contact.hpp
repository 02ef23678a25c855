// A finger's contact given exactly: on an edge at a rational λ, or at a vertex with a
// rational direction in its normal cone; or by a finger parameter as everywhere else.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

#include "regrasp/model/convex_polygon.hpp"
#include "regrasp/model/grasp.hpp"

namespace regrasp {

/// One finger's placement. `segment`: contact v_i + λ e_i on edge i, λ ∈ [0, 1] (the finger
/// centre on S_i). `arc`: contact v_j, the centre at v_j + r·d/|d| for a direction d in the
/// vertex's normal cone (from o_{j−1} to o_j, ends included). `parameter`: the point at s·L.
struct Contact {
  enum class Kind { parameter, segment, arc };
  Kind kind = Kind::parameter;
  FingerParameter parameter;  ///< kind parameter
  std::size_t index = 0;      ///< edge (segment) or vertex (arc)
  Rational lambda;            ///< segment
  Rational dx, dy;            ///< arc: the direction d, exact

  static Contact at_parameter(FingerParameter s);
  /// Throws InputError naming `what` unless edge < n and 0 ≤ λ ≤ 1.
  static Contact on_edge(const ConvexPolygon& p, long edge, Rational lambda, std::string_view what);
  /// Throws InputError naming `what` unless vertex < n and d ≠ 0 lies in the normal cone.
  static Contact at_vertex(const ConvexPolygon& p, long vertex, Rational dx, Rational dy, std::string_view what);

  bool exact() const { return kind != Kind::parameter; }
};

using ContactGrasp = std::array<Contact, 4>;

/// The unnormalised inward normal of an exact contact, a positive multiple of the unit one
/// (docs/model.md §3: form closure does not change under positive scaling): (−e_y, e_x) on edge i,
/// −d at a vertex.
RationalPoint exact_inward_normal(const ConvexPolygon& p, const Contact& c);
/// The contact point of an exact contact: v_i + λ e_i, or v_j.
RationalPoint exact_contact_point(const ConvexPolygon& p, const Contact& c);

/// One description per point: an arc contact at an end of its normal cone (direction along
/// o_{j−1} or o_j) is the junction with a segment, returned as that segment's end (λ = 1 on
/// edge j−1, λ = 0 on edge j); every other contact is returned unchanged. Exact decisions see
/// the edge then (two fingers on one edge have an exactly rational distance).
Contact canonical_contact(const ConvexPolygon& p, const Contact& c);

}  // namespace regrasp
