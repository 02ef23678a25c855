#include "regrasp/finger_mapping.hpp"

#include <algorithm>
#include <string>

#include "regrasp/input_error.hpp"

namespace regrasp {

std::string_view to_string(MappingRule m) { return m == MappingRule::given ? "given" : "thesis"; }
std::string_view to_string(Method m) { return m == Method::parallel ? "parallel" : "sequential"; }

MappingRule parse_mapping_rule(std::string_view text, std::string_view what) {
  if (text == "given") return MappingRule::given;
  if (text == "thesis") return MappingRule::thesis;
  throw InputError(std::string(what) + ": \"" + std::string(text) + "\" is not a mapping; use \"given\" or \"thesis\"");
}

Method parse_method(std::string_view text, std::string_view what) {
  if (text == "parallel") return Method::parallel;
  if (text == "sequential") return Method::sequential;
  throw InputError(std::string(what) + ": \"" + std::string(text) +
                   "\" is not a method; use \"parallel\" or \"sequential\"");
}

namespace {

// The fingers listed by increasing parameter (ties by index), read as a cyclic sequence.
template <class Key>
std::array<int, 4> cyclic_sequence(Key key) {
  std::array<int, 4> idx{0, 1, 2, 3};
  std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return key(a) < key(b); });
  return idx;
}

bool same_cycle(const std::array<int, 4>& a, const std::array<int, 4>& b) {
  for (int shift = 0; shift < 4; ++shift) {
    bool equal = true;
    for (int k = 0; k < 4 && equal; ++k) equal = a[k] == b[(k + shift) % 4];
    if (equal) return true;
  }
  return false;
}

}  // namespace

bool keeps_cyclic_order(const Grasp& from, const Grasp& to, const Permutation& pi) {
  auto before = cyclic_sequence([&](int i) -> const Rational& { return from[i].exact; });
  auto after = cyclic_sequence([&](int i) -> const Rational& { return to[pi[i]].exact; });
  return same_cycle(before, after);
}

Permutation thesis_mapping(const Grasp& from, const Grasp& to, Interpolation interpolation, Method method) {
  std::array<std::array<Rational, 4>, 4> travel;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) travel[i][j] = abs(signed_travel(from[i].exact, to[j].exact, interpolation));
  struct Key {
    Rational primary, secondary;
    bool breaks_cycle;
  };
  auto key_of = [&](const Permutation& pi) {
    Rational largest = travel[0][pi[0]], sum = travel[0][pi[0]];
    for (int i = 1; i < 4; ++i) {
      sum += travel[i][pi[i]];
      if (travel[i][pi[i]] > largest) largest = travel[i][pi[i]];
    }
    const bool breaks = !keeps_cyclic_order(from, to, pi);
    return method == Method::parallel ? Key{largest, sum, breaks} : Key{sum, largest, breaks};
  };
  auto better = [](const Key& a, const Key& b) {
    if (int c = cmp(a.primary, b.primary); c != 0) return c < 0;
    if (int c = cmp(a.secondary, b.secondary); c != 0) return c < 0;
    return a.breaks_cycle < b.breaks_cycle;
  };
  // Permutations come in lexicographic order and only a strictly better key replaces the
  // best, so the last tie rule (lexicographically smallest) holds by construction.
  const auto& perms = all_permutations();
  Permutation best = perms[0];
  Key best_key = key_of(best);
  for (std::size_t k = 1; k < perms.size(); ++k) {
    Key key = key_of(perms[k]);
    if (better(key, best_key)) {
      best = perms[k];
      best_key = std::move(key);
    }
  }
  return best;
}

Permutation choose_mapping(const Grasp& from, const Grasp& to, Interpolation interpolation, Method method,
                           MappingRule rule) {
  if (rule == MappingRule::given) return {0, 1, 2, 3};
  return thesis_mapping(from, to, interpolation, method);
}

}  // namespace regrasp
