#include "regrasp/io/graph_report.hpp"

#include <cstdio>
#include <sstream>

namespace regrasp {

namespace {

nlohmann::json summary_json(const ComponentSummary& s) {
  return {
      {"edges", s.edges}, {"components", s.components}, {"largest_component", s.largest}, {"component_sizes", s.sizes}};
}

double per(std::int64_t count, std::size_t valid) {
  return valid ? static_cast<double>(count) / static_cast<double>(valid) : 0.0;
}

}  // namespace

nlohmann::json graph_json(const GraspGraph& graph) {
  const std::size_t n = graph.grasps.size();
  const auto& c = graph.counts;
  nlohmann::json seq = summary_json(graph.sequential);
  std::int64_t orders = 0;
  for (const auto& p : graph.pairs) orders += static_cast<std::int64_t>(p.orders.size());
  seq["valid_orders_per_edge"] =
      graph.sequential.edges ? static_cast<double>(orders) / static_cast<double>(graph.sequential.edges) : 0.0;
  return {{"grasps", n},
          {"pairs", graph.pairs.size()},
          {"attempts", c.attempts},
          {"attempts_per_grasp", per(c.attempts, n)},
          {"rejected",
           {{"form_closure", per(c.form_closure, n)}, {"distance", per(c.distance, n)}, {"both", per(c.both, n)}}},
          {"parallel", summary_json(graph.parallel)},
          {"sequential", seq},
          {"combined", summary_json(graph.combined)}};
}

nlohmann::json graph_full_json(const GraspGraph& graph) {
  nlohmann::json out = graph_json(graph);
  nlohmann::json grasps = nlohmann::json::array();
  for (const Grasp& g : graph.grasps) {
    nlohmann::json one{{"parameters", nlohmann::json::array()}, {"exact", nlohmann::json::array()}};
    for (const FingerPosition& f : g) {
      one["parameters"].push_back(f.parameter().value);
      one["exact"].push_back(to_string(f.parameter().exact));
    }
    grasps.push_back(std::move(one));
  }
  nlohmann::json edges = nlohmann::json::array();
  for (const auto& p : graph.pairs) {
    if (p.parallel != Verdict::valid && p.sequential != Verdict::valid) continue;
    edges.push_back({{"i", p.i},
                     {"j", p.j},
                     {"parallel", p.parallel == Verdict::valid},
                     {"sequential", p.sequential == Verdict::valid},
                     {"parallel_mapping", graph_motion(graph, p.i, p.j, Method::parallel).mapping},
                     {"sequential_mapping", graph_motion(graph, p.i, p.j, Method::sequential).mapping},
                     {"orders", p.orders.list()}});
  }
  out["grasp_list"] = std::move(grasps);
  out["edge_list"] = std::move(edges);
  return out;
}

std::string edge_list_csv(const GraspGraph& graph) {
  std::ostringstream out;
  out << "i,j,parallel,sequential,orders\n";
  for (const auto& p : graph.pairs) {
    const bool par = p.parallel == Verdict::valid, seq = p.sequential == Verdict::valid;
    if (!par && !seq) continue;
    out << p.i << ',' << p.j << ',' << par << ',' << seq << ',';
    const std::vector<Order> orders = p.orders.list();
    for (std::size_t k = 0; k < orders.size(); ++k) {
      if (k) out << ' ';
      for (int f : orders[k]) out << f;
    }
    out << '\n';
  }
  return out.str();
}

std::string graph_table(const GraspGraph& graph, const std::string& title) {
  const std::size_t n = graph.grasps.size();
  const auto& c = graph.counts;
  std::ostringstream out;
  char buf[200];
  out << "Grasp graph: " << title << '\n';
  std::snprintf(buf, sizeof buf,
                "%zu grasps from %lld draws: %.2f attempts per grasp; rejected per grasp: "
                "form closure %.2f, distance %.2f, both %.2f\n\n",
                n, static_cast<long long>(c.attempts), per(c.attempts, n), per(c.form_closure, n), per(c.distance, n),
                per(c.both, n));
  out << buf;
  std::snprintf(buf, sizeof buf, "%-12s %8s %8s %11s %8s\n", "method", "edges", "of", "components", "largest");
  out << buf;
  const auto row = [&](const char* name, const ComponentSummary& s) {
    std::snprintf(buf, sizeof buf, "%-12s %8lld %8zu %11lld %8lld\n", name, static_cast<long long>(s.edges),
                  graph.pairs.size(), static_cast<long long>(s.components), static_cast<long long>(s.largest));
    out << buf;
  };
  row("parallel", graph.parallel);
  row("sequential", graph.sequential);
  row("combined", graph.combined);
  return out.str();
}

}  // namespace regrasp
