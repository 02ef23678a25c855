// `regrasp roadmap`: build roadmaps with the connection methods of the thesis's chapter 4 on the
// same nodes and print the quantities of its Tables 4.1–4.5 (docs/model.md §10).
#include <cstdio>
#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "graph_options.hpp"
#include "output_files.hpp"
#include "regrasp/io/graph_report.hpp"
#include "regrasp/io/roadmap_report.hpp"
#include "regrasp/model/input_error.hpp"
#include "regrasp/plan/roadmap.hpp"
#include "roadmap_cli.hpp"

namespace regrasp::cli {
namespace {

std::vector<MethodChoice> parse_methods(const std::string& text) {
  std::vector<MethodChoice> out;
  const std::vector<std::string> all{"Sp", "Ep", "Mp", "Cp", "Ss", "Es", "Ms", "Cs"};
  for (const auto& name : text == "all" ? all : split_commas(text)) {
    out.push_back(parse_method_choice(name, "--methods"));
    for (std::size_t k = 0; k + 1 < out.size(); ++k)
      if (out[k].name == name) throw UsageError("--methods: " + name + " is given twice");
  }
  if (out.empty()) throw UsageError("--methods: give at least one");
  return out;
}

// One line of the table: the method left-aligned, the counts right-aligned in their columns.
std::string table_line(const std::string& method, const std::string& nodes, const std::string& edges,
                       const std::string& components, const std::string& largest, const std::string& collision,
                       const std::string& not_adjacent, const std::string& undecided) {
  char line[200];
  std::snprintf(line, sizeof line, "%-7s %7s %7s %11s %8s %10s %13s %10s\n", method.c_str(), nodes.c_str(),
                edges.c_str(), components.c_str(), largest.c_str(), collision.c_str(), not_adjacent.c_str(),
                undecided.c_str());
  return line;
}

}  // namespace

int roadmap_command(int argc, char** argv) {
  po::options_description options("roadmap options");
  add_problem_options(options);
  add_backend_options(options);
  add_graph_options(options);
  add_roadmap_options(options, "cluttered", 50);
  // clang-format off
  options.add_options()
    ("methods", po::value<std::string>()->default_value("all"), "connection methods: all, or a list such as Sp,Mp,Cs")
    ("json", "print a JSON object instead of a table")
    ("full", "with --json: also the grasp graph's grasps and edges, and each roadmap's nodes and edges")
    ("out", po::value<std::string>(), "save the roadmap (one --methods) with its grasp graph, for `plan --roadmap FILE`");
  // clang-format on
  auto vm = parse_subcommand(argc, argv, options, "regrasp roadmap [options]",
                             "Builds a grasp graph (--grasps, with the chosen backend), then for each connection\n"
                             "method a roadmap of --nodes nodes on the same nodes, and prints its edges, components,\n"
                             "and the connections refused because the grasps are not adjacent or by a collision.");
  if (!vm) return kExitOk;
  if (vm->count("full") && !vm->count("json")) throw UsageError("--full: only with --json");
  std::string polygon_name;
  const Problem problem = problem_from_options(*vm, &polygon_name);
  const auto checker = backend_from_options(*vm)->checker(problem);
  const RandomGraphSpec settings = graph_spec_from_options(*vm);
  const Environment environment = resolve_environment((*vm)["environment"].as<std::string>());
  RoadmapOptions base = roadmap_options_from(*vm, settings.options.threads);
  const auto methods = parse_methods((*vm)["methods"].as<std::string>());
  if (vm->count("out")) {
    if (methods.size() != 1) throw UsageError("--out: saves one roadmap; give one --methods");
    check_output_file((*vm)["out"].as<std::string>(), "--out");
  }

  Progress progress("roadmap");
  const GraspGraph graph = build_random_grasp_graph(
      *checker, settings, [&](std::int64_t d, std::int64_t t) { progress.update(d, t, "grasp graph"); });
  nlohmann::json results = nlohmann::json::array();
  std::string table =
      table_line("method", "nodes", "edges", "components", "largest", "collision", "not adjacent", "undecided");
  for (const auto& m : methods) {
    RoadmapOptions o = base;
    o.connection = m.connection, o.method = m.method;
    Rng rng = Rng::stream(settings.seed, 1);  // the same nodes for every method
    const Roadmap map = build_roadmap(*checker, environment, graph, o, rng,
                                      [&](std::int64_t d, std::int64_t t) { progress.update(d, t, m.name); });
    results.push_back(roadmap_summary_json(m.name, map));
    if (vm->count("full")) results.back().update(roadmap_full_json(map));
    if (vm->count("out"))
      write_file_atomically((*vm)["out"].as<std::string>(),
                            saved_roadmap_json(saved_roadmap(problem, *vm, polygon_name, checker->name(), environment,
                                                             o, m.name, graph, map))
                                    .dump() +
                                "\n");
    auto text = [](auto n) { return std::to_string(n); };
    table +=
        table_line(m.name, text(map.nodes.size()), text(map.edges.size()), text(map.components.components),
                   text(map.components.largest), text(map.collisions), text(map.not_adjacent), text(map.undecided));
  }
  if (vm->count("json")) {
    nlohmann::json report{{"polygon", polygon_name},
                          {"radius", problem.radius},
                          {"radius_spec", radius_label(*vm)},
                          {"backend", checker->name()},
                          {"environment", (*vm)["environment"].as<std::string>()},
                          {"seed", settings.seed},
                          {"sd", base.sd},
                          {"neighbourhood", (*vm)["neighbourhood"].as<std::string>()},
                          {"max_regrasps", base.regrasps},
                          {"grasp_choice", (*vm)["grasp-choice"].as<std::string>()},
                          {"grasp_graph", vm->count("full") ? graph_full_json(graph) : graph_json(graph)},
                          {"roadmaps", results}};
    std::cout << report.dump(2) << '\n';
  } else {
    std::cout << "Roadmaps: " << polygon_name << ", r = " << radius_label(*vm) << ", " << checker->name()
              << " backend, environment " << (*vm)["environment"].as<std::string>() << ", sd " << base.sd << ", "
              << graph.grasps.size() << " grasps (" << graph.parallel.edges << " M_p and " << graph.sequential.edges
              << " M_s edges)\n\n"
              << table;
  }
  return kExitOk;
}

}  // namespace regrasp::cli
