// Cases built on purpose next to the boundary of validity, which random grasps and regrasps
// almost never reach: grasps on a cofactor's zero, regrasps ending with two fingers 2r(1 ± ε)
// apart, and parallel regrasps whose separation or cofactor comes within ε of zero strictly
// inside the motion (a graze: the condition's minimum over t). All are constructed in double
// (tests/support is free to use the library); what they are is decided by the exact backend and
// the independent re-checker, and the properties only rely on margins a thousand times double's
// rounding.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "regrasp/model/problem.hpp"
#include "regrasp/model/grasp.hpp"

namespace regrasp::test {

/// A grasp moved onto the form-closure boundary in double: one finger slides (within ±0.05 of its
/// parameter) to where the double value of a cofactor containing it changes sign, found by
/// bisection to the last bit (the grasp unchanged when that cofactor keeps its sign there).
Grasp onto_a_cofactor_zero(const Problem& p, Grasp g);

/// The end grasp of a regrasp from `a` in which finger i slides towards finger j (which stands)
/// until, by bisection in double, their centres are `factor`·2r apart (factor near 1); nullopt
/// when they start closer than that.
std::optional<Grasp> ending_at_separation(const Problem& p, const Grasp& a, int i, int j, double factor);

/// The next finger counter-clockwise from finger i of `g`.
int next_finger(const Grasp& g, int i);

/// A condition of validity (docs/model.md §3–4): cofactor `index` (0–3), or the separation of the
/// finger pair kFingerPairs[index] (0–5).
struct Condition {
  enum class Kind { cofactor, separation } kind = Kind::cofactor;
  int index = 0;
  std::string name() const { return kind == Kind::cofactor ? "cofactor" : "separation"; }
};

/// A parallel regrasp (mapping given, shortest travel) whose condition grazes zero inside it.
struct Graze {
  Grasp from, to;  ///< `a` and `b` with one finger's path shifted
  Condition condition;
  double t = 0;  ///< where the condition is least, in (0.02, 0.98)
};

/// A graze of a condition of `kind` whose least value over the motion, relative to its scale (a
/// cofactor: the largest coordinate at t = 0; a separation: 2r), is `margin` — positive: it comes
/// that close and turns back; negative: it crosses over a short interval — at an instant strictly
/// inside the motion, with both ends clear by 10⁻³:
/// - a cofactor of the regrasp `a` → `b`, one finger's whole path shifted (by at most 0.1);
/// - the separation of two neighbouring fingers of `a`, one placed just ahead of the other, the
///   two moving in lockstep past a vertex (the chord across its arc is shorter than on an edge).
/// Tries six times (other cofactors, fingers, pairs); nullopt when none has such a graze.
std::optional<Graze> grazing_mid_motion(const Problem& p, const Grasp& a, const Grasp& b, Condition::Kind kind,
                                        double margin);

}  // namespace regrasp::test
