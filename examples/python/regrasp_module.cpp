// The Python module's C++ side (`regrasp._regrasp`; the package is examples/python/regrasp/):
// the oracle and the grasp graph over JSON texts, so that a query and its answer are the very
// objects `regrasp check` reads and writes (docs/python.md). InputError becomes
// regrasp.InputError (a ValueError) with the same message.
#include <pybind11/pybind11.h>

#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>

#include "regrasp/exact/allocation_failures.hpp"
#include "regrasp/io/graph_report.hpp"
#include "regrasp/io/json_input.hpp"
#include "regrasp/io/oracle.hpp"
#include "regrasp/io/program_version.hpp"
#include "regrasp/experiments/backend_by_name.hpp"
#include "regrasp/model/input_error.hpp"
#include "regrasp/model/random.hpp"
#include "regrasp/plan/grasp_graph.hpp"
#include "regrasp/plan/random_grasps.hpp"

namespace py = pybind11;
using nlohmann::json;

namespace regrasp {
namespace {

// One oracle per (backend, overlap, sd), kept for the process: an oracle keeps the checkers of
// the problems it has met, which a script asking many questions of one polygon reuses. Python
// calls hold the GIL, so one oracle is never used by two threads at once.
Oracle& oracle(const std::string& backend, double overlap, double sd) {
  struct Kept {
    std::unique_ptr<Backend> backend;
    std::unique_ptr<Oracle> oracle;
  };
  static std::map<std::tuple<std::string, double, double>, Kept> kept;
  const auto key = std::make_tuple(backend, backend == "sampled" ? overlap : 0.0, sd);
  auto it = kept.find(key);
  if (it == kept.end()) {
    Kept k{make_backend(backend, overlap), nullptr};
    k.oracle = std::make_unique<Oracle>(*k.backend, sd);
    it = kept.emplace(key, std::move(k)).first;
  }
  return *it->second.oracle;
}

// A query given as JSON text, its answer as JSON text.
std::string respond(const std::string& query, const std::string& backend, double overlap, double sd, bool explain) {
  const json q = parse_json(query, "query");
  Oracle& o = oracle(backend, overlap, sd);
  return (explain ? o.explain(q) : o.answer(q)).dump();
}

std::string grasp_graph(const std::string& polygon, const std::string& radius, int grasps, std::uint64_t seed,
                        const std::string& backend, double overlap, int threads, const std::string& mapping,
                        const std::string& interpolation) {
  const Problem problem = problem_from_json(parse_json(polygon, "polygon"), parse_json(radius, "radius"));
  const auto checker = make_backend(backend, overlap)->checker(problem);
  if (grasps < 2) throw InputError("grasps: a graph needs at least 2 grasps");
  RandomGraphSpec spec;
  spec.grasps = grasps;
  spec.seed = seed;
  spec.options.threads = threads;
  spec.options.mapping = parse_mapping_rule(mapping, "mapping");
  spec.options.interpolation = parse_interpolation(interpolation, "interpolation");
  GraspGraph graph;
  {
    py::gil_scoped_release unlocked;  // the pairs may be decided on several threads
    graph = build_random_grasp_graph(*checker, spec);
  }
  json out{{"backend", checker->name()},
           {"radius", problem.radius},
           {"seed", seed},
           {"mapping", mapping},
           {"interpolation", interpolation}};
  if (backend == "sampled") out["overlap"] = overlap;
  out.update(graph_full_json(graph));
  return out.dump();
}

std::string sample_grasps(const std::string& polygon, const std::string& radius, int count, std::uint64_t seed,
                          const std::string& backend, double overlap) {
  const Problem problem = problem_from_json(parse_json(polygon, "polygon"), parse_json(radius, "radius"));
  const auto checker = make_backend(backend, overlap)->checker(problem);
  if (count < 0) throw InputError("count: must be at least 0");
  Rng rng(seed);
  const GeneratedGrasps g = generate_valid_grasps(*checker, count, rng, 1000000);
  json out = json::array();
  for (const Grasp& grasp : g.grasps) {
    json one = json::array();
    for (const FingerPosition& f : grasp) one.push_back(f.parameter().value);
    out.push_back(std::move(one));
  }
  return out.dump();
}

}  // namespace
}  // namespace regrasp

PYBIND11_MODULE(_regrasp, m) {
  m.doc() = "regrasp's oracle and grasp graphs (C++), over JSON texts; use the regrasp package";
  py::register_exception<regrasp::InputError>(m, "InputError", PyExc_ValueError);
  // GMP, MPFR and Arb out of memory as std::bad_alloc, which pybind11 raises as MemoryError,
  // rather than abort() taking the interpreter with it.
  regrasp::exact::route_allocation_failures();
  m.def(
      "answer",
      [](const std::string& q, const std::string& backend, double overlap, double sd) {
        return regrasp::respond(q, backend, overlap, sd, false);
      },
      py::arg("query"), py::arg("backend") = "exact", py::arg("overlap") = 0.95, py::arg("sd") = 0.1);
  m.def(
      "explain",
      [](const std::string& q, const std::string& backend, double overlap) {
        return regrasp::respond(q, backend, overlap, 0.1, true);
      },
      py::arg("query"), py::arg("backend") = "exact", py::arg("overlap") = 0.95);
  m.def("grasp_graph", &regrasp::grasp_graph, py::arg("polygon"), py::arg("radius"), py::arg("grasps"), py::arg("seed"),
        py::arg("backend"), py::arg("overlap"), py::arg("threads"), py::arg("mapping"), py::arg("interpolation"));
  m.def("sample_grasps", &regrasp::sample_grasps, py::arg("polygon"), py::arg("radius"), py::arg("count"),
        py::arg("seed"), py::arg("backend"), py::arg("overlap"));
  m.def("version", [] { return regrasp::program_text(); });
}
