// An independent re-checker of the exact backend's certificates and witnesses:
// MPFI interval arithmetic instead of Arb, its own boundary construction (exterior angles by
// acos, not atan2), its own determinant expansion, and its own subdivision.
#pragma once

#include <array>
#include <string>

#include "regrasp/decide/checker.hpp"

namespace regrasp::test {

/// True iff, at the witness's t, the stage's state certainly fails for the witness's reason:
/// the named finger pair is certainly at most 2r apart, or the cofactors certainly do not have
/// one non-zero sign (two strictly opposite, or one exactly zero — the latter also when three
/// fingers sit on pairwise parallel edges, decided exactly). `why` says what failed otherwise.
bool witness_holds(const Problem& problem, const Stage& stage, const Witness& witness, std::string* why = nullptr,
                   long precision = 256);

/// True iff the stage's state at t certainly fails (a distance certainly at most 2r, or
/// cofactors of certainly mixed sign or one exactly zero): the direct high-precision
/// evaluation the exact backend is compared with.
bool certainly_invalid_at(const Problem& problem, const Stage& stage, const Rational& t, long precision = 256);

/// For a state given by exact contacts whose finger centres are rational (r and the edge
/// lengths involved rational): the ten conditions in exact rational arithmetic, computed along
/// this checker's own path (contact points and unnormalised normals from the vertices, its own
/// determinant expansion, centres c + r·u/|u|). Throws if a centre is not rational.
std::array<Rational, 10> exact_contact_conditions(const Problem& problem, const Grasp& contacts);

/// True iff the witness's condition certainly fails at the exact contact state `contacts`
/// (the stage's state at the witness's t), by exact_contact_conditions.
bool contact_witness_holds(const Problem& problem, const Grasp& contacts, const Witness& witness,
                           std::string* why = nullptr);

/// True iff every state of the stage on [t0, t1] certainly fails: some distance certainly at
/// most 2r over the whole range, or two cofactors certainly of opposite signs over it.
bool certainly_invalid_on(const Problem& problem, const Stage& stage, const Rational& t0, const Rational& t1,
                          long precision = 256);

/// The ten conditions (0–3 cofactors, 4–9 the pairs' |c_i − c_j|² − 4r²) at t, as the exact
/// rational midpoints of MPFI enclosures at `precision` bits, with the largest enclosure width.
struct ConditionValues {
  std::array<Rational, 10> mid;
  double width = 0;
};
ConditionValues condition_values(const Problem& problem, const Stage& stage, const Rational& t, long precision = 256);

/// True iff the certified ranges tile [0, 1] in order and, on each (subdivided at most
/// `extra_depth` times where MPFI's enclosures are wider), every cofactor has the certified sign
/// and every finger distance exceeds 2r.
bool certificate_holds(const Problem& problem, const Stage& stage, const CertifiedStage& certified,
                       std::string* why = nullptr, long precision = 128, int extra_depth = 10);

}  // namespace regrasp::test
