// `regrasp plan`: a query on a roadmap — connect a start and a goal (placement and grasp) and
// print the path as moves and regrasps (JSON), optionally drawn as SVG.
#include <iostream>

#include "cli_common.hpp"
#include "output_files.hpp"
#include "commands.hpp"
#include "graph_options.hpp"
#include "regrasp/model/input_error.hpp"
#include "regrasp/io/json_format.hpp"
#include "regrasp/plan/roadmap_query.hpp"
#include "regrasp/io/svg_drawing.hpp"
#include "roadmap_cli.hpp"

namespace regrasp::cli {
namespace {

nlohmann::json placement_json(const Placement& p) { return {p.x, p.y, p.theta}; }

nlohmann::json grasp_values(const Grasp& g) { return parameter_values(g); }

}  // namespace

int plan_command(int argc, char** argv) {
  po::options_description options("plan options");
  add_problem_options(options);
  add_backend_options(options);
  add_graph_options(options);
  add_roadmap_options(options, "narrow_passage", 200);
  options.add_options()
    ("method", po::value<std::string>()->default_value("Sp"), "connection method: S, E, M or C, then p or s (e.g. Mp)")
    ("start", po::value<std::string>(), "start placement x,y,theta (theta in radians)")
    ("start-grasp", po::value<std::string>(), "start grasp: four finger parameters")
    ("goal", po::value<std::string>(), "goal placement x,y,theta (theta in radians)")
    ("goal-grasp", po::value<std::string>(), "goal grasp: four finger parameters")
    ("svg", po::value<std::string>(), "also draw the scene, the roadmap and the path into this SVG file")
    ("animate", po::value<std::string>(), "also write the path as an animated SVG (the body moving and regrasping) into this file");
  auto vm = parse_subcommand(argc, argv, options, "regrasp plan --start X,Y,T --start-grasp G --goal X,Y,T --goal-grasp G [options]",
                             "Builds a grasp graph and a roadmap (--nodes, --method), connects the start and the goal\n"
                             "to every roadmap node, and prints the shortest path by placement distance as steps:\n"
                             "moves (grasp kept), regrasps (placement kept; method and order), combined steps (C).");
  if (!vm) return kExitOk;
  for (const char* required : {"start", "start-grasp", "goal", "goal-grasp"})
    if (!vm->count(required)) throw UsageError(std::string("--") + required + " is required");
  std::string polygon_name;
  const Problem problem = problem_from_options(*vm, &polygon_name);
  const auto checker = backend_from_options(*vm)->checker(problem);
  const RandomGraphSpec settings = graph_spec_from_options(*vm);
  const Environment environment = resolve_environment((*vm)["environment"].as<std::string>());
  RoadmapOptions o = roadmap_options_from(*vm, settings.options.threads);
  const std::string method = (*vm)["method"].as<std::string>();
  const MethodChoice choice = parse_method_choice(method, "--method");
  o.connection = choice.connection, o.method = choice.method;
  const Placement start = parse_placement((*vm)["start"].as<std::string>(), "--start");
  const Placement goal = parse_placement((*vm)["goal"].as<std::string>(), "--goal");
  const Grasp start_grasp = parse_grasp_list((*vm)["start-grasp"].as<std::string>(), "--start-grasp");
  const Grasp goal_grasp = parse_grasp_list((*vm)["goal-grasp"].as<std::string>(), "--goal-grasp");
  for (const char* option : {"svg", "animate"})
    if (vm->count(option)) check_output_file((*vm)[option].as<std::string>(), std::string("--") + option);
  for (const auto& [g, what] : {std::pair{&start_grasp, "--start-grasp"}, std::pair{&goal_grasp, "--goal-grasp"}})
    if (checker->check_grasp(*g).verdict != Verdict::valid)
      throw InputError(std::string(what) + ": not a valid grasp (form closure and fingers apart) for the " +
                       checker->name() + " backend");

  Progress progress("plan");
  const GraspGraph graph = build_random_grasp_graph(*checker, settings, settings.seed,
                                       [&](std::int64_t d, std::int64_t t) { progress.update(d, t, "grasp graph"); });
  Rng rng = Rng::stream(settings.seed, 1);
  const Roadmap map = build_roadmap(*checker, environment, graph, o, rng,
                                    [&](std::int64_t d, std::int64_t t) { progress.update(d, t, "roadmap"); });
  const GraspGraph extended = extend_grasp_graph(*checker, graph, {start_grasp, goal_grasp}, o.threads);
  const int n = static_cast<int>(graph.grasps.size());
  const PlanResult plan = plan_path(*checker, environment, extended, map, {start, n}, {goal, n + 1}, o);

  nlohmann::json steps = nlohmann::json::array();
  for (const PathStep& s : plan.steps) {
    nlohmann::json j{{"kind", std::string(to_string(s.kind))}};
    const Grasp& from = extended.grasps[static_cast<std::size_t>(s.grasp_from)];
    const Grasp& to = extended.grasps[static_cast<std::size_t>(s.grasp_to)];
    if (s.kind == PathStep::Kind::move) {
      j["from"] = placement_json(s.from), j["to"] = placement_json(s.to), j["grasp"] = grasp_values(from);
    } else {
      if (s.kind == PathStep::Kind::regrasp)
        j["at"] = placement_json(s.from);
      else
        j["from"] = placement_json(s.from), j["to"] = placement_json(s.to);
      j["from_grasp"] = grasp_values(from), j["to_grasp"] = grasp_values(to);
      j["method"] = std::string(to_string(s.method));
      j["mapping"] = s.mapping;
      if (s.order) j["order"] = *s.order;
    }
    steps.push_back(j);
  }
  int regrasps = 0;
  for (const auto& s : plan.steps) regrasps += s.kind != PathStep::Kind::move;
  const nlohmann::json report{{"found", plan.found},
                              {"polygon", polygon_name},
                              {"radius_spec", radius_label(*vm)},
                              {"backend", checker->name()},
                              {"environment", (*vm)["environment"].as<std::string>()},
                              {"method", method},
                              {"length", plan.length},
                              {"regrasps", regrasps},
                              {"roadmap", {{"nodes", map.nodes.size()}, {"edges", map.edges.size()},
                                           {"components", map.components.components}}},
                              {"start_connections", plan.start_connections},
                              {"goal_connections", plan.goal_connections},
                              {"steps", steps}};
  const std::string title = (*vm)["environment"].as<std::string>() + ": " + polygon_name + ", " + method + ", " +
                            (plan.found ? "path with " + std::to_string(regrasps) + " regrasp(s)" : "no path");
  auto values = [&](int g) { return parameter_values(extended.grasps[static_cast<std::size_t>(g)]); };
  std::vector<std::pair<std::filesystem::path, std::string>> pictures;  // written together, or neither
  if (vm->count("animate")) {
    // The path drawn still, and the body going along it: 4 frames per unit of distance, 24 per
    // regrasp (6 per sequential stage), 25 frames a second.
    SceneOverlay overlay;
    overlay.path.push_back({start.x, start.y});
    for (const auto& s : plan.steps) overlay.path.push_back({s.to.x, s.to.y});
    SceneAnimation animation;
    for (const PathFrame& f : path_frames(extended, plan.steps, 4, 24, o.rotation))
      animation.frames.push_back({f.state.placement, f.state.fingers, false, "step " + std::to_string(f.step), f.who});
    if (animation.frames.empty()) animation.frames.push_back({start, values(n), false, "start"});
    pictures.emplace_back((*vm)["animate"].as<std::string>(),
                          svg_scene(problem, environment, {{goal, values(n + 1), false, "goal"}}, title, overlay, animation));
  }
  if (vm->count("svg")) {
    SceneOverlay overlay;
    for (const auto& node : map.nodes) overlay.nodes.push_back({node.placement.x, node.placement.y});
    for (const auto& e : map.edges)
      overlay.edges.push_back({Vec2{map.nodes[e.a].placement.x, map.nodes[e.a].placement.y},
                               Vec2{map.nodes[e.b].placement.x, map.nodes[e.b].placement.y}});
    std::vector<SceneBody> bodies;
    bodies.push_back({start, values(n), false, "start"});
    if (plan.found) {
      overlay.path.push_back({start.x, start.y});
      for (const auto& s : plan.steps) {
        overlay.path.push_back({s.to.x, s.to.y});
        if (s.kind != PathStep::Kind::move) bodies.push_back({s.to, values(s.grasp_to), false, "after a regrasp"});
      }
    }
    bodies.push_back({goal, values(n + 1), false, "goal"});
    pictures.emplace_back((*vm)["svg"].as<std::string>(), svg_scene(problem, environment, bodies, title, overlay));
  }
  write_files_atomically(pictures);
  std::cout << report.dump() << '\n';
  if (!plan.found)
    std::cerr << "regrasp plan: no path (the start joins " << plan.start_connections << " of the " << map.nodes.size()
              << " nodes, the goal " << plan.goal_connections << "); try more --nodes, another --method (Mp and Ms "
              << "regrasp where a move is blocked), more --grasps, or a finer --sd\n";
  return kExitOk;
}

}  // namespace regrasp::cli
