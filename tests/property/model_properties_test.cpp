// The model around the decisions: grasp graphs equal an independent recount, travel goes the way
// the model says, JSON round-trips exactly. Each property runs under the CTest label `property`
// with a fixed seed (RC_PARAMS in tests/CMakeLists.txt); property_support.hpp holds what they
// share, docs/testing.md lists them.
#include "property_support.hpp"

namespace regrasp {
namespace {

// 6. Grasp graphs: edges and components equal an independent recount (each pair decided
// directly, components by a depth-first search), and the union's largest component is at
// least each method's.
TEST(BackendProperties, GraspGraphsEqualAnIndependentRecount) {
  check_reaching({"some edge"}, [&](Reached& reached) {
    const test::ProblemCase c = *test::problems();
    const Problem p = c.problem();
    const bool exact = *rc::gen::arbitrary<bool>();
    const sampled::SampledChecker sampled(p, 0.95);
    const exact::ExactChecker certified(p);
    const Checker& checker = exact ? static_cast<const Checker&>(certified) : sampled;
    GeneratedGrasps g;
    for (int k = 0; k < 7; ++k) g.grasps.push_back(test::valid_grasp(checker));
    GraspGraphOptions options;
    options.threads = test::uniform(1, 4);
    const GraspGraph graph = build_grasp_graph(checker, g, options);
    const int n = static_cast<int>(g.grasps.size());
    std::vector<std::pair<int, int>> edges_p, edges_s, edges_u;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        const Grasp& a = g.grasps[i];
        const Grasp& b = g.grasps[j];
        const RegraspMotion mp = RegraspMotion::make(
            a, b, thesis_mapping(a, b, Interpolation::shortest, Method::parallel), Interpolation::shortest);
        const RegraspMotion ms = RegraspMotion::make(
            a, b, thesis_mapping(a, b, Interpolation::shortest, Method::sequential), Interpolation::shortest);
        const bool ep = checker.check_parallel(mp).verdict == Verdict::valid;
        const bool es = checker.check_all_orders(ms).verdict == Verdict::valid;
        for (auto [edge, edges] : {std::pair{ep, &edges_p}, std::pair{es, &edges_s}, std::pair{ep || es, &edges_u}})
          if (edge) edges->push_back({i, j});
      }
    auto largest = [&](const std::vector<std::pair<int, int>>& edges) {
      return test::component_sizes(n, edges).front();
    };
    RC_ASSERT(graph.parallel.edges == static_cast<std::int64_t>(edges_p.size()));
    RC_ASSERT(graph.sequential.edges == static_cast<std::int64_t>(edges_s.size()));
    RC_ASSERT(graph.combined.edges == static_cast<std::int64_t>(edges_u.size()));
    RC_ASSERT(graph.parallel.largest == largest(edges_p));
    RC_ASSERT(graph.sequential.largest == largest(edges_s));
    RC_ASSERT(graph.combined.largest == largest(edges_u));
    RC_ASSERT(graph.combined.largest >= std::max(graph.parallel.largest, graph.sequential.largest));
    reached("some edge", !edges_u.empty());
  });
}

// 8. Travel follows docs/model.md §6: under `shortest` the signed change δ ≡ b − a (mod 1) lies in
// (−1/2, 1/2] (the shorter way round, ties counter-clockwise); under `direct` δ = b − a.
TEST(BackendProperties, TravelGoesTheWayTheModelSays) {
  // Parameters on a grid of sixteenths half the time, so that half-turn ties (b − a = ±1/2)
  // occur; the expected change is the representative of b − a modulo 1 in (−1/2, 1/2], found
  // here by floor(1/2 − d) rather than by comparisons with ±1/2 as the library does.
  check_reaching({"half-turn tie", "through the origin"}, [&](Reached& reached) {
    const bool grid = *rc::gen::arbitrary<bool>();
    auto parameter = [&] {
      return grid ? FingerParameter::make(ratio(test::uniform(0, 16), 16), "s")
                  : (*test::grasps())[test::uniform(0, 4)].parameter();
    };
    const FingerParameter a = parameter(), b = parameter();
    const Rational d = b.exact - a.exact, half(1, 2);
    mpz_class turns;
    mpz_fdiv_q(turns.get_mpz_t(), Rational(half - d).get_num_mpz_t(), Rational(half - d).get_den_mpz_t());
    const Rational expected = d + Rational(turns);
    RC_ASSERT(signed_travel(a.exact, b.exact, Interpolation::shortest) == expected);
    RC_ASSERT(signed_travel(a.exact, b.exact, Interpolation::direct) == d);
    RC_ASSERT(FingerTravel::between(a, b, Interpolation::shortest).delta == expected);
    reached("half-turn tie", expected == half);
    reached("through the origin", expected != d);
  });
}

// 7. JSON round trip: polygons, grasps and exact rationals are read back unchanged.
RC_GTEST_PROP(BackendProperties, JsonRoundTripsExactly, ()) {
  const test::ProblemCase c = *test::problems();
  RC_ASSERT(vertices_from_json(vertices_to_json(c.vertices), "v") == c.vertices);
  const Grasp g = *test::grasps();
  const Grasp back = grasp_from_json(grasp_to_json(g), "g");
  for (int i = 0; i < 4; ++i) RC_ASSERT(back[i].parameter().exact == g[i].parameter().exact);
  const Rational q = ratio(test::uniform(-1000000, 1000000), test::uniform(1, 1000000));
  RC_ASSERT(rational_from_json(rational_to_json(q), "q") == q);
}

}  // namespace
}  // namespace regrasp
