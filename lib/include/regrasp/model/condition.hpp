// The ten conditions a grasp's validity rests on (docs/model.md §3–§4): the four cofactors of
// the form-closure rule and the six finger distances |c_i − c_j| − 2r, named as values rather
// than as the numbers 0–9, and sets of them.
#pragma once

#include <array>
#include <cstdint>

#include "regrasp/model/feasibility.hpp"

namespace regrasp {

/// Cofactor k (0–3), or the distance of a finger pair, in kFingerPairs' order.
enum class Condition : std::uint8_t {
  cofactor0,
  cofactor1,
  cofactor2,
  cofactor3,
  fingers01,
  fingers02,
  fingers03,
  fingers12,
  fingers13,
  fingers23,
};
inline constexpr int kConditionCount = 10;

/// The condition numbered `index` (0–3 the cofactors, 4–9 the pairs), its number, and the
/// conditions of cofactor k and of pair p (an index into kFingerPairs).
constexpr Condition condition_at(int index) { return static_cast<Condition>(index); }
constexpr int index_of(Condition c) { return static_cast<int>(c); }
constexpr Condition cofactor_condition(int k) { return condition_at(k); }
constexpr Condition pair_condition(int p) { return condition_at(4 + p); }

constexpr bool is_cofactor(Condition c) { return index_of(c) < 4; }
/// The cofactor (0–3) of a cofactor condition; the pair index (0–5) and its fingers of a pair's.
constexpr int cofactor_of(Condition c) { return index_of(c); }
constexpr int pair_of(Condition c) { return index_of(c) - 4; }
constexpr std::array<int, 2> fingers_of(Condition c) { return kFingerPairs[static_cast<std::size_t>(pair_of(c))]; }

/// A set of conditions (a bit per condition: as cheap as the mask it is).
class ConditionSet {
 public:
  constexpr ConditionSet() = default;
  constexpr ConditionSet(Condition c) : bits_(1u << index_of(c)) {}  // NOLINT: a condition is a set of one
  static constexpr ConditionSet from_bits(unsigned bits) { return ConditionSet(bits & 0x3ffu); }
  static constexpr ConditionSet all() { return ConditionSet(0x3ffu); }
  static constexpr ConditionSet cofactors() { return ConditionSet(0x00fu); }
  static constexpr ConditionSet pairs() { return ConditionSet(0x3f0u); }

  constexpr bool contains(Condition c) const { return (bits_ >> index_of(c)) & 1u; }
  constexpr bool empty() const { return bits_ == 0; }
  constexpr unsigned bits() const { return bits_; }
  constexpr void insert(ConditionSet s) { bits_ |= s.bits_; }
  constexpr void erase(ConditionSet s) { bits_ &= ~s.bits_; }
  /// The lowest-numbered condition of a set that is not empty.
  constexpr Condition first() const {
    int k = 0;
    while (!((bits_ >> k) & 1u)) ++k;
    return condition_at(k);
  }

  friend constexpr ConditionSet operator|(ConditionSet a, ConditionSet b) { return ConditionSet(a.bits_ | b.bits_); }
  friend constexpr ConditionSet operator&(ConditionSet a, ConditionSet b) { return ConditionSet(a.bits_ & b.bits_); }
  /// The conditions of `a` not in `b`.
  friend constexpr ConditionSet operator-(ConditionSet a, ConditionSet b) { return ConditionSet(a.bits_ & ~b.bits_); }
  friend constexpr bool operator==(ConditionSet a, ConditionSet b) = default;

 private:
  constexpr explicit ConditionSet(unsigned bits) : bits_(bits) {}
  unsigned bits_ = 0;
};

}  // namespace regrasp
