// What `roadmap` and `plan` (and `draw` for placements) share on the command line.
#pragma once

#include <string>
#include <vector>

#include "cli_common.hpp"
#include "regrasp/plan/roadmap.hpp"

namespace regrasp::cli {

/// A connection method and regrasp method named as in the thesis's tables: "Sp", "Ms", ...
struct MethodChoice {
  Connection connection = Connection::start;
  Method method = Method::parallel;
  std::string name;
};
/// One name (UsageError naming `what` otherwise).
MethodChoice parse_method_choice(const std::string& name, const std::string& what);

/// "x,y,theta" (UsageError naming `what` otherwise).
Placement parse_placement(const std::string& text, const std::string& what);

/// Adds --environment and --nodes (with these defaults), --sd, --neighbourhood, --nearest,
/// --regrasps and --grasp-choice.
void add_roadmap_options(po::options_description& options, const std::string& default_environment, int default_nodes);
/// The roadmap options those give (threads from `threads`).
RoadmapOptions roadmap_options_from(const po::variables_map& vm, int threads);

}  // namespace regrasp::cli
