// Ferrari–Canny's ε of a set of wrenches, certified (docs/model.md §15, proofs/epsilon_bounds.md):
// the radius of the largest ball about the origin inside their convex hull, bounded from Arb balls
// of the wrenches, which may be a state's tight enclosures or a t-range's wide ones.
#pragma once

#include <vector>

#include "ball.hpp"
#include "certified_boundary.hpp"
#include "regrasp/decide/grasp_quality.hpp"
#include "regrasp/model/problem.hpp"
#include "regrasp/model/wrench.hpp"

namespace regrasp::exact {

/// The torque's reference point and scale (docs/model.md §15): the vertex mean m in the frame of
/// a boundary (relative to its origin), and 1/ρ, ρ the largest distance of a vertex from m.
struct QualityFrame {
  BallPoint centre;
  Ball inverse_scale;
};
QualityFrame quality_frame(const Problem& problem, const CertifiedBoundary& b);

/// A contact's unit-force wrench (n, ((p − m) × n)/ρ) for its contact p and unit inward normal n,
/// both in b's frame.
WrenchT<Ball> scaled_wrench(const FingerEnclosure& f, const QualityFrame& frame, slong prec);

/// Bounds on ε(w) that hold for every choice of wrenches inside the balls: ε is 0 where the origin
/// is not inside the hull (no form closure), and min over the hull's facets of the origin's
/// distance to the facet's plane otherwise. Every triple that may span a facet bounds it from
/// below; every triple's plane normal y bounds it from above by max_k y·w_k (proofs/epsilon_bounds.md).
/// `force`, if given, names for each wrench a class of exactly equal forces (the normal class of
/// the edge its contact is certainly on, ProblemGeometry::normal_class) or −1: a triple with two
/// of one class has a plane that holds the torque axis, whose normal is taken from the forces
/// alone — exact where the balls of the torques would lose to their dependence, so a facet that
/// stays put while those contacts slide keeps a tight bound (proofs/epsilon_bounds.md, claim 3).
EpsilonBounds epsilon_bounds(const std::vector<WrenchT<Ball>>& w, slong prec, const std::vector<int>* force = nullptr);

}  // namespace regrasp::exact
