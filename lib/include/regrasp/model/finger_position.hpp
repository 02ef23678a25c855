// Where one finger is (docs/model.md §2, §5): a parameter on the offset boundary, or an exact
// contact on an edge or at a vertex. One type for both, so that a grasp, a regrasp and a stage
// can hold fingers of either kind and every backend takes the same inputs.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <variant>

#include "regrasp/model/polygon.hpp"
#include "regrasp/model/offset_boundary.hpp"
#include "regrasp/model/rational.hpp"

namespace regrasp {

/// A feature of the polygon a finger's disc touches (docs/model.md §2): an edge (the finger on its
/// offset segment) or a convex vertex (on its arc). Named in text "edge i" or "arc j".
struct TouchFeature {
  bool edge = true;
  std::size_t index = 0;
  friend bool operator==(const TouchFeature&, const TouchFeature&) = default;
};
/// "edge i" or "arc j".
std::string to_string(const TouchFeature& f);

/// A finger parameter s ∈ [0,1): exact, with its nearest double for the double-precision parts.
struct FingerParameter {
  Rational exact;
  double value = 0;

  /// Throws InputError naming `what` unless 0 ≤ s < 1 (docs/model.md §2: no silent wrapping).
  static FingerParameter make(Rational s, std::string_view what);
  static FingerParameter make(double s, std::string_view what);
};

/// A finger's position. `parameter`: the point at s·L of the offset boundary. `edge`: contact
/// v_i + λ e_i on edge i, λ ∈ [0, 1] (the finger centre on S_i). `vertex`: contact v_j, the
/// centre at v_j + r·d/|d| for a direction d in the vertex's normal cone (from o_{j−1} to o_j,
/// ends included). `notch` (a simple polygon's finger locus Γ): the corner of Γ where the piece
/// on one feature meets the piece on another, the finger touching both (docs/model.md §2's note
/// on simple polygons); which notch that is depends on the radius, so it is found on Γ when the
/// position is used. Only the data of its kind are stored (a grasp of parameters stays as small
/// as four parameters).
class FingerPosition {
 public:
  enum class Kind { parameter, edge, vertex, notch };

  /// Parameter 0.
  FingerPosition() = default;
  /// A parameter is a position (implicit: a grasp can be filled with parameters).
  FingerPosition(FingerParameter s) : data_(std::move(s)) {}
  /// Throws InputError naming `what` unless edge < n and 0 ≤ λ ≤ 1.
  static FingerPosition on_edge(const Polygon& p, long edge, Rational lambda, std::string_view what);
  /// Throws InputError naming `what` unless vertex < n and d ≠ 0 lies in the normal cone (and,
  /// on a polygon that is not convex, the vertex is convex: a reflex one is never touched alone).
  static FingerPosition at_vertex(const Polygon& p, long vertex, Rational dx, Rational dy, std::string_view what);
  /// The notch of Γ between the pieces on features `a` and `b` (either order). Throws InputError
  /// naming `what` unless the polygon is not convex, both features exist, differ, and a vertex
  /// feature is a convex vertex.
  static FingerPosition at_notch(const Polygon& p, TouchFeature a, TouchFeature b, std::string_view what);

  Kind kind() const { return static_cast<Kind>(data_.index()); }
  bool is_parameter() const { return kind() == Kind::parameter; }
  /// An exact contact (edge, vertex or notch).
  bool is_contact() const { return !is_parameter(); }
  bool is_notch() const { return kind() == Kind::notch; }

  /// The parameter (kind parameter).
  const FingerParameter& parameter() const { return std::get<FingerParameter>(data_); }
  /// The edge (kind edge) or vertex (kind vertex) of an exact contact.
  std::size_t index() const { return is_edge() ? std::get<Edge>(data_).index : std::get<Vertex>(data_).index; }
  /// λ on the edge (kind edge).
  const Rational& lambda() const { return std::get<Edge>(data_).lambda; }
  /// The direction d at the vertex (kind vertex), exact.
  const Rational& dx() const { return std::get<Vertex>(data_).dx; }
  const Rational& dy() const { return std::get<Vertex>(data_).dy; }
  /// The two features of a notch, as given (kind notch).
  const std::array<TouchFeature, 2>& notch_features() const { return std::get<Notch>(data_).features; }

  /// The same edge contact at another λ (kind edge; λ ∈ [0, 1] is the caller's promise).
  FingerPosition with_lambda(Rational lambda) const;

 private:
  struct Edge {
    std::size_t index = 0;
    Rational lambda;
  };
  struct Vertex {
    std::size_t index = 0;
    Rational dx, dy;
  };
  struct Notch {
    std::array<TouchFeature, 2> features;
  };
  bool is_edge() const { return kind() == Kind::edge; }

  // The alternatives in the order of Kind.
  std::variant<FingerParameter, Edge, Vertex, Notch> data_;
};

/// Equal as positions: the same parameter, the same edge and λ, the same vertex with
/// directions that are positive multiples of each other, or the same notch (features in either
/// order).
bool same_position(const FingerPosition& a, const FingerPosition& b);

/// The unnormalised inward normal of an edge or vertex contact (not a notch, which has two), a positive multiple of the
/// unit one (docs/model.md §3: form closure does not change under positive scaling): (−e_y, e_x) on edge i, −d at a
/// vertex.
RationalPoint exact_inward_normal(const Polygon& p, const FingerPosition& c);
/// The edge vector e_i = v_{i+1} − v_i, exactly.
RationalPoint exact_edge_vector(const Polygon& p, std::size_t i);
/// The unnormalised outward normal of edge i, (e_i.y, −e_i.x): a positive multiple of o_i.
RationalPoint exact_outward_normal(const Polygon& p, std::size_t i);
/// The contact point of an edge or vertex contact: v_i + λ e_i, or v_j.
RationalPoint exact_contact_point(const Polygon& p, const FingerPosition& c);

/// One description per point: a vertex contact at an end of its normal cone (direction along
/// o_{j−1} or o_j) is the junction with a segment, returned as that segment's end (λ = 1 on
/// edge j−1, λ = 0 on edge j); every other position is returned unchanged. Exact decisions see
/// the edge then (two fingers on one edge have an exactly rational distance).
FingerPosition canonical_contact(const Polygon& p, const FingerPosition& c);

/// A position's finger parameter in double: a parameter's own, an exact contact's arc length
/// / L within a few ulps (how a double-precision backend places an exact contact). Throws
/// InputError when the contact is not on Γ (OffsetBoundary::feature_of) or names no notch of it.
double approximate_parameter(const OffsetBoundary& boundary, const FingerPosition& c);

/// The index into locus.notches of the notch a position of kind notch names: the corner of Γ
/// where the piece on one of its features ends and the piece on the other starts (in the order
/// given if that names one, else the other). InputError naming `what` when Γ has no such notch
/// at this radius (its notches listed, up to a few), or more than one.
std::size_t locus_notch(const FingerLocus& locus, const FingerPosition& notch, std::string_view what);

}  // namespace regrasp
