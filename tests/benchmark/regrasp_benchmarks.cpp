// Speed of the decisions (docs/speed.md): Google Benchmark, every backend in this one binary,
// on the same seeded random inputs. Run: build/release/tests/benchmark/regrasp_benchmarks
#include <benchmark/benchmark.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <string>

#include "certified_locus.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/io/builtin_data.hpp"
#include "regrasp/model/form_closure.hpp"
#include "regrasp/plan/grasp_graph.hpp"
#include "regrasp/io/json_format.hpp"
#include "regrasp/io/oracle.hpp"
#include "regrasp/plan/roadmap.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace regrasp {
namespace {

// P1 with r = d/75, the thesis's setting for the largest graphs.
const Problem& p1_d75() {
  static const Problem p = [] {
    std::ifstream in(std::string(REGRASP_DATA_DIR) + "/polygons/P1.json");
    return Problem(Polygon(polygon_from_json(nlohmann::json::parse(in), "P1")), FingerRadius::relative(Rational(75)));
  }();
  return p;
}

const std::vector<Grasp>& random_grasps_p1() {
  static const std::vector<Grasp> g = [] {
    Rng rng(2024);
    std::vector<Grasp> out;
    for (int k = 0; k < 4096; ++k) out.push_back(random_grasp(rng));
    return out;
  }();
  return g;
}

const std::vector<Grasp>& valid_grasps_p1() {
  static const std::vector<Grasp> g = [] {
    Rng rng(2025);
    return generate_valid_grasps(sampled::SampledChecker(p1_d75(), 0.95), 64, rng, 1000000).grasps;
  }();
  return g;
}

// The static test on random grasps: finger states, wrenches, cofactors, signs.
void BM_FormClosureDouble(benchmark::State& state) {
  const Problem& p = p1_d75();
  std::vector<std::array<Wrench, 4>> wrenches;
  for (const Grasp& g : random_grasps_p1()) {
    std::array<Wrench, 4> w;
    for (int i = 0; i < 4; ++i) w[i] = wrench(p.boundary.state(g[i].parameter().value));
    wrenches.push_back(w);
  }
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(form_closure_failure(signs_of(cofactors(wrenches[k]))));
    k = (k + 1) % wrenches.size();
  }
}
BENCHMARK(BM_FormClosureDouble);

// The same test from the parameters: finger states (sin/cos on arcs), wrenches, cofactors, signs.
void BM_FormClosureDoubleFromParameters(benchmark::State& state) {
  const Problem& p = p1_d75();
  std::size_t k = 0;
  for (auto _ : state) {
    const Grasp& g = random_grasps_p1()[k];
    std::array<Wrench, 4> w;
    for (int i = 0; i < 4; ++i) w[i] = wrench(p.boundary.state(g[i].parameter().value));
    benchmark::DoNotOptimize(form_closure_failure(signs_of(cofactors(w))));
    k = (k + 1) % random_grasps_p1().size();
  }
}
BENCHMARK(BM_FormClosureDoubleFromParameters);

// Both backends, one code path per benchmark: the checker is the only difference. It is bound to
// its problem before the timed loop (the exact one builds its certified boundaries then).
std::unique_ptr<Checker> backend(std::int64_t which, const Problem& problem) {
  if (which == 0) return std::make_unique<sampled::SampledChecker>(problem, 0.95);
  return std::make_unique<exact::ExactChecker>(problem);
}
void name_backend(benchmark::State& state) { state.SetLabel(state.range(0) == 0 ? "sampled o=0.95" : "exact"); }

void BM_Grasp(benchmark::State& state) {
  const auto bound = backend(state.range(0), p1_d75());
  const Checker& checker = *bound;
  name_backend(state);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(checker.check_grasp(random_grasps_p1()[k]));
    k = (k + 1) % random_grasps_p1().size();
  }
}
BENCHMARK(BM_Grasp)->Arg(0)->Arg(1);

// A polygon of n vertices on two parabolas (y = i² below, 2m² − i² above; exact integers).
std::vector<RationalPoint> many_sided(std::int64_t n) {
  const long m = static_cast<long>(n / 4);
  std::vector<RationalPoint> v;
  for (long i = -m; i <= m; ++i) v.push_back({Rational(i), Rational(i * i)});
  for (long i = m - 1; i > -m; --i) v.push_back({Rational(i), Rational(2 * m * m - i * i)});
  return v;
}

// Validating a polygon (exact convexity and diameter), and binding each backend's checker to
// its problem at d/25 (the exact one builds its certified boundaries): linear in n (the exact
// checker's parallel-edge classes n log n), where both were quadratic.
void BM_ValidatePolygon(benchmark::State& state) {
  const auto v = many_sided(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(Polygon(v));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_ValidatePolygon)->RangeMultiplier(10)->Range(1000, 100000)->Unit(benchmark::kMillisecond)->Complexity();

void BM_BindChecker(benchmark::State& state) {
  const Problem problem(Polygon(many_sided(state.range(1))), FingerRadius::relative(Rational(25)));
  name_backend(state);
  for (auto _ : state) benchmark::DoNotOptimize(backend(state.range(0), problem));
}
BENCHMARK(BM_BindChecker)->ArgsProduct({{0, 1}, {1000, 10000, 100000}})->Unit(benchmark::kMillisecond);

// A star of n vertices, alternately on circles of radius 1000 and 800 (exact from their doubles):
// n/2 reflex vertices, and at d/75 a notch between every two spikes.
std::vector<RationalPoint> spiked_star(std::int64_t n) {
  std::vector<RationalPoint> v;
  for (std::int64_t k = 0; k < n; ++k) {
    const double angle = 2 * M_PI * static_cast<double>(k) / static_cast<double>(n), radius = k % 2 ? 800 : 1000;
    v.push_back({exact_rational(std::round(radius * std::cos(angle) * 1024) / 1024),
                 exact_rational(std::round(radius * std::sin(angle) * 1024) / 1024)});
  }
  return v;
}

// The finger locus Γ of a simple polygon (issue 32: under 2 s at 10^4 vertices): Arg 0 the double
// construction alone, Arg 1 with its exact certificate (exact/src/certified_locus.hpp).
void BM_FingerLocus(benchmark::State& state) {
  const Polygon p(spiked_star(state.range(1)));
  const double r = p.diameter() / 75;
  const Rational r2 = p.squared_diameter() / Rational(75 * 75);
  state.SetLabel(state.range(0) ? "double + certificate" : "double");
  for (auto _ : state) {
    const FingerLocus locus = finger_locus(p.vertices(), r);
    if (state.range(0))
      if (const auto c = exact::certify_locus(p, r2, locus, 128); !c.locus) state.SkipWithError(c.failure.c_str());
    benchmark::DoNotOptimize(locus);
  }
}
BENCHMARK(BM_FingerLocus)->ArgsProduct({{0, 1}, {1000, 10000}})->Unit(benchmark::kMillisecond);

// Regrasp pairs between valid grasps with the thesis's mapping, as the grasp graph makes them.
std::vector<RegraspMotion> motions(Method method) {
  const auto& g = valid_grasps_p1();
  std::vector<RegraspMotion> out;
  for (std::size_t i = 0; i + 1 < g.size(); i += 2)
    out.push_back(RegraspMotion::make(g[i], g[i + 1], thesis_mapping(g[i], g[i + 1], Interpolation::shortest, method),
                                      Interpolation::shortest));
  return out;
}

void BM_Parallel(benchmark::State& state) {
  const auto bound = backend(state.range(0), p1_d75());
  const Checker& checker = *bound;
  name_backend(state);
  const auto m = motions(Method::parallel);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(checker.check_parallel(m[k]));
    k = (k + 1) % m.size();
  }
}
BENCHMARK(BM_Parallel)->Arg(0)->Arg(1);

// Short regrasps that stay valid (each valid grasp of P1 at d/75 to itself moved by 0.01 in
// every finger, kept where the exact backend certifies the parallel regrasp): the whole stage is
// certified, witnesses cannot end the search early. Arg 1: 0 the answer with its certificate
// (check_parallel, as `check` and the Python module ask), 1 the verdict alone (parallel_verdict,
// as a grasp graph asks); docs/speed.md.
const std::vector<RegraspMotion>& valid_motions() {
  static const std::vector<RegraspMotion> out = [] {
    const exact::ExactChecker exact(p1_d75());
    std::vector<RegraspMotion> m;
    for (const Grasp& g : valid_grasps_p1()) {
      const std::array<double, 4> s = parameter_values(g);
      Grasp to;
      for (int i = 0; i < 4; ++i) to[i] = FingerParameter::make(std::fmod(s[i] + 0.01, 1.0), "to");
      RegraspMotion motion = RegraspMotion::make(g, to, {0, 1, 2, 3}, Interpolation::shortest);
      if (exact.parallel_verdict(motion) == Verdict::valid) m.push_back(std::move(motion));
    }
    return m;
  }();
  return out;
}

void BM_ParallelValid(benchmark::State& state) {
  const auto bound = backend(state.range(0), p1_d75());
  const Checker& checker = *bound;
  name_backend(state);
  const auto& m = valid_motions();
  std::size_t k = 0;
  for (auto _ : state) {
    if (state.range(1) == 0)
      benchmark::DoNotOptimize(checker.check_parallel(m[k]));
    else
      benchmark::DoNotOptimize(checker.parallel_verdict(m[k]));
    k = (k + 1) % m.size();
  }
  state.counters["motions"] = static_cast<double>(m.size());
}
BENCHMARK(BM_ParallelValid)->ArgsProduct({{0, 1}, {0, 1}});

void BM_SequentialAllOrders(benchmark::State& state) {
  const auto bound = backend(state.range(0), p1_d75());
  const Checker& checker = *bound;
  name_backend(state);
  const auto m = motions(Method::sequential);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(checker.check_all_orders(m[k]));
    k = (k + 1) % m.size();
  }
}
BENCHMARK(BM_SequentialAllOrders)->Arg(0)->Arg(1);

void BM_ThesisMapping(benchmark::State& state) {
  const auto& g = valid_grasps_p1();
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(thesis_mapping(g[k], g[k + 1], Interpolation::shortest, Method::parallel));
    k = (k + 2) % (g.size() - 1);
  }
}
BENCHMARK(BM_ThesisMapping);

// A whole 50-grasp graph on one core: generation and all 1225 pairs, both methods.
void time_grasp_graph50(benchmark::State& state, const Checker& checker) {
  GraspGraphOptions options;
  options.threads = 1;
  std::int64_t edges = 0;
  for (auto _ : state) {
    Rng rng(7);
    const GraspGraph g = build_grasp_graph(checker, generate_valid_grasps(checker, 50, rng, 1000000), options);
    edges = g.combined.edges;
  }
  state.counters["combined_edges"] = static_cast<double>(edges);
}

void BM_GraspGraph50(benchmark::State& state) {
  name_backend(state);
  time_grasp_graph50(state, *backend(state.range(0), p1_d75()));
}
BENCHMARK(BM_GraspGraph50)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The same graph on the non-convex built-ins at d/25 (docs/model.md §1; range(1): L, U, star,
// comb): fingers pass notches of Γ, and the exact backend certifies the spans around them.
void BM_GraspGraph50NonConvex(benchmark::State& state) {
  static const char* const kNames[] = {"L", "U", "star", "comb"};
  const char* name = kNames[state.range(1)];
  static std::map<std::string, Problem> problems;
  auto it = problems.find(name);
  if (it == problems.end())
    it = problems.emplace(name, Problem(*builtin_polygon(name), FingerRadius::relative(Rational(25)))).first;
  state.SetLabel(std::string(state.range(0) == 0 ? "sampled o=0.95 " : "exact ") + name);
  time_grasp_graph50(state, *backend(state.range(0), it->second));
}
BENCHMARK(BM_GraspGraph50NonConvex)->ArgsProduct({{0, 1}, {0, 1, 2, 3}})->Unit(benchmark::kMillisecond);

const Problem& p2_d75() {
  static const Problem p2 = [] {
    std::ifstream in(std::string(REGRASP_DATA_DIR) + "/polygons/P2.json");
    return Problem(Polygon(polygon_from_json(nlohmann::json::parse(in), "P2")), FingerRadius::relative(Rational(75)));
  }();
  return p2;
}

const Environment& cluttered() {
  static const Environment e = [] {
    std::ifstream in(std::string(REGRASP_DATA_DIR) + "/environments/cluttered.json");
    return environment_from_json(nlohmann::json::parse(in), "cluttered");
  }();
  return e;
}

// All eight connection methods on the same `nodes` nodes for P2 (d/75, sd = 0.1) in the
// cluttered workspace, over a 50-grasp graph, on all cores; the edges of all eight.
void roadmaps_all_methods(benchmark::State& state, int nodes, int regrasps, GraspChoice choice) {
  const auto bound = backend(state.range(0), p2_d75());
  const Checker& checker = *bound;
  name_backend(state);
  GraspGraphOptions go;
  go.threads = 0;
  Rng grng(1);
  const GraspGraph graph = build_grasp_graph(checker, generate_valid_grasps(checker, 50, grng, 1000000), go);
  std::int64_t edges = 0;
  for (auto _ : state) {
    edges = 0;
    for (Connection c : {Connection::start, Connection::end, Connection::midway, Connection::continuous})
      for (Method m : {Method::parallel, Method::sequential}) {
        RoadmapOptions o;
        o.nodes = nodes, o.connection = c, o.method = m, o.sd = 0.1, o.threads = 0;
        o.regrasps = regrasps, o.grasp_choice = choice;
        Rng rng(2);
        edges += static_cast<std::int64_t>(build_roadmap(checker, cluttered(), graph, o, rng).edges.size());
      }
  }
  state.counters["edges_all_methods"] = static_cast<double>(edges);
}

// The roadmap the exact backend aimed to build within a minute: 100 nodes, the thesis's rule.
void BM_Roadmap100AllMethods(benchmark::State& state) { roadmaps_all_methods(state, 100, 1, GraspChoice::random); }
BENCHMARK(BM_Roadmap100AllMethods)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kSecond);

// What the thesis's §5.2 options cost (50 nodes): range(1) = 0 the thesis's rule, 1 up to three
// regrasps per edge, 2 the grasp chosen at the first connection, 3 both.
void BM_Roadmap50Improvements(benchmark::State& state) {
  const int v = static_cast<int>(state.range(1));
  roadmaps_all_methods(state, 50, v % 2 ? 3 : 1, v >= 2 ? GraspChoice::first_connection : GraspChoice::random);
  state.SetLabel(std::string(state.range(0) ? "exact" : "sampled") + (v == 0   ? " thesis"
                                                                      : v == 1 ? " regrasps<=3"
                                                                      : v == 2 ? " first-connection"
                                                                               : " both"));
}
BENCHMARK(BM_Roadmap50Improvements)->ArgsProduct({{0, 1}, {0, 1, 2, 3}})->Iterations(1)->Unit(benchmark::kSecond);

// The exact backend's continuous motions against the sampled backend's sd = 0.1 samples
// (docs/model.md §10): a grasp graph of 50 grasps and the eight roadmaps of 50 nodes on one
// thread, in the cluttered workspace; range(1) = 0 for P2 at d/75, 1 for P1 at d/25, 2 for the
// L20 (not convex, P1's size) at d/25.
void BM_Roadmap50OneThread(benchmark::State& state) {
  const std::int64_t which = state.range(1);
  auto at_d25 = [](const char* name) {
    std::ifstream in(std::string(REGRASP_DATA_DIR) + "/polygons/" + name + ".json");
    return Problem(Polygon(polygon_from_json(nlohmann::json::parse(in), name)), FingerRadius::relative(Rational(25)));
  };
  static const Problem p1_d25 = at_d25("P1"), l20_d25 = at_d25("L20");
  const Problem& problem = which == 1 ? p1_d25 : which == 2 ? l20_d25 : p2_d75();
  std::int64_t edges = 0;
  for (auto _ : state) {
    const auto bound = backend(state.range(0), problem);
    const Checker& checker = *bound;
    GraspGraphOptions go;
    go.threads = 1;
    Rng grng(1);
    const GraspGraph graph = build_grasp_graph(checker, generate_valid_grasps(checker, 50, grng, 1000000), go);
    edges = 0;
    for (Connection c : {Connection::start, Connection::end, Connection::midway, Connection::continuous})
      for (Method m : {Method::parallel, Method::sequential}) {
        RoadmapOptions o;
        o.nodes = 50, o.connection = c, o.method = m, o.sd = 0.1, o.threads = 1;
        Rng rng(2);
        edges += static_cast<std::int64_t>(build_roadmap(checker, cluttered(), graph, o, rng).edges.size());
      }
  }
  state.counters["edges_all_methods"] = static_cast<double>(edges);
  state.SetLabel(std::string(state.range(0) ? "exact (continuous)" : "sampled sd=0.1") + (which == 1   ? " P1 d/25"
                                                                                          : which == 2 ? " L20 d/25"
                                                                                                       : " P2 d/75"));
}
BENCHMARK(BM_Roadmap50OneThread)->ArgsProduct({{0, 1}, {0, 1, 2}})->Iterations(1)->Unit(benchmark::kSecond);

// The backend of a benchmark's first argument: 0 sampled (o = 0.95), 1 exact.
std::unique_ptr<Backend> backend_named(std::int64_t which) {
  if (which == 0) return std::make_unique<sampled::SampledBackend>(0.95);
  return std::make_unique<exact::ExactBackend>();
}

// `check` on 1000 move queries among the first 10 obstacles of the cluttered workspace (P1, d/25,
// a random grasp, moves of up to 30 in x and y and up to π in θ from random placements), as the
// oracle answers the lines; items are queries.
void BM_MoveQueries1000(benchmark::State& state) {
  static const std::vector<std::string> lines = [] {
    std::ifstream in(std::string(REGRASP_DATA_DIR) + "/environments/cluttered.json");
    nlohmann::json env = nlohmann::json::parse(in);
    env.erase("name"), env.erase("description");
    env["obstacles"].erase(env["obstacles"].begin() + 10, env["obstacles"].end());
    Rng rng(3);
    const Grasp g = random_grasp(rng);
    std::vector<std::string> out;
    for (int k = 0; k < 1000; ++k) {
      const double x = 200 * rng.uniform01(), y = 120 * rng.uniform01(), th = 6.283185307179586 * rng.uniform01();
      const nlohmann::json q{
          {"query", "move"},
          {"polygon", "P1"},
          {"radius", {{"factor", 25}}},
          {"grasp", parameter_values(g)},
          {"environment", env},
          {"from", nlohmann::json::array({x, y, th})},
          {"to", nlohmann::json::array({x + 60 * rng.uniform01() - 30, y + 60 * rng.uniform01() - 30,
                                        th + 6.283185307179586 * rng.uniform01() - 3.141592653589793})}};
      out.push_back(q.dump());
    }
    return out;
  }();
  const std::unique_ptr<Backend> b = backend_named(state.range(0));
  name_backend(state);
  for (auto _ : state) {
    Oracle oracle(*b, 0.1);
    std::int64_t n = 0;
    for (const std::string& l : lines) benchmark::DoNotOptimize(oracle.answer_line(l, ++n));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * 1000);
}
BENCHMARK(BM_MoveQueries1000)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kMillisecond);

// One move line through a corridor of 3,000 boxes (1/2 × 1, 1.1 above and 1.2 below the path),
// run 1,490 long, answer written (docs/exact-backend.md): arg 1 = 0, the square [0,2]² (r = 1/20)
// turning by 1/20; arg 1 = 1, a regular octagon of circumradius 1 turning by 400, boxes 1.09 away
// on both sides (within its reach, 1.1).
void BM_CorridorMove3000(benchmark::State& state) {
  const bool octagon = state.range(1) == 1;
  nlohmann::json obstacles = nlohmann::json::array();
  const double above = octagon ? 1.09 : 1.1, below = octagon ? 1.09 : 1.2;
  for (int i = 0; i < 1500; ++i) {
    const double x = -750 + i;
    obstacles.push_back({{x, above}, {x + 0.5, above}, {x + 0.5, above + 1}, {x, above + 1}});
    obstacles.push_back({{x, -below - 1}, {x + 0.5, -below - 1}, {x + 0.5, -below}, {x, -below}});
  }
  nlohmann::json polygon = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  if (octagon) {
    polygon = nlohmann::json::array();
    for (int k = 0; k < 8; ++k) polygon.push_back({std::cos(k * 0.7853981633974483), std::sin(k * 0.7853981633974483)});
  }
  const nlohmann::json q{
      {"query", "move"},
      {"polygon", polygon},
      {"radius", "1/20"},
      {"grasp", octagon ? nlohmann::json{0.05, 0.3, 0.55, 0.8} : nlohmann::json{0.05, 0.15, 0.85, 0.95}},
      {"environment", {{"bounds", {{-760, -10}, {760, 10}}}, {"obstacles", obstacles}}},
      {"from", {-745, 0, 0}},
      {"to", {745, 0, octagon ? 400 : 0.05}}};
  const std::string line = q.dump();
  const std::unique_ptr<Backend> b = backend_named(state.range(0));
  state.SetLabel(std::string(state.range(0) == 0 ? "sampled sd=0.1" : "exact") +
                 (octagon ? " octagon turning 400" : " square"));
  for (auto _ : state) {
    Oracle oracle(*b, 0.1);
    benchmark::DoNotOptimize(oracle.answer_line(line, 1));
  }
}
BENCHMARK(BM_CorridorMove3000)->ArgsProduct({{0, 1}, {0, 1}})->Iterations(3)->Unit(benchmark::kMillisecond);

// `check` throughput (docs/speed.md), lines answered by the oracle in one process as the program
// answers them (parse, decide, serialise): the public conformance cases (every line of the three
// files, grasps, regrasps, moves and regrasps among obstacles), and 10^5 regrasp lines on P1-P4
// at d/25, parallel and sequential alternating, between random parameters (arg 1 = 0; most
// start from an invalid grasp) or between valid grasps (arg 1 = 1). Items are lines.
void answer_lines(benchmark::State& state, const std::vector<std::string>& lines) {
  const std::unique_ptr<Backend> b = backend_named(state.range(0));
  name_backend(state);
  for (auto _ : state) {
    Oracle oracle(*b, 0.1);
    std::int64_t n = 0;
    for (const std::string& l : lines)
      // A benchmark of errors would measure nothing: every line must be answered.
      if (oracle.answer_line(l, ++n).error) state.SkipWithError(("line " + std::to_string(n) + " was refused").c_str());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(lines.size()));
}

void BM_CheckConformanceCases(benchmark::State& state) {
  static const std::vector<std::string> lines = [] {
    std::vector<std::string> out;
    for (const char* file : {"cases.jsonl", "motions_cases.jsonl", "regrasps_among_obstacles_cases.jsonl"}) {
      std::ifstream in(std::string(REGRASP_TEST_DATA) + "/conformance/" + file);
      for (std::string line; std::getline(in, line);)
        if (!line.empty()) out.push_back(line);
    }
    return out;
  }();
  answer_lines(state, lines);
}
BENCHMARK(BM_CheckConformanceCases)->Arg(0)->Arg(1)->Iterations(3)->Unit(benchmark::kMillisecond);

// The 10^5 regrasp lines of BM_CheckRegraspLines100k, for each kind (0: between random
// parameters, 1: between valid grasps), and each line's polygon, method and ends.
struct RegraspLines {
  std::vector<std::string> text;
  struct Query {
    std::size_t polygon;
    Method method;
    Grasp from, to;
  };
  std::vector<Query> query;
};
const std::vector<std::string> kLinePolygons{"P1", "P2", "P3", "P4"};
const RegraspLines& regrasp_lines(std::int64_t kind) {
  static const std::array<RegraspLines, 2> lines = [] {
    std::array<RegraspLines, 2> out;
    for (int k = 0; k < 2; ++k) {
      Rng rng(static_cast<std::uint64_t>(11 + k));
      std::vector<std::vector<Grasp>> valid;
      for (const std::string& name : kLinePolygons) {
        const Problem p(*builtin_polygon(name), FingerRadius::relative(Rational(25)));
        valid.push_back(generate_valid_grasps(sampled::SampledChecker(p, 0.95), 64, rng, 1000000).grasps);
      }
      for (int n = 0; n < 100000; ++n) {
        const std::size_t polygon = static_cast<std::size_t>(n) % kLinePolygons.size();
        const auto pick = [&] {
          const auto& v = valid[polygon];
          return k == 0 ? random_grasp(rng)
                        : v[static_cast<std::size_t>(rng.uniform01() * static_cast<double>(v.size())) % v.size()];
        };
        const Grasp a = pick(), b = pick();
        const Method method = n % 2 == 0 ? Method::parallel : Method::sequential;
        const nlohmann::json q{{"id", std::to_string(n)},           {"query", "regrasp"},
                               {"polygon", kLinePolygons[polygon]}, {"radius", {{"factor", 25}}},
                               {"method", to_string(method)},       {"from", parameter_values(a)},
                               {"to", parameter_values(b)}};
        out[static_cast<std::size_t>(k)].text.push_back(q.dump());
        out[static_cast<std::size_t>(k)].query.push_back({polygon, method, a, b});
      }
    }
    return out;
  }();
  return lines[static_cast<std::size_t>(kind)];
}

void BM_CheckRegraspLines100k(benchmark::State& state) { answer_lines(state, regrasp_lines(state.range(1)).text); }
BENCHMARK(BM_CheckRegraspLines100k)->ArgsProduct({{0, 1}, {0, 1}})->Iterations(1)->Unit(benchmark::kMillisecond);

// The decisions alone of BM_CheckRegraspLines100k's lines, each polygon's checker bound once:
// what a line costs beyond this is reading the query, making its motion and writing the answer.
void BM_DecideRegraspLines100k(benchmark::State& state) {
  const RegraspLines& lines = regrasp_lines(state.range(1));
  std::vector<Problem> problems;
  for (const std::string& name : kLinePolygons)
    problems.emplace_back(*builtin_polygon(name), FingerRadius::relative(Rational(25)));
  std::vector<std::unique_ptr<Checker>> checkers;
  for (const Problem& p : problems) checkers.push_back(backend(state.range(0), p));
  std::vector<RegraspMotion> motions;
  for (const RegraspLines::Query& q : lines.query)
    motions.push_back(RegraspMotion::make(q.from, q.to, {0, 1, 2, 3}, Interpolation::shortest));
  name_backend(state);
  for (auto _ : state)
    for (std::size_t n = 0; n < motions.size(); ++n) {
      const Checker& checker = *checkers[lines.query[n].polygon];
      if (lines.query[n].method == Method::parallel)
        benchmark::DoNotOptimize(checker.check_parallel(motions[n]));
      else
        benchmark::DoNotOptimize(checker.check_all_orders(motions[n]));
    }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(motions.size()));
}
BENCHMARK(BM_DecideRegraspLines100k)->ArgsProduct({{0, 1}, {0, 1}})->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace regrasp
BENCHMARK_MAIN();
