// docs/model.md §10: connecting roadmap nodes by the four methods, and building roadmaps.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "backends.hpp"
#include "model_fixtures.hpp"
#include "regrasp/io/json_format.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/plan/roadmap.hpp"
#include "regrasp/plan/roadmap_query.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace regrasp {
namespace {

using test::points;

// The 2 × 2 square [0,2]², r = 1/4, placed about its mean (1, 1). Grasp A holds every edge at
// its middle, grasp B at three quarters along it (counter-clockwise); the regrasp A → B slides
// each finger by 1/2. Relative to the placement point, finger 0 (bottom) goes from (0, −5/4) to
// (1/2, −5/4) and finger 2 (top) from (0, 5/4) to (−1/2, 5/4). The grasp graph is made by hand:
// A and B adjacent for both methods, with every sequential order valid.
struct Scene {
  Problem problem = test::problem_with_radius(Polygon(points({{"0", "0"}, {"2", "0"}, {"2", "2"}, {"0", "2"}})), "1/4");
  GraspGraph graph;
  Scene() {
    const double arc = problem.radius * std::numbers::pi / 2;
    for (double along : {1.0, 1.5}) {
      Grasp g;
      for (int k = 0; k < 4; ++k) g[k] = FingerParameter::make(test::at_length(problem, 2 * k + k * arc + along), "g");
      graph.grasps.push_back(g);
    }
    GraspPair p{0, 1, Verdict::valid, Verdict::valid, {}};
    Order o{0, 1, 2, 3};
    do p.orders.insert(o);
    while (std::next_permutation(o.begin(), o.end()));
    graph.pairs.push_back(p);
  }
  // Grasp B becomes A with finger 1 moved from the right edge's middle round the corner (2, 2)
  // to the top edge at x = 1.5.
  void take_finger_1_round_the_corner() {
    const double arc = problem.radius * std::numbers::pi / 2;
    graph.grasps[1] = graph.grasps[0];
    graph.grasps[1][1] = FingerParameter::make(test::at_length(problem, 4 + 2 * arc + 0.5), "top");
  }
  Environment environment(const std::string& obstacles) const {
    return environment_from_json(
        nlohmann::json::parse(R"({"bounds": [[-20, -20], [40, 40]], "obstacles": )" + obstacles + "}"), "scene");
  }
};

// A triangle just below the middle of finger 0's slide when the body is at (10, 0): the slide
// passes 0.2 from its top, the fingers at rest 0.32.
const std::string kUnderTheSlideAtTheBottom = "[[[10.25, -1.45], [10.5, -2.5], [10, -2.5]]]";

class Connections : public ::testing::TestWithParam<int> {
 protected:
  std::unique_ptr<Checker> checker(const Problem& p) const { return test::sampled_or_exact(GetParam(), p); }
  ConnectionOutcome connect(const Scene& s, const Environment& e, RoadmapNode a, RoadmapNode b, Connection c,
                            Method m = Method::parallel, RoadmapEdge* edge = nullptr) const {
    RoadmapOptions o;
    o.connection = c, o.method = m, o.sd = 0.1;
    return connect_nodes(*checker(s.problem)->motion_validator(o.sd), e, s.graph, a, b, o, edge);
  }
};

// Down from (10, 10) with A to (10, 0) with B: regrasping first is free (S), regrasping at the
// bottom sweeps finger 0 over the triangle (E, and M, whose move meets nothing).
TEST_P(Connections, StartConnectsWhereEndDoesNot) {
  const Scene s;
  const Environment e = s.environment(kUnderTheSlideAtTheBottom);
  const RoadmapNode top{{10, 10, 0}, 0}, bottom{{10, 0, 0}, 1};
  for (Method m : {Method::parallel, Method::sequential}) {
    RoadmapEdge edge;
    EXPECT_EQ(connect(s, e, top, bottom, Connection::start, m, &edge), ConnectionOutcome::connected);
    ASSERT_EQ(edge.regrasps.size(), 1u);
    EXPECT_EQ(*edge.regrasp_at, top.placement);
    if (m == Method::sequential) {
      EXPECT_EQ(*edge.regrasps[0].order, (Order{0, 1, 2, 3}));
    }
    EXPECT_EQ(connect(s, e, top, bottom, Connection::end, m), ConnectionOutcome::collision);
    EXPECT_EQ(connect(s, e, top, bottom, Connection::midway, m), ConnectionOutcome::collision);
    // Regrasping while moving, finger 0 is far from the triangle by the time it slides over it.
    EXPECT_EQ(connect(s, e, top, bottom, Connection::continuous, m), ConnectionOutcome::connected);
  }
}

// The reverse: up from (10, 0) with A to (10, 10) with B; and against the grasp graph's edge
// direction (B to A), where the regrasp runs backwards and M_s uses the reversed order.
TEST_P(Connections, EndConnectsWhereStartDoesNot) {
  const Scene s;
  const Environment e = s.environment(kUnderTheSlideAtTheBottom);
  const RoadmapNode bottom{{10, 0, 0}, 0}, top{{10, 10, 0}, 1};
  EXPECT_EQ(connect(s, e, bottom, top, Connection::end), ConnectionOutcome::connected);
  EXPECT_EQ(connect(s, e, bottom, top, Connection::start), ConnectionOutcome::collision);
  const RoadmapNode bottom_b{{10, 0, 0}, 1}, top_a{{10, 10, 0}, 0};
  RoadmapEdge edge;
  EXPECT_EQ(connect(s, e, bottom_b, top_a, Connection::end, Method::sequential, &edge), ConnectionOutcome::connected);
  ASSERT_EQ(edge.regrasps.size(), 1u);
  EXPECT_EQ(edge.regrasps[0].from, 1);
  EXPECT_EQ(*edge.regrasps[0].order, (Order{3, 2, 1, 0}));
  EXPECT_EQ(connect(s, e, bottom_b, top_a, Connection::start, Method::sequential), ConnectionOutcome::collision);
}

// Down from (10, 10) with A to (10, 0) with B, with a post under finger 0 of A at the bottom and
// a triangle over finger 2's slide at the top: S cannot regrasp at the top, E's move with A meets
// the post at the last sample; M stops there, steps back one sample to (10, 0.1), where the slide
// clears the post by 0.02, regrasps, and moves on with B, whose finger 0 is 1/2 to the side.
TEST_P(Connections, MidwayRegraspsWhereTheMoveIsBlocked) {
  const Scene s;
  const Environment e =
      s.environment("[[[9.9, -5], [10.1, -5], [10.1, -1.42], [9.9, -1.42]], [[9.75, 11.45], [10, 12.5], [9.5, 12.5]]]");
  const RoadmapNode top{{10, 10, 0}, 0}, bottom{{10, 0, 0}, 1};
  EXPECT_EQ(checker(s.problem)
                ->motion_validator(0.1)
                ->check_body(e, top.placement, parameter_values(s.graph.grasps[0]))
                .clearance,
            Clearance::free);
  EXPECT_EQ(connect(s, e, top, bottom, Connection::start), ConnectionOutcome::collision);
  EXPECT_EQ(connect(s, e, top, bottom, Connection::end), ConnectionOutcome::collision);
  RoadmapEdge edge;
  EXPECT_EQ(connect(s, e, top, bottom, Connection::midway, Method::parallel, &edge), ConnectionOutcome::connected);
  ASSERT_TRUE(edge.regrasp_at);
  EXPECT_NEAR(edge.regrasp_at->y, 0.1, 1e-12);
  // Not adjacent in the grasp graph: refused before any collision check.
  Scene apart;
  apart.graph.pairs[0].parallel = Verdict::invalid;
  EXPECT_EQ(connect(apart, e, top, bottom, Connection::midway), ConnectionOutcome::not_adjacent);
  // The same grasp at both nodes: only a move.
  EXPECT_EQ(connect(s, e, top, {{10, 5, 0}, 0}, Connection::start), ConnectionOutcome::connected);
}

// Thesis §5.2, several regrasps per edge: a third grasp C (every finger 1.75 along its edge) is
// adjacent to B but, by hand, not to A. From A at (0, 0) to C at (10, 0) in the open, the
// thesis's rule refuses (not adjacent); with two regrasps allowed the edge goes A → B → C, at the
// start (S) or over the two halves of the way (C), and the path's steps and states join up.
TEST_P(Connections, SeveralRegraspsFollowAGraspGraphPath) {
  Scene s;
  const double arc = s.problem.radius * std::numbers::pi / 2;
  Grasp c;
  for (int k = 0; k < 4; ++k) c[k] = FingerParameter::make(test::at_length(s.problem, 2 * k + k * arc + 1.75), "c");
  s.graph.grasps.push_back(c);
  GraspPair ac{0, 2, Verdict::invalid, Verdict::invalid, {}}, bc = s.graph.pairs[0];
  bc.i = 1, bc.j = 2;
  s.graph.pairs = {s.graph.pairs[0], ac, bc};
  const Environment e = s.environment("[]");
  const RoadmapNode a{{0, 0, 0}, 0}, goal{{10, 0, 0}, 2};
  RoadmapOptions o;
  o.sd = 0.5;
  for (Connection how : {Connection::start, Connection::end, Connection::midway, Connection::continuous})
    for (Method m : {Method::parallel, Method::sequential}) {
      o.connection = how, o.method = m, o.regrasps = 1;
      EXPECT_EQ(connect_nodes(*checker(s.problem)->motion_validator(o.sd), e, s.graph, a, goal, o),
                ConnectionOutcome::not_adjacent);
      o.regrasps = 2;
      RoadmapEdge edge;
      ASSERT_EQ(connect_nodes(*checker(s.problem)->motion_validator(o.sd), e, s.graph, a, goal, o, &edge),
                ConnectionOutcome::connected);
      ASSERT_EQ(edge.regrasps.size(), 2u);
      EXPECT_EQ(edge.regrasps[0].from, 0);
      EXPECT_EQ(edge.regrasps[0].to, 1);
      EXPECT_EQ(edge.regrasps[1].to, 2);
      EXPECT_EQ(edge.regrasps[0].order.has_value(), m == Method::sequential);
      EXPECT_EQ(edge.regrasp_at.has_value(), how != Connection::continuous);
      // Walked as a path, each step starts where the last ended, with the fingers where they were.
      Roadmap map;
      map.nodes = {{{0, 20, 0}, 1}};
      const PlanResult plan = plan_path(*checker(s.problem), e, s.graph, map, a, goal, o);
      ASSERT_TRUE(plan.found);
      int regrasps = 0;
      for (std::size_t k = 0; k < plan.steps.size(); ++k) {
        const PathStep& step = plan.steps[k];
        regrasps += step.kind != PathStep::Kind::move;
        const BodyState begin = body_state(s.graph, step, 0), end = body_state(s.graph, step, 1);
        EXPECT_EQ(begin.placement, step.from);
        EXPECT_EQ(end.placement, step.to);
        const auto from = parameter_values(s.graph.grasps[static_cast<std::size_t>(step.grasp_from)]);
        const auto to = parameter_values(s.graph.grasps[static_cast<std::size_t>(step.grasp_to)]);
        for (int i = 0; i < 4; ++i) {
          EXPECT_NEAR(std::remainder(begin.fingers[i] - from[i], 1.0), 0, 1e-12) << k << " finger " << i;
          EXPECT_NEAR(std::remainder(end.fingers[i] - to[step.mapping[i]], 1.0), 0, 1e-12) << k << " finger " << i;
        }
        if (k > 0) {
          EXPECT_EQ(step.from, plan.steps[k - 1].to);
        }
      }
      EXPECT_EQ(regrasps, 2);
      // The frames for a picture: every step begins with one, the last ends the path.
      const auto frames = path_frames(s.graph, plan.steps, 2, 8);
      ASSERT_FALSE(frames.empty());
      EXPECT_EQ(frames.back().state.placement, goal.placement);
      EXPECT_EQ(frames.back().step, plan.steps.size() - 1);
    }
}

INSTANTIATE_TEST_SUITE_P(SampledAndExact, Connections, ::testing::Values(0, 1));

// A roadmap over a real grasp graph: the counts add up, every edge joins grasps that are equal or
// adjacent, and the roadmap is the same for any thread count.
TEST(Roadmap, CountsAddUpAndDoNotDependOnTheThreadCount) {
  const Problem p(
      Polygon(points({{"0", "0"}, {"16", "0"}, {"17", "7"}, {"14", "13"}, {"8", "16"}, {"2", "14"}, {"-1", "8"}})),
      FingerRadius::relative(Rational(25)));
  const sampled::SampledChecker checker(p, 0.95);
  Rng grng(3);
  GraspGraphOptions go;
  const GraspGraph g = build_grasp_graph(checker, generate_valid_grasps(checker, 12, grng, 100000), go);
  const Environment e = environment_from_json(
      nlohmann::json::parse(R"({"bounds": [[0, 0], [120, 80]], "obstacles": [[[50, 0], [60, 0], [60, 35], [50, 35]],
                                                                        [[50, 50], [60, 50], [60, 80], [50, 80]]]})"),
      "wall");
  RoadmapOptions o;
  o.nodes = 14, o.connection = Connection::midway, o.method = Method::sequential, o.sd = 0.5;
  std::vector<Roadmap> maps;
  for (int threads : {1, 2}) {
    o.threads = threads;
    Rng rng(5);
    maps.push_back(build_roadmap(checker, e, g, o, rng));
  }
  const Roadmap& m = maps[0];
  EXPECT_EQ(m.attempts, 14 * 13 / 2);
  EXPECT_EQ(m.attempts, static_cast<std::int64_t>(m.edges.size()) + m.not_adjacent + m.collisions + m.undecided);
  EXPECT_GT(m.edges.size(), 0u);
  EXPECT_GT(m.not_adjacent, 0);
  ASSERT_EQ(maps[1].edges.size(), m.edges.size());
  for (std::size_t k = 0; k < m.edges.size(); ++k) {
    EXPECT_EQ(maps[1].edges[k].a, m.edges[k].a);
    EXPECT_EQ(maps[1].edges[k].b, m.edges[k].b);
    const int ga = m.nodes[m.edges[k].a].grasp, gb = m.nodes[m.edges[k].b].grasp;
    if (ga != gb) {
      EXPECT_EQ(g.pair(ga, gb).sequential, Verdict::valid);
      ASSERT_EQ(m.edges[k].regrasps.size(), 1u);
      EXPECT_TRUE(m.edges[k].regrasps[0].order.has_value());
    }
  }
  for (const auto& n : m.nodes) {
    EXPECT_EQ(checker.motion_validator(0.1)->check_body(e, n.placement, parameter_values(g.grasps[n.grasp])).clearance,
              Clearance::free);
  }
  // Skipping nodes already connected tries fewer pairs; since each connection's outcome does not
  // depend on the roadmap, the components come out the same.
  o.neighbourhood = Neighbourhood::skip_connected;
  Rng rng(5);
  const Roadmap skip = build_roadmap(checker, e, g, o, rng);
  EXPECT_LT(skip.attempts, m.attempts);
  EXPECT_EQ(skip.components.components, m.components.components);
  EXPECT_EQ(skip.attempts + skip.skipped, m.attempts);
}

// Thesis §5.2 on a real grasp graph: allowing up to three regrasps keeps every edge the thesis's
// rule makes and adds some; each edge's regrasps walk the method's grasp graph from one node's
// grasp to the other's. Choosing a node's grasp at its first connection keeps the drawn grasp or
// takes the first connected node's grasp or a neighbour of it, where the body is free; both
// options give the same roadmap on any number of threads.
TEST(Roadmap, TheImprovementsOfSection5_2KeepTheirPromises) {
  const Problem p(
      Polygon(points({{"0", "0"}, {"16", "0"}, {"17", "7"}, {"14", "13"}, {"8", "16"}, {"2", "14"}, {"-1", "8"}})),
      FingerRadius::relative(Rational(25)));
  const sampled::SampledChecker checker(p, 0.95);
  Rng grng(3);
  const GraspGraph g = build_grasp_graph(checker, generate_valid_grasps(checker, 12, grng, 100000), {});
  const Environment e = environment_from_json(
      nlohmann::json::parse(R"({"bounds": [[0, 0], [120, 80]], "obstacles": [[[50, 0], [60, 0], [60, 35], [50, 35]],
                                                                        [[50, 50], [60, 50], [60, 80], [50, 80]]]})"),
      "wall");
  for (Connection how : {Connection::start, Connection::end, Connection::midway, Connection::continuous})
    for (Method method : {Method::parallel, Method::sequential}) {
      SCOPED_TRACE(std::string(to_string(how)) + " " + std::string(to_string(method)));
      auto adjacent = [&](int a, int b) {
        const GraspPair& pair = g.pair(a, b);
        return (method == Method::parallel ? pair.parallel : pair.sequential) == Verdict::valid;
      };
      RoadmapOptions o;
      o.nodes = 12, o.connection = how, o.method = method, o.sd = 0.5;
      auto build = [&](int regrasps, GraspChoice choice, int threads) {
        o.regrasps = regrasps, o.grasp_choice = choice, o.threads = threads;
        Rng rng(5);
        return build_roadmap(checker, e, g, o, rng);
      };
      const Roadmap one = build(1, GraspChoice::random, 2), three = build(3, GraspChoice::random, 2);
      std::set<std::array<int, 2>> kept;
      for (const auto& edge : three.edges) kept.insert({edge.a, edge.b});
      for (const auto& edge : one.edges) EXPECT_TRUE(kept.count({edge.a, edge.b})) << edge.a << "-" << edge.b;
      EXPECT_GT(three.edges.size(), one.edges.size());
      EXPECT_LT(three.not_adjacent, one.not_adjacent);
      for (const auto& edge : three.edges) {
        int grasp = three.nodes[edge.a].grasp;
        EXPECT_LE(edge.regrasps.size(), 3u);
        for (const auto& hop : edge.regrasps) {
          EXPECT_EQ(hop.from, grasp);
          EXPECT_TRUE(adjacent(hop.from, hop.to));
          EXPECT_EQ(hop.order.has_value(), method == Method::sequential);
          grasp = hop.to;
        }
        EXPECT_EQ(grasp, three.nodes[edge.b].grasp);
      }

      const Roadmap chosen = build(1, GraspChoice::first_connection, 2);
      EXPECT_EQ(chosen.attempts, static_cast<std::int64_t>(chosen.edges.size()) + chosen.not_adjacent +
                                     chosen.collisions + chosen.undecided);
      EXPECT_GT(chosen.changed_grasps, 0);
      for (std::size_t i = 0; i < chosen.nodes.size(); ++i) {
        const RoadmapNode& n = chosen.nodes[i];
        EXPECT_EQ(
            checker.motion_validator(0.1)->check_body(e, n.placement, parameter_values(g.grasps[n.grasp])).clearance,
            Clearance::free);
        if (n.grasp == one.nodes[i].grasp) continue;
        // Changed: joined to its first connected node j by a grasp equal or adjacent to j's.
        int first = -1;
        for (const auto& edge : chosen.edges)
          if (edge.a == static_cast<int>(i) && (first < 0 || edge.b < first)) first = edge.b;
        ASSERT_GE(first, 0) << i;
        const int theirs = chosen.nodes[first].grasp;
        EXPECT_TRUE(n.grasp == theirs || adjacent(n.grasp, theirs)) << i;
      }
      const Roadmap again = build(1, GraspChoice::first_connection, 1);
      ASSERT_EQ(again.edges.size(), chosen.edges.size());
      for (std::size_t k = 0; k < chosen.edges.size(); ++k)
        EXPECT_EQ(again.edges[k].regrasps, chosen.edges[k].regrasps);
    }
}

// A query around a wall (x = 4 to 6, up to y = 10): the start (0, 0) with grasp A and the goal
// (10, 0) with grasp B cannot be joined directly, but through two roadmap nodes above the wall:
// up with A, regrasp to B and over (S), down with B. The steps join up, and the regrasp is there.
TEST_P(Connections, APlanGoesAroundTheWallAndRegrasps) {
  const Scene s;
  const Environment e = s.environment("[[[4, -20], [6, -20], [6, 10], [4, 10]]]");
  Roadmap map;
  map.nodes = {{{0, 20, 0}, 0}, {{10, 20, 0}, 1}};
  RoadmapOptions o;
  o.connection = Connection::start, o.sd = 0.5;
  // As build_roadmap would have made it: from node 1 (grasp B) to node 0, regrasping at node 1.
  map.edges.push_back({1, 0, {make_hop(s.graph, 1, 0, Method::parallel, std::nullopt)}, Placement{10, 20, 0}});
  const RoadmapNode start{{0, 0, 0}, 0}, goal{{10, 0, 0}, 1};
  const PlanResult plan = plan_path(*checker(s.problem), e, s.graph, map, start, goal, o);
  ASSERT_TRUE(plan.found);
  EXPECT_EQ(plan.nodes, (std::vector<int>{-1, 0, 1, -2}));
  EXPECT_DOUBLE_EQ(plan.length, 50);
  ASSERT_GE(plan.steps.size(), 3u);
  EXPECT_EQ(plan.steps.front().from, start.placement);
  EXPECT_EQ(plan.steps.back().to, goal.placement);
  int regrasps = 0;
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    if (k > 0) {
      EXPECT_EQ(plan.steps[k].from, plan.steps[k - 1].to) << k;
      EXPECT_EQ(plan.steps[k].grasp_from, plan.steps[k - 1].grasp_to) << k;
    }
    regrasps += plan.steps[k].kind == PathStep::Kind::regrasp;
  }
  EXPECT_EQ(regrasps, 1);
  EXPECT_EQ(plan.steps.front().grasp_from, 0);
  EXPECT_EQ(plan.steps.back().grasp_to, 1);
  // Without the nodes above the wall there is no path; a start inside the wall is refused.
  EXPECT_FALSE(plan_path(*checker(s.problem), e, s.graph, Roadmap{}, start, goal, o).found);
  EXPECT_THROW(plan_path(*checker(s.problem), e, s.graph, map, {{5, 0, 0}, 0}, goal, o), InputError);
}

// Culling (proofs/conservative_advancement.md): a target is set aside only beyond the body's
// reach ρ + 2r from the vertex mean, a finger's far side. The square turns by π/2 in place at
// (10, 10) with finger 0 half-way round the corner (2, 0), its centre √2 + r from the mean: at
// θ = π/4 it points along +x, its centre at x ≈ 11.66 and its far side at 11.91, over a triangle
// whose nearest point is (11.8, 10), beyond ρ + r (11.66) though within ρ + 2r. The polygon
// reaches 11.41 and the other fingers 11.5. No plan turns through it.
TEST_P(Connections, APureTurnMeetsAnObstacleWithAFingersFarSide) {
  Scene s;
  const double arc = s.problem.radius * std::numbers::pi / 2;
  Grasp g = s.graph.grasps[0];
  g[0] = FingerParameter::make(test::at_length(s.problem, 2 + arc / 2), "corner");
  s.graph.grasps = {g};
  s.graph.pairs.clear();
  const Environment e = s.environment("[[[11.8, 10], [12.5, 9.5], [12.5, 10.5]]]");
  const RoadmapNode start{{10, 10, 0}, 0}, goal{{10, 10, std::numbers::pi / 2}, 0};
  for (Connection c : {Connection::start, Connection::continuous}) {
    RoadmapOptions o;
    o.connection = c, o.sd = 0.1;
    EXPECT_FALSE(plan_path(*checker(s.problem), e, s.graph, Roadmap{}, start, goal, o).found) << to_string(c);
    // Without the triangle the turn is free.
    EXPECT_TRUE(plan_path(*checker(s.problem), s.environment("[]"), s.graph, Roadmap{}, start, goal, o).found)
        << to_string(c);
  }
}

// C's intermediate grasps are not S's: grasp B moves only finger 1, from the right edge's middle
// up and round the corner (2, 2) to the top edge at x = 1.5 (relative to the placement point:
// from (5/4, 0) over (1 + cos φ / 4, 1 + sin φ / 4) to (1/2, 5/4); 1.89 of travel, the corner
// between 1 and 1.39). Moving right by 1 from (0, 0) while regrasping in parallel (C), finger 1
// is at the corner at t ≈ 0.63, at about (1.81, 1.18), and meets a triangle pointing at
// (1.82, 1.32); regrasping first and moving with B (S), finger 1 travels along y = 5/4 and stops
// at (1.5, 1.25), 0.33 from it.
TEST_P(Connections, ContinuousCollidesWhereStartDoesNot) {
  Scene s;
  s.take_finger_1_round_the_corner();
  const Environment e = s.environment("[[[1.82, 1.32], [2.3, 1.4], [1.9, 1.8]]]");
  const RoadmapNode a{{0, 0, 0}, 0}, b{{1, 0, 0}, 1};
  EXPECT_EQ(connect(s, e, a, b, Connection::start), ConnectionOutcome::connected);
  EXPECT_EQ(connect(s, e, a, b, Connection::continuous), ConnectionOutcome::collision);
  // With M_s finger 1 moves in one quarter of t, which the order chooses: moving second it
  // reaches the corner at x ≈ 0.4 and passes 0.28 from the triangle, so C connects.
  EXPECT_EQ(connect(s, e, a, b, Connection::start, Method::sequential), ConnectionOutcome::connected);
  EXPECT_EQ(connect(s, e, a, b, Connection::continuous, Method::sequential), ConnectionOutcome::connected);
  // The same way walked back, from B at (1, 0) to A at (0, 0), against the grasp graph's
  // direction: C runs the regrasp backwards, so the body passes the same states at the same
  // places and meets the triangle again. Run forwards instead (finger 1 at the corner when the
  // body is at x ≈ 0.37), finger 1 would pass below the triangle, and C would wrongly connect.
  const RoadmapNode b_back{{1, 0, 0}, 1}, a_back{{0, 0, 0}, 0};
  EXPECT_EQ(connect(s, e, b_back, a_back, Connection::continuous), ConnectionOutcome::collision);
  // Regrasping at A's placement (E backwards, S forwards) is free; at B's (S backwards) finger 1
  // goes round the corner next to the triangle.
  EXPECT_EQ(connect(s, e, b_back, a_back, Connection::end), ConnectionOutcome::connected);
  EXPECT_EQ(connect(s, e, b_back, a_back, Connection::start), ConnectionOutcome::collision);
  EXPECT_EQ(connect(s, e, b_back, a_back, Connection::continuous, Method::sequential), ConnectionOutcome::connected);
}

// A hop walked against the grasp graph's direction: the mapping inverted and the order reversed,
// named in the other grasp's fingers. Forwards, finger i of grasp 2 becomes finger π(i) of grasp 5,
// π = (2, 0, 3, 1), moving in the order 1, 3, 0, 2 (grasp 2's names). Backwards, finger j of
// grasp 5 becomes finger π⁻¹(j): (1, 3, 0, 2); the last to move goes first, named in grasp 5:
// finger 2 of grasp 2 is finger 3 of grasp 5, then 0 ↦ 2, 3 ↦ 1, 1 ↦ 0: the order (3, 2, 1, 0).
TEST(RegraspHops, WalkedBackInvertTheMappingAndReverseTheOrder) {
  const RegraspHop forwards{2, 5, {2, 0, 3, 1}, Order{1, 3, 0, 2}};
  const RegraspHop back = reversed(forwards);
  EXPECT_EQ(back.from, 5);
  EXPECT_EQ(back.to, 2);
  EXPECT_EQ(back.mapping, (Permutation{1, 3, 0, 2}));
  ASSERT_TRUE(back.order);
  EXPECT_EQ(*back.order, (Order{3, 2, 1, 0}));
  EXPECT_EQ(reversed(back), forwards);
  const RegraspHop parallel{0, 1, {3, 2, 0, 1}, std::nullopt};
  EXPECT_EQ(reversed(parallel).mapping, (Permutation{2, 3, 1, 0}));
  EXPECT_FALSE(reversed(parallel).order);
}

// M connects where S, E and C all fail, with the corner-passing grasp B above. Down from
// (10, 10) with A to (10, 0) with B: a wedge over the corner (11, 11) blocks the regrasp at the
// start (S); a wedge pointing at (11.3, 5) meets A's finger 1, which descends along x = 11.25, at
// y ≈ 5.2 (E); regrasping while moving (C) brings finger 1 round the corner at t ≈ 0.63, into the
// same wedge. M stops at the first blocked sample (y = 5.2), steps back to y = 5.3, regrasps
// there (finger 1 leaves upwards, 0.28 from the wedge) and moves on with B, whose fingers pass
// the wedge 0.8 away.
TEST_P(Connections, MidwayConnectsWhereStartEndAndContinuousFail) {
  Scene s;
  s.take_finger_1_round_the_corner();
  const Environment e =
      s.environment("[[[11.3, 11.3], [11.9, 11.5], [11.5, 11.9]], [[11.3, 5], [11.9, 4.6], [11.9, 5.4]]]");
  const RoadmapNode top{{10, 10, 0}, 0}, bottom{{10, 0, 0}, 1};
  EXPECT_EQ(connect(s, e, top, bottom, Connection::start), ConnectionOutcome::collision);
  EXPECT_EQ(connect(s, e, top, bottom, Connection::end), ConnectionOutcome::collision);
  EXPECT_EQ(connect(s, e, top, bottom, Connection::continuous), ConnectionOutcome::collision);
  RoadmapEdge edge;
  EXPECT_EQ(connect(s, e, top, bottom, Connection::midway, Method::parallel, &edge), ConnectionOutcome::connected);
  ASSERT_TRUE(edge.regrasp_at);
  EXPECT_NEAR(edge.regrasp_at->y, 5.3, 1e-9);
}

}  // namespace
}  // namespace regrasp
