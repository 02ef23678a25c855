// The way a finger goes between two exact contacts that are not on one edge (docs/model.md §6,
// "Regrasps between exact contacts"): along the offset boundary the shorter way round, cut into
// legs, one per feature it moves on, each passed in an equal share of the finger's time. On a
// segment leg λ is affine in time, on an arc leg the unnormalised outward direction, so every
// state at a rational instant is again an exact contact.
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "regrasp/model/polygon.hpp"
#include "regrasp/model/finger_position.hpp"
#include "regrasp/model/rational.hpp"

namespace regrasp {

/// One leg: part of an edge (λ from `lambda0` to `lambda1`) or of a vertex's arc (outward
/// directions from `d0` to `d1`, unnormalised, turning by less than π).
struct ContactLeg {
  bool arc = false;
  std::size_t index = 0;  ///< the edge, or the vertex
  Rational lambda0, lambda1;
  RationalPoint d0, d1;
  /// On a simple polygon's finger locus Γ: the piece the leg lies on (an index into its pieces),
  /// and whether its start or end is a notch. A notch's λ or direction is algebraic: the leg
  /// then holds the nearest rationals of its doubles (the unit direction, on an arc), which a
  /// double-precision reading uses, while the exact backend encloses the notch itself.
  std::size_t piece = 0;
  bool notch0 = false, notch1 = false;
  /// Whether the leg starts or ends at a notch.
  bool meets_notch() const { return notch0 || notch1; }
  /// The position at local time τ ∈ [0, 1], as one description (canonical_contact).
  FingerPosition at(const Polygon& p, const Rational& tau) const;
};

/// A finger's whole way: leg k of m during t ∈ [k/m, (k+1)/m].
struct ContactRoute {
  bool counter_clockwise = true;
  std::vector<ContactLeg> legs;
  /// The polygon the route was made on (a Problem's, which outlives the motions made on it).
  const Polygon* polygon = nullptr;
  /// The leg that holds t (the earlier one at a junction instant k/m) and t's local time in it.
  std::size_t leg_of(const Rational& t, Rational& tau) const;
  /// The position at t: on its leg, or — where two legs meet at a notch — the notch (kind notch).
  FingerPosition at(const Rational& t) const;
  /// Whether a leg starts or ends at a notch (a route on a simple polygon's Γ through one).
  bool meets_notch() const;
};

/// The route from exact contact `a` to exact contact `b` (not both on one edge, not the same
/// position). The two ways round are compared by length exactly: they can tie only when the
/// outward normals at a and b are opposite, and that case is decided in the algebraic numbers
/// it lives in (sums of square roots); otherwise the lengths differ by a transcendental amount
/// and rigorous enclosures at rising precision separate them. A tie goes counter-clockwise.
/// Throws InputError naming `what` if the enclosures do not separate them at 4096 bits.
ContactRoute contact_route(const Polygon& p, const Rational& squared_radius, const FingerPosition& a,
                           const FingerPosition& b, std::string_view what);

}  // namespace regrasp
