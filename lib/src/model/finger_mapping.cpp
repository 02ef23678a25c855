#include "regrasp/model/finger_mapping.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "regrasp/model/input_error.hpp"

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

// Ranks of four exact values (0 = smallest; equal values ranked by their index in their own
// grasp), the order fingers stand in.
std::array<int, 4> ranks(const std::array<const Rational*, 4>& v) {
  std::array<int, 4> r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (*v[j] < *v[i] || (*v[j] == *v[i] && j < i)) ++r[i];
  return r;
}

// True iff two sequences of finger indices are rotations of each other.
bool same_cycle(const std::array<int, 4>& a, const std::array<int, 4>& b) {
  for (int shift = 0; shift < 4; ++shift) {
    bool equal = true;
    for (int k = 0; k < 4 && equal; ++k) equal = a[k] == b[(k + shift) % 4];
    if (equal) return true;
  }
  return false;
}

// The fingers in the order they stand around the boundary (by increasing parameter).
std::array<int, 4> standing_order(const std::array<int, 4>& rank) {
  std::array<int, 4> by{};
  for (int i = 0; i < 4; ++i) by[rank[i]] = i;
  return by;
}

}  // namespace

bool keeps_cyclic_order(const Grasp& from, const Grasp& to, const Permutation& pi) {
  const auto before = standing_order(ranks({&from[0].parameter().exact, &from[1].parameter().exact,
                                            &from[2].parameter().exact, &from[3].parameter().exact}));
  const auto to_rank =
      ranks({&to[0].parameter().exact, &to[1].parameter().exact, &to[2].parameter().exact, &to[3].parameter().exact});
  const auto after = standing_order({to_rank[pi[0]], to_rank[pi[1]], to_rank[pi[2]], to_rank[pi[3]]});
  return same_cycle(before, after);
}

namespace {

// The keys of one permutation: the largest travel and the sum, in double with the exact values
// computed only when a comparison needs them (a filter in the manner of CGAL's predicates).
struct MappingKey {
  int perm = 0;
  double largest = 0, sum = 0;
  bool breaks_cycle = false;
  std::optional<Rational> exact_sum;
  std::optional<Rational> exact_largest;
};

}  // namespace

Permutation thesis_mapping(const Grasp& from, const Grasp& to, Interpolation interpolation, Method method) {
  // |δ| in double from the parameters' doubles: |d| (direct) or min(|d|, 1 − |d|) (shortest),
  // d = b − a. Each parameter's double is within 2^-53 of it (FingerParameter), and the
  // subtraction and 1 − |d| round once each, so every approximate travel is within 4·2^-53.
  std::array<std::array<double, 4>, 4> approx{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const double d = std::fabs(to[j].parameter().value - from[i].parameter().value);
      approx[i][j] = interpolation == Interpolation::shortest ? std::min(d, 1.0 - d) : d;
    }
  std::array<std::array<std::optional<Rational>, 4>, 4> exact;
  auto travel = [&](int i, int j) -> const Rational& {
    if (!exact[i][j])
      exact[i][j] = abs(signed_travel(from[i].parameter().exact, to[j].parameter().exact, interpolation));
    return *exact[i][j];
  };
  // The cyclic-order test needs only the ranks of the parameters, computed once exactly.
  const std::array<int, 4> from_rank = ranks(
      {&from[0].parameter().exact, &from[1].parameter().exact, &from[2].parameter().exact, &from[3].parameter().exact});
  const std::array<int, 4> to_rank =
      ranks({&to[0].parameter().exact, &to[1].parameter().exact, &to[2].parameter().exact, &to[3].parameter().exact});
  const std::array<int, 4> by_from = standing_order(from_rank);

  const auto& perms = all_permutations();
  auto key_of = [&](int k) {
    const Permutation& pi = perms[k];
    MappingKey key;
    key.perm = k;
    for (int i = 0; i < 4; ++i) {
      key.sum += approx[i][pi[i]];
      key.largest = std::max(key.largest, approx[i][pi[i]]);
    }
    key.breaks_cycle =
        !same_cycle(by_from, standing_order({to_rank[pi[0]], to_rank[pi[1]], to_rank[pi[2]], to_rank[pi[3]]}));
    return key;
  };
  auto exact_sum = [&](MappingKey& key) -> const Rational& {
    if (!key.exact_sum) {
      const Permutation& pi = perms[key.perm];
      key.exact_sum = travel(0, pi[0]) + travel(1, pi[1]) + travel(2, pi[2]) + travel(3, pi[3]);
    }
    return *key.exact_sum;
  };
  auto exact_largest = [&](MappingKey& key) -> const Rational& {
    if (!key.exact_largest) {
      const Permutation& pi = perms[key.perm];
      const Rational* m = &travel(0, pi[0]);
      for (int i = 1; i < 4; ++i)
        if (travel(i, pi[i]) > *m) m = &travel(i, pi[i]);
      key.exact_largest = *m;
    }
    return *key.exact_largest;
  };
  // A largest travel is within 4·2^-53 of its exact value; a sum of four (each below 1) within
  // 16·2^-53 plus three roundings of at most 2^-52 each: 22·2^-53. Keys further apart than
  // twice the bound (rounded up) are ordered by their doubles; closer ones exactly.
  constexpr double kLargestBound = 16 * 0x1p-53, kSumBound = 64 * 0x1p-53;
  auto compare_largest = [&](MappingKey& a, MappingKey& b) {
    if (a.largest < b.largest - kLargestBound) return -1;
    if (a.largest > b.largest + kLargestBound) return 1;
    return cmp(exact_largest(a), exact_largest(b));
  };
  auto compare_sum = [&](MappingKey& a, MappingKey& b) {
    if (a.sum < b.sum - kSumBound) return -1;
    if (a.sum > b.sum + kSumBound) return 1;
    return cmp(exact_sum(a), exact_sum(b));
  };
  auto better = [&](MappingKey& a, MappingKey& b) {
    int c = method == Method::parallel ? compare_largest(a, b) : compare_sum(a, b);
    if (c == 0) c = method == Method::parallel ? compare_sum(a, b) : compare_largest(a, b);
    if (c != 0) return c < 0;
    return a.breaks_cycle < b.breaks_cycle;
  };
  // Permutations come in lexicographic order and only a strictly better key replaces the
  // best, so the last tie rule (lexicographically smallest) holds by construction.
  MappingKey best = key_of(0);
  for (int k = 1; k < static_cast<int>(perms.size()); ++k) {
    MappingKey key = key_of(k);
    if (better(key, best)) best = std::move(key);
  }
  return perms[best.perm];
}

Permutation choose_mapping(const Grasp& from, const Grasp& to, Interpolation interpolation, Method method,
                           MappingRule rule) {
  if (rule == MappingRule::given) return {0, 1, 2, 3};
  return thesis_mapping(from, to, interpolation, method);
}

}  // namespace regrasp
