// `regrasp draw`: an SVG of the polygon, its offset boundary, a grasp and a regrasp's tracks.
#include <cstdio>
#include <iostream>

#include "cli_common.hpp"
#include "output_files.hpp"
#include "commands.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/model/input_error.hpp"
#include "regrasp/io/svg_drawing.hpp"
#include "roadmap_cli.hpp"

namespace regrasp::cli {

int draw_command(int argc, char** argv) {
  po::options_description options("draw options");
  add_problem_options(options);
  options.add_options()
    ("grasp", po::value<std::string>(), "a grasp to draw: four comma-separated parameters")
    ("to", po::value<std::string>(), "also draw the regrasp from --grasp to this grasp as finger tracks")
    ("method", po::value<std::string>()->default_value("parallel"), "regrasp method, for --mapping thesis")
    ("mapping", po::value<std::string>()->default_value("given"), "finger mapping: given or thesis")
    ("interpolation", po::value<std::string>()->default_value("shortest"), "finger travel: shortest or direct")
    ("environment", po::value<std::string>(), "draw the body in this workspace instead: open, cluttered, narrow_passage or a file")
    ("placement", po::value<std::string>(), "with --environment: the placement x,y,theta, theta in radians (default: the middle, theta 0)")
    ("out", po::value<std::string>()->default_value("-"), "SVG file to write ('-': stdout)");
  auto vm = parse_subcommand(argc, argv, options, "regrasp draw [options]",
                             "Draws the polygon, its offset boundary with the origin (s = 0) marked, a grasp\n"
                             "(finger discs and inward normals) and, with --to, the fingers' tracks and targets.");
  if (!vm) return kExitOk;
  std::string name;
  const Problem problem = problem_from_options(*vm, &name);
  DrawingRequest request;
  request.title = name + ", r = " + radius_label(*vm);
  if (vm->count("grasp")) request.grasp = parse_grasp_list((*vm)["grasp"].as<std::string>(), "--grasp");
  if (vm->count("to")) {
    if (!request.grasp) throw UsageError("--to needs --grasp (the regrasp's start)");
    const Grasp to = parse_grasp_list((*vm)["to"].as<std::string>(), "--to");
    try {
      const Interpolation interpolation = parse_interpolation((*vm)["interpolation"].as<std::string>(), "--interpolation");
      const Method method = parse_method((*vm)["method"].as<std::string>(), "--method");
      const MappingRule rule = parse_mapping_rule((*vm)["mapping"].as<std::string>(), "--mapping");
      const Permutation pi = choose_mapping(*request.grasp, to, interpolation, method, rule);
      request.motion = RegraspMotion::make(*request.grasp, to, pi, interpolation);
      request.title += ", " + std::string(to_string(method)) + " regrasp (" + std::string(to_string(interpolation)) + ")";
    } catch (const InputError& e) {
      throw UsageError(e.what());
    }
  }
  const std::string out = (*vm)["out"].as<std::string>();
  if (out != "-") check_output_file(out, "--out");
  std::string svg;
  if (vm->count("environment")) {
    if (request.motion) throw UsageError("--to cannot be drawn in a scene yet; give --grasp alone");
    const Environment environment = resolve_environment((*vm)["environment"].as<std::string>());
    const auto b = environment.bounds_double();
    Placement at{(b[0] + b[2]) / 2, (b[1] + b[3]) / 2, 0};
    if (vm->count("placement")) at = parse_placement((*vm)["placement"].as<std::string>(), "--placement");
    std::vector<SceneBody> bodies;
    std::string title = (*vm)["environment"].as<std::string>();
    if (request.grasp) {
      const std::array<double, 4> fingers = parameter_values(*request.grasp);
      const CollisionAnswer c = exact::ExactChecker(problem).check_body(environment, at, fingers);
      std::string answer = c.clearance == Clearance::free       ? "collision-free"
                           : c.clearance == Clearance::collides ? "collides with " +
                                                                 (c.obstacle < 0 ? std::string("the boundary")
                                                                                 : "obstacle " + std::to_string(c.obstacle)) +
                                                                 (c.part < 0 ? "" : " (finger " + std::to_string(c.part) + ")")
                                                           : "undecided (degenerate)";
      bodies.push_back({at, fingers, c.clearance != Clearance::free, request.title});
      char where[96];
      std::snprintf(where, sizeof where, " at (%g, %g, %g)", at.x, at.y, at.theta);
      title += ": " + request.title + where + ", exact: " + answer;
    }
    svg = svg_scene(problem, environment, bodies, title);
  } else {
    svg = svg_drawing(problem, request);
  }
  if (out == "-")
    std::cout << svg;
  else
    write_file_atomically(out, svg);
  return kExitOk;
}

}  // namespace regrasp::cli
