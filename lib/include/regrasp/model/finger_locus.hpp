// The finger locus Γ of a simple polygon, in double precision: the outer boundary of P ⊕ D_r,
// the curve a finger's centre follows (the offset boundary of §2, generalised; docs/model.md §3's
// note on simple polygons). Pieces of offset segments and of arcs about convex vertices, in
// order; where two pieces meet at a corner, a notch — the disc touching P at two points. A
// pocket whose mouth is narrower than 2r is closed off: its pieces bound a hole of P ⊕ D_r, not
// Γ. The first step of the oracle's simple polygons (issue 32): the sampled reading, and the
// reference the exact construction is to be checked against; not yet taken by the oracle.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "regrasp/model/vec2.hpp"

namespace regrasp {

/// One piece of Γ: part of the offset segment of edge `feature` (λ from `from` to `to` along the
/// edge, increasing), or part of the arc of radius r about vertex `feature` (angle from `from`
/// to `to`, counter-clockwise, to > from).
struct LocusPiece {
  enum class Kind { segment, arc };
  Kind kind;
  std::size_t feature;
  double from, to;
  Vec2 start, end;
  double length;
};

/// Γ from its origin, counter-clockwise: the pieces in order, each starting where the previous
/// one ends (the last ending where the first starts).
struct FingerLocus {
  std::vector<LocusPiece> pieces;
  /// The pieces k that start at a notch: a corner of Γ between piece k − 1 and piece k, where
  /// the disc touches P at the two features at once.
  std::vector<std::size_t> notches;
  double length = 0;
};

/// One contact point of a finger and its unit inward normal n = (p − c) / r (docs/model.md §3).
struct LocusContact {
  Vec2 point, normal;
};

/// A finger centred on Γ: its centre and every point where it touches the polygon — one on a
/// piece, both of the features that meet at a notch (notch_state).
struct LocusState {
  Vec2 centre;
  std::vector<LocusContact> contacts;
  std::size_t piece = 0;  // the piece holding the centre (the one that starts there at a junction)
};

/// Γ of the simple counter-clockwise polygon `vertices` (validated: validate_simple_polygon) at
/// finger radius r > 0. The origin is the start of the first piece on the offset segment of the
/// lowest-numbered edge that has one, at its smallest λ (where no offset segment has a piece, as
/// on a star whose pockets are all closed: of the arc of the lowest-numbered vertex, at its
/// smallest angle). In double precision: a centre nearer to an
/// edge than r by less than 10^-12 of the polygon's size is taken as r away (a mouth within that
/// of 2r wide is read either way), and pieces' ends within 10^-7 of it as one point; InputError
/// if the pieces then do not close up. Near-linear where each edge has few others within r of it (an R-tree of the
/// edges widened by r picks the ones that can cut a piece); quadratic at worst.
FingerLocus finger_locus(const std::vector<Vec2>& vertices, double r);

/// The point of piece `p` at its own parameter (λ on a segment, the angle on an arc).
Vec2 locus_point(const std::vector<Vec2>& vertices, double r, const LocusPiece& p, double at);

/// The finger at parameter s ∈ [0, 1) of Γ (arc length s·L from the origin, counter-clockwise),
/// with its one contact: pieces are half-open, a finger at a junction belonging to the piece
/// that starts there. A notch's s is irrational in general, and which side of it a double lies
/// on is not for double precision to say: the exact construction will decide it.
LocusState locus_state(const std::vector<Vec2>& vertices, double r, const FingerLocus& locus, double s);

/// The finger exactly at notch `notch` (an index into locus.notches): both contacts, the
/// previous piece's first.
LocusState notch_state(const std::vector<Vec2>& vertices, double r, const FingerLocus& locus, std::size_t notch);

/// Why a finger centred at `centre` is not on Γ, in words for an error message: "its disc would
/// overlap edge k" (or "vertex k", the polygon's point nearest the centre, closer than r), else
/// "it lies in a pocket closed at this radius" (its disc fits there but cannot get out).
std::string locus_miss(const std::vector<Vec2>& vertices, double r, Vec2 centre);

/// Where each notch is, as a finger parameter (its arc length from Γ's origin over L), in the
/// order of locus.notches.
std::vector<double> notch_parameters(const FingerLocus& locus);

/// Four fingers on Γ read in double, as the sampled backend reads a grasp (locus_state: one
/// contact each; a finger at a notch through notch_state elsewhere): form closure with every
/// contact (the wrenches of all contact points positively span R³: positive_span.hpp) and
/// feasibility (every two centres more than 2r apart, docs/model.md §4).
struct LocusGrasp {
  bool form_closure = false, feasible = false;
  std::size_t contacts = 0;  // all four fingers' contact points
};
LocusGrasp locus_grasp(const std::vector<Vec2>& vertices, double r, const FingerLocus& locus,
                       const std::array<double, 4>& s);

}  // namespace regrasp
