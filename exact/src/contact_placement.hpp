// Where an exact contact lies on a simple polygon's finger locus Γ, decided exactly (private to
// exact/; docs/model.md §2's note on simple polygons): which certified piece holds the finger's
// centre, and whether the centre is exactly a notch there (the finger then touches both
// features). A contact whose centre is not on Γ — its disc would overlap the polygon, or it lies
// in a pocket closed at this radius — is an input error that says which.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

#include "certified_boundary.hpp"
#include "problem_geometry.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/model/finger_position.hpp"

namespace regrasp::exact {

/// A contact's place on Γ: the certified feature (a piece of Γ, CertifiedBoundary::features())
/// holding its centre, and — when the centre is exactly a notch — the feature that starts there.
struct ContactPlace {
  std::size_t feature = 0;
  std::optional<std::size_t> notch;
};

/// Places an edge, vertex or notch contact on Γ of the (not convex) polygon of `geometry`.
/// Balls at rising precision compare its λ or direction with the pieces' ends; where one is
/// within the balls of a notch, the exact sign of the centre's clearance from the notch's other
/// feature (CORE's Expr: square roots of rationals) says on which side it is, or that it is the
/// notch. Throws InputError naming `what` and the edge or vertex the disc would overlap, or the
/// closed pocket.
ContactPlace place_contact(const ProblemGeometry& geometry, const FingerPosition& contact, std::string_view what,
                           const ExactOptions& options);

/// Where an edge or vertex contact on certified feature `feature` (its place) lies on Γ: its arc
/// length from Γ's origin, at b's precision.
Ball locus_position(const Problem& problem, const CertifiedBoundary& b, const FingerPosition& contact,
                    std::size_t feature);

/// An edge or vertex contact's enclosures at `b`'s precision, in its frame (relative to
/// b.origin()): the rational contact point, the unit inward normal and the centre through one
/// square root each.
FingerEnclosure contact_enclosure(const Problem& problem, const CertifiedBoundary& b, const FingerPosition& contact);

}  // namespace regrasp::exact
