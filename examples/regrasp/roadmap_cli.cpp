#include "roadmap_cli.hpp"

#include "regrasp/input_error.hpp"

namespace regrasp::cli {

MethodChoice parse_method_choice(const std::string& name, const std::string& what) {
  if (name.size() != 2 || (name[1] != 'p' && name[1] != 's'))
    throw UsageError(what + ": \"" + name + "\" is not a method (S, E, M or C, then p or s: e.g. Mp, Cs)");
  try {
    return {parse_connection(name.substr(0, 1), what), name[1] == 'p' ? Method::parallel : Method::sequential, name};
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
}

Placement parse_placement(const std::string& text, const std::string& what) {
  const auto parts = split_commas(text);
  if (parts.size() != 3) throw UsageError(what + ": expected x,y,theta, got \"" + text + "\"");
  try {
    return {std::stod(parts[0]), std::stod(parts[1]), std::stod(parts[2])};
  } catch (const std::logic_error&) {
    throw UsageError(what + ": expected three numbers x,y,theta, got \"" + text + "\"");
  }
}

void add_roadmap_options(po::options_description& options, const std::string& default_environment) {
  options.add_options()
    ("environment", po::value<std::string>()->default_value(default_environment), "workspace: open, cluttered, narrow_passage or a file")
    ("nodes", po::value<int>()->default_value(50), "roadmap nodes")
    ("sd", po::value<double>()->default_value(0.1), "largest sample distance of motions (MODEL section 10)");
}

RoadmapOptions roadmap_options_from(const po::variables_map& vm, int threads) {
  RoadmapOptions o;
  o.nodes = vm["nodes"].as<int>();
  if (o.nodes < 1 || o.nodes > 100000) throw UsageError("--nodes: must be between 1 and 100000");
  o.sd = vm["sd"].as<double>();
  if (!(o.sd > 0)) throw UsageError("--sd: must be positive");
  o.threads = threads;
  return o;
}

}  // namespace regrasp::cli
