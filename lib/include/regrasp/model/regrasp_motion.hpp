// A regrasp as a motion: the mapping, every finger's travel, the stages and their pieces (docs/model.md §6).
#pragma once

#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "regrasp/model/finger_mapping.hpp"
#include "regrasp/model/finger_travel.hpp"
#include "regrasp/model/grasp.hpp"
#include "regrasp/model/offset_boundary.hpp"
#include "regrasp/model/problem.hpp"

namespace regrasp {

/// Finger i travels from from[i] to to[mapping[i]] under `interpolation` (finger_travel.hpp).
/// A regrasp's fingers are all parameters or all exact contacts; between exact contacts each
/// finger stands or moves within one edge, whatever the interpolation.
struct RegraspMotion {
  std::array<FingerTravel, 4> fingers;
  Permutation mapping{0, 1, 2, 3};
  Interpolation interpolation = Interpolation::shortest;

  /// Throws InputError naming `what` and the finger when exact contacts and parameters are
  /// mixed, or a finger between exact contacts would leave its edge.
  static RegraspMotion make(const Grasp& from, const Grasp& to, const Permutation& mapping, Interpolation interpolation,
                            std::string_view what = "from/to");
  /// The same, the grasps' positions moved into the travels rather than copied.
  static RegraspMotion make(Grasp&& from, Grasp&& to, const Permutation& mapping, Interpolation interpolation,
                            std::string_view what = "from/to");
  /// The same on `problem`, where a finger between exact contacts may also pass vertices (its
  /// route, contact_route.hpp); the problem must outlive the motion.
  static RegraspMotion make(const Grasp& from, const Grasp& to, const Permutation& mapping, Interpolation interpolation,
                            std::string_view what, const Problem& problem);
  /// Whether the fingers are exact contacts (else parameters).
  bool between_contacts() const { return fingers[0].between_contacts(); }
  /// The state before (from) and after (to, mapped) as grasps indexed by finger.
  Grasp start() const;
  Grasp end() const;
  /// The target grasp as it was given: to[mapping[i]] is finger i's end.
  Grasp target() const;
};

/// One finger within a stage: it follows its travel, or stands at the travel's start or end.
/// It refers to the RegraspMotion's travel, which must outlive the stage.
struct StageFinger {
  enum class Role { moving, at_start, at_end };
  const FingerTravel* travel = nullptr;
  Role role = Role::at_start;

  bool moves() const { return role == Role::moving && travel->moves(); }
  const FingerPosition& start() const { return role == Role::at_end ? travel->end : travel->start; }
  const FingerPosition& end() const { return role == Role::at_start ? travel->start : travel->end; }
  /// The signed change over the stage: the travel's δ if moving, else 0.
  double delta_value() const { return role == Role::moving ? travel->delta_value : 0.0; }
  /// The parameter at local time t, in double (a travel between parameters).
  double at(double t) const { return role == Role::moving ? travel->at(t) : start().parameter().value; }
  /// The position at a rational local time t, exactly.
  FingerPosition at(const Rational& t) const { return role == Role::moving ? travel->at(t) : start(); }
};

/// One stage: over local t ∈ [0,1], finger i does what fingers[i] says. A stage is a view of
/// its RegraspMotion and must not outlive it.
struct Stage {
  std::array<StageFinger, 4> fingers;
  /// Whether the fingers are exact contacts (else parameters).
  bool between_contacts() const { return fingers[0].travel->between_contacts(); }
  /// Whether a moving finger follows a route that meets a notch of a simple polygon's Γ.
  bool passes_notch() const;
  /// Whether a finger stands at a notch of Γ through the stage (given in its notch form: every
  /// state has its two contacts, docs/model.md §6).
  bool stands_at_notch() const;
  /// Either: the stage's states are not all four single contacts.
  bool meets_notch() const { return passes_notch() || stands_at_notch(); }
  /// 0, 1 and every routed mover's leg ends k/m, in order, once each: a finger on a route passes
  /// its legs in equal shares of the stage, leg k during [k/m, (k+1)/m], so between two of these
  /// instants every finger stays on one feature (docs/model.md §6).
  std::vector<Rational> leg_cuts() const;
  /// The largest travel length max_i |δ_i|·L (the sampled rule of docs/model.md §7 uses it; a
  /// stage between parameters).
  double travel_length(const OffsetBoundary& boundary) const;
  /// Finger i's parameter at local time t, in double (a stage between parameters).
  double parameter(int finger, double t) const { return fingers[finger].at(t); }
  /// The four positions at a rational local time t, exactly.
  Grasp at(const Rational& t) const;
};

/// The one stage of a parallel regrasp: every finger moves over the same t.
Stage parallel_stage(const RegraspMotion& motion);
/// The sequential stage in which `finger` moves while the fingers in `moved_mask` (bit i for
/// finger i) already stand at their targets and the others at their starts. A stage depends on
/// the order only through this pair, so all 24 orders share 32 distinct stages.
Stage sequential_stage(const RegraspMotion& motion, int finger, unsigned moved_mask);
/// The four stages of a sequential regrasp in `order` (stage k moves finger order[k]).
std::array<Stage, 4> sequential_stages(const RegraspMotion& motion, const Order& order);
/// A regrasp's stages under `method`: the one parallel stage, or the four sequential ones in
/// `order` (InputError when a sequential regrasp has no order).
std::vector<Stage> regrasp_stages(const RegraspMotion& motion, Method method, const std::optional<Order>& order);

/// A maximal t-range of a stage on which every finger stays on one boundary feature.
struct Piece {
  double t0 = 0, t1 = 1;
  std::array<int, 4> feature{};
};

/// The pieces of a stage, from the double-precision junction crossings t = (σ_m − a)/δ (mod 1).
/// This decomposition is for drawing and reporting; a certified decision must locate the
/// junction crossings itself (the exact backend does).
std::vector<Piece> pieces(const Stage& stage, const OffsetBoundary& boundary);

}  // namespace regrasp
