// The Python module's C++ side (`regrasp._regrasp`; the package is examples/python/regrasp/):
// the oracle and the grasp graph over JSON texts, so that a query and its answer are the very
// objects `regrasp check` reads and writes (docs/python.md). The module's own exceptions derive
// from regrasp.Error: InputError (also a ValueError) with the message `check` writes, and
// InternalError (also a RuntimeError) for what the program reports with exit status 3.
#include <pybind11/pybind11.h>

#include <cmath>
#include <list>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>

#include "python_values.hpp"
#include "regrasp/exact/allocation_failures.hpp"
#include "regrasp/io/graph_report.hpp"
#include "regrasp/io/json_input.hpp"
#include "regrasp/io/oracle.hpp"
#include "regrasp/io/program_version.hpp"
#include "regrasp/experiments/backend_by_name.hpp"
#include "regrasp/model/input_error.hpp"
#include "regrasp/model/interruption.hpp"
#include "regrasp/model/memory_reserve.hpp"
#include "regrasp/model/random.hpp"
#include "regrasp/plan/grasp_graph.hpp"
#include "regrasp/plan/random_grasps.hpp"

namespace py = pybind11;
using nlohmann::json;

namespace regrasp {
namespace {

// The oracles of the (backend, overlap, sd) asked for, each keeping the checkers of the problems
// it has met (a script asking many questions of one polygon reuses them), least recently used
// first dropped while their problems' bytes together exceed the limit (set_cache_bytes; 1 GiB,
// as `check --cache-bytes`). Python calls hold the GIL: one oracle is never used by two threads.
class Oracles {
 public:
  Oracle& get(const std::string& backend, double overlap, double sd) {
    // Checked before the lookup: a NaN key would compare equal to every other.
    if (!(overlap >= 0 && overlap < 1)) throw InputError("overlap: must be in [0, 1), got " + std::to_string(overlap));
    if (!(sd > 0 && std::isfinite(sd))) throw InputError("sd: the sample distance must be a positive finite number");
    const auto key = std::make_tuple(backend, backend == "sampled" ? overlap : 0.0, sd);
    for (auto it = kept_.begin(); it != kept_.end(); ++it)
      if (it->key == key) {
        kept_.splice(kept_.begin(), kept_, it);
        return *kept_.front().oracle;
      }
    Kept k{key, make_backend(backend, overlap), nullptr};
    k.oracle = std::make_unique<Oracle>(*k.backend, sd, OracleLimits{limit_, OracleLimits{}.max_digits});
    kept_.push_front(std::move(k));
    return *kept_.front().oracle;
  }
  // After an answer: the oracles beyond the first dropped while all together hold too much.
  void trim() {
    std::size_t bytes = 0;
    for (const Kept& k : kept_) bytes += k.oracle->cached_bytes();
    while (bytes > limit_ && kept_.size() > 1) {
      bytes -= kept_.back().oracle->cached_bytes();
      kept_.pop_back();
    }
  }
  void set_limit(std::size_t bytes) {
    limit_ = bytes;
    kept_.clear();  // each oracle holds its limit from its making
  }
  std::size_t limit() const { return limit_; }
  std::size_t bytes() const {
    std::size_t bytes = 0;
    for (const Kept& k : kept_) bytes += k.oracle->cached_bytes();
    return bytes;
  }

 private:
  struct Kept {
    std::tuple<std::string, double, double> key;
    std::unique_ptr<Backend> backend;
    std::unique_ptr<Oracle> oracle;
  };
  std::list<Kept> kept_;  // most recently used first
  std::size_t limit_ = OracleLimits{}.cache_bytes;
};

Oracles& oracles() {
  static Oracles kept;
  return kept;
}

// Ctrl-C: Python's handler only notes SIGINT until the interpreter runs again; polled from the
// decisions' loops (interruption.hpp), this runs the handlers and unwinds with KeyboardInterrupt.
void python_poll() {
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

// f(), the memory reserve taken back when it runs out of memory: unwound (pybind11 raises
// MemoryError), the reserve for the next failure comes back.
template <class F>
auto restoring_reserve(F&& f) {
  try {
    return f();
  } catch (const std::bad_alloc&) {
    restore_memory_reserve();
    throw;
  }
}

// One query's answer by the oracle of (backend, overlap, sd), or its explanation.
json respond_json(const json& query, const std::string& backend, double overlap, double sd, bool explain) {
  Oracle& o = oracles().get(backend, overlap, sd);
  json answer = explain ? o.explain(query) : o.answer(query);
  oracles().trim();
  return answer;
}

// One query's answer by the oracle of (backend, overlap, sd), written as Python objects as it is
// made (no JSON value between).
py::object answer_objects(const json& query, const std::string& backend, double overlap, double sd) {
  Oracle& o = oracles().get(backend, overlap, sd);
  PythonSink answer;
  o.answer_into(query, answer);
  oracles().trim();
  return answer.take();
}

// A query given as JSON text, its answer as JSON text.
std::string respond(const std::string& query, const std::string& backend, double overlap, double sd, bool explain) {
  const InterruptScope interruptible(python_poll);
  return restoring_reserve(
      [&] { return respond_json(parse_json(query, "query"), backend, overlap, sd, explain).dump(); });
}

// A query given as Python objects, its answer as Python objects; None when the query is not
// plain (python_values.hpp), which the package then sends as JSON text.
py::object respond_objects(py::handle query, const std::string& backend, double overlap, double sd, bool explain) {
  const InterruptScope interruptible(python_poll);
  return restoring_reserve([&] {
    std::optional<json> q = plain_json_of(query);
    if (!q) return py::object(py::none());
    if (explain) return python_of(respond_json(*q, backend, overlap, sd, true));
    return answer_objects(*q, backend, overlap, sd);
  });
}

// The answers of queries[start:] up to the first that is not plain (which the package answers
// through the text, then asks for the rest): a refused query is InputError("queries[k]: …").
py::list respond_many(const py::list& queries, std::size_t start, const std::string& backend, double overlap,
                      double sd) {
  const InterruptScope interruptible(python_poll);
  return restoring_reserve([&] {
    py::list answers;
    for (std::size_t k = start; k < queries.size(); ++k) {
      std::optional<json> q = plain_json_of(queries[k]);
      if (!q) break;
      try {
        answers.append(answer_objects(*q, backend, overlap, sd));
      } catch (const InputError& e) {
        throw InputError("queries[" + std::to_string(k) + "]: " + e.what());
      }
    }
    return answers;
  });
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
  const InterruptScope interruptible(python_poll);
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

// A C++ exception that is neither a refused query nor out of memory is a bug: InternalError,
// with the message the program writes for exit status 3. pybind11's own exceptions (a Python
// error raised inside, Ctrl-C's KeyboardInterrupt among them) and std::bad_alloc (MemoryError)
// pass on to pybind11's translators. (A translator is a plain function: the class is a global.)
PyObject* internal_error = nullptr;

void translate_internal_error(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const py::builtin_exception&) {
    throw;
  } catch (const py::error_already_set&) {
    throw;
  } catch (const std::exception& e) {
    PyErr_SetString(internal_error, (std::string("internal error: ") + e.what()).c_str());
  }
}

}  // namespace
}  // namespace regrasp

PYBIND11_MODULE(_regrasp, m) {
  m.doc() = "regrasp's oracle and grasp graphs (C++), over JSON texts; use the regrasp package";
  // Translators are tried last registered first: InputError's before the catch-all for the rest.
  static const py::handle error = PyErr_NewException("regrasp.Error", PyExc_Exception, nullptr);
  regrasp::internal_error =
      PyErr_NewException("regrasp.InternalError", py::make_tuple(error, py::handle(PyExc_RuntimeError)).ptr(), nullptr);
  m.add_object("Error", error);
  m.add_object("InternalError", regrasp::internal_error);
  py::register_exception_translator(&regrasp::translate_internal_error);
  py::register_exception<regrasp::InputError>(m, "InputError", py::make_tuple(error, py::handle(PyExc_ValueError)));
  m.attr("__version__") = std::string(regrasp::program_version());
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
      "answer_object",
      [](py::handle q, const std::string& backend, double overlap, double sd) {
        return regrasp::respond_objects(q, backend, overlap, sd, false);
      },
      py::arg("query"), py::arg("backend") = "exact", py::arg("overlap") = 0.95, py::arg("sd") = 0.1);
  m.def(
      "explain_object",
      [](py::handle q, const std::string& backend, double overlap) {
        return regrasp::respond_objects(q, backend, overlap, 0.1, true);
      },
      py::arg("query"), py::arg("backend") = "exact", py::arg("overlap") = 0.95);
  m.def("answer_many", &regrasp::respond_many, py::arg("queries"), py::arg("start"), py::arg("backend") = "exact",
        py::arg("overlap") = 0.95, py::arg("sd") = 0.1);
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
  m.def(
      "set_cache_bytes",
      [](std::int64_t bytes) {
        if (bytes < 0) throw regrasp::InputError("cache_bytes: must be at least 0, got " + std::to_string(bytes));
        regrasp::oracles().set_limit(static_cast<std::size_t>(bytes));
      },
      py::arg("bytes"));
  m.def("cache_bytes", [] { return std::make_pair(regrasp::oracles().bytes(), regrasp::oracles().limit()); });
}
