// The notches of a simple polygon's finger locus as algebraic points (proofs/finger_locus.md): a
// notch is where the disc of radius r touches two features at once — two edges (their offset
// lines meet: coordinates in Q(r|e_a|, r|e_b|)), an edge and a convex vertex (an offset line meets
// the vertex's circle: a root of a quadratic), or two convex vertices (their circles meet: one
// square root) — and its centre is enclosed here at any precision from the exact vertices and r².
// The first exact part of the locus (issue 32); the structure itself is still found in double.
#pragma once

#include <optional>
#include <vector>

#include "ball.hpp"
#include "certified_boundary.hpp"
#include "regrasp/model/polygon.hpp"
#include "regrasp/model/finger_locus.hpp"
#include "regrasp/model/finger_position.hpp"

namespace regrasp::exact {

/// A feature a finger's disc touches: edge `index` (along its offset line) or vertex `index`
/// (on the circle of radius r about it) — the model's TouchFeature.
using TouchedFeature = TouchFeature;

/// The centre of the disc of radius r (r² = `squared_radius`) touching both features, on the
/// outer side of each edge, at `prec` bits: of the (at most two) such centres, the one nearer
/// `near` (a double estimate, the double locus's notch). Nothing when there is none, when the
/// two candidates' enclosures overlap (a tangency: the features' offsets touch, a degenerate
/// notch) or when two edges' offset lines are parallel.
std::optional<BallPoint> junction_centre(const std::vector<RationalPoint>& vertices, const Rational& squared_radius,
                                         TouchedFeature a, TouchedFeature b, Vec2 near, slong prec);

/// Whether every edge but those of `touched` (and, for a touched vertex, its two edges) is
/// certainly farther than r from `centre` at `prec` bits: the notch is then a corner of ∂(P ⊕ D_r)
/// with exactly those contacts (proofs/finger_locus.md, 3). False where some edge may be exactly
/// r away — three features at r at once, as at the floor of a pocket exactly 2r wide — or the
/// enclosures are too wide to tell.
/// `candidates`, if given, are the only edges that can come within r of the centre (the caller's
/// culling, as by boxes widened by more than r); else every edge is tried.
bool notch_is_isolated(const std::vector<RationalPoint>& vertices, const Rational& squared_radius,
                       const BallPoint& centre, const std::array<TouchedFeature, 2>& touched, slong prec,
                       const std::vector<int>* candidates = nullptr);

/// A lower bound of the squared distance from q to the segment ab: the squared distance to the
/// line where the foot may fall inside, else the nearer end's (an enclosure of the true one).
Ball squared_distance_below(const BallPoint& q, const BallPoint& a, const BallPoint& b, slong prec);

/// The features the two pieces of a double locus meet at, at its notch k.
std::array<TouchedFeature, 2> notch_features(const FingerLocus& locus, std::size_t k);

}  // namespace regrasp::exact
