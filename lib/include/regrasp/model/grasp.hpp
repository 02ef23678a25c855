// Grasps: four fingers, each a parameter on the offset boundary or an exact contact
// (docs/model.md §2, §5).
#pragma once

#include <array>
#include <bit>
#include <cstdint>
#include <vector>
#include <string_view>

#include "regrasp/model/finger_position.hpp"

namespace regrasp {

/// Four finger positions, in any mix of parameters and exact contacts; finger i is the i-th entry.
using Grasp = std::array<FingerPosition, 4>;

/// Whether every finger is given by a parameter (the grasps of graphs, roadmaps and studies).
bool all_parameters(const Grasp& g);
/// Whether every finger is an exact contact.
bool all_contacts(const Grasp& g);

/// The four parameters' doubles (what the collision question and the samplers take); every
/// finger must be a parameter.
inline std::array<double, 4> parameter_values(const Grasp& g) {
  return {g[0].parameter().value, g[1].parameter().value, g[2].parameter().value, g[3].parameter().value};
}

/// The order in which the fingers of a sequential regrasp move (a permutation of 0–3).
using Order = std::array<int, 4>;

/// A finger mapping π: finger i of the first grasp goes to finger π(i) of the second.
using Permutation = std::array<int, 4>;

/// The 24 permutations of 0–3 in lexicographic order.
const std::array<Permutation, 24>& all_permutations();

/// The index of `p` in all_permutations() (its lexicographic rank); `p` must be a permutation.
int permutation_index(const Permutation& p);

/// A set of orders, one bit each in all_permutations()'s order: four bytes where a list of them
/// took up to 400 (a grasp graph of 5000 grasps keeps 12.5 million of these).
class OrderSet {
 public:
  OrderSet() = default;
  explicit OrderSet(const std::vector<Order>& orders) {
    for (const Order& o : orders) insert(o);
  }
  void insert(const Order& o) { bits_ |= std::uint32_t(1) << permutation_index(o); }
  bool contains(const Order& o) const { return (bits_ >> permutation_index(o)) & 1u; }
  std::size_t size() const { return static_cast<std::size_t>(std::popcount(bits_)); }
  bool empty() const { return bits_ == 0; }
  /// The orders, in all_permutations()'s (lexicographic) order.
  std::vector<Order> list() const {
    std::vector<Order> out;
    for (int k = 0; k < 24; ++k)
      if ((bits_ >> k) & 1u) out.push_back(all_permutations()[static_cast<std::size_t>(k)]);
    return out;
  }
  friend bool operator==(const OrderSet&, const OrderSet&) = default;

 private:
  std::uint32_t bits_ = 0;
};

/// Throws InputError naming `what` unless `p` is a permutation of 0–3.
void check_permutation(const std::array<int, 4>& p, std::string_view what);

}  // namespace regrasp
