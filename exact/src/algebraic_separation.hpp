// Exact signs of finger separations between exact contacts where square roots enter (private
// to exact/). A finger's centre is c + r·u/|u| (c the rational contact, u the rational outward
// direction): r = √(r²) and |u| = √(u·u) are square roots of rationals, so |c_i − c_j|² − 4r²
// lies in a field of square roots over the rationals, where signs are decidable exactly. CORE's
// Expr decides them (floating-point filters first, then root separation bounds), so a touch at
// exactly 2r is a touch, not an enclosure that shrinks around zero for ever.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "regrasp/model/rational.hpp"
#include "regrasp/model/finger_position.hpp"
#include "regrasp/model/grasp.hpp"
#include "regrasp/model/problem.hpp"
#include "rational_polynomial.hpp"

namespace regrasp::exact {

/// A finger centre of an exact contact: the contact and the outward direction (rational; not
/// unit), as docs/model.md §2 defines them.
struct ContactCentre {
  RationalPoint contact, outward;
};
ContactCentre contact_centre(const Problem& problem, const FingerPosition& contact);

/// The cofactors of a grasp of exact contacts, in rationals (wrenches with unnormalised normals,
/// docs/model.md §3: positive scaling keeps every sign).
std::array<Rational, 4> exact_cofactors(const Problem& problem, const Grasp& contacts);

/// √q when it is rational.
std::optional<Rational> rational_sqrt(const Rational& q);

/// The exact sign (−1, 0, +1) of |c_a − c_b|² − 4r².
int separation_sign(const ContactCentre& a, const ContactCentre& b, const Rational& squared_radius);

/// What a decision of two fingers' separation over a stretch shows (docs/model.md §4): more than
/// 2r apart throughout (`apart`); at most 2r at a rational instant (`fails`); exactly 2r at one
/// irrational instant and farther apart on either side (`touches`); or neither was shown.
enum class PairSeparation { apart, fails, touches, undecided };

/// Two fingers over a stage between exact contacts: each contact moves linearly (its edge's
/// outward direction fixed), from a0 to a1 and from b0 to b1, so Δ(t) = c_a − c_b is affine in t
/// and |Δ(t)|² − 4r² a convex quadratic (proofs/affine_cofactors.md).
struct StageSeparation {
  PairSeparation outcome = PairSeparation::apart;
  Rational t;         ///< fails: an exact instant where the separation is at most 2r
  std::string value;  ///< fails: |Δ(t)|² − 4r² there ("0" when exactly zero, else a decimal)
};
/// Decided exactly. `touches`: the least separation is exactly 2r, at an irrational
/// instant strictly inside — a case with no rational instant to name, which
/// proofs/no_irrational_touch.md shows cannot arise for fingers on a convex polygon's edges (it
/// stays as a guard, answered degenerate). `undecided` only
/// when a loss narrower than 2^-4194304 about its instant holds no rational the search tries.
StageSeparation stage_separation(const ContactCentre& a0, const ContactCentre& b0, const ContactCentre& a1,
                                 const ContactCentre& b1, const Rational& squared_radius);

/// A finger turning at vertex v over an arc leg (centre v + r·d/|d|, d from d0 to d1, both
/// rational and turning by less than π; the model's route, contact_route.hpp) against a
/// standing finger's centre, decided exactly: by the leg's two ends (proofs/contact_routes.md).
struct ArcSeparation {
  PairSeparation outcome = PairSeparation::apart;  ///< apart or fails
  Rational t;                                      ///< fails: the end (0 or 1) at most 2r apart
  std::string value;                               ///< fails: |c − c_other|² − 4r² there
};
ArcSeparation arc_separation(const RationalPoint& vertex, const RationalPoint& d0, const RationalPoint& d1,
                             const ContactCentre& other, const Rational& squared_radius);

/// A finger over one piece of a stage between exact contacts, s ∈ [0, 1]: contact
/// c0 + s(c1 − c0) and unnormalised outward direction u0 + s(u1 − u0) — on an edge (u fixed)
/// or turning at a vertex (c fixed at the vertex, u turning by less than π).
struct PieceCentre {
  RationalPoint c0, c1, u0, u1;
  ContactCentre at(const Rational& s) const;
};

/// An instant given as the only zero of `polynomial` in (lo, hi], not hi: irrational (a rational
/// zero is named as itself; rational_zero decides which).
struct IrrationalZero {
  RationalPolynomial polynomial;  ///< square-free
  Rational lo, hi;
};

/// Two fingers of one piece, at least one turning and both moving (a parallel regrasp: the
/// separation is an algebraic function of s, not a quadratic), decided by subdividing [0, 1]:
/// a range is apart when the ball enclosure of q(s) = |c_a − c_b|² − 4r² there, its mean-value
/// form, or the sign of q' with both ends apart shows it; a rational instant where q ≤ 0,
/// decided exactly, is a failure. Where the ranges narrow below 2^-max_depth about an instant
/// the balls cannot settle, or after `max_ranges` ranges, the pair is decided algebraically
/// (algebraic_moving_separation).
struct MovingSeparation {
  PairSeparation outcome = PairSeparation::apart;
  Rational t;          ///< fails: the instant (piece time); touches: instant->lo; undecided: where the search stopped
  std::string value;   ///< fails: q there ("0" when exactly zero, else a decimal); touches: "0"
  long precision = 0;  ///< the highest ball precision used, bits
  /// touches: the fingers are exactly 2r apart at this irrational instant (piece time) and
  /// farther apart on either side of it.
  std::optional<IrrationalZero> instant;
};
MovingSeparation moving_separation(const PieceCentre& a, const PieceCentre& b, const Rational& squared_radius,
                                   int max_depth = 120, int max_ranges = 20000);

/// The polynomial with rational coefficients among whose zeros (in the piece's s) are those of
/// q for two fingers of a piece (proofs/contact_routes.md, claim 6): x = q·αβ written over the
/// square roots α = |u_a(s)|/r and β = |u_b(s)|/r, times its conjugates (those roots' signs
/// flipped, one root at a time, for each root still present).
RationalPolynomial separation_polynomial(const PieceCentre& a, const PieceCentre& b, const Rational& squared_radius);

/// The same pair decided exactly, without subdivision, both apart at s = 0 and 1 (claim 6):
/// q's zeros are among separation_polynomial's, isolated by Sturm sequences; the sign of q at
/// each, by balls (its factor holds 0 while every conjugate factor excludes it) or by CORE's
/// Expr at the algebraic instant, names the first. A crossing gives a rational instant just
/// after it (`fails`), a touch without crossing the irrational instant itself (`touches`), or a
/// rational one (`fails`, value "0"). `undecided` only when the polynomial vanishes identically,
/// which claim 6 shows it never does (kept as a guard).
MovingSeparation algebraic_moving_separation(const PieceCentre& a, const PieceCentre& b,
                                             const Rational& squared_radius);

}  // namespace regrasp::exact
