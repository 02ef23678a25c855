// `regrasp graph`: build one grasp graph and report its statistics (docs/model.md §9, thesis §3.4).
#include <cstdio>
#include <iostream>
#include <sstream>

#include "cli_common.hpp"
#include "regrasp/io/program_version.hpp"
#include "output_files.hpp"
#include "commands.hpp"
#include "graph_options.hpp"
#include "regrasp/io/graph_report.hpp"
#include "regrasp/plan/grasp_graph.hpp"

namespace regrasp::cli {

int graph_command(int argc, char** argv) {
  po::options_description options("graph options");
  add_problem_options(options);
  add_backend_options(options);
  add_graph_options(options);
  // clang-format off
  options.add_options()
    ("json", "print a JSON object instead of a table")
    ("full", "with --json: also the grasps (parameters, exact) and every edge with its mappings and valid orders")
    ("edges", po::value<std::string>(), "write the edge list (CSV: i,j,parallel,sequential,orders) to this file");
  // clang-format on
  auto vm = parse_subcommand(argc, argv, options, "regrasp graph [options]",
                             "Generates --grasps valid random grasps (seeded) and decides every pair with\n"
                             "both methods, using the thesis's finger mapping by default. Output is\n"
                             "identical for every --threads.");
  if (!vm) return kExitOk;
  if (vm->count("full") && !vm->count("json")) throw UsageError("--full: only with --json");
  std::string polygon_name;
  const Problem problem = problem_from_options(*vm, &polygon_name);
  const auto checker = backend_from_options(*vm)->checker(problem);
  const RandomGraphSpec settings = graph_spec_from_options(*vm);
  if (vm->count("edges")) check_output_file((*vm)["edges"].as<std::string>(), "--edges");
  Progress progress("graph: pairs");
  const GraspGraph graph =
      build_random_grasp_graph(*checker, settings, [&](std::int64_t d, std::int64_t t) { progress.update(d, t); });
  if (vm->count("edges")) write_file_atomically((*vm)["edges"].as<std::string>(), edge_list_csv(graph));
  nlohmann::json report{{"polygon", polygon_name},
                        {"radius", problem.radius},
                        {"radius_spec", radius_label(*vm)},
                        {"backend", checker->name()},
                        {"seed", settings.seed},
                        {"program", program_json()},
                        {"interpolation", to_string(settings.options.interpolation)},
                        {"mapping", to_string(settings.options.mapping)}};
  if (checker->name() == "sampled") report["overlap"] = (*vm)["overlap"].as<double>();
  report.update(vm->count("full") ? graph_full_json(graph) : graph_json(graph));
  if (vm->count("json"))
    std::cout << report.dump(2) << '\n';
  else
    std::cout << graph_table(graph, polygon_name + ", r = " + radius_label(*vm) + ", " + checker->name() + " backend");
  return kExitOk;
}

}  // namespace regrasp::cli
