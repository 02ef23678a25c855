#include "regrasp/roadmap_query.hpp"

#include <algorithm>
#include <limits>
#include <queue>

#include "regrasp/input_error.hpp"
#include "regrasp/parallel_for.hpp"

namespace regrasp {

std::string_view to_string(PathStep::Kind k) {
  switch (k) {
    case PathStep::Kind::move: return "move";
    case PathStep::Kind::regrasp: return "regrasp";
    case PathStep::Kind::combined: return "combined";
  }
  return "?";
}

namespace {

// The steps of an edge made from node a (placement pa, grasp ga) to node b, in that direction.
std::vector<PathStep> edge_steps(const RoadmapEdge& e, const RoadmapNode& a, const RoadmapNode& b,
                                 const RoadmapOptions& options) {
  using K = PathStep::Kind;
  auto move = [&](const Placement& from, const Placement& to, int grasp) {
    return PathStep{K::move, from, to, grasp, grasp, options.method, std::nullopt};
  };
  auto regrasp = [&](const Placement& at) { return PathStep{K::regrasp, at, at, a.grasp, b.grasp, options.method, e.order}; };
  if (!e.regrasp) return {move(a.placement, b.placement, a.grasp)};
  switch (options.connection) {
    case Connection::start: return {regrasp(a.placement), move(a.placement, b.placement, b.grasp)};
    case Connection::end: return {move(a.placement, b.placement, a.grasp), regrasp(b.placement)};
    case Connection::midway: {
      const Placement at = e.regrasp_at ? *e.regrasp_at : b.placement;
      std::vector<PathStep> s;
      if (!(at == a.placement)) s.push_back(move(a.placement, at, a.grasp));
      s.push_back(regrasp(at));
      if (!(at == b.placement)) s.push_back(move(at, b.placement, b.grasp));
      return s;
    }
    case Connection::continuous:
      return {PathStep{K::combined, a.placement, b.placement, a.grasp, b.grasp, options.method, e.order}};
  }
  return {};
}

// The same steps walked the other way.
std::vector<PathStep> reversed(std::vector<PathStep> steps) {
  std::reverse(steps.begin(), steps.end());
  for (auto& s : steps) {
    std::swap(s.from, s.to);
    std::swap(s.grasp_from, s.grasp_to);
    if (s.order) *s.order = {(*s.order)[3], (*s.order)[2], (*s.order)[1], (*s.order)[0]};
  }
  return steps;
}

}  // namespace

PlanResult plan_path(const Checker& checker, const Problem& problem, const Environment& environment,
                     const GraspGraph& graph, const Roadmap& map, const RoadmapNode& start, const RoadmapNode& goal,
                     const RoadmapOptions& options) {
  const int n = static_cast<int>(map.nodes.size());
  const int s_id = n, g_id = n + 1;
  for (const auto& [node, what] : {std::pair{&start, "start"}, std::pair{&goal, "goal"}}) {
    if (node->grasp < 0 || node->grasp >= static_cast<int>(graph.grasps.size()))
      throw InputError(std::string(what) + ": its grasp is not in the grasp graph");
    const CollisionAnswer c =
        checker.check_body(problem, environment, node->placement, parameter_values(graph.grasps[static_cast<std::size_t>(node->grasp)]));
    if (c.verdict != Verdict::valid)
      throw InputError(std::string(what) + ": the body is not collision-free there (" +
                       (c.verdict == Verdict::degenerate ? std::string("undecided")
                                                         : c.obstacle < 0 ? std::string("it meets the boundary")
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
        connect_nodes(checker, problem, environment, graph, nodes[static_cast<std::size_t>(a)],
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
  // Dijkstra by placement distance; an edge is walked in either direction.
  std::vector<std::vector<std::pair<int, std::size_t>>> adjacent(static_cast<std::size_t>(n + 2));
  for (std::size_t k = 0; k < edges.size(); ++k) {
    adjacent[static_cast<std::size_t>(edges[k].a)].push_back({edges[k].b, k});
    adjacent[static_cast<std::size_t>(edges[k].b)].push_back({edges[k].a, k});
  }
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(static_cast<std::size_t>(n + 2), inf);
  std::vector<std::size_t> via(static_cast<std::size_t>(n + 2), edges.size());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  dist[static_cast<std::size_t>(s_id)] = 0;
  queue.push({0, s_id});
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (d > dist[static_cast<std::size_t>(u)]) continue;
    for (const auto& [v, k] : adjacent[static_cast<std::size_t>(u)]) {
      const double w = placement_distance(nodes[static_cast<std::size_t>(u)].placement,
                                          nodes[static_cast<std::size_t>(v)].placement, options.rotation);
      if (d + w < dist[static_cast<std::size_t>(v)]) {
        dist[static_cast<std::size_t>(v)] = d + w;
        via[static_cast<std::size_t>(v)] = k;
        queue.push({d + w, v});
      }
    }
  }
  if (dist[static_cast<std::size_t>(g_id)] == inf) return result;
  result.found = true;
  result.length = dist[static_cast<std::size_t>(g_id)];
  std::vector<int> path{g_id};
  while (path.back() != s_id) {
    const RoadmapEdge& e = edges[via[static_cast<std::size_t>(path.back())]];
    path.push_back(e.a == path.back() ? e.b : e.a);
  }
  std::reverse(path.begin(), path.end());
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const int u = path[k], v = path[k + 1];
    const RoadmapEdge& e = edges[via[static_cast<std::size_t>(v)]];
    const auto steps = edge_steps(e, nodes[static_cast<std::size_t>(e.a)], nodes[static_cast<std::size_t>(e.b)], options);
    const auto walked = e.a == u ? steps : reversed(steps);
    result.steps.insert(result.steps.end(), walked.begin(), walked.end());
  }
  for (int id : path) result.nodes.push_back(id == s_id ? -1 : id == g_id ? -2 : id);
  return result;
}

}  // namespace regrasp
