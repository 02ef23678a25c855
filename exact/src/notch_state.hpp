// A state with a finger exactly at a notch of Γ — the origin's, or one given exactly (docs/model.md §3's note on more
// than four wrenches, proofs/positive_span.md): that finger pushes at both its contacts, so the state has five or more
// wrenches and is decided by the certified pair test, not by §3's cofactor rule. A grasp given so, and every instant of
// a stage in which a finger stands at the origin's notch.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "contact_placement.hpp"
#include "problem_geometry.hpp"
#include "regrasp/model/wrench.hpp"
#include "regrasp/decide/answers.hpp"
#include "regrasp/exact/exact_checker.hpp"

namespace regrasp::exact {

/// Whether finger parameter s is exactly the origin of Γ and a notch is there (docs/model.md
/// §2's note on simple polygons: s = 0 then has both contacts). Other notches lie at parameters
/// that are not rational in general, and a finger given by one is near, not at, it.
bool at_origin_notch(const ProblemGeometry& geometry, const Rational& s);

/// The state of fingers at parameters `s`, some of them at the origin's notch, decided at
/// rising precision: every contact's wrench, positive span by the certified pair test, the
/// distances between centres as ever. A finger of the others that may be at a notch leaves form
/// closure undecided (which side it is on, or whether it is at it, is not known). The answer
/// names every finger's contacts and, without form closure, the separating pair.
GraspAnswer decide_notch_state(const ProblemGeometry& geometry, const std::array<Rational, 4>& s,
                               const ExactOptions& options);

/// The same for a grasp of parameters and exact contacts in any mix, some finger at a notch: a
/// parameter at the origin's, or an exact contact whose place (contact_placement.hpp, given
/// for each exact contact) is a notch. Exact contacts elsewhere push at their one rational
/// contact.
GraspAnswer decide_notch_state(const ProblemGeometry& geometry, const Grasp& grasp,
                               const std::array<std::optional<ContactPlace>, 4>& places, const ExactOptions& options);

/// One state of more than four wrenches judged at `prec`: positive span of `wrenches` by the
/// certified pair and hull tests (when `known`: no finger's enclosure may hold a notch it does
/// not name), the distances of the centres. `degenerate` where either is not settled.
GraspAnswer judge_contacts(const std::vector<WrenchT<Ball>>& wrenches, const std::array<BallPoint, 4>& centre,
                           const Ball& radius, slong prec, bool known);

/// The witness of a failure at the instant t from that state's answer (invalid).
Witness notch_witness(const Rational& t, const GraspAnswer& state);

}  // namespace regrasp::exact
