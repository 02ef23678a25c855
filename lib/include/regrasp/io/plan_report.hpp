// A planned path as JSON, as `regrasp plan` prints it (docs/roadmaps.md), and the query lines
// of `plan --queries`.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "regrasp/model/polygon.hpp"
#include "regrasp/model/grasp.hpp"
#include "regrasp/model/placement.hpp"
#include "regrasp/plan/grasp_graph.hpp"
#include "regrasp/plan/roadmap.hpp"
#include "regrasp/plan/roadmap_query.hpp"

namespace regrasp {

/// The names a plan report gives its setting.
struct PlanLabels {
  std::string polygon, radius_spec, backend, environment, method;
};

/// {"found", "polygon", "radius_spec", "backend", "environment", "method", "length", "regrasps",
/// "roadmap": {"nodes", "edges", "components"}, "start_connections", "goal_connections",
/// "steps"}: a step is {"kind", "from", "to", "grasp"} for a move, {"kind", "at" (a regrasp) or
/// "from" and "to" (combined), "from_grasp", "to_grasp", "method", "mapping", "order"?} else;
/// grasps are `extended`'s (the graph with the query's start and goal grasps).
nlohmann::json plan_report_json(const PlanLabels& labels, const Roadmap& map, const GraspGraph& extended,
                                const PlanResult& plan);

/// The regrasps of a path (its regrasp and combined steps).
int path_regrasps(const PlanResult& plan);

/// One `plan --queries` line: {"id" (a string, optional), "start", "start_grasp", "goal",
/// "goal_grasp"} — placements [x, y, θ], grasps as a `check` query gives them (on `polygon`).
/// InputError naming the field otherwise.
struct PlanQuery {
  nlohmann::json id;
  Placement start, goal;
  Grasp start_grasp, goal_grasp;
};
PlanQuery plan_query_from_json(const nlohmann::json& query, const Polygon& polygon);

}  // namespace regrasp
