// docs/model.md §6: the thesis's finger mapping with its exact keys and tie rules (hand-computed).
#include <gtest/gtest.h>

#include "model_fixtures.hpp"
#include "regrasp/model/finger_mapping.hpp"
#include "regrasp/model/random.hpp"

#include <optional>
#include <tuple>

namespace regrasp {
namespace {

using test::grasp;

TEST(FingerMapping, GivenIsTheIdentity) {
  const Grasp a = grasp("0", "1/4", "1/2", "3/4"), b = grasp("3/4", "0", "1/4", "1/2");
  EXPECT_EQ(choose_mapping(a, b, Interpolation::shortest, Method::parallel, MappingRule::given),
            (Permutation{0, 1, 2, 3}));
}

TEST(FingerMapping, ParallelMinimisesTheLargestTravel) {
  // b is a rotated by one finger's place; sending finger i to b[i+1] moves nobody.
  const Grasp a = grasp("0", "1/4", "1/2", "3/4"), b = grasp("3/4", "0", "1/4", "1/2");
  EXPECT_EQ(thesis_mapping(a, b, Interpolation::shortest, Method::parallel), (Permutation{1, 2, 3, 0}));
  EXPECT_EQ(thesis_mapping(a, b, Interpolation::shortest, Method::sequential), (Permutation{1, 2, 3, 0}));
}

TEST(FingerMapping, EqualKeysGoToTheLexicographicallySmallestPermutation) {
  // Every finger 1/8 forward under the identity, or 1/8 back under (3,0,1,2): equal sums (1/2)
  // and equal maxima (1/8), both keep the cyclic order: the identity is smaller.
  const Grasp a = grasp("0", "1/4", "1/2", "3/4"), b = grasp("1/8", "3/8", "5/8", "7/8");
  EXPECT_EQ(thesis_mapping(a, b, Interpolation::shortest, Method::sequential), (Permutation{0, 1, 2, 3}));
  EXPECT_EQ(thesis_mapping(a, b, Interpolation::shortest, Method::parallel), (Permutation{0, 1, 2, 3}));
}

TEST(FingerMapping, EqualKeysPreferKeepingTheCyclicOrder) {
  // Found by exhaustive search on a 1/16 grid and checked by hand: for the sequential key
  // (sum 5/8, then largest 5/16), π = (1,2,0,3) and (2,1,0,3) tie; the first is smaller but
  // sends fingers 0 and 1 past each other, so the second wins.
  const Grasp a = grasp("3/16", "3/8", "1/2", "5/8"), b = grasp("9/16", "3/16", "1/8", "15/16");
  EXPECT_FALSE(keeps_cyclic_order(a, b, {1, 2, 0, 3}));
  EXPECT_TRUE(keeps_cyclic_order(a, b, {2, 1, 0, 3}));
  EXPECT_EQ(thesis_mapping(a, b, Interpolation::shortest, Method::sequential), (Permutation{2, 1, 0, 3}));
}

TEST(FingerMapping, SequentialComparesTheSumFirstAndParallelTheMaximum) {
  // Fingers 0,1 at 0 and 1/16 go to {2/16, 3/16}. Identity: travels 2/16, 2/16 (max 1/8);
  // crossed: 3/16, 1/16 (same sum, max 3/16). Fingers 2,3 fixed far away.
  const Grasp a = grasp("0", "1/16", "1/2", "5/8"), b = grasp("1/8", "3/16", "1/2", "5/8");
  EXPECT_EQ(thesis_mapping(a, b, Interpolation::shortest, Method::sequential), (Permutation{0, 1, 2, 3}));
  EXPECT_EQ(thesis_mapping(a, b, Interpolation::shortest, Method::parallel), (Permutation{0, 1, 2, 3}));
}

TEST(FingerMapping, ParallelAndSequentialKeysChooseDifferently) {
  // Identity: travels 1/8, 0, 0, 5/16 (sum 7/16, largest 5/16). π = (3,0,1,2): travels
  // −3/16, −1/16, −1/4, −1/16 (sum 9/16, largest 1/4). No other permutation beats either key.
  const Grasp a = grasp("1/8", "5/16", "9/16", "5/8"), b = grasp("1/4", "5/16", "9/16", "15/16");
  EXPECT_EQ(thesis_mapping(a, b, Interpolation::shortest, Method::parallel), (Permutation{3, 0, 1, 2}));
  EXPECT_EQ(thesis_mapping(a, b, Interpolation::shortest, Method::sequential), (Permutation{0, 1, 2, 3}));
}

TEST(FingerMapping, CyclicOrderIsReadAroundTheCircle) {
  const Grasp a = grasp("1/10", "2/5", "3/5", "9/10");
  EXPECT_TRUE(keeps_cyclic_order(a, a, {0, 1, 2, 3}));
  EXPECT_TRUE(keeps_cyclic_order(a, a, {1, 2, 3, 0}));  // a rotation of the labels
  EXPECT_FALSE(keeps_cyclic_order(a, a, {1, 0, 2, 3}));
  EXPECT_FALSE(keeps_cyclic_order(a, a, {3, 2, 1, 0}));  // reversed
}

// The rule of docs/model.md §6 written out plainly in exact arithmetic: the reference the filtered
// implementation must agree with.
Permutation brute_force_mapping(const Grasp& a, const Grasp& b, Interpolation interpolation, Method method) {
  Permutation best{};
  std::optional<std::tuple<Rational, Rational, bool>> best_key;
  for (const Permutation& pi : all_permutations()) {
    Rational largest(0), sum(0);
    for (int i = 0; i < 4; ++i) {
      const Rational t = abs(signed_travel(a[i].parameter().exact, b[pi[i]].parameter().exact, interpolation));
      sum += t;
      if (t > largest) largest = t;
    }
    const bool breaks = !keeps_cyclic_order(a, b, pi);
    auto key =
        method == Method::parallel ? std::make_tuple(largest, sum, breaks) : std::make_tuple(sum, largest, breaks);
    if (!best_key || key < *best_key) best_key = key, best = pi;
  }
  return best;
}

TEST(FingerMapping, FilteredKeysAgreeWithExactBruteForceIncludingNearTies) {
  // Grids with denominator 16 make exact ties common; adding k·2^-70 to a parameter changes
  // its exact value but not its double, so the double filter sees a tie that is not one and
  // must defer to exact arithmetic.
  Rng rng(99);
  const Rational tiny(1, mpz_class(1) << 70);
  int cases = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    std::array<Grasp, 2> g;
    for (auto& grasp : g)
      for (auto& p : grasp) {
        Rational s(static_cast<long>(rng.next() % 16), 16);
        if (rng.next() % 2) s += tiny * static_cast<long>(rng.next() % 5);
        if (trial % 3 == 0) s = exact_rational(rng.uniform01());
        p = FingerParameter::make(s, "s");
      }
    for (Interpolation in : {Interpolation::shortest, Interpolation::direct})
      for (Method m : {Method::parallel, Method::sequential}) {
        ASSERT_EQ(thesis_mapping(g[0], g[1], in, m), brute_force_mapping(g[0], g[1], in, m))
            << "trial " << trial << " " << to_string(in) << " " << to_string(m);
        ++cases;
      }
  }
  EXPECT_EQ(cases, 16000);
}

TEST(FingerMapping, ParsesItsNamesAndRejectsOthers) {
  EXPECT_EQ(parse_mapping_rule("thesis", "mapping"), MappingRule::thesis);
  EXPECT_EQ(parse_method("sequential", "method"), Method::sequential);
  EXPECT_THROW(parse_mapping_rule("best", "mapping"), InputError);
  EXPECT_THROW(parse_method("serial", "method"), InputError);
}

}  // namespace
}  // namespace regrasp
