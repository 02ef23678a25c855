// Building a seeded grasp graph from options, and its reports (table, JSON, edge list).
#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>

#include <string>

#include "cli_common.hpp"
#include "regrasp/plan/grasp_graph.hpp"

namespace regrasp::cli {

struct GraphSettings {
  int grasps = 50;
  std::uint64_t seed = 1;
  std::int64_t max_attempts = 1000000;
  GraspGraphOptions options;
};

/// Adds --grasps, --seed, --interpolation, --mapping, --threads, --max-attempts.
void add_graph_options(po::options_description& options);
GraphSettings graph_settings_from_options(const po::variables_map& vm);

/// Generates settings.grasps valid grasps from Rng(seed) and decides every pair.
GraspGraph build_graph(const Checker& checker, const Problem& problem, const GraphSettings& settings,
                       std::uint64_t seed, std::function<void(std::int64_t, std::int64_t)> progress = {});

/// The statistics as JSON: attempts_per_grasp, rejected (per valid grasp), and per method
/// (parallel, sequential, combined) edges, components, largest_component, component_sizes.
nlohmann::json graph_json(const GraspGraph& graph);
/// The edge list: a header, then one line per pair joined by either method.
std::string edge_list_csv(const GraspGraph& graph);
/// A readable table of the same statistics.
std::string graph_table(const GraspGraph& graph, const std::string& title);

}  // namespace regrasp::cli
