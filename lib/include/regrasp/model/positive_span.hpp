// Form closure with any number of contacts: whether wrenches positively span R³, decided by the
// signs of determinants alone (proofs/positive_span.md). A finger at a notch of a simple polygon
// pushes at each of its contact points, so a state may have more than four wrenches; with four,
// the answer is that of §3's cofactor rule (form_closure.hpp), which stays the rule that names a
// failing cofactor.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "regrasp/model/wrench.hpp"

namespace regrasp {

/// A direction in wrench space (force x, force y, torque).
template <class T>
using WrenchDirection = std::array<T, 3>;

/// Whether the wrenches positively span R³ and, when they do not, a separating direction: y ≠ 0
/// with y · w ≤ 0 for every wrench w (no non-negative combination of them has y · x > 0).
template <class T>
struct PositiveSpan {
  bool spans = false;
  std::optional<WrenchDirection<T>> separating;  // when not
  /// The pair i < j whose cross product gave `separating` (−1s when the wrenches have rank at
  /// most 1, or span).
  std::array<int, 2> pair{-1, -1};
};

/// The pair test of proofs/positive_span.md: the wrenches positively span R³ iff, for every pair
/// i < j with y = w_i × w_j ≠ 0, the determinants det(w_i, w_j, w_k) = y · w_k take both signs
/// (and some pair has y ≠ 0). Exact for exact T (Rational); in double, the signs of rounded
/// determinants (the sampled backend's reading). O(m³) for m wrenches.
template <class T>
PositiveSpan<T> positive_span(const std::vector<WrenchT<T>>& w) {
  const T zero(0);
  // Explicit result types: with GMP's expression templates an `auto` result would refer to
  // temporaries gone by the time it is read.
  auto cross = [](const WrenchT<T>& a, const WrenchT<T>& b) -> WrenchDirection<T> {
    return WrenchDirection<T>{a.fy * b.torque - a.torque * b.fy, a.torque * b.fx - a.fx * b.torque,
                              a.fx * b.fy - a.fy * b.fx};
  };
  auto dot = [](const WrenchDirection<T>& y, const WrenchT<T>& v) -> T {
    return y[0] * v.fx + y[1] * v.fy + y[2] * v.torque;
  };
  auto is_zero = [&](const WrenchDirection<T>& y) { return y[0] == zero && y[1] == zero && y[2] == zero; };
  bool independent_pair = false;
  for (std::size_t i = 0; i < w.size(); ++i)
    for (std::size_t j = i + 1; j < w.size(); ++j) {
      WrenchDirection<T> y = cross(w[i], w[j]);
      if (is_zero(y)) continue;
      independent_pair = true;
      bool positive = false, negative = false;
      for (std::size_t k = 0; k < w.size() && !(positive && negative); ++k) {
        const T d = dot(y, w[k]);
        positive = positive || d > zero;
        negative = negative || d < zero;
      }
      if (positive && negative) continue;
      // Every y · w_k ≤ 0: y separates; every one ≥ 0: −y does.
      if (positive)
        for (T& c : y) c = -c;
      return {false, y, {static_cast<int>(i), static_cast<int>(j)}};
    }
  if (independent_pair) return {true, std::nullopt, {-1, -1}};
  // Rank at most 1: a direction orthogonal to the one line the wrenches lie on (or any, if none).
  for (const WrenchT<T>& v : w)
    for (const WrenchT<T>& axis : {WrenchT<T>{T(1), zero, zero}, WrenchT<T>{zero, T(1), zero}}) {
      const WrenchDirection<T> y = cross(v, axis);
      if (!is_zero(y)) return {false, y, {-1, -1}};
    }
  return {false, WrenchDirection<T>{T(1), zero, zero}, {-1, -1}};
}

}  // namespace regrasp
