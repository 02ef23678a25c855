// Which finger of the first grasp goes to which finger of the second (docs/model.md §6, thesis §3.3).
#pragma once

#include <string_view>

#include "regrasp/model/finger_travel.hpp"
#include "regrasp/model/grasp.hpp"

namespace regrasp {

/// How a mapping is chosen: `given` (π(i) = i) or `thesis` (chosen over all 24 as §3.3 does).
enum class MappingRule { given, thesis };
/// The regrasp methods M_p (all fingers at once) and M_s (one finger at a time).
enum class Method { parallel, sequential };

std::string_view to_string(MappingRule m);
std::string_view to_string(Method m);
MappingRule parse_mapping_rule(std::string_view text, std::string_view what);
Method parse_method(std::string_view text, std::string_view what);

/// True iff sending finger i to b[π(i)] keeps the fingers' cyclic order around the boundary
/// (a mapping that does not is always invalid: fingers cannot pass each other, docs/model.md §4).
bool keeps_cyclic_order(const Grasp& from, const Grasp& to, const Permutation& pi);

/// The thesis's mapping: parallel minimises the largest travel |δ|, then the sum; sequential
/// the sum, then the largest. Keys are compared exactly. Ties prefer a permutation that keeps
/// the cyclic order, then the lexicographically smallest (π(0), π(1), π(2), π(3)).
Permutation thesis_mapping(const Grasp& from, const Grasp& to, Interpolation interpolation, Method method);

/// π for `rule`: the identity for `given`, thesis_mapping for `thesis`.
Permutation choose_mapping(const Grasp& from, const Grasp& to, Interpolation interpolation, Method method,
                           MappingRule rule);

}  // namespace regrasp
