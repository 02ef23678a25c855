// A roadmap as JSON, for comparison with another implementation (`roadmap --json --full`,
// docs/roadmaps.md): its nodes and the edges with the regrasps they make.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "regrasp/plan/grasp_graph.hpp"
#include "regrasp/plan/roadmap.hpp"

namespace regrasp {

/// {"node_list": [{"placement": [x, y, θ], "grasp": i}, …], "edge_list": [{"a", "b",
/// "regrasps": [{"from", "to", "mapping", "order"}, …], "regrasp_at": [x, y, θ] or null}, …]}:
/// grasps are indices into the grasp graph's grasp_list, orders null for M_p.
nlohmann::json roadmap_full_json(const Roadmap& roadmap);

/// One roadmap's statistics under its method's name, as `roadmap --json` lists them:
/// {"method", "nodes", "edges", "components", "largest_component", "component_sizes",
/// "attempts", "collisions", "not_adjacent", "undecided", "regrasps", "changed_grasps",
/// "placement_draws"}.
nlohmann::json roadmap_summary_json(const std::string& method, const Roadmap& roadmap);

/// A roadmap saved whole (`roadmap --out FILE`), for `plan --roadmap FILE` to answer queries on
/// it without building it again: the problem (as a query gives it), the backend, the workspace,
/// the options, the grasp graph (every pair's verdicts and valid orders) and the roadmap.
struct SavedRoadmap {
  nlohmann::json polygon, radius;  ///< exact vertices, and r or {"factor": K}
  std::string polygon_name, radius_label, backend, environment_name, method;  ///< method as "Sp", "Ms", …
  double overlap = 0.95;
  nlohmann::json environment;  ///< environment_to_json
  RoadmapOptions options;
  GraspGraph graph;
  Roadmap roadmap;
};
/// The file's JSON ({"format": "regrasp roadmap", "version": 1, "program", …}).
nlohmann::json saved_roadmap_json(const SavedRoadmap& saved);
/// Read back; InputError naming `what` and the field for a file that is not one.
SavedRoadmap saved_roadmap_from_json(const nlohmann::json& file, std::string_view what);

}  // namespace regrasp
