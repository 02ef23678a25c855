#include "regrasp/io/plan_report.hpp"

#include "regrasp/io/json_format.hpp"
#include "regrasp/model/input_error.hpp"

namespace regrasp {

using nlohmann::json;

namespace {

json placement_json(const Placement& p) { return {p.x, p.y, p.theta}; }

// A move keeps its grasp; a regrasp its placement; a combined step changes both.
json step_json(const GraspGraph& extended, const PathStep& s) {
  json j{{"kind", std::string(to_string(s.kind))}};
  const auto from = parameter_values(extended.grasps[static_cast<std::size_t>(s.grasp_from)]);
  const auto to = parameter_values(extended.grasps[static_cast<std::size_t>(s.grasp_to)]);
  if (s.kind == MotionKind::move) {
    j["from"] = placement_json(s.from), j["to"] = placement_json(s.to), j["grasp"] = from;
    return j;
  }
  if (s.kind == MotionKind::regrasp)
    j["at"] = placement_json(s.from);
  else
    j["from"] = placement_json(s.from), j["to"] = placement_json(s.to);
  j["from_grasp"] = from, j["to_grasp"] = to;
  j["method"] = std::string(to_string(s.method));
  j["mapping"] = s.mapping;
  if (s.order) j["order"] = *s.order;
  return j;
}

}  // namespace

int path_regrasps(const PlanResult& plan) {
  int regrasps = 0;
  for (const auto& s : plan.steps) regrasps += s.kind != MotionKind::move;
  return regrasps;
}

json plan_report_json(const PlanLabels& labels, const Roadmap& map, const GraspGraph& extended,
                      const PlanResult& plan) {
  json steps = json::array();
  for (const PathStep& s : plan.steps) steps.push_back(step_json(extended, s));
  return {{"found", plan.found},
          {"polygon", labels.polygon},
          {"radius_spec", labels.radius_spec},
          {"backend", labels.backend},
          {"environment", labels.environment},
          {"method", labels.method},
          {"length", plan.length},
          {"regrasps", path_regrasps(plan)},
          {"roadmap",
           {{"nodes", map.nodes.size()}, {"edges", map.edges.size()}, {"components", map.components.components}}},
          {"start_connections", plan.start_connections},
          {"goal_connections", plan.goal_connections},
          {"steps", std::move(steps)}};
}

PlanQuery plan_query_from_json(const json& q, const Polygon& polygon) {
  if (!q.is_object()) throw InputError("a query must be a JSON object");
  for (const auto& [key, value] : q.items())
    if (key != "id" && key != "start" && key != "start_grasp" && key != "goal" && key != "goal_grasp")
      throw InputError("unknown field \"" + key + "\"");
  auto field = [&](const char* name) -> const json& {
    if (!q.contains(name)) throw InputError(std::string("missing field \"") + name + "\"");
    return q[name];
  };
  PlanQuery out;
  if (q.contains("id")) {
    if (!q["id"].is_string()) throw InputError("id: expected a string");
    out.id = q["id"];
  }
  out.start = placement_from_json(field("start"), "start");
  out.start_grasp = grasp_from_json(field("start_grasp"), polygon, "start_grasp");
  out.goal = placement_from_json(field("goal"), "goal");
  out.goal_grasp = grasp_from_json(field("goal_grasp"), polygon, "goal_grasp");
  return out;
}

}  // namespace regrasp
