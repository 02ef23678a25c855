// RapidCheck generators and printers for the property tests: problems (convex
// polygons of several kinds with a finger radius), grasps, valid grasps and regrasp pairs.
#pragma once

#include <rapidcheck.h>

#include <ostream>
#include <string>
#include <vector>

#include "regrasp/decide/checker.hpp"
#include "regrasp/model/problem.hpp"

namespace regrasp {

void showValue(const FingerParameter& s, std::ostream& os);

namespace test {

/// A problem as a property sees it: the exact vertices, the radius, and how they were made.
struct ProblemCase {
  std::vector<RationalPoint> vertices;
  FingerRadius radius = FingerRadius::relative(Rational(25));
  std::string kind;  ///< "grid", "ellipse", "thin", "symmetric", "near-collinear", "short-edge"
  Problem problem() const { return Problem(Polygon(vertices), radius); }
};
void showValue(const ProblemCase& c, std::ostream& os);

/// A value drawn uniformly from [lo, hi) whatever RapidCheck's current size (its `inRange`
/// scales the range with the size, which would crowd small tests near `lo`); it still shrinks.
template <class T>
T uniform(T lo, T hi) {
  return *rc::gen::resize(100, rc::gen::inRange<T>(lo, hi));
}

/// Convex polygons with 3–16 vertices: from small integer grids (exact), from doubles on fat and
/// thin ellipses at scales 1e-6 to 1e6, centrally symmetric ones (parallel edges), with nearly
/// collinear neighbours and with very short edges; radii absolute and as d_P / K (a quarter of
/// them large, K from 3 to 10). Every generated case is a valid problem.
rc::Gen<ProblemCase> problems();
/// Problems of one kind only (the kinds above).
rc::Gen<ProblemCase> problems(const std::string& kind);

/// Four parameters drawn uniformly and sorted (docs/model.md §5), each an exact double.
rc::Gen<Grasp> grasps();

/// A grasp the given checker accepts (for its problem), by rejection from grasps() (at most
/// `tries` draws; the property is discarded when none is found).
Grasp valid_grasp(const Checker& checker, int tries = 200);

/// A second grasp for a regrasp from `a`: half the time a valid neighbour (each finger moved by
/// at most 0.03, as the close pairs that make a grasp graph's edges), else an independent valid
/// grasp.
Grasp partner_grasp(const Checker& checker, const Grasp& a);

}  // namespace test
}  // namespace regrasp
