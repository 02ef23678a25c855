// A finger's disc touching an obstacle edge, or a side of the workspace, parallel to the polygon
// edge the finger is on, with the body unturned (θ = 0), decided exactly
// (proofs/swept_translation.md, claim 9): the disc's centre is the contact, on that edge at an
// irrational place, plus r times the edge's unit normal, but its distance to a parallel line is a
// rational plus or minus r, and whether it is at most r is a question in rationals. Balls only
// approach such a touch (a disc sliding along an edge, or standing on it), so it is asked where
// they leave a pair undecided.
#pragma once

#include <array>
#include <optional>

#include "certified_boundary.hpp"
#include "regrasp/model/environment.hpp"
#include "regrasp/model/problem.hpp"

namespace regrasp::exact {

/// A finger certainly on one polygon edge, the body's vertex mean at a rational point and θ = 0:
/// the edge's start (placed) and direction, exactly, the centre's enclosure (placed, exact ends)
/// and 4r².
struct FingerOnEdge {
  Rational ax, ay, dx, dy;
  std::array<Rational, 2> cx, cy;
  Rational four_r2;
};
/// A finger whose parameter lies in [lo, hi] with the body's vertex mean at `at` (θ = 0), or
/// nothing when it is not certainly on one edge over the whole range.
std::optional<FingerOnEdge> finger_on_edge(const Problem& problem, const CertifiedBoundary& boundary,
                                           const RationalPoint& at, double lo, double hi);
/// Whether its disc certainly meets `obstacle` through an edge parallel to its own: the centre at
/// most r from that edge's line (exactly) and its projection on the closed edge.
bool disc_meets_parallel_edge(const FingerOnEdge& f, const Obstacle& obstacle);
/// Whether its disc certainly meets the complement of the open rectangle `bounds` through a side
/// parallel to its edge: the centre at most r inside that side's line, or beyond it (exactly).
bool disc_leaves_by_parallel_side(const FingerOnEdge& f, const BoundingRectangle& bounds);

}  // namespace regrasp::exact
