// A roadmap as JSON (roadmap_report.hpp).
#include "regrasp/io/roadmap_report.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

#include "regrasp/io/json_format.hpp"
#include "regrasp/io/program_version.hpp"
#include "regrasp/model/finger_mapping.hpp"
#include "regrasp/model/input_error.hpp"

namespace regrasp {

using nlohmann::json;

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

namespace {

// A reader of one saved roadmap file: every field checked, named in its message with the file.
class SavedRoadmapReader {
 public:
  explicit SavedRoadmapReader(std::string where) : where_(std::move(where)) {}

  SavedRoadmap read(const json& f) {
    keys(f,
         {"format", "version", "program", "polygon", "polygon_name", "radius", "radius_label", "backend", "overlap",
          "environment", "environment_name", "method", "options", "grasp_graph", "roadmap"},
         "the file");
    SavedRoadmap s;
    s.polygon = field(f, "polygon", ""), s.radius = field(f, "radius", "");
    s.polygon_name = text(field(f, "polygon_name", ""), "polygon_name");
    s.radius_label = text(field(f, "radius_label", ""), "radius_label");
    s.backend = text(field(f, "backend", ""), "backend");
    s.overlap = number(field(f, "overlap", ""), "overlap");
    if (!(s.overlap >= 0 && s.overlap < 1)) fail("overlap", "not in [0, 1)");
    s.environment = field(f, "environment", "");
    s.environment_name = text(field(f, "environment_name", ""), "environment_name");
    s.method = text(field(f, "method", ""), "method");
    s.options = options(field(f, "options", ""));
    graph(field(f, "grasp_graph", ""), s.graph);
    roadmap(field(f, "roadmap", ""), s);
    return s;
  }

 private:
  [[noreturn]] void fail(const std::string& what, const std::string& why) const {
    throw InputError(where_ + ": " + what + ": " + why);
  }
  void keys(const json& object, std::initializer_list<std::string_view> allowed, const std::string& what) const {
    if (!object.is_object()) fail(what, "expected an object");
    check_keys(object, allowed, where_ + ": " + what);
  }
  const json& field(const json& object, const char* name, const std::string& in) const {
    if (object.contains(name)) return object[name];
    if (in.empty()) throw InputError(where_ + ": missing field \"" + name + "\"");
    fail(in, std::string("missing field \"") + name + "\"");
  }
  std::string text(const json& v, const std::string& what) const {
    if (!v.is_string()) fail(what, "expected a string");
    return v.get<std::string>();
  }
  double number(const json& v, const std::string& what) const {
    if (!v.is_number()) fail(what, "expected a number");
    return v.get<double>();
  }
  // An integer in [lo, hi]: a fraction, a string or a value out of range is refused.
  long long integer(const json& v, long long lo, long long hi, const std::string& what) const {
    if (!v.is_number_integer()) fail(what, "expected an integer");
    const bool in_range = v.is_number_unsigned() ? v.get<unsigned long long>() <= static_cast<unsigned long long>(hi)
                                                 : v.get<long long>() >= lo && v.get<long long>() <= hi;
    if (!in_range) fail(what, v.dump() + " is not in " + std::to_string(lo) + "–" + std::to_string(hi));
    return v.get<long long>();
  }
  int index(const json& v, int count, const std::string& what) const {
    return static_cast<int>(integer(v, 0, count - 1, what));
  }
  Order permutation(const json& v, const std::string& what) const {
    if (!v.is_array() || v.size() != 4) fail(what, "expected four finger indices");
    Order o{};
    for (std::size_t i = 0; i < 4; ++i) o[i] = index(v[i], 4, what);
    check_permutation(o, where_ + ": " + what);
    return o;
  }

  RoadmapOptions options(const json& o) const {
    keys(o, {"nodes", "connection", "regrasp_method", "sd", "rotation", "regrasps", "paths"}, "options");
    RoadmapOptions out;
    out.nodes = static_cast<int>(integer(field(o, "nodes", "options"), 1, 100000, "options.nodes"));
    out.connection = parse_connection(text(field(o, "connection", "options"), "options.connection"),
                                      where_ + ": options.connection");
    out.method = parse_method(text(field(o, "regrasp_method", "options"), "options.regrasp_method"),
                              where_ + ": options.regrasp_method");
    out.sd = number(field(o, "sd", "options"), "options.sd");
    if (!(out.sd > 0 && std::isfinite(out.sd))) fail("options.sd", "not a positive finite number");
    out.rotation =
        parse_interpolation(text(field(o, "rotation", "options"), "options.rotation"), where_ + ": options.rotation");
    out.regrasps = static_cast<int>(integer(field(o, "regrasps", "options"), 1, 1000, "options.regrasps"));
    out.paths = static_cast<int>(integer(field(o, "paths", "options"), 1, 1000000, "options.paths"));
    return out;
  }

  void graph(const json& g, GraspGraph& out) const {
    keys(g, {"interpolation", "mapping", "grasps", "pairs"}, "grasp_graph");
    out.interpolation = parse_interpolation(text(field(g, "interpolation", "grasp_graph"), "grasp_graph.interpolation"),
                                            where_ + ": grasp_graph.interpolation");
    out.mapping = parse_mapping_rule(text(field(g, "mapping", "grasp_graph"), "grasp_graph.mapping"),
                                     where_ + ": grasp_graph.mapping");
    const json& grasps = field(g, "grasps", "grasp_graph");
    if (!grasps.is_array()) fail("grasp_graph.grasps", "expected an array");
    for (const json& one : grasps) {
      if (!one.is_array() || one.size() != 4) fail("grasp_graph.grasps", "a grasp is four parameters");
      Grasp grasp;
      for (std::size_t i = 0; i < 4; ++i)
        grasp[i] = FingerParameter::make(parse_rational(text(one[i], "grasp_graph.grasps"), "grasp_graph.grasps"),
                                         where_ + ": grasp_graph.grasps");
      out.grasps.push_back(grasp);
    }
    const auto ij = grasp_pairs(static_cast<int>(out.grasps.size()));
    const json& pairs = field(g, "pairs", "grasp_graph");
    if (!pairs.is_array() || pairs.size() != ij.size())
      fail("grasp_graph.pairs",
           "expected " + std::to_string(ij.size()) + " pairs for " + std::to_string(out.grasps.size()) + " grasps");
    for (std::size_t k = 0; k < ij.size(); ++k) {
      const json& p = pairs[k];
      if (!p.is_array() || p.size() != 3 || !p[2].is_array())
        fail("grasp_graph.pairs", "a pair is [parallel, sequential, [orders]]");
      std::vector<Order> orders;
      for (const json& o : p[2]) orders.push_back(permutation(o, "grasp_graph.pairs (an order)"));
      out.pairs.push_back(GraspPair{ij[k][0], ij[k][1], verdict(p[0]), verdict(p[1]), OrderSet(orders)});
    }
    out.summarise();
  }
  Verdict verdict(const json& v) const {
    const std::string t = text(v, "grasp_graph.pairs");
    if (t == "valid") return Verdict::valid;
    if (t == "invalid") return Verdict::invalid;
    if (t == "degenerate") return Verdict::degenerate;
    fail("grasp_graph.pairs", "\"" + t + "\" is not a verdict");
  }

  void roadmap(const json& m, SavedRoadmap& s) const {
    keys(m, {"node_list", "edge_list", "stats"}, "roadmap");
    const int grasps = static_cast<int>(s.graph.grasps.size());
    const json& nodes = field(m, "node_list", "roadmap");
    if (!nodes.is_array() || static_cast<long long>(nodes.size()) != s.options.nodes)
      fail("roadmap.node_list", "expected options.nodes = " + std::to_string(s.options.nodes) + " nodes");
    for (const json& node : nodes) {
      keys(node, {"placement", "grasp"}, "roadmap.node_list");
      s.roadmap.nodes.push_back(
          {placement_from_json(field(node, "placement", "roadmap.node_list"), where_ + ": roadmap.node_list.placement"),
           index(field(node, "grasp", "roadmap.node_list"), grasps, "roadmap.node_list.grasp")});
    }
    const json& edges = field(m, "edge_list", "roadmap");
    if (!edges.is_array()) fail("roadmap.edge_list", "expected an array");
    for (const json& e : edges) s.roadmap.edges.push_back(edge(e, s));
    stats(field(m, "stats", "roadmap"), s.roadmap);
    std::vector<std::array<int, 2>> pairs;
    for (const RoadmapEdge& e : s.roadmap.edges) pairs.push_back({e.a, e.b});
    s.roadmap.components = summarise_components(static_cast<int>(s.roadmap.nodes.size()), pairs);
  }
  RoadmapEdge edge(const json& e, const SavedRoadmap& s) const {
    keys(e, {"a", "b", "regrasps", "regrasp_at"}, "roadmap.edge_list");
    const int nodes = static_cast<int>(s.roadmap.nodes.size()), grasps = static_cast<int>(s.graph.grasps.size());
    RoadmapEdge out;
    out.a = index(field(e, "a", "roadmap.edge_list"), nodes, "roadmap.edge_list.a");
    out.b = index(field(e, "b", "roadmap.edge_list"), nodes, "roadmap.edge_list.b");
    if (out.a == out.b) fail("roadmap.edge_list", "an edge joins node " + std::to_string(out.a) + " to itself");
    const json& hops = field(e, "regrasps", "roadmap.edge_list");
    if (!hops.is_array()) fail("roadmap.edge_list.regrasps", "expected an array");
    for (const json& h : hops) {
      keys(h, {"from", "to", "mapping", "order"}, "roadmap.edge_list.regrasps");
      RegraspHop hop;
      hop.from = index(field(h, "from", "roadmap.edge_list.regrasps"), grasps, "roadmap.edge_list.regrasps.from");
      hop.to = index(field(h, "to", "roadmap.edge_list.regrasps"), grasps, "roadmap.edge_list.regrasps.to");
      if (hop.from == hop.to) fail("roadmap.edge_list.regrasps", "a regrasp from a grasp to itself");
      hop.mapping =
          permutation(field(h, "mapping", "roadmap.edge_list.regrasps"), "roadmap.edge_list.regrasps.mapping");
      const json& order = field(h, "order", "roadmap.edge_list.regrasps");
      if (s.options.method == Method::sequential) {
        hop.order = permutation(order, "roadmap.edge_list.regrasps.order");
      } else if (!order.is_null()) {
        fail("roadmap.edge_list.regrasps.order", "a parallel regrasp has no order (null)");
      }
      out.regrasps.push_back(hop);
    }
    const json& at = field(e, "regrasp_at", "roadmap.edge_list");
    if (!at.is_null()) out.regrasp_at = placement_from_json(at, where_ + ": roadmap.edge_list.regrasp_at");
    return out;
  }
  void stats(const json& st, Roadmap& r) const {
    keys(st,
         {"attempts", "not_adjacent", "collisions", "undecided", "skipped", "placement_draws", "regrasps",
          "changed_grasps"},
         "roadmap.stats");
    auto count = [&](const char* name) {
      return integer(field(st, name, "roadmap.stats"), 0, std::numeric_limits<std::int32_t>::max(),
                     std::string("roadmap.stats.") + name);
    };
    r.attempts = count("attempts"), r.not_adjacent = count("not_adjacent"), r.collisions = count("collisions");
    r.undecided = count("undecided"), r.skipped = count("skipped"), r.placement_draws = count("placement_draws");
    r.regrasps = count("regrasps"), r.changed_grasps = static_cast<int>(count("changed_grasps"));
  }

  std::string where_;
};

}  // namespace

SavedRoadmap saved_roadmap_from_json(const json& f, std::string_view what) {
  const std::string where(what);
  if (!f.is_object() || !f.contains("format") || f["format"] != "regrasp roadmap")
    throw InputError(where + ": not a roadmap file (written by `regrasp roadmap --out`)");
  if (!f.contains("version") || f["version"] != kVersion)
    throw InputError(where + ": roadmap file version " + (f.contains("version") ? f["version"].dump() : "null") +
                     ", this program reads " + std::to_string(kVersion));
  return SavedRoadmapReader(where).read(f);
}

}  // namespace regrasp
