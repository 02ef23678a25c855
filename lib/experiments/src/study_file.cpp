#include "regrasp/experiments/study_file.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "regrasp/io/json_format.hpp"
#include "regrasp/io/json_input.hpp"
#include "regrasp/io/text_table.hpp"
#include "regrasp/model/input_error.hpp"
#include "raw_fields.hpp"

namespace regrasp::experiments {
namespace {

using nlohmann::json;
using namespace raw;

constexpr std::size_t kMethods = 3;  // parallel, sequential, combined (GraphKind)

// ---- unit lines ----

json counts_json(const RejectionCounts& c) { return {c.attempts, c.form_closure, c.distance, c.both, c.undecided}; }

RejectionCounts counts_from(const json& j, const std::string& what) {
  array_of(j, 5, what);
  const RejectionCounts c{count(j[0], what + "[0] (attempts)"), count(j[1], what + "[1] (form closure)"),
                          count(j[2], what + "[2] (distance)"), count(j[3], what + "[3] (both)"),
                          count(j[4], what + "[4] (undecided)")};
  at_most(c.form_closure + c.distance + c.both + c.undecided, what + " rejections", c.attempts, "the attempts");
  return c;
}

// A tally as a flat array, in the order of DecisionTally's fields; doubles keep every bit
// (nlohmann::json writes the shortest text that reads back to the same double).
json tally_json(const DecisionTally& t) {
  return {t.pairs,
          t.sampled_valid,
          t.exact_valid,
          t.false_accepts,
          t.false_rejects,
          t.degenerate,
          t.order_false_accepts,
          t.order_false_rejects,
          t.order_degenerate,
          t.missed,
          t.missed_steps_sum,
          t.missed_steps_max,
          t.missed_radii_sum,
          t.missed_radii_max,
          t.sampled_graph.edges,
          t.sampled_graph.components,
          t.sampled_graph.largest,
          t.exact_graph.edges,
          t.exact_graph.components,
          t.exact_graph.largest,
          t.sampled_ns,
          t.exact_ns,
          t.missed_epsilon_count,
          t.missed_epsilon_sum,
          t.missed_epsilon_max};
}

// A file from before the grasp quality has tallies of the first 22 fields.
constexpr std::size_t kTalliesBeforeEpsilon = 22;
constexpr const char* kTallyFields[25] = {"pairs",
                                          "sampled_valid",
                                          "exact_valid",
                                          "false_accepts",
                                          "false_rejects",
                                          "degenerate",
                                          "order_false_accepts",
                                          "order_false_rejects",
                                          "order_degenerate",
                                          "missed",
                                          "missed_steps_sum",
                                          "missed_steps_max",
                                          "missed_radii_sum",
                                          "missed_radii_max",
                                          "sampled_graph.edges",
                                          "sampled_graph.components",
                                          "sampled_graph.largest",
                                          "exact_graph.edges",
                                          "exact_graph.components",
                                          "exact_graph.largest",
                                          "sampled_ns",
                                          "exact_ns",
                                          "missed_epsilon_count",
                                          "missed_epsilon_sum",
                                          "missed_epsilon_max"};

DecisionTally tally_from(const json& j, const std::string& what, int grasps) {
  array_of(j, j.is_array() && j.size() == kTalliesBeforeEpsilon ? kTalliesBeforeEpsilon : std::size(kTallyFields),
           what);
  std::size_t k = 0;
  auto name = [&](std::size_t i) { return what + " " + kTallyFields[i]; };
  auto i = [&] {
    const std::size_t at = k++;
    return count(j[at], name(at));
  };
  auto d = [&] {
    const std::size_t at = k++;
    return measure(j[at], name(at));
  };
  DecisionTally t;
  t.pairs = i(), t.sampled_valid = i(), t.exact_valid = i(), t.false_accepts = i(), t.false_rejects = i();
  t.degenerate = i(), t.order_false_accepts = i(), t.order_false_rejects = i(), t.order_degenerate = i();
  t.missed = i(), t.missed_steps_sum = d(), t.missed_steps_max = d(), t.missed_radii_sum = d();
  t.missed_radii_max = d();
  t.sampled_graph = {i(), i(), i()};
  t.exact_graph = {i(), i(), i()};
  t.sampled_ns = i(), t.exact_ns = i();
  if (j.size() > kTalliesBeforeEpsilon) {
    t.missed_epsilon_count = i(), t.missed_epsilon_sum = d(), t.missed_epsilon_max = d();
    at_most(t.missed_epsilon_count, name(22), t.missed, "the missed intervals");
    if (t.missed_epsilon_max > t.missed_epsilon_sum)
      throw InputError(what + ": the largest missed interval's grasp quality exceeds the sum of them");
  }
  // The invariants of the counts (docs/sampling-study.md): pairs of `grasps` grasps, each
  // decided once by each backend, the sequential method's orders 24 to a pair.
  const std::int64_t g = grasps, pairs = g * (g - 1) / 2;
  at_most(t.pairs, name(0), pairs, "the pairs of " + std::to_string(g) + " grasps");
  at_most(t.sampled_valid, name(1), t.pairs, "the pairs");
  at_most(t.exact_valid + t.degenerate, what + " exact_valid + degenerate", t.pairs, "the pairs");
  at_most(t.false_accepts, name(3), t.pairs - t.exact_valid - t.degenerate,
          "the pairs the exact backend finds invalid");
  at_most(t.false_accepts, name(3), t.sampled_valid, "the pairs the sampled backend accepts");
  at_most(t.false_rejects, name(4), t.exact_valid, "the pairs the exact backend finds valid");
  for (const auto& [value, field] :
       {std::pair{t.order_false_accepts, 6}, std::pair{t.order_false_rejects, 7}, std::pair{t.order_degenerate, 8}})
    at_most(value, name(static_cast<std::size_t>(field)), 24 * t.pairs, "24 orders of every pair");
  at_most(t.missed, name(9), std::max(t.false_accepts, t.order_false_accepts), "the false accepts");
  if (t.missed_steps_max > t.missed_steps_sum || t.missed_radii_max > t.missed_radii_sum)
    throw InputError(what + ": a largest missed interval exceeds the sum of them");
  for (const GraphFigures* f : {&t.sampled_graph, &t.exact_graph}) {
    const std::string which = what + (f == &t.sampled_graph ? " sampled_graph" : " exact_graph");
    at_most(f->edges, which + ".edges", pairs, "the pairs");
    at_most(f->components, which + ".components", g, "the grasps");
    at_most(f->largest, which + ".largest", g, "the grasps");
  }
  return t;
}

}  // namespace

void check_spec(const SamplingStudySpec& spec) {
  if (spec.polygons.empty()) throw InputError("polygons: no polygon to study");
  std::vector<std::string> names;
  for (const auto& p : spec.polygons) {
    if (p.name.empty()) throw InputError("polygons: a polygon without a name");
    names.push_back(p.name);
  }
  distinct(names, "polygons (names)");
  if (spec.radius_factors.empty()) throw InputError("radius_factors: give at least one");
  for (const int k : spec.radius_factors)
    if (k < 2 || k > 100000)
      throw InputError("radius_factors: " + std::to_string(k) + " is not a whole number in [2, 100000]");
  distinct(spec.radius_factors, "radius_factors");
  if (spec.overlaps.empty()) throw InputError("overlaps: give at least one");
  for (std::size_t k = 0; k < spec.overlaps.size(); ++k) {
    const double o = spec.overlaps[k];
    if (!(o >= 0 && o < 1)) throw InputError("overlaps: " + significant(o, 17) + " is not an overlap in [0, 1)");
    if (k > 0 && !(o > spec.overlaps[k - 1])) throw InputError("overlaps: list them in increasing order, each once");
  }
  if (spec.interpolations.empty()) throw InputError("interpolations: give at least one");
  distinct(spec.interpolations, "interpolations");
  if (spec.runs < 1 || spec.runs > 100000) throw InputError("runs: must be between 1 and 100000");
  if (spec.grasps < 2 || spec.grasps > 5000) throw InputError("grasps: must be between 2 and 5000");
  if (spec.max_attempts < 1) throw InputError("max_attempts: must be at least 1");
  const double units =
      static_cast<double>(spec.polygons.size()) * static_cast<double>(spec.radius_factors.size()) * spec.runs;
  if (units > 1e6) throw InputError("runs: polygons × radius factors × runs must be at most 10^6 units");
}

json spec_json(const SamplingStudySpec& spec) {
  json polygons = json::array();
  for (const auto& p : spec.polygons) {
    json vertices = json::array();
    for (const auto& v : p.polygon.exact_vertices()) vertices.push_back({to_string(v.x), to_string(v.y)});
    polygons.push_back({{"name", p.name}, {"vertices", vertices}});
  }
  json interpolations = json::array();
  for (auto i : spec.interpolations) interpolations.push_back(std::string(to_string(i)));
  return {{"format", "regrasp-study-sampling/1"},
          {"polygons", polygons},
          {"radius_factors", spec.radius_factors},
          {"overlaps", spec.overlaps},
          {"interpolations", interpolations},
          {"runs", spec.runs},
          {"grasps", spec.grasps},
          {"seed", spec.seed},
          {"max_attempts", spec.max_attempts},
          {"mapping", std::string(to_string(spec.mapping))},
          {"timing", spec.timing},
          {"program", {{"name", "regrasp"}, {"version", spec.program_version}, {"commit", spec.program_commit}}}};
}

SamplingStudySpec spec_from_json(const json& j) {
  if (!j.is_object() || !j.contains("format") || j["format"] != "regrasp-study-sampling/1")
    throw InputError("not a sampling-study file (its first line has no \"format\": \"regrasp-study-sampling/1\")");
  check_keys(j,
             {"format", "polygons", "radius_factors", "overlaps", "interpolations", "runs", "grasps", "seed",
              "max_attempts", "mapping", "timing", "shard", "units", "program"},
             "header");
  SamplingStudySpec s;
  s.polygons.clear();
  const json& polygons = field(j, "polygons", "");
  if (!polygons.is_array()) throw InputError("polygons: expected an array");
  for (std::size_t k = 0; k < polygons.size(); ++k) {
    const std::string here = "polygons[" + std::to_string(k) + "]";
    check_keys(polygons[k], {"name", "vertices"}, here);
    s.polygons.push_back({text(field(polygons[k], "name", here), named(here, "name")),
                          Polygon(vertices_from_json(field(polygons[k], "vertices", here), named(here, "vertices")))});
  }
  s.radius_factors.clear();
  const json& radii = field(j, "radius_factors", "");
  if (!radii.is_array()) throw InputError("radius_factors: expected an array");
  for (std::size_t k = 0; k < radii.size(); ++k)
    s.radius_factors.push_back(small_count(radii[k], "radius_factors[" + std::to_string(k) + "]"));
  s.overlaps.clear();
  const json& overlaps = field(j, "overlaps", "");
  if (!overlaps.is_array()) throw InputError("overlaps: expected an array");
  for (std::size_t k = 0; k < overlaps.size(); ++k)
    s.overlaps.push_back(measure(overlaps[k], "overlaps[" + std::to_string(k) + "]"));
  s.interpolations.clear();
  const json& interpolations = field(j, "interpolations", "");
  if (!interpolations.is_array()) throw InputError("interpolations: expected an array");
  for (std::size_t k = 0; k < interpolations.size(); ++k) {
    const std::string here = "interpolations[" + std::to_string(k) + "]";
    s.interpolations.push_back(parse_interpolation(text(interpolations[k], here), here));
  }
  s.runs = small_count(field(j, "runs", ""), "runs");
  s.grasps = small_count(field(j, "grasps", ""), "grasps");
  const json& seed = field(j, "seed", "");
  if (!seed.is_number_unsigned() && !(seed.is_number_integer() && seed.get<std::int64_t>() >= 0))
    throw InputError("seed: expected a whole number ≥ 0");
  s.seed = seed.get<std::uint64_t>();
  s.max_attempts = count(field(j, "max_attempts", ""), "max_attempts");
  s.mapping = parse_mapping_rule(text(field(j, "mapping", ""), "mapping"), "mapping");
  const json& timing = field(j, "timing", "");
  if (!timing.is_boolean()) throw InputError("timing: expected true or false");
  s.timing = timing.get<bool>();
  // Files written before the program was recorded have no "program": it is then unknown.
  s.program_version = s.program_commit = "unknown";
  if (j.contains("program")) {
    const json& program = j["program"];
    check_keys(program, {"name", "version", "commit"}, "program");
    s.program_version = text(field(program, "version", "program"), "program.version");
    s.program_commit = text(field(program, "commit", "program"), "program.commit");
  }
  check_spec(s);
  return s;
}

json unit_json(const UnitResult& r) {
  json tallies = json::array();
  for (const auto& by_method : r.tallies) {
    json m = json::array();
    for (const auto& by_overlap : by_method) {
      json o = json::array();
      for (const auto& t : by_overlap) o.push_back(tally_json(t));
      m.push_back(o);
    }
    tallies.push_back(m);
  }
  return {{"unit", r.unit},
          {"exact_draws", counts_json(r.exact_draws)},
          {"sampled_draws", counts_json(r.sampled_draws)},
          {"sampled_valid_draws", r.sampled_valid_draws},
          {"grasp_disagreements", r.grasp_disagreements},
          {"grasp_epsilon", {r.grasp_epsilon_count, r.grasp_epsilon_sum}},
          {"wall_ns", r.wall_ns},
          {"threads", r.threads},
          {"tallies", tallies}};
}

UnitResult unit_from_json(const json& j, const SamplingStudySpec& spec) {
  if (!j.is_object()) throw InputError("expected a unit object");
  check_keys(j,
             {"unit", "exact_draws", "sampled_draws", "sampled_valid_draws", "grasp_disagreements", "grasp_epsilon",
              "wall_ns", "threads", "tallies"},
             "unit line");
  UnitResult r;
  r.unit = count(field(j, "unit", ""), "unit");
  r.exact_draws = counts_from(field(j, "exact_draws", ""), "exact_draws");
  r.sampled_draws = counts_from(field(j, "sampled_draws", ""), "sampled_draws");
  if (r.sampled_draws.attempts != r.exact_draws.attempts)
    throw InputError("sampled_draws: the two backends classify the same draws, but their attempts differ");
  r.sampled_valid_draws = count(field(j, "sampled_valid_draws", ""), "sampled_valid_draws");
  at_most(r.sampled_valid_draws, "sampled_valid_draws", r.exact_draws.attempts, "the attempts");
  r.grasp_disagreements = count(field(j, "grasp_disagreements", ""), "grasp_disagreements");
  at_most(r.grasp_disagreements, "grasp_disagreements", r.exact_draws.attempts, "the attempts");
  if (j.contains("grasp_epsilon")) {  // absent from a file from before the grasp quality
    const json& e = array_of(j["grasp_epsilon"], 2, "grasp_epsilon");
    r.grasp_epsilon_count = count(e[0], "grasp_epsilon[0] (grasps)");
    r.grasp_epsilon_sum = measure(e[1], "grasp_epsilon[1] (sum)");
    at_most(r.grasp_epsilon_count, "grasp_epsilon[0]", spec.grasps, "the grasps");
  }
  r.wall_ns = count(field(j, "wall_ns", ""), "wall_ns");
  r.threads = small_count(field(j, "threads", ""), "threads");
  const json& tallies = array_of(field(j, "tallies", ""), spec.interpolations.size(), "tallies");
  for (std::size_t i = 0; i < tallies.size(); ++i) {
    const std::string here = "tallies[" + std::to_string(i) + "]";
    array_of(tallies[i], kMethods, here);
    auto& by_method = r.tallies.emplace_back();
    for (std::size_t m = 0; m < kMethods; ++m) {
      const std::string method = here + "[" + std::to_string(m) + "]";
      array_of(tallies[i][m], spec.overlaps.size(), method);
      for (std::size_t o = 0; o < spec.overlaps.size(); ++o)
        by_method[m].push_back(tally_from(tallies[i][m][o], method + "[" + std::to_string(o) + "]", spec.grasps));
    }
  }
  return r;
}

std::string raw_study_text(const SamplingStudySpec& spec, const Shard& shard, const std::vector<UnitResult>& units) {
  nlohmann::json header = spec_json(spec);
  header["shard"] = std::to_string(shard.index) + "/" + std::to_string(shard.count);
  header["units"] = study_units(spec).size();
  std::string out = header.dump() + '\n';
  for (const auto& u : units) out += unit_json(u).dump() + '\n';
  return out;
}

RawStudy parse_raw_study(const std::string& content, const std::string& file) {
  RawStudy raw;
  read_raw_lines(
      content, file, "sampling-study",
      [&](const json& j) {
        raw.spec = spec_from_json(j);
        read_raw_header(
            raw, j,
            static_cast<std::int64_t>(raw.spec.polygons.size() * raw.spec.radius_factors.size()) * raw.spec.runs);
      },
      [&](const json& j) { raw.units.push_back(unit_from_json(j, raw.spec)); });
  return raw;
}

StudyData merge_shards(std::vector<RawStudy> shards) {
  if (shards.empty()) throw InputError("merge: no study files given");
  const auto& spec = shards.front().spec;
  const std::size_t total = spec.polygons.size() * spec.radius_factors.size() * static_cast<std::size_t>(spec.runs);
  StudyData data{spec, {}};
  data.units = merge_shard_units(shards, total);
  return data;
}

}  // namespace regrasp::experiments
