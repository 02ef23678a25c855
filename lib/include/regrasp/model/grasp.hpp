// Grasps: four fingers, each a parameter on the offset boundary or an exact contact
// (docs/model.md §2, §5).
#pragma once

#include <array>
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

/// Throws InputError naming `what` unless `p` is a permutation of 0–3.
void check_permutation(const std::array<int, 4>& p, std::string_view what);

}  // namespace regrasp
