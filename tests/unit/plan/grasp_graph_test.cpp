// docs/model.md §9: grasp graphs over a checker, independent of the thread count, recounted.
#include <gtest/gtest.h>

#include "model_fixtures.hpp"
#include "regrasp/plan/grasp_graph.hpp"
#include "regrasp/plan/union_find.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace regrasp {
namespace {

TEST(Components, HandCountedExample) {
  // 0–1–2 and 3–4, vertex 5 alone.
  const ComponentSummary s = summarise_components(6, {{0, 1}, {1, 2}, {3, 4}});
  EXPECT_EQ(s.edges, 3);
  EXPECT_EQ(s.components, 3);
  EXPECT_EQ(s.largest, 3);
  EXPECT_EQ(s.sizes, (std::vector<std::int64_t>{3, 2, 1}));
  const ComponentSummary none = summarise_components(4, {});
  EXPECT_EQ(none.components, 4);
  EXPECT_EQ(none.largest, 1);
}

TEST(UnionFind, JoinsSetsAndNamesEachByItsSmallestMember) {
  UnionFind sets(6);
  EXPECT_FALSE(sets.connected(1, 4));
  sets.unite(4, 1);
  sets.unite(5, 4);
  sets.unite(2, 3);
  EXPECT_TRUE(sets.connected(5, 1));
  EXPECT_FALSE(sets.connected(5, 2));
  EXPECT_EQ(sets.find(5), 1);
  EXPECT_EQ(sets.find(3), 2);
  EXPECT_EQ(sets.find(0), 0);
  sets.unite(3, 5);
  EXPECT_EQ(sets.find(2), 1);
  EXPECT_EQ(sets.find(4), 1);
}

class SmallGraph : public ::testing::Test {
 protected:
  Problem p = test::problem_with_radius(test::rectangle_4x2(), "1/5");
  sampled::SampledChecker checker{p, 0.9};
  GraspGraph build(int threads) {
    Rng rng(5);
    GraspGraphOptions o;
    o.threads = threads;
    return build_grasp_graph(checker, generate_valid_grasps(checker, 14, rng, 100000), o);
  }
};

TEST(GraspPair, IsSmallEnoughForFiveThousandGraspsInUnderAGigabyte) {
  // 12.5 million pairs at 5000 grasps: with its orders as a list a pair took 40 bytes and its
  // orders up to 400 more; as 24 bits (OrderSet) it takes at most 24.
  EXPECT_LE(sizeof(GraspPair), 24u);
  EXPECT_EQ(sizeof(OrderSet), 4u);
}

TEST(OrderSet, HoldsEachOfThe24OrdersByItsLexicographicIndex) {
  OrderSet all;
  for (int k = 0; k < 24; ++k) {
    const Order& o = all_permutations()[static_cast<std::size_t>(k)];
    EXPECT_EQ(permutation_index(o), k);
    EXPECT_FALSE(all.contains(o));
    all.insert(o);
    EXPECT_TRUE(all.contains(o));
  }
  EXPECT_EQ(all.size(), 24u);
  const std::vector<Order> some{{3, 2, 1, 0}, {0, 1, 2, 3}, {1, 0, 3, 2}};
  // Listed in lexicographic order, whatever order they were given in.
  EXPECT_EQ(OrderSet(some).list(), (std::vector<Order>{{0, 1, 2, 3}, {1, 0, 3, 2}, {3, 2, 1, 0}}));
  EXPECT_EQ(permutation_index({3, 2, 1, 0}), 23);
  EXPECT_EQ(permutation_index({1, 0, 3, 2}), 7);
}

TEST_F(SmallGraph, IsTheSameForEveryThreadCount) {
  const GraspGraph one = build(1), two = build(2), three = build(3);
  ASSERT_EQ(one.pairs.size(), 14u * 13u / 2u);
  for (const GraspGraph* g : {&two, &three}) {
    ASSERT_EQ(g->pairs.size(), one.pairs.size());
    for (std::size_t k = 0; k < one.pairs.size(); ++k) {
      EXPECT_EQ(g->pairs[k].i, one.pairs[k].i);
      EXPECT_EQ(g->pairs[k].j, one.pairs[k].j);
      EXPECT_EQ(g->pairs[k].parallel, one.pairs[k].parallel);
      EXPECT_EQ(g->pairs[k].orders, one.pairs[k].orders);
    }
    EXPECT_EQ(g->combined.sizes, one.combined.sizes);
  }
}

TEST_F(SmallGraph, EdgesAreTheCheckersAnswersAndTheUnionDominates) {
  const GraspGraph g = build(2);
  std::int64_t parallel = 0, sequential = 0, either = 0;
  for (const GraspPair& pair : g.pairs) {
    ASSERT_LT(pair.i, pair.j);
    const Grasp& a = g.grasps[pair.i];
    const Grasp& b = g.grasps[pair.j];
    const auto mp = RegraspMotion::make(a, b, thesis_mapping(a, b, Interpolation::shortest, Method::parallel),
                                        Interpolation::shortest);
    EXPECT_EQ(pair.parallel, checker.check_parallel(mp).verdict);
    const auto ms = RegraspMotion::make(a, b, thesis_mapping(a, b, Interpolation::shortest, Method::sequential),
                                        Interpolation::shortest);
    std::vector<Order> orders;
    for (const Order& o : all_permutations())
      if (checker.check_sequential(ms, o).verdict == Verdict::valid) orders.push_back(o);
    EXPECT_EQ(pair.orders.list(), orders);
    EXPECT_EQ(pair.sequential == Verdict::valid, !orders.empty());
    parallel += pair.parallel == Verdict::valid;
    sequential += pair.sequential == Verdict::valid;
    either += pair.parallel == Verdict::valid || pair.sequential == Verdict::valid;
  }
  EXPECT_EQ(g.parallel.edges, parallel);
  EXPECT_EQ(g.sequential.edges, sequential);
  EXPECT_EQ(g.combined.edges, either);
  EXPECT_GE(g.combined.largest, g.parallel.largest);
  EXPECT_GE(g.combined.largest, g.sequential.largest);
  EXPECT_LE(g.combined.components, std::min(g.parallel.components, g.sequential.components));
  // Some pairs connect and some do not, or this test would not show much.
  EXPECT_GT(either, 0);
  EXPECT_LT(either, static_cast<std::int64_t>(g.pairs.size()));
}

// A checker that refuses the regrasps from one grasp, as the sampled one refuses absurd sample
// counts.
class RefusingChecker final : public Checker {
 public:
  RefusingChecker(const Checker& inner, Grasp refused)
      : Checker(inner.problem()), inner_(inner), refused_(std::move(refused)) {}
  std::string name() const override { return "refusing"; }
  GraspAnswer check_grasp(const Grasp& g) const override { return inner_.check_grasp(g); }
  RegraspAnswer check_parallel(const RegraspMotion& m) const override {
    if (m.fingers[0].start.parameter().exact == refused_[0].parameter().exact) throw InputError("refused on purpose");
    return inner_.check_parallel(m);
  }
  RegraspAnswer check_sequential(const RegraspMotion& m, const Order& o) const override {
    return inner_.check_sequential(m, o);
  }
  SequentialAnswer check_all_orders(const RegraspMotion& m) const override { return inner_.check_all_orders(m); }
  std::unique_ptr<MotionValidator> motion_validator(double sd) const override { return inner_.motion_validator(sd); }

 private:
  const Checker& inner_;
  Grasp refused_;
};

TEST_F(SmallGraph, AFailureOnAWorkerThreadReachesTheCaller) {
  Rng rng(5);
  const GeneratedGrasps grasps = generate_valid_grasps(checker, 40, rng, 100000);
  const RefusingChecker refusing(checker, grasps.grasps[20]);
  for (int threads : {1, 2, 4}) {
    GraspGraphOptions o;
    o.threads = threads;
    EXPECT_THROW(build_grasp_graph(refusing, grasps, o), InputError) << threads;
  }
}

}  // namespace
}  // namespace regrasp
