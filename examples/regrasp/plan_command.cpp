// `regrasp plan`: a query on a roadmap — connect a start and a goal (placement and grasp) and
// print the path as moves and regrasps (JSON), optionally drawn as SVG.
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "cli_common.hpp"
#include "output_files.hpp"
#include "commands.hpp"
#include "graph_options.hpp"
#include "regrasp/experiments/backend_by_name.hpp"
#include "regrasp/model/input_error.hpp"
#include "regrasp/io/json_format.hpp"
#include "regrasp/io/json_input.hpp"
#include "regrasp/io/oracle.hpp"
#include "regrasp/io/plan_report.hpp"
#include "regrasp/plan/roadmap_query.hpp"
#include "regrasp/io/svg_drawing.hpp"
#include "query_lines.hpp"
#include "roadmap_cli.hpp"

namespace regrasp::cli {
namespace {

// Where plan queries are answered: the problem and its checker, the workspace, the roadmap's
// options, its grasp graph and the roadmap itself (read from a saved roadmap or built), and the
// names the report gives them.
struct PlanSetting {
  std::unique_ptr<const Problem> problem;  // at a fixed address: the checker refers to it
  std::unique_ptr<Backend> backend;
  std::unique_ptr<Checker> checker;
  std::unique_ptr<const Environment> environment;
  RoadmapOptions options;
  std::string method, polygon_name, radius_text, environment_name;
  GraspGraph graph;
  Roadmap map;
};

// The usage rules: one query from the options or several from --queries; drawings of one only.
void check_plan_usage(const po::variables_map& vm) {
  const bool many = vm.count("queries");
  for (const char* required : {"start", "start-grasp", "goal", "goal-grasp"}) {
    if (!many && !vm.count(required)) throw UsageError(std::string("--") + required + " is required (or --queries)");
    if (many && vm.count(required))
      throw UsageError(std::string("--") + required + ": the queries come from --queries");
  }
  if (!many) return;
  for (const char* option : {"svg", "animate"})
    if (vm.count(option)) throw UsageError(std::string("--") + option + ": draws one query; not with --queries");
  // Before the roadmap is built, not after.
  const std::string file = vm["queries"].as<std::string>();
  if (file != "-" && std::filesystem::is_directory(file))
    throw UsageError("cannot read " + file + ": it is a directory");
  if (file != "-" && !std::ifstream(file)) throw UsageError("cannot read " + file + ": " + std::strerror(errno));
}

// --roadmap FILE: the saved roadmap, the options it fixes refused.
std::optional<SavedRoadmap> saved_roadmap(const po::variables_map& vm) {
  if (!vm.count("roadmap")) return std::nullopt;
  for (const char* fixed :
       {"polygon", "radius", "radius-factor", "backend", "overlap", "environment", "method", "nodes", "grasps", "seed",
        "sd", "neighbourhood", "nearest", "regrasps", "grasp-choice", "mapping", "interpolation", "max-attempts"})
    if (vm.count(fixed) && !vm[fixed].defaulted())
      throw UsageError(std::string("--") + fixed + ": the roadmap file fixes it");
  const std::string file = vm["roadmap"].as<std::string>();
  std::ifstream in(file);
  if (!in) throw UsageError("cannot read " + file);
  std::ostringstream text;
  text << in.rdbuf();
  return saved_roadmap_from_json(parse_json(text.str(), file), file);
}

// The setting: from the saved roadmap, or from the options, its grasp graph and roadmap built.
PlanSetting plan_setting(const po::variables_map& vm) {
  std::optional<SavedRoadmap> saved = saved_roadmap(vm);
  PlanSetting p;
  p.problem = std::make_unique<const Problem>(saved ? problem_from_json(saved->polygon, saved->radius)
                                                    : problem_from_options(vm, &p.polygon_name));
  if (saved) p.polygon_name = saved->polygon_name;
  p.backend = saved ? make_backend(saved->backend, saved->overlap) : backend_from_options(vm);
  p.checker = p.backend->checker(*p.problem);
  const RandomGraphSpec settings = graph_spec_from_options(vm);
  p.environment_name = saved ? saved->environment_name : vm["environment"].as<std::string>();
  p.radius_text = saved ? saved->radius_label : radius_label(vm);
  p.environment = std::make_unique<const Environment>(saved ? environment_from_query(saved->environment, "environment")
                                                            : resolve_environment(p.environment_name));
  p.options = saved ? saved->options : roadmap_options_from(vm, settings.options.threads);
  p.options.threads = settings.options.threads;
  p.method = saved ? saved->method : vm["method"].as<std::string>();
  if (!saved) {
    const MethodChoice choice = parse_method_choice(p.method, "--method");
    p.options.connection = choice.connection, p.options.method = choice.method;
  }
  // The drawings' files, before any work is done.
  for (const char* option : {"svg", "animate"})
    if (vm.count(option)) check_output_file(vm[option].as<std::string>(), std::string("--") + option);
  if (saved) {
    p.graph = std::move(saved->graph), p.map = std::move(saved->roadmap);
    return p;
  }
  Progress progress("plan");
  p.graph = build_random_grasp_graph(*p.checker, settings,
                                     [&](std::int64_t d, std::int64_t t) { progress.update(d, t, "grasp graph"); });
  Rng rng = Rng::stream(settings.seed, 1);
  p.map = build_roadmap(*p.checker, *p.environment, p.graph, p.options, rng,
                        [&](std::int64_t d, std::int64_t t) { progress.update(d, t, "roadmap"); });
  return p;
}

// One query's answer: its start and goal connected to the roadmap, the path, and its report.
struct PlanAnswer {
  GraspGraph extended;
  PlanResult plan;
  nlohmann::json report;
};

PlanAnswer answer_plan(const PlanSetting& p, const Placement& start, const Grasp& start_grasp, const Placement& goal,
                       const Grasp& goal_grasp, const std::string& start_what, const std::string& goal_what) {
  for (const auto& [g, what] : {std::pair{&start_grasp, start_what}, std::pair{&goal_grasp, goal_what}})
    if (p.checker->check_grasp(*g).verdict != Verdict::valid)
      throw InputError(what + ": not a valid grasp (form closure and fingers apart) for the " + p.checker->name() +
                       " backend");
  const int n = static_cast<int>(p.graph.grasps.size());
  PlanAnswer a;
  a.extended = extend_grasp_graph(*p.checker, p.graph, {start_grasp, goal_grasp}, p.options.threads);
  a.plan = plan_path(*p.checker, *p.environment, a.extended, p.map, {start, n}, {goal, n + 1}, p.options);
  a.report = plan_report_json({p.polygon_name, p.radius_text, p.checker->name(), p.environment_name, p.method}, p.map,
                              a.extended, a.plan);
  return a;
}

// --queries: one query per line (plan_query_from_json), each answered with the report of a
// single query and its "id", by the line loop of `check` (its limits and per-line errors).
int answer_queries(const po::variables_map& vm, const PlanSetting& p) {
  return answer_lines(vm, vm["queries"].as<std::string>(), [&](std::string_view line, std::int64_t number) {
    return answer_json_line(line, number, [&](const nlohmann::json& q) {
      const PlanQuery query = plan_query_from_json(q, p.problem->polygon);
      nlohmann::json out =
          answer_plan(p, query.start, query.start_grasp, query.goal, query.goal_grasp, "start_grasp", "goal_grasp")
              .report;
      out["id"] = query.id;
      return out;
    });
  });
}

// --animate and --svg of one query's path, written together or neither.
void draw_plan(const po::variables_map& vm, const PlanSetting& p, const PlanAnswer& a, const Placement& start,
               const Placement& goal) {
  const PlanResult& plan = a.plan;
  const int n = static_cast<int>(p.graph.grasps.size());
  const std::string title =
      p.environment_name + ": " + p.polygon_name + ", " + p.method + ", " +
      (plan.found ? "path with " + std::to_string(path_regrasps(plan)) + " regrasp(s)" : "no path");
  auto values = [&](int g) { return parameter_values(a.extended.grasps[static_cast<std::size_t>(g)]); };
  std::vector<std::pair<std::filesystem::path, std::string>> pictures;
  if (vm.count("animate")) {
    // The path drawn still, and the body going along it: 4 frames per unit of distance, 24 per
    // regrasp (6 per sequential stage), 25 frames a second.
    SceneOverlay overlay;
    overlay.path.push_back({start.x, start.y});
    for (const auto& s : plan.steps) overlay.path.push_back({s.to.x, s.to.y});
    SceneAnimation animation;
    const std::string steps = std::to_string(plan.steps.size());
    for (const PathFrame& f : path_frames(a.extended, plan.steps, 4, 24, p.options.rotation))
      animation.frames.push_back({f.state.placement, f.state.fingers, false,
                                  "step " + std::to_string(f.step + 1) + " of " + steps + " (" +
                                      std::string(to_string(plan.steps[f.step].kind)) + ")",
                                  f.who, ""});
    if (animation.frames.empty()) animation.frames.push_back({start, values(n), false, "start", {0, 1, 2, 3}, ""});
    pictures.emplace_back(vm["animate"].as<std::string>(),
                          svg_scene(*p.problem, *p.environment,
                                    {{start, values(n), false, "start", {0, 1, 2, 3}, "start"},
                                     {goal, values(n + 1), false, "goal", {0, 1, 2, 3}, "goal"}},
                                    title, overlay, animation));
  }
  if (vm.count("svg")) {
    SceneOverlay overlay;
    for (const auto& node : p.map.nodes) overlay.nodes.push_back({node.placement.x, node.placement.y});
    for (const auto& e : p.map.edges)
      overlay.edges.push_back({Vec2{p.map.nodes[e.a].placement.x, p.map.nodes[e.a].placement.y},
                               Vec2{p.map.nodes[e.b].placement.x, p.map.nodes[e.b].placement.y}});
    std::vector<SceneBody> bodies;
    bodies.push_back({start, values(n), false, "start", {0, 1, 2, 3}, "start"});
    if (plan.found) {
      overlay.path.push_back({start.x, start.y});
      for (const auto& s : plan.steps) {
        overlay.path.push_back({s.to.x, s.to.y});
        if (s.kind != PathStep::Kind::move)
          bodies.push_back({s.to, values(s.grasp_to), false, "after a regrasp", {0, 1, 2, 3}, ""});
      }
    }
    bodies.push_back({goal, values(n + 1), false, "goal", {0, 1, 2, 3}, "goal"});
    pictures.emplace_back(vm["svg"].as<std::string>(), svg_scene(*p.problem, *p.environment, bodies, title, overlay));
  }
  write_files_atomically(pictures);
}

}  // namespace

int plan_command(int argc, char** argv) {
  po::options_description options("plan options");
  add_problem_options(options);
  add_backend_options(options);
  add_graph_options(options);
  add_roadmap_options(options, "narrow_passage", 200);
  // clang-format off
  options.add_options()
    ("method", po::value<std::string>()->default_value("Sp"), "connection method: S, E, M or C, then p or s (e.g. Mp)")
    ("start", po::value<std::string>(), "start placement x,y,theta (theta in radians)")
    ("start-grasp", po::value<std::string>(), "start grasp: four finger parameters")
    ("goal", po::value<std::string>(), "goal placement x,y,theta (theta in radians)")
    ("goal-grasp", po::value<std::string>(), "goal grasp: four finger parameters")
    ("svg", po::value<std::string>(), "also draw the scene, the roadmap and the path into this SVG file")
    ("animate", po::value<std::string>(), "also write the path as an animated SVG (the body moving and regrasping) into this file")
    ("roadmap", po::value<std::string>(), "answer on this saved roadmap (`roadmap --out`) instead of building one: its polygon, radius, backend, workspace, method and grasp graph")
    ("queries", po::value<std::string>(), "several queries, one JSON line each {\"id\", \"start\", \"start_grasp\", \"goal\", \"goal_grasp\"} ('-': stdin): one JSON line out for each");
  // clang-format on
  add_max_line_option(options);
  auto vm = parse_subcommand(argc, argv, options,
                             "regrasp plan --start X,Y,T --start-grasp G --goal X,Y,T --goal-grasp G [options]",
                             "Builds a grasp graph and a roadmap (--nodes, --method), connects the start and the goal\n"
                             "to every roadmap node, and prints the shortest path by placement distance as steps:\n"
                             "moves (grasp kept), regrasps (placement kept; method and order), combined steps (C).");
  if (!vm) return kExitOk;
  check_plan_usage(*vm);
  const PlanSetting setting = plan_setting(*vm);
  if (vm->count("queries")) return answer_queries(*vm, setting);

  const Placement start = parse_placement((*vm)["start"].as<std::string>(), "--start");
  const Placement goal = parse_placement((*vm)["goal"].as<std::string>(), "--goal");
  const Grasp start_grasp = parse_grasp_list((*vm)["start-grasp"].as<std::string>(), "--start-grasp");
  const Grasp goal_grasp = parse_grasp_list((*vm)["goal-grasp"].as<std::string>(), "--goal-grasp");
  const PlanAnswer a = answer_plan(setting, start, start_grasp, goal, goal_grasp, "--start-grasp", "--goal-grasp");
  draw_plan(*vm, setting, a, start, goal);
  std::cout << a.report.dump() << '\n';
  if (!a.plan.found)
    std::cerr
        << "regrasp plan: no path (the start joins " << a.plan.start_connections << " of the "
        << setting.map.nodes.size() << " nodes, the goal " << a.plan.goal_connections
        << "); try more --nodes, another --method (Mp and Ms regrasp where a move is blocked), more --grasps, or a "
           "finer --sd\n";
  return kExitOk;
}

}  // namespace regrasp::cli
