// What `roadmap` and `plan` (and `draw` for placements) share on the command line.
#pragma once

#include <string>
#include <vector>

#include "cli_common.hpp"
#include "regrasp/io/roadmap_report.hpp"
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

/// The largest |θ| a placement option takes (radians; a JSON query takes any finite θ).
inline constexpr double kMaxOptionTheta = 1e6;

/// "x,y,theta", |theta| at most kMaxOptionTheta (UsageError naming `what` otherwise).
Placement parse_placement(const std::string& text, const std::string& what);

/// Adds --environment and --nodes (with these defaults), --sd, --neighbourhood, --nearest,
/// --regrasps and --grasp-choice.
void add_roadmap_options(po::options_description& options, const std::string& default_environment, int default_nodes);
/// The roadmap options those give (threads from `threads`).
RoadmapOptions roadmap_options_from(const po::variables_map& vm, int threads);

/// A built roadmap with what `plan --roadmap` needs to answer queries on it (`roadmap --out`).
SavedRoadmap saved_roadmap(const Problem& problem, const po::variables_map& vm, const std::string& polygon_name,
                           const std::string& backend, const Environment& environment, const RoadmapOptions& options,
                           const std::string& method, GraspGraph graph, Roadmap roadmap);

}  // namespace regrasp::cli
