// A roadmap as JSON (roadmap_report.hpp).
#include "regrasp/io/roadmap_report.hpp"

#include "regrasp/io/program_version.hpp"
#include "regrasp/model/finger_mapping.hpp"
#include "regrasp/model/input_error.hpp"

namespace regrasp {

nlohmann::json roadmap_summary_json(const std::string& method, const Roadmap& map) {
  return {{"method", method},
          {"nodes", map.nodes.size()},
          {"edges", map.edges.size()},
          {"components", map.components.components},
          {"largest_component", map.components.largest},
          {"component_sizes", map.components.sizes},
          {"attempts", map.attempts},
          {"collisions", map.collisions},
          {"not_adjacent", map.not_adjacent},
          {"undecided", map.undecided},
          {"regrasps", map.regrasps},
          {"changed_grasps", map.changed_grasps},
          {"placement_draws", map.placement_draws}};
}

nlohmann::json roadmap_full_json(const Roadmap& roadmap) {
  auto placement = [](const Placement& p) { return nlohmann::json::array({p.x, p.y, p.theta}); };
  nlohmann::json nodes = nlohmann::json::array(), edges = nlohmann::json::array();
  for (const RoadmapNode& n : roadmap.nodes)
    nodes.push_back({{"placement", placement(n.placement)}, {"grasp", n.grasp}});
  for (const RoadmapEdge& e : roadmap.edges) {
    nlohmann::json hops = nlohmann::json::array();
    for (const RegraspHop& h : e.regrasps)
      hops.push_back({{"from", h.from},
                      {"to", h.to},
                      {"mapping", h.mapping},
                      {"order", h.order ? nlohmann::json(*h.order) : nlohmann::json()}});
    edges.push_back({{"a", e.a},
                     {"b", e.b},
                     {"regrasps", std::move(hops)},
                     {"regrasp_at", e.regrasp_at ? placement(*e.regrasp_at) : nlohmann::json()}});
  }
  return {{"node_list", std::move(nodes)}, {"edge_list", std::move(edges)}};
}

namespace {

constexpr int kVersion = 1;

Verdict verdict_of(const std::string& text, const std::string& where) {
  if (text == "valid") return Verdict::valid;
  if (text == "invalid") return Verdict::invalid;
  if (text == "degenerate") return Verdict::degenerate;
  throw InputError(where + ": grasp_graph.pairs: \"" + text + "\" is not a verdict");
}

Placement placement_of(const nlohmann::json& v) {
  return {v.at(0).get<double>(), v.at(1).get<double>(), v.at(2).get<double>()};
}

}  // namespace

nlohmann::json saved_roadmap_json(const SavedRoadmap& s) {
  const RoadmapOptions& o = s.options;
  nlohmann::json grasps = nlohmann::json::array(), pairs = nlohmann::json::array();
  for (const Grasp& g : s.graph.grasps) {
    nlohmann::json one = nlohmann::json::array();
    for (const FingerPosition& f : g) one.push_back(to_string(f.parameter().exact));
    grasps.push_back(std::move(one));
  }
  // Every pair in the graph's order (i < j), its verdicts and valid orders.
  for (const GraspPair& p : s.graph.pairs)
    pairs.push_back({to_string(p.parallel), to_string(p.sequential), p.orders.list()});
  nlohmann::json map = roadmap_full_json(s.roadmap);
  map["stats"] = {{"attempts", s.roadmap.attempts},     {"not_adjacent", s.roadmap.not_adjacent},
                  {"collisions", s.roadmap.collisions}, {"undecided", s.roadmap.undecided},
                  {"skipped", s.roadmap.skipped},       {"placement_draws", s.roadmap.placement_draws},
                  {"regrasps", s.roadmap.regrasps},     {"changed_grasps", s.roadmap.changed_grasps}};
  return {{"format", "regrasp roadmap"},
          {"version", kVersion},
          {"program", program_json()},
          {"polygon", s.polygon},
          {"polygon_name", s.polygon_name},
          {"radius", s.radius},
          {"radius_label", s.radius_label},
          {"backend", s.backend},
          {"overlap", s.overlap},
          {"environment", s.environment},
          {"environment_name", s.environment_name},
          {"method", s.method},
          {"options",
           {{"nodes", o.nodes},
            {"connection", to_string(o.connection)},
            {"regrasp_method", to_string(o.method)},
            {"sd", o.sd},
            {"rotation", to_string(o.rotation)},
            {"regrasps", o.regrasps},
            {"paths", o.paths}}},
          {"grasp_graph",
           {{"interpolation", to_string(s.graph.interpolation)},
            {"mapping", to_string(s.graph.mapping)},
            {"grasps", std::move(grasps)},
            {"pairs", std::move(pairs)}}},
          {"roadmap", std::move(map)}};
}

SavedRoadmap saved_roadmap_from_json(const nlohmann::json& f, std::string_view what) {
  const std::string where(what);
  if (!f.is_object() || f.value("format", "") != "regrasp roadmap")
    throw InputError(where + ": not a roadmap file (written by `regrasp roadmap --out`)");
  if (f.value("version", 0) != kVersion)
    throw InputError(where + ": roadmap file version " + f.value("version", nlohmann::json()).dump() +
                     ", this program reads " + std::to_string(kVersion));
  try {
    SavedRoadmap s;
    s.polygon = f.at("polygon"), s.radius = f.at("radius");
    s.polygon_name = f.at("polygon_name"), s.radius_label = f.at("radius_label");
    s.backend = f.at("backend"), s.overlap = f.at("overlap"), s.environment = f.at("environment");
    s.environment_name = f.at("environment_name"), s.method = f.at("method");
    const nlohmann::json& o = f.at("options");
    s.options.nodes = o.at("nodes");
    s.options.connection = parse_connection(o.at("connection").get<std::string>(), "options.connection");
    s.options.method = parse_method(o.at("regrasp_method").get<std::string>(), "options.regrasp_method");
    s.options.sd = o.at("sd");
    s.options.rotation = o.at("rotation") == "shortest" ? Interpolation::shortest : Interpolation::direct;
    s.options.regrasps = o.at("regrasps"), s.options.paths = o.at("paths");
    const nlohmann::json& g = f.at("grasp_graph");
    s.graph.interpolation = parse_interpolation(g.at("interpolation").get<std::string>(), "grasp_graph.interpolation");
    s.graph.mapping = parse_mapping_rule(g.at("mapping").get<std::string>(), "grasp_graph.mapping");
    for (const nlohmann::json& one : g.at("grasps")) {
      Grasp grasp;
      for (int i = 0; i < 4; ++i)
        grasp[i] = FingerParameter::make(parse_rational(one.at(i).get<std::string>(), "grasp_graph.grasps"),
                                         "grasp_graph.grasps");
      s.graph.grasps.push_back(grasp);
    }
    const int n = static_cast<int>(s.graph.grasps.size());
    const auto ij = grasp_pairs(n);
    if (g.at("pairs").size() != ij.size())
      throw InputError(where + ": grasp_graph.pairs: " + std::to_string(g.at("pairs").size()) + " pairs for " +
                       std::to_string(n) + " grasps");
    for (std::size_t k = 0; k < ij.size(); ++k) {
      const nlohmann::json& p = g["pairs"][k];
      GraspPair pair{ij[k][0], ij[k][1], verdict_of(p.at(0).get<std::string>(), where),
                     verdict_of(p.at(1).get<std::string>(), where), OrderSet(p.at(2).get<std::vector<Order>>())};
      s.graph.pairs.push_back(pair);
    }
    s.graph.summarise();
    const nlohmann::json& m = f.at("roadmap");
    for (const nlohmann::json& node : m.at("node_list")) {
      const int grasp = node.at("grasp");
      if (grasp < 0 || grasp >= n)
        throw InputError(where + ": roadmap.node_list: grasp " + std::to_string(grasp) + " is not one");
      s.roadmap.nodes.push_back({placement_of(node.at("placement")), grasp});
    }
    const int nodes = static_cast<int>(s.roadmap.nodes.size());
    for (const nlohmann::json& e : m.at("edge_list")) {
      RoadmapEdge edge;
      edge.a = e.at("a"), edge.b = e.at("b");
      if (edge.a < 0 || edge.a >= nodes || edge.b < 0 || edge.b >= nodes)
        throw InputError(where + ": roadmap.edge_list: an edge's node is not one");
      for (const nlohmann::json& h : e.at("regrasps")) {
        RegraspHop hop;
        hop.from = h.at("from"), hop.to = h.at("to");
        hop.mapping = h.at("mapping").get<Permutation>();
        check_permutation(hop.mapping, "roadmap.edge_list.mapping");
        if (!h.at("order").is_null()) hop.order = h["order"].get<Order>();
        edge.regrasps.push_back(hop);
      }
      if (!e.at("regrasp_at").is_null()) edge.regrasp_at = placement_of(e["regrasp_at"]);
      s.roadmap.edges.push_back(std::move(edge));
    }
    const nlohmann::json& st = m.at("stats");
    s.roadmap.attempts = st.at("attempts"), s.roadmap.not_adjacent = st.at("not_adjacent");
    s.roadmap.collisions = st.at("collisions"), s.roadmap.undecided = st.at("undecided");
    s.roadmap.skipped = st.at("skipped"), s.roadmap.placement_draws = st.at("placement_draws");
    s.roadmap.regrasps = st.at("regrasps"), s.roadmap.changed_grasps = st.at("changed_grasps");
    std::vector<std::array<int, 2>> edges;
    for (const RoadmapEdge& e : s.roadmap.edges) edges.push_back({e.a, e.b});
    s.roadmap.components = summarise_components(nodes, edges);
    return s;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(where + ": not a roadmap file: " + e.what());
  }
}

}  // namespace regrasp
