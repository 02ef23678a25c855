// The grasp-graph options that graph, roadmap, plan and reproduce share.
#pragma once

#include "cli_common.hpp"
#include "regrasp/plan/grasp_graph.hpp"

namespace regrasp::cli {

/// Adds --grasps, --seed, --interpolation, --mapping, --threads, --max-attempts.
void add_graph_options(po::options_description& options);
/// The random grasp graph those options describe (UsageError for values out of range).
RandomGraphSpec graph_spec_from_options(const po::variables_map& vm);

}  // namespace regrasp::cli
