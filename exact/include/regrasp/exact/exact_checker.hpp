// The certified backend (docs/model.md §8): decisions for the whole continuum of t, never wrong.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "regrasp/decide/checker.hpp"

namespace regrasp::exact {

class ProblemGeometry;
class MotionEnds;
class ExactMotionValidator;

/// Limits of the certified search. A sign that is not settled within them is `degenerate`.
struct ExactOptions {
  long start_precision = 64;              ///< bits for the first enclosures
  long max_precision = 1024;              ///< bits beyond which a point's sign is not pursued
  int max_depth = 40;                     ///< t-ranges are halved at most this often: widths ≥ 2^-40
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
  /// An ExactMotionValidator (exact_motion_validator.hpp) at `sd`, sharing this checker's
  /// geometry.
  std::unique_ptr<MotionValidator> motion_validator(double sd) const override;
  /// The doubles of approximate_report, with Arb enclosures of every quantity at the lowest
  /// precision (64, 128, … 1024 bits) at which every cofactor's and margin's sign is certain.
  StateReport explain_state(const Grasp& grasp) const override;
  /// ε from Arb balls of every contact, at rising precision until no finger's enclosure may
  /// hold a notch it does not name (docs/model.md §15).
  std::optional<GraspQuality> grasp_quality(const Grasp& grasp) const override;
  /// Branch and bound over each stage's t (proofs/epsilon_bounds.md): a t-range's enclosures bound
  /// ε from below on all of it, an instant's from above; the range of least lower bound is halved
  /// until the bounds are within 10⁻⁶ of each other (relative) or 20,000 enclosures are made.
  std::optional<MotionQuality> motion_quality(const std::vector<Stage>& stages, const Witness* lost) const override;

 private:
  GraspAnswer check_contact_grasp(const Grasp& grasp) const;
  RegraspAnswer check_contact_stage(const Stage& stage) const;
  /// One stage; `ends`, if given, holds the shared states of the stage's motion. Without
  /// `proofs` the answer carries no witness or certificate, and its search looks for a certain
  /// failure first.
  RegraspAnswer check_stage(const Stage& stage, const MotionEnds* ends, bool proofs) const;
  friend class ExactMotionValidator;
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
