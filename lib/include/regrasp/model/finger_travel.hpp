// How one finger travels from a to b along the boundary (docs/model.md §6).
#pragma once

#include <memory>
#include <string_view>

#include "regrasp/model/contact_route.hpp"
#include "regrasp/model/finger_position.hpp"
#include "regrasp/model/interpolation.hpp"
#include "regrasp/model/rational.hpp"

namespace regrasp {

struct Problem;

/// The exact signed change δ of a finger moving from a to b (both in [0,1)).
Rational signed_travel(const Rational& a, const Rational& b, Interpolation interpolation);

/// One finger's motion over t ∈ [0,1]. Between parameters a and b: s(t) = a + tδ (mod 1), δ the
/// signed change under the interpolation. Between exact contacts the finger stands (equal
/// positions, δ = 0) or moves within one edge: λ(t) = λ_a + tδ, δ = λ_b − λ_a. An edge is shorter
/// than L/2 (the rest of the boundary is longer: triangle inequality), so that is the `shortest`
/// interpolation of docs/model.md §6, and the position at a rational t is an exact contact.
struct FingerTravel {
  FingerPosition start;
  FingerPosition end;
  Rational delta;          ///< the change of s (parameters) or of λ (an edge contact); ±1 on a route
  double delta_value = 0;  ///< δ in double
  /// Between exact contacts not on one edge: the way along the boundary (contact_route.hpp),
  /// δ = +1 counter-clockwise, −1 clockwise. Shared by the copies of a motion.
  std::shared_ptr<const ContactRoute> route;

  /// Throws InputError naming `what` when a and b are not both parameters, or are exact
  /// contacts that neither are equal nor lie on one edge.
  /// (Taken by value: a motion made from grasps it may use up moves them in.)
  static FingerTravel between(FingerPosition a, FingerPosition b, Interpolation interpolation,
                              std::string_view what = "travel");
  /// Between exact contacts on a polygon, also across vertices (a route); parameters as
  /// `between` takes them. Throws InputError naming `what` as `between` and contact_route do.
  static FingerTravel between(const FingerPosition& a, const FingerPosition& b, Interpolation interpolation,
                              std::string_view what, const Polygon& polygon, const Rational& squared_radius);
  /// Between exact contacts on a polygon that is not convex (docs/model.md §6, "on a simple
  /// polygon"): the finger stands, or moves within one piece of the finger locus Γ — along its
  /// edge (λ affine) or turning on its vertex's arc (one leg) — or along the pieces from one
  /// place to the other, the shorter way round Γ, through smooth junctions and notches (a route,
  /// one leg a piece; a contact given in its notch form may start or end it). Throws InputError
  /// naming `what` when a contact is not on Γ, the two ways round are too close in length to
  /// choose, a finger stands at a notch, or a contact at a notch not given in its notch form
  /// starts or ends a move (neither is decided yet).
  static FingerTravel on_locus(const FingerPosition& a, const FingerPosition& b, std::string_view what,
                               const Problem& problem);
  static FingerTravel standing(const FingerPosition& at) { return {at, at, Rational(0), 0.0, nullptr}; }
  bool moves() const { return sgn(delta) != 0; }
  /// Between parameters or between exact contacts.
  bool between_contacts() const { return start.is_contact(); }
  /// s(t) in double, wrapped into [0,1) (a travel between parameters).
  double at(double t) const;
  /// The position at a rational t ∈ [0, 1], exactly: the parameter a + tδ wrapped into [0, 1),
  /// the edge contact at λ(t), or the route's (its ends at notches the notch contacts given).
  FingerPosition at(const Rational& t) const;
};

}  // namespace regrasp
