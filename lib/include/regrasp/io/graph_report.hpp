// A grasp graph's reports: its statistics as JSON and as a readable table, and its edge list.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "regrasp/plan/grasp_graph.hpp"

namespace regrasp {

/// The statistics as JSON: attempts_per_grasp, rejected (per valid grasp), and per method
/// (parallel, sequential, combined) edges, components, largest_component, component_sizes.
nlohmann::json graph_json(const GraspGraph& graph);
/// What graph_json gives, for comparison with another implementation: the grasps (their four
/// parameters, each with its exact text) under "grasp_list", and under "edge_list" every pair
/// joined by either method, with each method's verdict and mapping and the valid orders.
nlohmann::json graph_full_json(const GraspGraph& graph);
/// The edge list: a header, then one line per pair joined by either method.
std::string edge_list_csv(const GraspGraph& graph);
/// A readable table of the same statistics.
std::string graph_table(const GraspGraph& graph, const std::string& title);

}  // namespace regrasp
