// A regrasp between two grasps given by exact contacts (docs/model.md §2 and §6).
#pragma once

#include <array>
#include <optional>

#include "regrasp/model/contact.hpp"
#include "regrasp/model/problem.hpp"
#include "regrasp/model/regrasp_motion.hpp"

namespace regrasp {

/// Finger i goes from `from[i]` to `to[i]` (the caller labels the targets: π = identity). Each
/// finger either stands (equal contacts) or moves within one edge: both contacts on edge i, λ
/// going from λ_a to λ_b at constant speed, λ(t) = λ_a + t(λ_b − λ_a). An edge is shorter than
/// L/2 (the rest of the boundary is longer: triangle inequality), so this is the `shortest`
/// interpolation of docs/model.md §6, and every state at a rational t is an exact contact grasp.
struct ContactMotion {
  ContactGrasp from, to;

  /// Throws InputError naming `what` and the finger when a finger is given by a parameter, or
  /// moves other than within one edge.
  static ContactMotion make(ContactGrasp from, ContactGrasp to, std::string_view what);

  bool moves(int finger) const;
  /// Finger i's contact at fraction t ∈ [0, 1] of its travel.
  Contact at(int finger, const Rational& t) const;
};

/// One stage of a contact motion (docs/model.md §6): which fingers move; the others stand at their
/// start (`from`) or, in a sequential stage, at their target once moved.
struct ContactStage {
  const ContactMotion* motion = nullptr;
  std::array<StageFinger::Role, 4> role{};

  bool moves(int finger) const { return role[finger] == StageFinger::Role::moving && motion->moves(finger); }
  /// The four contacts at local time t ∈ [0, 1].
  ContactGrasp at(const Rational& t) const;
};

ContactStage parallel_stage(const ContactMotion& motion);
/// The sequential stage in which `finger` moves while those in `moved_mask` stand at their targets.
ContactStage sequential_stage(const ContactMotion& motion, int finger, unsigned moved_mask);

/// A contact's finger parameter in double (s = arc length / L, within a few ulps): how a
/// double-precision backend places it.
double approximate_parameter(const Problem& problem, const Contact& contact);
/// The motion with every contact replaced by its approximate parameter (identity mapping,
/// `shortest` interpolation): what a double-precision backend decides.
RegraspMotion approximate_motion(const Problem& problem, const ContactMotion& motion);

}  // namespace regrasp
