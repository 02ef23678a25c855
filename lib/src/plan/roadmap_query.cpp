#include "regrasp/plan/roadmap_query.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "regrasp/model/input_error.hpp"
#include "regrasp/plan/parallel_for.hpp"

namespace regrasp {

BodyState body_state(const GraspGraph& graph, const PathStep& step, double t, Interpolation rotation) {
  BodyState state{step.kind == PathStep::Kind::regrasp ? step.from : interpolate(step.from, step.to, t, rotation), {}};
  if (step.kind == PathStep::Kind::move) {
    state.fingers = parameter_values(graph.grasps[static_cast<std::size_t>(step.grasp_from)]);
    return state;
  }
  const RegraspHop hop{step.grasp_from, step.grasp_to, step.mapping, step.order};
  const RegraspMotion motion = graph_motion(graph, hop.from, hop.to, step.method);
  const std::vector<Stage> stages = regrasp_stages(motion, step.method, motion_order(hop));
  // The motion runs from the lower-numbered grasp; its finger j is the from grasp's finger j
  // when walked forwards, and its finger π(j) when walked backwards.
  const bool backwards = hop.from > hop.to;
  const double u = backwards ? 1 - t : t;
  const double m = static_cast<double>(stages.size());
  const std::size_t k = std::min(stages.size() - 1, static_cast<std::size_t>(u * m));
  for (int j = 0; j < 4; ++j)
    state.fingers[static_cast<std::size_t>(backwards ? motion.mapping[static_cast<std::size_t>(j)] : j)] =
        stages[k].parameter(j, u * m - static_cast<double>(k));
  return state;
}

std::vector<PathFrame> path_frames(const GraspGraph& graph, const std::vector<PathStep>& steps, double per_unit,
                                   int per_regrasp, Interpolation rotation) {
  std::vector<PathFrame> frames;
  std::array<int, 4> who{0, 1, 2, 3};
  double distance = 0;
  for (const PathStep& s : steps) distance += placement_distance(s.from, s.to, rotation);
  if (distance * per_unit > kMaxDistanceFrames) per_unit = kMaxDistanceFrames / distance;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const PathStep& s = steps[k];
    const double moving = std::ceil(placement_distance(s.from, s.to, rotation) * per_unit);
    const int n =
        std::max({1, static_cast<int>(std::min(moving, 1e6)), s.kind == PathStep::Kind::move ? 1 : per_regrasp});
    for (int q = 0; q < n; ++q) frames.push_back({body_state(graph, s, static_cast<double>(q) / n, rotation), who, k});
    if (k + 1 == steps.size()) frames.push_back({body_state(graph, s, 1, rotation), who, k});
    // The from grasp's finger i is the to grasp's finger mapping[i] from here on.
    std::array<int, 4> next{};
    for (int i = 0; i < 4; ++i)
      next[static_cast<std::size_t>(s.mapping[static_cast<std::size_t>(i)])] = who[static_cast<std::size_t>(i)];
    who = next;
  }
  return frames;
}

std::vector<PathStep> edge_steps(const RoadmapEdge& e, const RoadmapNode& a, const RoadmapNode& b,
                                 const RoadmapOptions& options) {
  using K = PathStep::Kind;
  auto move = [&](const Placement& from, const Placement& to, int grasp) {
    return PathStep{K::move, from, to, grasp, grasp, options.method, std::nullopt, {0, 1, 2, 3}};
  };
  auto regrasp = [&](K kind, const Placement& from, const Placement& to, const RegraspHop& h) {
    return PathStep{kind, from, to, h.from, h.to, options.method, h.order, h.mapping};
  };
  if (e.regrasps.empty()) return {move(a.placement, b.placement, a.grasp)};
  std::vector<PathStep> s;
  if (options.connection == Connection::continuous) {
    const double n = static_cast<double>(e.regrasps.size());
    for (std::size_t k = 0; k < e.regrasps.size(); ++k)
      s.push_back(regrasp(
          K::combined, interpolate(a.placement, b.placement, static_cast<double>(k) / n, options.rotation),
          interpolate(a.placement, b.placement, static_cast<double>(k + 1) / n, options.rotation), e.regrasps[k]));
    s.front().from = a.placement, s.back().to = b.placement;
    return s;
  }
  const Placement at = e.regrasp_at ? *e.regrasp_at : b.placement;
  if (!(at == a.placement)) s.push_back(move(a.placement, at, a.grasp));
  for (const RegraspHop& h : e.regrasps) s.push_back(regrasp(K::regrasp, at, at, h));
  if (!(at == b.placement)) s.push_back(move(at, b.placement, b.grasp));
  return s;
}

MotionClearance step_clearance(const MotionValidator& motions, const Environment& environment, const GraspGraph& graph,
                               const PathStep& step, Interpolation rotation) {
  if (step.kind == PathStep::Kind::move)
    return motions.check_motion(
        environment,
        BodyMotion::move(step.from, step.to, parameter_values(graph.grasps[static_cast<std::size_t>(step.grasp_from)]),
                         rotation));
  const RegraspHop hop{step.grasp_from, step.grasp_to, step.mapping, step.order};
  const RegraspMotion motion = graph_motion(graph, std::min(hop.from, hop.to), std::max(hop.from, hop.to), step.method);
  std::vector<Stage> stages = regrasp_stages(motion, step.method, motion_order(hop));
  const bool backwards = hop.from > hop.to;
  return motions.check_motion(environment,
                              step.kind == PathStep::Kind::regrasp
                                  ? BodyMotion::regrasp(step.from, std::move(stages), backwards)
                                  : BodyMotion::combined(step.from, step.to, std::move(stages), rotation, backwards));
}

namespace {

// The same steps walked the other way.
std::vector<PathStep> reversed(std::vector<PathStep> steps) {
  std::reverse(steps.begin(), steps.end());
  for (auto& s : steps) {
    std::swap(s.from, s.to);
    if (s.kind == PathStep::Kind::move) continue;
    const RegraspHop back = regrasp::reversed(RegraspHop{s.grasp_from, s.grasp_to, s.mapping, s.order});
    s.grasp_from = back.from, s.grasp_to = back.to, s.mapping = back.mapping, s.order = back.order;
  }
  return steps;
}

// The shortest path from node `from` to node `to` by placement distance (Dijkstra, ties by node
// order), an edge walked in either direction: its nodes in order, its length, and for each node
// the edge it was reached by.
struct ShortestPath {
  std::vector<int> nodes;
  double length = 0;
  std::vector<std::size_t> via;
};
std::optional<ShortestPath> shortest_path(const std::vector<RoadmapNode>& nodes, const std::vector<RoadmapEdge>& edges,
                                          int from, int to, Interpolation rotation) {
  const std::size_t n = nodes.size();
  std::vector<std::vector<std::pair<int, std::size_t>>> adjacent(n);
  for (std::size_t k = 0; k < edges.size(); ++k) {
    adjacent[static_cast<std::size_t>(edges[k].a)].push_back({edges[k].b, k});
    adjacent[static_cast<std::size_t>(edges[k].b)].push_back({edges[k].a, k});
  }
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(n, inf);
  ShortestPath out;
  out.via.assign(n, edges.size());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  dist[static_cast<std::size_t>(from)] = 0;
  queue.push({0, from});
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (d > dist[static_cast<std::size_t>(u)]) continue;
    for (const auto& [v, k] : adjacent[static_cast<std::size_t>(u)]) {
      const double w = placement_distance(nodes[static_cast<std::size_t>(u)].placement,
                                          nodes[static_cast<std::size_t>(v)].placement, rotation);
      if (d + w < dist[static_cast<std::size_t>(v)]) {
        dist[static_cast<std::size_t>(v)] = d + w;
        out.via[static_cast<std::size_t>(v)] = k;
        queue.push({d + w, v});
      }
    }
  }
  if (dist[static_cast<std::size_t>(to)] == inf) return std::nullopt;
  out.length = dist[static_cast<std::size_t>(to)];
  out.nodes = {to};
  while (out.nodes.back() != from) {
    const RoadmapEdge& e = edges[out.via[static_cast<std::size_t>(out.nodes.back())]];
    out.nodes.push_back(e.a == out.nodes.back() ? e.b : e.a);
  }
  std::reverse(out.nodes.begin(), out.nodes.end());
  return out;
}

}  // namespace

PlanResult plan_path(const MotionValidator& motions, const Environment& environment, const GraspGraph& graph,
                     const Roadmap& map, const RoadmapNode& start, const RoadmapNode& goal,
                     const RoadmapOptions& options) {
  if (motions.sd() != options.sd) throw InputError("plan: options.sd differs from the motion validator's sd");
  const int n = static_cast<int>(map.nodes.size());
  const int s_id = n, g_id = n + 1;
  for (const auto& [node, what] : {std::pair{&start, "start"}, std::pair{&goal, "goal"}}) {
    if (node->grasp < 0 || node->grasp >= static_cast<int>(graph.grasps.size()))
      throw InputError(std::string(what) + ": its grasp is not in the grasp graph");
    const CollisionAnswer c = motions.check_body(environment, node->placement,
                                                 parameter_values(graph.grasps[static_cast<std::size_t>(node->grasp)]));
    if (c.clearance != Clearance::free)
      throw InputError(std::string(what) + ": the body is not collision-free there (" +
                       (c.clearance == Clearance::undecided ? std::string("undecided")
                        : c.obstacle < 0                    ? std::string("it meets the boundary")
                                                            : "it meets obstacle " + std::to_string(c.obstacle)) +
                       ")");
  }
  std::vector<RoadmapNode> nodes = map.nodes;
  nodes.push_back(start);
  nodes.push_back(goal);
  // Connections of the start and the goal to every node, and to each other: from them.
  std::vector<std::array<int, 2>> attempts;
  for (int j = 0; j < n; ++j) attempts.push_back({s_id, j});
  for (int j = 0; j < n; ++j) attempts.push_back({g_id, j});
  attempts.push_back({s_id, g_id});
  std::vector<ConnectionOutcome> outcome(attempts.size());
  std::vector<RoadmapEdge> made(attempts.size());
  parallel_for(static_cast<std::int64_t>(attempts.size()), options.threads, [&](std::int64_t k) {
    const auto [a, b] = attempts[static_cast<std::size_t>(k)];
    outcome[static_cast<std::size_t>(k)] =
        connect_nodes(motions, environment, graph, nodes[static_cast<std::size_t>(a)],
                      nodes[static_cast<std::size_t>(b)], options, &made[static_cast<std::size_t>(k)]);
    made[static_cast<std::size_t>(k)].a = a, made[static_cast<std::size_t>(k)].b = b;
  });
  std::vector<RoadmapEdge> edges = map.edges;
  PlanResult result;
  for (std::size_t k = 0; k < attempts.size(); ++k)
    if (outcome[k] == ConnectionOutcome::connected) {
      edges.push_back(made[k]);
      if (attempts[k][1] != g_id) (attempts[k][0] == s_id ? result.start_connections : result.goal_connections) += 1;
    }
  const std::optional<ShortestPath> shortest = shortest_path(nodes, edges, s_id, g_id, options.rotation);
  if (!shortest) return result;
  result.found = true;
  result.length = shortest->length;
  const std::vector<int>& path = shortest->nodes;
  const std::vector<std::size_t>& via = shortest->via;
  // A step that changes nothing (a regrasp between two copies of one grasp, as from a start grasp
  // to an equal goal grasp; a move of no length) is not a step of the plan.
  auto changes_something = [&](const PathStep& s) {
    const Grasp& a = graph.grasps[static_cast<std::size_t>(s.grasp_from)];
    const Grasp& b = graph.grasps[static_cast<std::size_t>(s.grasp_to)];
    bool same_grasp = true;
    for (int i = 0; i < 4; ++i) same_grasp &= same_position(a[i], b[static_cast<std::size_t>(s.mapping[i])]);
    const bool same_place = s.from.x == s.to.x && s.from.y == s.to.y && s.from.theta == s.to.theta;
    return !(same_place && (s.kind == PathStep::Kind::move || same_grasp));
  };
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const int u = path[k], v = path[k + 1];
    const RoadmapEdge& e = edges[via[static_cast<std::size_t>(v)]];
    const auto steps =
        edge_steps(e, nodes[static_cast<std::size_t>(e.a)], nodes[static_cast<std::size_t>(e.b)], options);
    for (const PathStep& s : e.a == u ? steps : reversed(steps))
      if (changes_something(s)) result.steps.push_back(s);
  }
  for (int id : path) result.nodes.push_back(id == s_id ? -1 : id == g_id ? -2 : id);
  return result;
}

PlanResult plan_path(const Checker& checker, const Environment& environment, const GraspGraph& graph,
                     const Roadmap& map, const RoadmapNode& start, const RoadmapNode& goal,
                     const RoadmapOptions& options) {
  return plan_path(*checker.motion_validator(options.sd), environment, graph, map, start, goal, options);
}

}  // namespace regrasp
