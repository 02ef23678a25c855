#include "graph_report.hpp"

#include <cstdio>
#include <sstream>

#include "regrasp/model/input_error.hpp"

namespace regrasp::cli {

void add_graph_options(po::options_description& options) {
  options.add_options()
    ("grasps", po::value<int>()->default_value(50), "number of valid random grasps (graph vertices)")
    ("seed", po::value<std::uint64_t>()->default_value(1), "random seed")
    ("interpolation", po::value<std::string>()->default_value("shortest"), "finger travel: shortest or direct")
    ("mapping", po::value<std::string>()->default_value("thesis"), "finger mapping: thesis (chosen per method) or given")
    ("threads", po::value<int>()->default_value(0), "worker threads (0: all cores); output is the same for any count")
    ("max-attempts", po::value<std::int64_t>()->default_value(1000000), "give up after this many random draws");
}

GraphSettings graph_settings_from_options(const po::variables_map& vm) {
  GraphSettings s;
  s.grasps = vm["grasps"].as<int>();
  // 5000 grasps already make 12.5 million pairs; more would exhaust memory before time.
  if (s.grasps < 1 || s.grasps > 5000) throw UsageError("--grasps: must be between 1 and 5000");
  s.seed = vm["seed"].as<std::uint64_t>();
  s.max_attempts = vm["max-attempts"].as<std::int64_t>();
  if (s.max_attempts < 1) throw UsageError("--max-attempts: must be at least 1");
  s.options.threads = vm["threads"].as<int>();
  if (s.options.threads < 0) throw UsageError("--threads: must be 0 (all cores) or more");
  try {
    s.options.interpolation = parse_interpolation(vm["interpolation"].as<std::string>(), "--interpolation");
    s.options.mapping = parse_mapping_rule(vm["mapping"].as<std::string>(), "--mapping");
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
  return s;
}

GraspGraph build_graph(const Checker& checker, const Problem& problem, const GraphSettings& settings,
                       std::uint64_t seed, std::function<void(std::int64_t, std::int64_t)> progress) {
  Rng rng(seed);
  GeneratedGrasps grasps = generate_valid_grasps(checker, problem, settings.grasps, rng, settings.max_attempts);
  GraspGraphOptions options = settings.options;
  options.progress = std::move(progress);
  return build_grasp_graph(checker, problem, std::move(grasps), options);
}

namespace {

nlohmann::json summary_json(const ComponentSummary& s) {
  return {{"edges", s.edges}, {"components", s.components}, {"largest_component", s.largest},
          {"component_sizes", s.sizes}};
}

double per(std::int64_t count, std::size_t valid) { return valid ? static_cast<double>(count) / static_cast<double>(valid) : 0.0; }

}  // namespace

nlohmann::json graph_json(const GraspGraph& graph) {
  const std::size_t n = graph.grasps.size();
  const auto& c = graph.counts;
  nlohmann::json seq = summary_json(graph.sequential);
  std::int64_t orders = 0;
  for (const auto& p : graph.pairs) orders += static_cast<std::int64_t>(p.orders.size());
  seq["valid_orders_per_edge"] = graph.sequential.edges ? static_cast<double>(orders) / static_cast<double>(graph.sequential.edges) : 0.0;
  return {{"grasps", n},
          {"pairs", graph.pairs.size()},
          {"attempts", c.attempts},
          {"attempts_per_grasp", per(c.attempts, n)},
          {"rejected", {{"form_closure", per(c.form_closure, n)}, {"distance", per(c.distance, n)}, {"both", per(c.both, n)}}},
          {"parallel", summary_json(graph.parallel)},
          {"sequential", seq},
          {"combined", summary_json(graph.combined)}};
}

std::string edge_list_csv(const GraspGraph& graph) {
  std::ostringstream out;
  out << "i,j,parallel,sequential,orders\n";
  for (const auto& p : graph.pairs) {
    const bool par = p.parallel == Verdict::valid, seq = p.sequential == Verdict::valid;
    if (!par && !seq) continue;
    out << p.i << ',' << p.j << ',' << par << ',' << seq << ',';
    for (std::size_t k = 0; k < p.orders.size(); ++k) {
      if (k) out << ' ';
      for (int f : p.orders[k]) out << f;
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
  std::snprintf(buf, sizeof buf, "%zu grasps from %lld draws: %.2f attempts per grasp; rejected per grasp: "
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

}  // namespace regrasp::cli
