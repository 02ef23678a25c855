// A roadmap as JSON, for comparison with another implementation (`roadmap --json --full`,
// docs/roadmaps.md): its nodes and the edges with the regrasps they make.
#pragma once

#include <nlohmann/json.hpp>

#include "regrasp/plan/roadmap.hpp"

namespace regrasp {

/// {"node_list": [{"placement": [x, y, θ], "grasp": i}, …], "edge_list": [{"a", "b",
/// "regrasps": [{"from", "to", "mapping", "order"}, …], "regrasp_at": [x, y, θ] or null}, …]}:
/// grasps are indices into the grasp graph's grasp_list, orders null for M_p.
nlohmann::json roadmap_full_json(const Roadmap& roadmap);

}  // namespace regrasp
