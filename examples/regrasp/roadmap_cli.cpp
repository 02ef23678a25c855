#include "roadmap_cli.hpp"

#include <cmath>

#include "regrasp/io/json_format.hpp"
#include "regrasp/model/input_error.hpp"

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
  const double x = parse_finite(parts[0], what + " x"), y = parse_finite(parts[1], what + " y");
  const double theta = parse_finite(parts[2], what + " theta");
  // θ is taken as given, and a direct motion from it turns through every turn in between: a
  // start of 10^308 radians planned a spin of 5·10^307. Beyond 10^6 radians (159,155 turns) an
  // angle on the command line is a mistake; normalised, it is the same placement.
  if (!(std::fabs(theta) <= kMaxOptionTheta))
    throw UsageError(what + " theta: " + parts[2] +
                     " radians is beyond 10^6 (159,155 turns); give the angle within a few turns, e.g. in [0, 2 pi)");
  return {x, y, theta};
}

void add_roadmap_options(po::options_description& options, const std::string& default_environment, int default_nodes) {
  // clang-format off
  options.add_options()
    ("environment", po::value<std::string>()->default_value(default_environment), "workspace: open, cluttered, narrow_passage, slot or a file")
    ("nodes", po::value<int>()->default_value(default_nodes), "roadmap nodes")
    ("sd", po::value<std::string>()->default_value("0.1"), "largest sample distance of motions (docs/model.md section 10)")
    ("neighbourhood", po::value<std::string>()->default_value("all"), "all (the thesis), skip-connected, or nearest")
    ("nearest", po::value<int>()->default_value(10), "with --neighbourhood nearest: how many")
    ("regrasps", po::value<int>()->default_value(1), "most regrasps per edge: 1 (the thesis) or more along grasp-graph paths (thesis section 5.2)")
    ("grasp-choice", po::value<std::string>()->default_value("random"), "a node's grasp: random (the thesis) or first-connection (thesis section 5.2)");
  // clang-format on
}

RoadmapOptions roadmap_options_from(const po::variables_map& vm, int threads) {
  RoadmapOptions o;
  o.nodes = vm["nodes"].as<int>();
  if (o.nodes < 1 || o.nodes > 100000) throw UsageError("--nodes: must be between 1 and 100000");
  o.sd = parse_finite(vm["sd"].as<std::string>(), "--sd");
  if (!(o.sd > 0 && std::isfinite(o.sd))) throw UsageError("--sd: must be a positive finite number");
  const std::string nb = vm["neighbourhood"].as<std::string>();
  if (nb == "all")
    o.neighbourhood = Neighbourhood::all;
  else if (nb == "skip-connected")
    o.neighbourhood = Neighbourhood::skip_connected;
  else if (nb == "nearest")
    o.neighbourhood = Neighbourhood::nearest;
  else
    throw UsageError("--neighbourhood: \"" + nb + "\" is not all, skip-connected or nearest");
  if (!vm["nearest"].defaulted() && o.neighbourhood != Neighbourhood::nearest)
    throw UsageError("--nearest: only with --neighbourhood nearest");
  o.nearest = vm["nearest"].as<int>();
  if (o.nearest < 1) throw UsageError("--nearest: must be at least 1");
  o.regrasps = vm["regrasps"].as<int>();
  if (o.regrasps < 1 || o.regrasps > 8) throw UsageError("--regrasps: must be between 1 and 8");
  const std::string choice = vm["grasp-choice"].as<std::string>();
  if (choice == "random")
    o.grasp_choice = GraspChoice::random;
  else if (choice == "first-connection")
    o.grasp_choice = GraspChoice::first_connection;
  else
    throw UsageError("--grasp-choice: \"" + choice + "\" is not random or first-connection");
  o.threads = threads;
  return o;
}

SavedRoadmap saved_roadmap(const Problem& problem, const po::variables_map& vm, const std::string& polygon_name,
                           const std::string& backend, const Environment& environment, const RoadmapOptions& options,
                           const std::string& method, GraspGraph graph, Roadmap roadmap) {
  SavedRoadmap s;
  s.polygon = nlohmann::json::array();
  for (const RationalPoint& v : problem.polygon.exact_vertices()) s.polygon.push_back({to_string(v.x), to_string(v.y)});
  const std::string r = to_string(problem.radius_spec.value());
  s.radius = problem.radius_spec.is_relative() ? nlohmann::json{{"factor", r}} : nlohmann::json(r);
  s.polygon_name = polygon_name, s.radius_label = radius_label(vm), s.backend = backend;
  s.overlap = vm["overlap"].as<double>();
  s.environment = environment_to_json(environment);
  s.environment_name = vm["environment"].as<std::string>();
  s.method = method, s.options = options, s.graph = std::move(graph), s.roadmap = std::move(roadmap);
  return s;
}

}  // namespace regrasp::cli
