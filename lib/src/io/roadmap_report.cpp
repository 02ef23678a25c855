// A roadmap as JSON (roadmap_report.hpp).
#include "regrasp/io/roadmap_report.hpp"

namespace regrasp {

nlohmann::json roadmap_full_json(const Roadmap& roadmap) {
  auto placement = [](const Placement& p) { return nlohmann::json::array({p.x, p.y, p.theta}); };
  nlohmann::json nodes = nlohmann::json::array(), edges = nlohmann::json::array();
  for (const RoadmapNode& n : roadmap.nodes) nodes.push_back({{"placement", placement(n.placement)}, {"grasp", n.grasp}});
  for (const RoadmapEdge& e : roadmap.edges) {
    nlohmann::json hops = nlohmann::json::array();
    for (const RegraspHop& h : e.regrasps)
      hops.push_back({{"from", h.from}, {"to", h.to}, {"mapping", h.mapping},
                      {"order", h.order ? nlohmann::json(*h.order) : nlohmann::json()}});
    edges.push_back({{"a", e.a},
                     {"b", e.b},
                     {"regrasps", std::move(hops)},
                     {"regrasp_at", e.regrasp_at ? placement(*e.regrasp_at) : nlohmann::json()}});
  }
  return {{"node_list", std::move(nodes)}, {"edge_list", std::move(edges)}};
}

}  // namespace regrasp
