// Queries on a roadmap (the step the thesis stops before, §4): connect a start and a goal
// (placement and grasp) to the roadmap and return the path as moves and regrasps.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "regrasp/roadmap.hpp"

namespace regrasp {

/// One step of a path. A move keeps the grasp; a regrasp keeps the placement; a combined step
/// (method C) changes both over one t.
struct PathStep {
  enum class Kind { move, regrasp, combined };
  Kind kind = Kind::move;
  Placement from, to;
  int grasp_from = 0, grasp_to = 0;  ///< indices into the (extended) grasp graph's grasps
  Method method = Method::parallel;  ///< regrasp and combined steps
  std::optional<Order> order;        ///< M_s: the order the fingers move in
};
std::string_view to_string(PathStep::Kind k);

struct PlanResult {
  bool found = false;
  std::vector<int> nodes;       ///< the path's nodes: −1 the start, −2 the goal, else roadmap nodes
  std::vector<PathStep> steps;  ///< in order from the start
  double length = 0;            ///< the sum of the placement distances along the path
  int start_connections = 0, goal_connections = 0;  ///< roadmap nodes the start and goal reach
};

/// Connects `start` and `goal` (their grasps are indices into `graph`, which must hold them) to
/// every node of `map` with the roadmap's own connection method, then finds the shortest path by
/// placement distance (Dijkstra, ties by node order). InputError when the start or the goal is
/// not certainly collision-free.
PlanResult plan_path(const Checker& checker, const Problem& problem, const Environment& environment,
                     const GraspGraph& graph, const Roadmap& map, const RoadmapNode& start, const RoadmapNode& goal,
                     const RoadmapOptions& options);

}  // namespace regrasp
