#include "regrasp/model/grasp.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "regrasp/model/input_error.hpp"

namespace regrasp {

bool all_parameters(const Grasp& g) {
  return std::all_of(g.begin(), g.end(), [](const FingerPosition& f) { return f.is_parameter(); });
}

bool all_contacts(const Grasp& g) {
  return std::all_of(g.begin(), g.end(), [](const FingerPosition& f) { return f.is_contact(); });
}

int permutation_index(const Permutation& p) {
  // Lexicographic rank: for each place, how many smaller values are still unused.
  int rank = 0;
  for (int i = 0; i < 4; ++i) {
    int smaller = 0;
    for (int j = i + 1; j < 4; ++j) smaller += p[j] < p[i];
    rank = rank * (4 - i) + smaller;
  }
  return rank;
}

const std::array<Permutation, 24>& all_permutations() {
  static const std::array<Permutation, 24> perms = [] {
    std::array<Permutation, 24> out{};
    Permutation p{0, 1, 2, 3};
    for (auto& slot : out) {
      slot = p;
      std::next_permutation(p.begin(), p.end());
    }
    return out;
  }();
  return perms;
}

void check_permutation(const std::array<int, 4>& p, std::string_view what) {
  std::array<bool, 4> seen{};
  for (int k = 0; k < 4; ++k) {
    if (p[k] < 0 || p[k] > 3)
      throw InputError(std::string(what) + ": entry " + std::to_string(k) + " is " + std::to_string(p[k]) +
                       "; finger indices are 0-3");
    if (seen[p[k]])
      throw InputError(std::string(what) + ": finger " + std::to_string(p[k]) +
                       " appears twice; give each of 0-3 once");
    seen[p[k]] = true;
  }
}

}  // namespace regrasp
