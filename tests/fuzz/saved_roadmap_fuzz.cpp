// Fuzz target: a saved roadmap, read as `plan --roadmap FILE` reads it, with what plan builds
// from it: the problem, the backend, the workspace, and every edge's steps on the grasp graph.
// Bad input is an InputError; anything else is a defect.
#include <string_view>

#include "fuzz_target.hpp"
#include "regrasp/experiments/backend_by_name.hpp"
#include "regrasp/io/json_format.hpp"
#include "regrasp/io/json_input.hpp"
#include "regrasp/io/oracle.hpp"
#include "regrasp/io/roadmap_report.hpp"
#include "regrasp/model/input_error.hpp"
#include "regrasp/plan/roadmap_query.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace regrasp;
  try {
    const SavedRoadmap saved = saved_roadmap_from_json(
        parse_json(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz"), "fuzz");
    const Problem problem = problem_from_json(saved.polygon, saved.radius);
    const auto checker = make_backend(saved.backend, saved.overlap)->checker(problem);
    (void)environment_from_query(saved.environment, "environment");
    for (const RoadmapEdge& e : saved.roadmap.edges)
      for (const PathStep& s : edge_steps(e, saved.roadmap.nodes[static_cast<std::size_t>(e.a)],
                                          saved.roadmap.nodes[static_cast<std::size_t>(e.b)], saved.options))
        (void)body_state(saved.graph, s, 0.5, saved.options.rotation);
  } catch (const InputError&) {}
  return 0;
}
