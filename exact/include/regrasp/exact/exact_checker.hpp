// The certified backend (docs/model.md §8): decisions for the whole continuum of t, never wrong.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "regrasp/decide/checker.hpp"
#include "regrasp/decide/swept_collision.hpp"

namespace regrasp::exact {

class ProblemGeometry;
class MotionEnds;

/// Which of a body's parts a motion decision covers (index part + 1: the polygon, then the four
/// finger discs).
using MotionParts = std::array<bool, 5>;
inline constexpr MotionParts kAllParts{true, true, true, true, true};

/// Limits of the certified search. A sign that is not settled within them is `degenerate`.
struct ExactOptions {
  long start_precision = 64;  ///< bits for the first enclosures
  long max_precision = 1024;  ///< bits beyond which a point's sign is not pursued
  int max_depth = 40;         ///< t-ranges are halved at most this often: widths ≥ 2^-40
  std::int64_t max_evaluations = 200000;  ///< range enclosures per stage before giving up

  /// Throws InputError unless 32 ≤ start ≤ max precision and 1 ≤ depth ≤ 200.
  void check() const;
  /// The precisions an exact decision may use: start_precision doubled while it stays at most
  /// max_precision, and max_precision itself.
  std::vector<long> precisions() const;
  /// Calls `attempt(prec)` at each of precisions() in turn until it returns true (settled) or
  /// max_precision has been tried; returns the precision of the last call. Every escalation of
  /// the exact backend goes through it, so each reaches max_precision exactly.
  template <class Attempt>
  long escalate(Attempt&& attempt) const {
    return escalate_from(start_precision, attempt);
  }
  /// The same from `first` (one of precisions()) on.
  template <class Attempt>
  long escalate_from(long first, Attempt&& attempt) const {
    for (long prec = first;; prec = std::min(2 * prec, max_precision))
      if (attempt(prec) || prec >= max_precision) return prec;
  }
};

/// Certified decisions: double intervals first, Arb balls at rising precision where they do not
/// suffice. A grasp is decided by enclosing its four cofactors and six finger distances until
/// every sign is certain. A stage of a regrasp is cut at the junction crossings into pieces,
/// each decided from its two ends by docs/model.md §8's structure (proofs/affine_cofactors.md,
/// proofs/arc_sinusoid.md) or by derivative bounds; what stays open is subdivided. A t-range is
/// certified when every cofactor keeps the sign it has at t = 0 and every distance exceeds 2r on
/// it; a t where two cofactors have certified opposite signs, or a distance is certified at most
/// 2r, is a witness. Ranges narrower than 2^-max_depth that settle neither way make the answer
/// `degenerate` (docs/model.md §8), with a proof of a truly degenerate configuration nearby where one
/// can be found.
class ExactChecker final : public StagewiseChecker {
 public:
  /// Builds what every decision about `problem` shares (the certified boundary at each
  /// precision the options allow, which edges are parallel) once, here; `problem` must outlive
  /// the checker. Throws InputError for options that ExactOptions::check refuses.
  explicit ExactChecker(const Problem& problem, ExactOptions options = {});
  ~ExactChecker() override;

  const ExactOptions& options() const { return options_; }
  std::string name() const override { return "exact"; }
  /// A grasp with exact contacts is decided in exact rational arithmetic where the data are
  /// rational (form closure when every finger is a contact, distances along one edge) and by
  /// enclosures where square roots enter.
  GraspAnswer check_grasp(const Grasp& grasp) const override;

  /// One stage, certified; witness and certificate name stage 0. A stage between exact contacts
  /// is decided exactly: every state at a rational t is an exact contact grasp, the cofactors
  /// are affine in t with rational values at the ends (proofs/affine_cofactors.md), so they are
  /// decided in rational arithmetic, zeros included; each distance is quadratic in t, decided in
  /// rationals where the centres are rational (r and the edge lengths involved rational) and by
  /// balls at rising precision otherwise (a pair at a constant distance by its start). Its
  /// witnesses name exact rational instants (precision 0: exact arithmetic).
  RegraspAnswer check_stage_validity(const Stage& stage) const override;
  /// As StagewiseChecker decides them, stage by stage; the stages of one regrasp share the
  /// filter's states at the ends of the fingers' travels.
  RegraspAnswer check_parallel(const RegraspMotion& motion) const override;
  RegraspAnswer check_sequential(const RegraspMotion& motion, const Order& order) const override;
  SequentialAnswer check_all_orders(const RegraspMotion& motion) const override;
  /// The same verdicts, found sooner (no witness or certificate is built, and the search looks
  /// for a certain failure first); prepared grasps lend their fingers' filter states.
  Verdict parallel_verdict(const RegraspMotion& motion, PreparedEnds ends = {}) const override;
  OrderVerdicts all_orders_verdicts(const RegraspMotion& motion, PreparedEnds ends = {}) const override;
  /// A grasp between parameters: its fingers' filter states and its completed instant.
  std::unique_ptr<const PreparedGrasp> prepare(const Grasp& grasp) const override;
  /// The body's collision question with certified enclosures at rising precision (touching
  /// counts as collision; `degenerate` when the body touches to within the enclosures' width at
  /// the highest precision).
  CollisionAnswer check_body(const Environment& environment, const Placement& placement,
                             const std::array<double, 4>& fingers) const override;
  /// A motion decided for every t in [0, 1] by certified conservative advancement
  /// (proofs/conservative_advancement.md): `free` only if the body is certainly collision-free
  /// throughout; `collides` with an instant where it certainly collides (MotionClearance::t) and
  /// the start of the first contact's enclosure (free_until); `undecided` where a part comes
  /// closer to a target than the enclosures tell. `sd` serves only MotionClearance::blocked.
  MotionClearance check_motion(const Environment& environment, const BodyMotion& motion, double sd,
                               MotionCertificate* certificate = nullptr) const override;
  /// Every order at once, each part's sweep decided once (order_sweeps.cpp): the polygon's
  /// pairs, and each finger's in each stage it moves in among the orders (at most 16 finger
  /// sweeps for 24 orders). Each order's answer combines its five parts' answers: it collides
  /// where one part does first, else is undecided where one is, else is free; each part's
  /// decision has its own evaluation budget.
  std::vector<MotionClearance> check_orders_motion(const Environment& environment, const Placement& at,
                                                   const RegraspMotion& motion, const std::vector<Order>& orders, double sd,
                                                   std::vector<MotionCertificate>* certificates = nullptr) const override;
  bool continuous_motions() const override { return true; }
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
  /// One stretch's answer per target (index target + 1): the finger over parameters `range`
  /// (exact, at the motion's instants `t`), on an edge (arc_vertex −1: its capsule) or turning on
  /// the arc of vertex `arc_vertex` (the body standing: its arc widened by r).
  std::vector<Truth> slide_apart(const Environment& environment, const BodyMotion& motion, const std::array<Rational, 2>& range,
                                 const std::array<Rational, 2>& t, long arc_vertex) const;
  SweptPairs swept_rotation(const Environment& environment, const Placement& at, const std::array<double, 2>& turn,
                            const std::array<double, 4>& fingers) const;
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
  /// The doubles of approximate_report, with Arb enclosures of every quantity at the lowest
  /// precision (64, 128, … 1024 bits) at which every cofactor's and margin's sign is certain.
  StateReport explain_state(const Grasp& grasp) const override;

 private:
  GraspAnswer check_contact_grasp(const Grasp& grasp) const;
  RegraspAnswer check_contact_stage(const Stage& stage) const;
  /// One stage; `ends`, if given, holds the shared states of the stage's motion. Without
  /// `proofs` the answer carries no witness or certificate, and its search looks for a certain
  /// failure first.
  RegraspAnswer check_stage(const Stage& stage, const MotionEnds* ends, bool proofs) const;
  /// check_motion for the pairs of `parts` alone (index part + 1: the polygon, then the four
  /// discs); with `start_free` the body at t = 0 is known to be certainly free and is not asked
  /// again.
  MotionClearance decide_parts(const Environment& environment, const BodyMotion& motion, double sd,
                               MotionCertificate* certificate, const MotionParts& parts, bool start_free) const;
  /// The shared geometry (and this thread's release of Arb's caches when it ends).
  const ProblemGeometry& geometry() const;

  ExactOptions options_;
  std::unique_ptr<const ProblemGeometry> geometry_;
};

/// The exact backend with its limits: an ExactChecker for each problem.
class ExactBackend final : public Backend {
 public:
  /// Throws InputError for options that ExactOptions::check refuses.
  explicit ExactBackend(ExactOptions options = {});
  const ExactOptions& options() const { return options_; }
  std::string name() const override { return "exact"; }
  std::unique_ptr<Checker> checker(const Problem& problem) const override;

 private:
  ExactOptions options_;
};

}  // namespace regrasp::exact
