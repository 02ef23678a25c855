// How one finger travels from a to b along the boundary (docs/model.md §6).
#pragma once

#include <string_view>

#include "regrasp/model/grasp.hpp"
#include "regrasp/model/rational.hpp"

namespace regrasp {

/// `shortest` (default): the signed change reduced into (−1/2, 1/2], a tie going
/// counter-clockwise. `direct` (the thesis read literally): b − a, never through the origin.
enum class Interpolation { shortest, direct };

std::string_view to_string(Interpolation i);
/// "shortest" or "direct"; throws InputError naming `what` otherwise.
Interpolation parse_interpolation(std::string_view text, std::string_view what);

/// The exact signed change δ of a finger moving from a to b (both in [0,1)).
Rational signed_travel(const Rational& a, const Rational& b, Interpolation interpolation);

/// One finger's motion s(t) = a + tδ (mod 1), t ∈ [0,1], exactly and in double.
struct FingerTravel {
  FingerParameter start;
  FingerParameter end;
  Rational delta;
  double delta_value = 0;

  static FingerTravel between(const FingerParameter& a, const FingerParameter& b, Interpolation interpolation);
  static FingerTravel standing(const FingerParameter& at) { return {at, at, Rational(0), 0.0}; }
  bool moves() const { return sgn(delta) != 0; }
  /// s(t) in double, wrapped into [0,1).
  double at(double t) const;
};

}  // namespace regrasp
