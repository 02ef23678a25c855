// What a checker answers (docs/model.md §6–§8, §10): verdicts, the witness of an invalid state or
// motion, the certificate of a valid one, the degeneracy a certified backend could not settle,
// and the body's collision answer.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "regrasp/model/condition.hpp"
#include "regrasp/model/grasp.hpp"

namespace regrasp {

/// `degenerate` is only ever returned by a certified backend; the sampled one cannot say it.
enum class Verdict { valid, invalid, degenerate };
/// Why a state is not valid (docs/model.md §6 witnesses).
enum class FailureReason { form_closure, finger_overlap };

std::string_view to_string(Verdict v);
/// The verdict of two conditions that must both hold (a regrasp among obstacles: valid and
/// collision-free): invalid if either fails, else degenerate if either is undecided, else valid.
Verdict both_hold(Verdict a, Verdict b);
std::string_view to_string(FailureReason r);

/// A certified enclosure in its backend's own notation (an Arb ball's, a double interval's): the
/// one part of an answer a backend writes as text, since the core has no number type that holds
/// an Arb ball; io writes it as given. An enclosure found in double intervals keeps its two ends
/// and is formatted only when read: a search meets many witnesses that nobody reports (a grasp graph
/// wants verdicts), and formatting one costs more than finding it. Nothing is stored on reading.
class EnclosureText {
 public:
  /// Formats the interval [lo, hi] (the backend's own notation).
  using Formatter = std::string (*)(double lo, double hi);
  EnclosureText() = default;
  EnclosureText(std::string text) : text_(std::move(text)) {}  // NOLINT: a text is an enclosure text
  EnclosureText(const char* text) : text_(text) {}             // NOLINT
  EnclosureText(double lo, double hi, Formatter format) : lo_(lo), hi_(hi), format_(format) {}
  bool empty() const { return !format_ && text_.empty(); }
  std::string text() const { return format_ ? format_(lo_, hi_) : text_; }

 private:
  std::string text_;
  double lo_ = 0, hi_ = 0;
  Formatter format_ = nullptr;
};

/// Where a certified backend could not settle a sign at its highest precision (docs/model.md §8).
struct Degeneracy {
  int stage = 0;
  Rational t0, t1;  ///< the t-range (equal for a single state)
  /// The condition left unsettled; none when it is whether all four cofactors change sign at
  /// one instant (`all_cofactors_flip`, docs/model.md §8).
  std::optional<Condition> condition;
  long precision = 0;       ///< bits
  EnclosureText enclosure;  ///< the last enclosure of the condition
  std::optional<Order> order;
  /// docs/model.md §8's contract, proved where it could be: moving finger `nearby_finger`'s parameter
  /// by at most 2^-`nearby_bits` (the others fixed, at the stalled instant) reaches a
  /// configuration where the condition is exactly zero (a certified sign change, so a zero in
  /// between). −1 when no finger's shift changes the sign (a zero of even order, or no zero).
  int nearby_finger = -1;
  int nearby_bits = 0;
  bool all_cofactors_flip = false;
  /// None of the ten conditions: form closure where a finger may be at a notch of Γ (a simple
  /// polygon), with every contact of each side, could not be settled (docs/model.md §8).
  bool at_notch = false;
};

/// Whether the grasped body is clear of the obstacles and the workspace's bounds (docs/model.md
/// §10): certainly free, certainly colliding (touching counts), or undecided (a certified backend
/// could not separate a touch at its highest precision; never taken as free).
enum class Clearance { free, collides, undecided };
std::string_view to_string(Clearance c);

/// The answer to "is the body at this placement collision-free?" (docs/model.md §10).
struct CollisionAnswer {
  Clearance clearance = Clearance::free;
  int obstacle = -1;   ///< the obstacle met (index), or −1: the boundary
  int part = -1;       ///< −1: the polygon, 0–3: that finger's disc
  long precision = 0;  ///< certified backends: bits used
};

/// The wrenches of a state with more than four (docs/model.md §3): contacts per finger, and
/// the separating pair found by the pair test, or −1s. `many()` is false for four wrenches.
struct ContactWrenches {
  std::array<int, 4> contacts{1, 1, 1, 1};
  std::array<int, 2> separating_pair{-1, -1};
  bool many() const { return contacts[0] + contacts[1] + contacts[2] + contacts[3] > 4; }
};

/// The answer for one static grasp.
struct GraspAnswer {
  Verdict verdict = Verdict::invalid;
  bool form_closure = false;
  bool feasible = false;
  int failing_cofactor = -1;         ///< a cofactor (0–3) that shows the lack of form closure, or −1
  int overlapping_pair = -1;         ///< index into kFingerPairs of an overlapping pair, or −1
  bool form_closure_decided = true;  ///< false: a certified backend could not settle it
  bool feasible_decided = true;
  std::optional<Degeneracy> degeneracy;
  /// More than four wrenches (a finger at a notch of a simple polygon's Γ, docs/model.md §3):
  /// how many contacts each finger has, and without form closure the pair of wrenches (numbered
  /// finger by finger, a notch's contacts in Γ's order) whose cross product separates them all.
  ContactWrenches wrenches;
};

/// The earlier instant of a loss of form closure proved by continuity (docs/model.md §8): the
/// witness's cofactor has the certified sign `sign` here and the opposite sign at the witness's
/// t, so it is exactly zero at some instant strictly between.
struct SignChange {
  Rational t_exact;  ///< the earlier instant
  int sign = 0;      ///< ±1
  EnclosureText enclosure;
  long precision = 0;
};

/// An instant given as the only zero of a polynomial with rational coefficients in the stage's
/// local t in the range (lo, hi], not hi itself (docs/model.md §8): irrational (a rational instant
/// is named as itself).
struct AlgebraicInstant {
  std::vector<Rational> polynomial;  ///< coefficients, lowest degree first
  Rational lo, hi;
};

/// Where a regrasp is not valid: a stage, a local t there, and the condition that fails.
struct Witness {
  int stage = 0;
  double t = 0;
  Rational t_exact;  ///< t exactly
  /// The sampled backend's witness is its sample k of N (t_exact = k/N), written "k/N" as it is.
  std::optional<std::array<std::int64_t, 2>> sample;
  FailureReason reason = FailureReason::form_closure;
  int cofactor = -1;                   ///< for form_closure: a failing cofactor 0–3
  std::array<int, 2> fingers{-1, -1};  ///< for finger_overlap: the pair
  std::optional<Order> order;          ///< for a sequential regrasp: the order the stage belongs to
  EnclosureText enclosure;             ///< certified backends: the failing condition's enclosure at t
  long precision = 0;                  ///< certified backends: bits used at t
  /// A certified backend's proof by a sign change: the state at t itself may be in form
  /// closure (all four cofactors of the opposite sign), the loss lies between.
  std::optional<SignChange> sign_change;
  /// A certified backend's touch at an instant it names only so: two fingers exactly 2r apart
  /// there and farther apart on both sides, so no other instant fails. `t` and `t_exact` are then
  /// a rational in its range, within 2^-64 of it, to show the state; the instant is this one.
  std::optional<AlgebraicInstant> root_of;
  /// A state with more than four wrenches that lacks form closure: no cofactor is named, the
  /// separating pair is (`cofactor` stays −1).
  ContactWrenches wrenches;
};

/// One stage of a certificate: on every listed t-range, every cofactor has the certified sign
/// `cofactor_sign` and every finger distance exceeds 2r. Range ends are doubles taken as the
/// exact dyadic rationals they are (written as exact "p/q" texts in JSON), or, where an end is
/// not a double, `exact_ranges`.
///
/// `across_notch` (a simple polygon's stage where fingers pass notches of Γ, docs/model.md §8):
/// the ranges are short spans around the crossings, and on them every state is in form closure
/// with the contacts it has: each choice of side for each finger that may pass a notch (its
/// piece before the notch, or after, the notch itself included) has its four cofactors of one
/// strict sign, which may differ between choices (`cofactor_sign` is 0), and every finger
/// distance exceeds 2r. A finger at the notch has both sides' contacts, so its state holds
/// either side's and is in form closure too.
struct CertifiedStage {
  int stage = 0;
  int cofactor_sign = 0;
  std::vector<std::array<double, 2>> ranges;
  long precision = 0;  ///< the highest precision used, bits
  bool across_notch = false;
  /// The ranges exactly, where an end is not a double: a route's cut k/m between exact contacts
  /// (a notch instant of a three-leg route is 1/3 or 2/3); written in JSON instead of `ranges`.
  std::vector<std::array<Rational, 2>> exact_ranges{};
};

/// What a certified backend proves for a valid regrasp (docs/model.md §8).
struct Certificate {
  std::vector<CertifiedStage> stages;
  std::optional<Order> order;  ///< sequential: the order certified
};

/// The answer for one regrasp (parallel, or sequential in one order).
struct RegraspAnswer {
  static RegraspAnswer valid() { return RegraspAnswer{Verdict::valid, std::nullopt, std::nullopt, std::nullopt}; }
  static RegraspAnswer invalid(Witness w) {
    return RegraspAnswer{Verdict::invalid, std::move(w), std::nullopt, std::nullopt};
  }

  Verdict verdict = Verdict::invalid;
  std::optional<Witness> witness;          ///< present iff verdict is invalid
  std::optional<Certificate> certificate;  ///< certified backends, valid verdicts
  std::optional<Degeneracy> degeneracy;    ///< certified backends, degenerate verdicts
};

/// The answer for a sequential regrasp over all 24 orders.
struct SequentialAnswer {
  Verdict verdict = Verdict::invalid;      ///< valid iff some order is valid
  std::vector<Order> valid_orders;         ///< in lexicographic order
  std::optional<Witness> witness;          ///< when none is valid: the failure of the first order
  std::optional<Certificate> certificate;  ///< certified backends: the first valid order's
  std::optional<Degeneracy> degeneracy;    ///< when none is valid and some is undecided
};

/// The order a sequential regrasp's answer in every order shows, over which its grasp quality is
/// taken (docs/model.md §15): the first valid order (its certificate's), else its witness's, else
/// (0, 1, 2, 3).
Order shown_order(const SequentialAnswer& a);

/// What a grasp graph keeps of a sequential regrasp: SequentialAnswer without its proofs.
struct OrderVerdicts {
  Verdict verdict = Verdict::invalid;
  std::vector<Order> valid_orders;  ///< in lexicographic order
};

}  // namespace regrasp
