// The finger locus Γ of a simple polygon certified (proofs/finger_locus.md, "The certificate"):
// the double-precision construction proposes the pieces and their order; this proves, in ball
// arithmetic at one precision, that they are exactly Γ — every notch an isolated corner with
// its two features, every smooth junction where S_i meets A_{i+1} or A_j meets S_j, every
// piece at distance at least r from the whole polygon (equal to r only at its own contact and
// at its notch ends), the chain's signed area positive (so it is the outer boundary, not a
// hole's), and its first piece the origin of docs/model.md §11 — or says which of these it could
// not show. Then every piece's ends, length and the locus's length are enclosed.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ball.hpp"
#include "certified_boundary.hpp"
#include "locus_junction.hpp"
#include "regrasp/model/finger_locus.hpp"
#include "regrasp/model/polygon.hpp"

namespace regrasp::exact {

/// One piece of Γ with certified ends: on the offset segment of edge `feature.index` (`from` and
/// `to` values of λ), or on the arc about the convex vertex `feature.index` (`from` and `to`
/// angles from o_{j−1}, counter-clockwise, in radians); the centres at its ends; its length;
/// whether it starts at a notch.
struct CertifiedPiece {
  TouchedFeature feature;
  Ball from, to;
  BallPoint start, end;
  Ball length;
  bool notch = false;
};

/// Γ from its origin, counter-clockwise, and its length L.
struct CertifiedLocus {
  std::vector<CertifiedPiece> pieces;
  Ball length;
};

/// The certified locus, or — when some condition could not be shown at this precision — none,
/// and which condition (a mouth exactly 2r wide, three features at r at once, a tangency, or
/// enclosures too wide to tell).
struct LocusCertification {
  std::optional<CertifiedLocus> locus;
  std::string failure;
};

/// Certifies that `proposed` (finger_locus on the polygon's doubles at the radius nearest r) is
/// Γ of `polygon` at the exact radius r (r² = `squared_radius`), at `prec` bits.
LocusCertification certify_locus(const Polygon& polygon, const Rational& squared_radius, const FingerLocus& proposed,
                                 slong prec);

}  // namespace regrasp::exact
