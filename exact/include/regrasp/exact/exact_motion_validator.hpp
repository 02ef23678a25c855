// The certified backend's motions (docs/model.md §10): the body's collision question and its
// motions decided for every t of the continuum, by certified conservative advancement
// (proofs/conservative_advancement.md) and swept regions (proofs/swept_translation.md,
// proofs/swept_rotation.md).
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "regrasp/decide/motion_validator.hpp"
#include "regrasp/decide/swept_collision.hpp"
#include "regrasp/exact/exact_checker.hpp"

namespace regrasp::exact {

/// Which of a body's parts a motion decision covers (index part + 1: the polygon, then the four
/// finger discs).
using MotionParts = std::array<bool, 5>;
inline constexpr MotionParts kAllParts{true, true, true, true, true};

/// The exact backend's motion validator: made by ExactChecker::motion_validator, it shares that
/// checker's geometry and options and must not outlive it.
class ExactMotionValidator final : public MotionValidator {
 public:
  ExactMotionValidator(const ExactChecker& checker, double sd);

  const ExactOptions& options() const { return checker_.options(); }
  /// The body's collision question with certified enclosures at rising precision (touching
  /// counts as collision; `degenerate` when the body touches to within the enclosures' width at
  /// the highest precision).
  CollisionAnswer check_body(const Environment& environment, const Placement& placement,
                             const std::array<double, 4>& fingers) const override;
  /// A motion decided for every t in [0, 1] by certified conservative advancement
  /// (proofs/conservative_advancement.md): `free` only if the body is certainly collision-free
  /// throughout; `collides` with an instant where it certainly collides (MotionClearance::t) and
  /// the start of the first contact's enclosure (free_until); `undecided` where a part comes
  /// closer to a target than the enclosures tell. sd() serves only MotionClearance::blocked.
  MotionClearance check_motion(const Environment& environment, const BodyMotion& motion,
                               MotionCertificate* certificate = nullptr) const override;
  /// Every order at once, each part's sweep decided once (order_sweeps.cpp): the polygon's
  /// pairs, and each finger's in each stage it moves in among the orders (at most 16 finger
  /// sweeps for 24 orders). Each order's answer combines its five parts' answers: it collides
  /// where one part does first, else is undecided where one is, else is free; each part's
  /// decision has its own evaluation budget.
  std::vector<MotionClearance> check_orders_motion(
      const Environment& environment, const Placement& at, const RegraspMotion& motion,
      const std::vector<Order>& orders, std::vector<MotionCertificate>* certificates = nullptr) const override;
  bool continuous() const override { return true; }
  /// A translation's swept regions (swept_collision.hpp): the body at `from` moved to `to` (the
  /// same θ) with its fingers standing, each (part, target) pair decided in double intervals,
  /// exactly for the polygon at θ = 0 (rational data), and in balls at rising precision up to
  /// the highest; `undecided` only for a pair still unsettled there.
  SweptPairs swept_translation(const Environment& environment, const Placement& from, const Placement& to,
                               const std::array<double, 4>& fingers) const;
  /// A turn in place's swept regions (proofs/swept_rotation.md): the body at `at` turned by Δ,
  /// enclosed by `turn` (certainly not zero), about the placement's point with its fingers
  /// standing; each (part, target) pair in balls at rising precision (`yes`: they meet). The
  /// body at `at` must be certainly free (check_body): the start's own predicates are not asked.
  SweptPairs swept_rotation(const Environment& environment, const Placement& at, const std::array<double, 2>& turn,
                            const std::array<double, 4>& fingers) const;
  /// One stretch's answer per target (index target + 1): the finger over parameters `range`
  /// (exact, at the motion's instants `t`), on an edge (arc_vertex −1: its capsule) or turning on
  /// the arc of vertex `arc_vertex` (the body standing: its arc widened by r).
  std::vector<Truth> slide_apart(const Environment& environment, const BodyMotion& motion,
                                 const std::array<Rational, 2>& range, const std::array<Rational, 2>& t,
                                 long arc_vertex) const;
  /// The polygon's first contact with `target` (−1: the workspace's boundary) in a translation
  /// at θ = 0, exactly (proofs/swept_translation.md, claim 7): `first`, the least t in [0, 1]
  /// where it touches the target, and `witness`, an instant where it certainly meets it —
  /// `first` itself, or the double just after it when the polygon is across the target there.
  /// Nothing when it never touches it.
  struct PolygonContact {
    Rational first, witness;
  };
  std::optional<PolygonContact> first_polygon_contact(const Environment& environment, const Placement& from,
                                                      const Placement& to, int target) const;
  /// The stretches [t0, t1] of a motion that does not turn (a regrasp at a placement, or a
  /// combined motion whose placements share θ) over which finger `finger` slides along one edge
  /// (its centre then moves affinely: a capsule; proofs/swept_translation.md, claim 8) or, the
  /// body standing, turns on one vertex's arc (proofs/swept_rotation.md, claim 6): `apart[target +
  /// 1]` says whether its swept region is certainly apart from that target (yes), certainly meets
  /// it (no), or neither was shown at the highest precision. t0 and t1 are doubles inside the
  /// exact stretch.
  struct Slide {
    double t0 = 0, t1 = 0;
    bool arc = false;  ///< on a vertex's arc (the body standing): no capsule, no gap bound
    std::vector<Truth> apart;
  };
  std::vector<Slide> sliding_stretches(const Environment& environment, const BodyMotion& motion, int finger) const;

 private:
  /// check_motion for the pairs of `parts` alone (index part + 1: the polygon, then the four
  /// discs); with `start_free` the body at t = 0 is known to be certainly free and is not asked
  /// again.
  MotionClearance decide_parts(const Environment& environment, const BodyMotion& motion, MotionCertificate* certificate,
                               const MotionParts& parts, bool start_free) const;
  const ProblemGeometry& geometry() const { return checker_.geometry(); }

  const ExactChecker& checker_;
};

}  // namespace regrasp::exact
