// `regrasp draw`: an SVG of the polygon, its offset boundary, a grasp and a regrasp's tracks.
#include <cmath>
#include <cstdio>
#include <iostream>

#include "cli_common.hpp"
#include "output_files.hpp"
#include "commands.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/model/feasibility.hpp"
#include "regrasp/model/input_error.hpp"
#include "regrasp/io/svg_drawing.hpp"
#include "roadmap_cli.hpp"

namespace regrasp::cli {

namespace {

// Why form closure fails, for the caption: the failing cofactor, or with more than four wrenches
// (a finger at a notch) the separating pair (docs/model.md, "Answer fields").
std::string closure_failure(int cofactor, const ContactWrenches& w) {
  if (w.many() && w.separating_pair[0] >= 0)
    return "wrenches " + std::to_string(w.separating_pair[0]) + " and " + std::to_string(w.separating_pair[1]) +
           " separate";
  return "cofactor " + std::to_string(cofactor);
}

// x to six significant digits, rounded down (or up): a bound shown stays a bound.
std::string rounded(double x, bool up) {
  if (x == 0) return "0";
  const double scale = std::pow(10.0, 5 - std::floor(std::log10(x)));
  const double digits = up ? std::ceil(x * scale * (1 + 1e-15)) : std::floor(x * scale * (1 - 1e-15));
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", digits / scale);
  return text;
}

std::string epsilon_text(const EpsilonBounds& e) {
  if (e.upper == 0) return "0 (no form closure)";
  return rounded(e.value(), false) + " (certified within [" + rounded(e.lower, false) + ", " + rounded(e.upper, true) +
         "])";
}

// A regrasp's least ε (docs/model.md §15) in `order` (a sequential one's: the order its answer
// shows, shown_order): the line under the verdict, and its weakest state drawn unless form
// closure is lost.
void add_motion_quality(const exact::ExactChecker& checker, const RegraspMotion& m, Method method,
                        const std::optional<Order>& order, const RegraspAnswer& a, DrawingRequest& request) {
  const std::vector<Stage> stages = regrasp_stages(m, method, order);
  const MotionQuality q = *checker.motion_quality(stages, a.witness ? &*a.witness : nullptr);
  if (q.form_closure_lost) {
    request.quality = "least grasp quality ε = 0: form closure is lost";
    return;
  }
  char at[96];
  std::snprintf(at, sizeof at, " at stage %d, t = %.6g (orange)", q.stage, q.t);
  request.quality = "least grasp quality ε = " + epsilon_text(q.least) + at;
  request.weakest = stages[static_cast<std::size_t>(q.stage)].at(q.t_exact);
}

// What the exact backend says of the grasp or the regrasp: in the picture and on a line of its own.
void add_exact_verdict(const po::variables_map& vm, const Problem& problem, DrawingRequest& request) {
  const exact::ExactChecker checker(problem);
  if (request.motion) {
    const Method method = parse_method(vm["method"].as<std::string>(), "--method");
    const RegraspMotion& m = *request.motion;
    std::optional<Order> order;
    const RegraspAnswer a = method == Method::parallel ? checker.check_parallel(m) : [&] {
      const SequentialAnswer all = checker.check_all_orders(m);
      order = shown_order(all);
      return RegraspAnswer{all.verdict, all.witness, all.certificate, all.degeneracy};
    }();
    request.verdict = "exact: " + std::string(to_string(a.verdict));
    add_motion_quality(checker, m, method, order, a, request);
    if (a.witness) {
      const Witness& w = *a.witness;
      const std::vector<Stage> stages = regrasp_stages(m, method, w.order);
      DrawingRequest::Witness mark;
      mark.state = stages[static_cast<std::size_t>(w.stage)].at(w.t_exact);
      char what[160];
      if (w.reason == FailureReason::form_closure)
        std::snprintf(what, sizeof what, "form closure fails (%s)%s", closure_failure(w.cofactor, w.wrenches).c_str(),
                      w.sign_change ? ", by a sign change before" : "");
      else
        std::snprintf(what, sizeof what, "fingers %d and %d closer than 2r", w.fingers[0], w.fingers[1]);
      mark.fingers = w.reason == FailureReason::finger_overlap ? w.fingers : std::array<int, 2>{-1, -1};
      if (w.reason == FailureReason::form_closure && !w.wrenches.many()) mark.cofactor = w.cofactor;
      char at[96];
      std::snprintf(at, sizeof at, " at stage %d, t = %.6g (red)", w.stage, w.t);
      mark.label = what + std::string(at);
      request.verdict += ": " + mark.label;
      request.witness = std::move(mark);
    }
  } else {
    const GraspAnswer g = checker.check_grasp(*request.grasp);
    request.verdict = "exact: " + std::string(to_string(g.verdict));
    const EpsilonBounds e = checker.grasp_quality(*request.grasp)->epsilon;
    request.quality = "grasp quality ε = " + epsilon_text(e);
    if (g.failing_cofactor >= 0 || g.wrenches.separating_pair[0] >= 0) {
      request.verdict += ": not form closure (" + closure_failure(g.failing_cofactor, g.wrenches) + ")";
      if (!g.wrenches.many()) request.failing_cofactor = g.failing_cofactor;
    } else if (g.overlapping_pair >= 0) {
      const auto& pair = kFingerPairs[static_cast<std::size_t>(g.overlapping_pair)];
      request.verdict += ": fingers " + std::to_string(pair[0]) + " and " + std::to_string(pair[1]) + " closer than 2r";
      request.failing_pair = {pair[0], pair[1]};
    }
  }
}

// The body in a workspace at a placement (the middle, θ = 0, by default), with the exact
// backend's collision answer in the title.
std::string scene_drawing(const po::variables_map& vm, const Problem& problem, const DrawingRequest& request) {
  if (request.motion) throw UsageError("--to cannot be drawn in a scene yet; give --grasp alone");
  const Environment environment = resolve_environment(vm["environment"].as<std::string>());
  const auto b = environment.bounds_double();
  Placement at{(b[0] + b[2]) / 2, (b[1] + b[3]) / 2, 0};
  if (vm.count("placement")) {
    at = parse_placement(vm["placement"].as<std::string>(), "--placement");
    // The picture is of the workspace: a point far outside it has no place on it (and would be
    // drawn at coordinates past the range of a double).
    if (!(at.x >= b[0] && at.x <= b[2] && at.y >= b[1] && at.y <= b[3]))
      throw UsageError("--placement: the point (" + vm["placement"].as<std::string>() +
                       ") lies outside the workspace's bounds");
  }
  std::vector<SceneBody> bodies;
  std::string title = vm["environment"].as<std::string>();
  if (request.grasp) {
    const std::array<double, 4> fingers = parameter_values(*request.grasp);
    // A placement, no motion: the validator's sample distance plays no part.
    const CollisionAnswer c = exact::ExactChecker(problem).motion_validator(0.1)->check_body(environment, at, fingers);
    std::string answer =
        c.clearance == Clearance::free ? "collision-free"
        : c.clearance == Clearance::collides
            ? "collides with " +
                  (c.obstacle < 0 ? std::string("the boundary") : "obstacle " + std::to_string(c.obstacle)) +
                  (c.part < 0 ? "" : " (finger " + std::to_string(c.part) + ")")
            : "undecided (degenerate)";
    bodies.push_back({at, fingers, c.clearance != Clearance::free, request.title, {0, 1, 2, 3}, ""});
    char where[96];
    std::snprintf(where, sizeof where, " at (%g, %g, %g)", at.x, at.y, at.theta);
    title += ": " + request.title + where + ", exact: " + answer;
  }
  return svg_scene(problem, environment, bodies, title);
}

}  // namespace

int draw_command(int argc, char** argv) {
  po::options_description options("draw options");
  add_problem_options(options);
  // clang-format off
  options.add_options()
    ("grasp", po::value<std::string>(), "a grasp to draw: four comma-separated parameters")
    ("to", po::value<std::string>(), "also draw the regrasp from --grasp to this grasp as finger tracks")
    ("method", po::value<std::string>()->default_value("parallel"), "regrasp method, for --mapping thesis")
    ("mapping", po::value<std::string>()->default_value("given"), "finger mapping: given or thesis")
    ("interpolation", po::value<std::string>()->default_value("shortest"), "finger travel: shortest or direct")
    ("environment", po::value<std::string>(), "draw the body in this workspace instead: open, cluttered, narrow_passage, slot or a file")
    ("placement", po::value<std::string>(), "with --environment: the placement x,y,theta, theta in radians (default: the middle, theta 0)")
    ("out", po::value<std::string>()->default_value("-"), "SVG file to write ('-': stdout)");
  // clang-format on
  auto vm = parse_subcommand(argc, argv, options, "regrasp draw [options]",
                             "Draws the polygon, its offset boundary with the origin (s = 0) marked, a grasp\n"
                             "(finger discs and inward normals) and, with --to, the fingers' tracks and targets,\n"
                             "with the exact backend's verdict and certified grasp quality (a regrasp's least, its\n"
                             "fingers drawn dashed orange; docs/model.md section 15).");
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
      const Interpolation interpolation =
          parse_interpolation((*vm)["interpolation"].as<std::string>(), "--interpolation");
      const Method method = parse_method((*vm)["method"].as<std::string>(), "--method");
      const MappingRule rule = parse_mapping_rule((*vm)["mapping"].as<std::string>(), "--mapping");
      const Permutation pi = choose_mapping(*request.grasp, to, interpolation, method, rule);
      request.motion = RegraspMotion::make(*request.grasp, to, pi, interpolation);
      request.title +=
          ", " + std::string(to_string(method)) + " regrasp (" + std::string(to_string(interpolation)) + ")";
    } catch (const InputError& e) {
      throw UsageError(e.what());
    }
  }
  if (vm->count("placement") && !vm->count("environment"))
    throw UsageError("--placement: places the body in a workspace; give --environment too");
  const std::string out = (*vm)["out"].as<std::string>();
  if (out != "-") check_output_file(out, "--out");
  if (!vm->count("environment") && request.grasp) add_exact_verdict(*vm, problem, request);
  const std::string svg =
      vm->count("environment") ? scene_drawing(*vm, problem, request) : svg_drawing(problem, request);
  if (out == "-")
    std::cout << svg;
  else
    write_file_atomically(out, svg);
  // The verdict on a line of its own: on stdout beside a file, on stderr beside the SVG.
  if (!request.verdict.empty())
    (out == "-" ? std::cerr : std::cout) << request.title << ": " << request.verdict
                                         << (request.quality.empty() ? "" : "; " + request.quality) << '\n';
  return kExitOk;
}

}  // namespace regrasp::cli
