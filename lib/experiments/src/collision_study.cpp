#include "regrasp/experiments/collision_study.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <set>
#include <sstream>

#include "raw_fields.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/io/json_format.hpp"
#include "regrasp/io/report_html.hpp"
#include "regrasp/io/svg_plot.hpp"
#include "regrasp/io/text_table.hpp"
#include "regrasp/plan/parallel_for.hpp"
#include "regrasp/plan/random_grasps.hpp"
#include "regrasp/plan/roadmap_query.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace regrasp::experiments {
namespace {

using nlohmann::json;
using namespace raw;

constexpr std::array<MotionCategory, kMotionCategories> kCategories{MotionCategory::rotation,
                                                                    MotionCategory::translation, MotionCategory::both,
                                                                    MotionCategory::regrasp, MotionCategory::combined};

struct UnitPlace {
  std::size_t polygon, radius, environment;
  int run;
};

UnitPlace place_of(const CollisionStudySpec& spec, std::int64_t unit) {
  const auto runs = static_cast<std::int64_t>(spec.runs);
  const auto envs = static_cast<std::int64_t>(spec.environments.size());
  const auto radii = static_cast<std::int64_t>(spec.radius_factors.size());
  return {static_cast<std::size_t>(unit / runs / envs / radii), static_cast<std::size_t>(unit / runs / envs % radii),
          static_cast<std::size_t>(unit / runs % envs), static_cast<int>(unit % runs)};
}

std::string method_label(const std::pair<Connection, Method>& m) {
  return std::string(to_string(m.first)) + (m.second == Method::parallel ? "p" : "s");
}

// The exact motion validator, recording how the samples at every sd would have decided each
// motion it is asked (the motions of the exact roadmap's attempts). Safe to call from several
// threads.
class RecordingValidator final : public MotionValidator {
 public:
  RecordingValidator(const MotionValidator& exact, const std::vector<std::unique_ptr<MotionValidator>>& sampled,
                     std::vector<std::array<MotionTally, kMotionCategories>>& tallies)
      : MotionValidator(exact.problem(), exact.sd()), exact_(exact), sampled_(sampled), tallies_(tallies) {}
  CollisionAnswer check_body(const Environment& e, const Placement& p, const std::array<double, 4>& f) const override {
    return exact_.check_body(e, p, f);
  }
  bool continuous() const override { return true; }
  MotionClearance check_motion(const Environment& e, const BodyMotion& motion,
                               MotionCertificate* certificate) const override {
    const MotionClearance exact = exact_.check_motion(e, motion, certificate);
    std::vector<MotionTally> add(sampled_.size());
    for (std::size_t k = 0; k < sampled_.size(); ++k) {
      const Clearance s = sampled_[k]->check_motion(e, motion).clearance;
      add[k].motions = 1;
      add[k].degenerate = exact.clearance == Clearance::undecided;
      add[k].false_free = s == Clearance::free && exact.clearance == Clearance::collides;
      add[k].false_collision = s == Clearance::collides && exact.clearance == Clearance::free;
      add[k].colliding = exact.clearance == Clearance::collides;
    }
    const auto c = static_cast<std::size_t>(motion_category(motion));
    const std::lock_guard<std::mutex> lock(mutex_);
    for (std::size_t k = 0; k < sampled_.size(); ++k) {
      MotionTally& t = tallies_[k][c];
      t.motions += add[k].motions, t.degenerate += add[k].degenerate;
      t.false_free += add[k].false_free, t.false_collision += add[k].false_collision;
      t.colliding += add[k].colliding;
    }
    return exact;
  }

 private:
  const MotionValidator& exact_;
  const std::vector<std::unique_ptr<MotionValidator>>& sampled_;  // one per sd
  std::vector<std::array<MotionTally, kMotionCategories>>& tallies_;
  mutable std::mutex mutex_;
};

// ---- the raw file ----

json spec_json(const CollisionStudySpec& s) {
  json polygons = json::array(), environments = json::array(), methods = json::array();
  for (const auto& p : s.polygons)
    polygons.push_back({{"name", p.name}, {"vertices", vertices_to_json(p.polygon.exact_vertices())}});
  for (const auto& e : s.environments) environments.push_back({{"name", e.name}, {"environment", e.json}});
  for (const auto& m : s.methods) methods.push_back(method_label(m));
  return {{"study", "collision"},
          {"polygons", polygons},
          {"radius_factors", s.radius_factors},
          {"environments", environments},
          {"sds", s.sds},
          {"methods", methods},
          {"runs", s.runs},
          {"nodes", s.nodes},
          {"grasps", s.grasps},
          {"seed", s.seed},
          {"max_attempts", s.max_attempts},
          {"program", {{"name", "regrasp"}, {"version", s.program_version}, {"commit", s.program_commit}}}};
}

CollisionStudySpec spec_from(const json& j) {
  check_keys(j,
             {"study", "polygons", "radius_factors", "environments", "sds", "methods", "runs", "nodes", "grasps",
              "seed", "max_attempts", "program", "shard", "units"},
             "header");
  CollisionStudySpec s;
  if (text(field(j, "study", ""), "study") != "collision") throw InputError("study: not a collision study");
  for (const json& p : field(j, "polygons", "")) {
    check_keys(p, {"name", "vertices"}, "polygons");
    s.polygons.push_back({text(field(p, "name", "polygons"), "polygons.name"),
                          Polygon(vertices_from_json(field(p, "vertices", "polygons"), "polygons.vertices"))});
  }
  s.radius_factors.clear();
  for (const json& f : field(j, "radius_factors", "")) s.radius_factors.push_back(small_count(f, "radius_factors"));
  for (const json& e : field(j, "environments", "")) {
    check_keys(e, {"name", "environment"}, "environments");
    const json& env = field(e, "environment", "environments");
    (void)environment_from_json(env, "environments.environment");
    s.environments.push_back({text(field(e, "name", "environments"), "environments.name"), env});
  }
  s.sds.clear();
  for (const json& v : field(j, "sds", "")) s.sds.push_back(measure(v, "sds"));
  for (const json& m : field(j, "methods", "")) {
    const std::string label = text(m, "methods");
    if (label.size() != 2 || (label[1] != 'p' && label[1] != 's'))
      throw InputError("methods: \"" + label + "\" is not a method");
    s.methods.emplace_back(parse_connection(label.substr(0, 1), "methods"),
                           label[1] == 'p' ? Method::parallel : Method::sequential);
  }
  s.runs = small_count(field(j, "runs", ""), "runs");
  s.nodes = small_count(field(j, "nodes", ""), "nodes");
  s.grasps = small_count(field(j, "grasps", ""), "grasps");
  s.seed = static_cast<std::uint64_t>(count(field(j, "seed", ""), "seed"));
  s.max_attempts = count(field(j, "max_attempts", ""), "max_attempts");
  const json& program = field(j, "program", "");
  check_keys(program, {"name", "version", "commit"}, "program");
  s.program_version = text(field(program, "version", "program"), "program.version");
  s.program_commit = text(field(program, "commit", "program"), "program.commit");
  check_collision_spec(s);
  return s;
}

json unit_json(const CollisionUnit& u) {
  json motions = json::array(), edges = json::array();
  for (const auto& by_sd : u.motions) {
    json m = json::array();
    for (const auto& cats : by_sd) {
      json c = json::array();
      for (const MotionTally& t : cats)
        c.push_back({t.motions, t.false_free, t.false_collision, t.degenerate, t.colliding});
      m.push_back(c);
    }
    motions.push_back(m);
  }
  for (const auto& by_sd : u.edges) {
    json e = json::array();
    for (const EdgeTally& t : by_sd) e.push_back({t.edges, t.false_edges, t.undecided});
    edges.push_back(e);
  }
  json probes = json::array();
  for (const auto& cats : u.probes) {
    json c = json::array();
    for (const MotionTally& t : cats)
      c.push_back({t.motions, t.false_free, t.false_collision, t.degenerate, t.colliding});
    probes.push_back(c);
  }
  return {{"unit", u.unit}, {"motions", motions}, {"edges", edges}, {"exact_edges", u.exact_edges}, {"probes", probes}};
}

// One tally per motion category, each [motions, false_free, false_collision, degenerate,
// colliding] with its invariants.
std::array<MotionTally, kMotionCategories> categories_from(const json& c, const std::string& where) {
  std::array<MotionTally, kMotionCategories> cats;
  for (std::size_t q = 0; q < kMotionCategories; ++q) {
    const std::string cw = where + "[" + std::to_string(q) + "]";
    const json& t = array_of(c[q], 5, cw);
    MotionTally& out = cats[q];
    out = {count(t[0], cw + " (motions)"), count(t[1], cw + " (false_free)"), count(t[2], cw + " (false_collision)"),
           count(t[3], cw + " (degenerate)"), count(t[4], cw + " (colliding)")};
    at_most(out.false_free, cw + " (false_free)", out.colliding, "the colliding motions");
    at_most(out.colliding + out.false_collision + out.degenerate, cw + " colliding, false collisions and degenerate",
            out.motions, "the motions");
  }
  return cats;
}

CollisionUnit unit_from(const json& j, const CollisionStudySpec& spec) {
  check_keys(j, {"unit", "motions", "edges", "exact_edges", "probes"}, "unit line");
  CollisionUnit u;
  u.unit = count(field(j, "unit", ""), "unit");
  const std::size_t methods = spec.methods.size(), sds = spec.sds.size();
  const json& motions = array_of(field(j, "motions", ""), methods, "motions");
  const json& edges = array_of(field(j, "edges", ""), methods, "edges");
  const json& exact = array_of(field(j, "exact_edges", ""), methods, "exact_edges");
  for (std::size_t m = 0; m < methods; ++m) {
    const std::string mw = "[" + std::to_string(m) + "]";
    u.exact_edges.push_back(count(exact[m], "exact_edges" + mw));
    at_most(u.exact_edges.back(), "exact_edges" + mw, static_cast<std::int64_t>(spec.nodes) * spec.nodes, "nodes²");
    auto& by_sd = u.motions.emplace_back();
    auto& edge_sd = u.edges.emplace_back();
    for (std::size_t k = 0; k < sds; ++k) {
      const std::string w = mw + "[" + std::to_string(k) + "]";
      auto& cats = by_sd.emplace_back();
      const json& c = array_of(array_of(motions[m], sds, "motions" + mw)[k], kMotionCategories, "motions" + w);
      cats = categories_from(c, "motions" + w);
      const std::string ew = "edges" + w;
      const json& e = array_of(array_of(edges[m], sds, "edges" + mw)[k], 3, ew);
      const EdgeTally t{count(e[0], ew + " (edges)"), count(e[1], ew + " (false_edges)"),
                        count(e[2], ew + " (undecided)")};
      at_most(t.false_edges + t.undecided, ew + " false and undecided", t.edges, "the edges");
      at_most(t.edges, ew + " (edges)", static_cast<std::int64_t>(spec.nodes) * spec.nodes, "nodes²");
      edge_sd.push_back(t);
    }
  }
  const json& probes = array_of(field(j, "probes", ""), sds, "probes");
  for (std::size_t k = 0; k < sds; ++k)
    u.probes.push_back(categories_from(array_of(probes[k], kMotionCategories, "probes[" + std::to_string(k) + "]"),
                                       "probes[" + std::to_string(k) + "]"));
  return u;
}

// ---- the tables, the report and the plot ----

struct Totals {
  MotionTally motions;
  std::array<MotionTally, kMotionCategories> by_category{};
  EdgeTally edges;
  std::int64_t exact_edges = 0;
};

void add(MotionTally& a, const MotionTally& b) {
  a.motions += b.motions, a.false_free += b.false_free, a.false_collision += b.false_collision,
      a.degenerate += b.degenerate;
  a.colliding += b.colliding;
}

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string share(std::int64_t part, std::int64_t whole) {
  if (whole == 0) return "";
  std::ostringstream s;
  s.precision(3);
  s << 100.0 * static_cast<double>(part) / static_cast<double>(whole) << " %";
  return s.str();
}

}  // namespace

std::string_view to_string(MotionCategory c) {
  switch (c) {
    case MotionCategory::rotation:
      return "rotation";
    case MotionCategory::translation:
      return "translation";
    case MotionCategory::both:
      return "rotation and translation";
    case MotionCategory::regrasp:
      return "regrasp at a placement";
    case MotionCategory::combined:
      return "combined";
  }
  return "?";
}

MotionCategory motion_category(const BodyMotion& m) {
  if (m.kind == BodyMotion::Kind::regrasp) return MotionCategory::regrasp;
  if (m.kind == BodyMotion::Kind::combined) return MotionCategory::combined;
  const bool moves = m.from.x != m.to.x || m.from.y != m.to.y;
  const bool turns = placement_distance(m.from, m.to, m.rotation) > std::hypot(m.to.x - m.from.x, m.to.y - m.from.y);
  return moves && turns ? MotionCategory::both : turns ? MotionCategory::rotation : MotionCategory::translation;
}

std::vector<std::pair<Connection, Method>> all_connection_methods() {
  std::vector<std::pair<Connection, Method>> out;
  for (Method m : {Method::parallel, Method::sequential})
    for (Connection c : {Connection::start, Connection::end, Connection::midway, Connection::continuous})
      out.emplace_back(c, m);
  return out;
}

std::int64_t collision_unit_count(const CollisionStudySpec& spec) {
  return static_cast<std::int64_t>(spec.polygons.size() * spec.radius_factors.size() * spec.environments.size()) *
         spec.runs;
}

void check_collision_spec(const CollisionStudySpec& spec) {
  if (spec.polygons.empty()) throw InputError("polygons: at least one");
  std::vector<std::string> names, envs;
  for (const auto& p : spec.polygons) {
    if (p.name.empty()) throw InputError("polygons: a polygon needs a name");
    names.push_back(p.name);
  }
  distinct(names, "polygons (names)");
  if (spec.environments.empty()) throw InputError("environments: at least one");
  for (const auto& e : spec.environments) envs.push_back(e.name);
  distinct(envs, "environments (names)");
  if (spec.radius_factors.empty()) throw InputError("radius_factors: at least one");
  for (int k : spec.radius_factors)
    if (k < 2 || k > 100000) throw InputError("radius_factors: " + std::to_string(k) + " is not within 2–100000");
  distinct(spec.radius_factors, "radius_factors");
  if (spec.sds.empty()) throw InputError("sds: at least one");
  for (double v : spec.sds)
    if (!(v > 0 && std::isfinite(v))) throw InputError("sds: " + number_text(v) + " is not a positive finite number");
  distinct(spec.sds, "sds");
  if (spec.methods.empty()) throw InputError("methods: at least one");
  distinct(spec.methods, "methods");
  if (spec.runs < 1 || spec.runs > 10000)
    throw InputError("runs: " + std::to_string(spec.runs) + " is not within 1–10000");
  if (spec.nodes < 2 || spec.nodes > 100000)
    throw InputError("nodes: " + std::to_string(spec.nodes) + " is not within 2–100000");
  if (spec.grasps < 2 || spec.grasps > 5000)
    throw InputError("grasps: " + std::to_string(spec.grasps) + " is not within 2–5000");
  if (spec.max_attempts < 1) throw InputError("max_attempts: at least one");
  if (collision_unit_count(spec) > 1000000) throw InputError("runs: more than 10^6 units in all");
}

CollisionUnit run_collision_unit(const CollisionStudySpec& spec, std::int64_t unit, int threads) {
  const UnitPlace at = place_of(spec, unit);
  const StudyPolygon& polygon = spec.polygons[at.polygon];
  const int factor = spec.radius_factors[at.radius];
  const StudyEnvironment& env_spec = spec.environments[at.environment];
  const Environment environment = environment_from_json(env_spec.json, env_spec.name);
  const Problem problem(polygon.polygon, FingerRadius::relative(Rational(factor)));
  const exact::ExactChecker exact(problem);
  const sampled::SampledChecker samples(problem, 0.95);
  const std::string key =
      polygon.name + "/" + std::to_string(factor) + "/" + env_spec.name + "/" + std::to_string(at.run);
  Rng grasp_rng = Rng::stream(spec.seed, stream_key(key + "/grasps"));
  GraspGraphOptions go;
  go.threads = threads;
  const GraspGraph graph =
      build_grasp_graph(exact, generate_valid_grasps(exact, spec.grasps, grasp_rng, spec.max_attempts), go);
  const Rng roadmap_rng = Rng::stream(spec.seed, stream_key(key + "/roadmap"));
  CollisionUnit out;
  out.unit = unit;
  // The exact validator at the last sd (its motions are continuous; the sd is the exact
  // roadmap's M grid), and the samples at every sd.
  const auto exact_motions = exact.motion_validator(spec.sds.back());
  std::vector<std::unique_ptr<MotionValidator>> sampled_motions;
  for (double sd : spec.sds) sampled_motions.push_back(samples.motion_validator(sd));
  std::vector<RoadmapNode> nodes;
  for (const auto& [connection, method] : spec.methods) {
    RoadmapOptions o;
    o.nodes = spec.nodes, o.connection = connection, o.method = method, o.threads = threads;
    auto& tallies = out.motions.emplace_back(spec.sds.size());
    const RecordingValidator recorder(*exact_motions, sampled_motions, tallies);
    Rng rng = roadmap_rng;
    o.sd = spec.sds.back();
    const Roadmap exact_map = build_roadmap(recorder, environment, graph, o, rng);
    out.exact_edges.push_back(static_cast<std::int64_t>(exact_map.edges.size()));
    nodes = exact_map.nodes;
    auto& edges = out.edges.emplace_back();
    for (std::size_t k = 0; k < spec.sds.size(); ++k) {
      o.sd = spec.sds[k];
      Rng srng = roadmap_rng;
      const Roadmap map = build_roadmap(*sampled_motions[k], environment, graph, o, srng);
      EdgeTally t;
      for (const RoadmapEdge& e : map.edges) {
        ++t.edges;
        bool collides = false, undecided = false;
        for (const PathStep& step :
             edge_steps(e, map.nodes[static_cast<std::size_t>(e.a)], map.nodes[static_cast<std::size_t>(e.b)], o)) {
          const Clearance c = step_clearance(*exact_motions, environment, graph, step, o.rotation).clearance;
          collides |= c == Clearance::collides, undecided |= c == Clearance::undecided;
        }
        t.false_edges += collides, t.undecided += !collides && undecided;
      }
      edges.push_back(t);
    }
  }
  // The probes, on the last roadmap's nodes, in pair order (decided on `threads` threads, the
  // tallies being sums).
  out.probes.resize(spec.sds.size());
  const RecordingValidator probe(*exact_motions, sampled_motions, out.probes);
  std::vector<BodyMotion> probes;
  for (std::size_t i = 0; i < nodes.size(); ++i)
    for (std::size_t j = i + 1; j < nodes.size(); ++j) {
      const Placement& a = nodes[i].placement;
      const Placement& b = nodes[j].placement;
      const auto fingers = parameter_values(graph.grasps[static_cast<std::size_t>(nodes[i].grasp)]);
      probes.push_back(BodyMotion::move(a, {a.x, a.y, b.theta}, fingers));
      probes.push_back(BodyMotion::move(a, {b.x, b.y, a.theta}, fingers));
    }
  parallel_for(static_cast<std::int64_t>(probes.size()), threads, [&](std::int64_t k) {
    (void)probe.check_motion(environment, probes[static_cast<std::size_t>(k)], nullptr);
  });
  return out;
}

std::vector<CollisionUnit> run_collision_units(const CollisionStudySpec& spec, const Shard& shard, int threads,
                                               const ProgressCallback& progress) {
  std::vector<CollisionUnit> out;
  const std::int64_t total = collision_unit_count(spec);
  std::int64_t mine = 0, done = 0;
  for (std::int64_t u = 0; u < total; ++u) mine += shard.contains(u);
  for (std::int64_t u = 0; u < total; ++u) {
    if (!shard.contains(u)) continue;
    if (progress) {
      const UnitPlace at = place_of(spec, u);
      progress(done, mine,
               spec.polygons[at.polygon].name + " d/" + std::to_string(spec.radius_factors[at.radius]) + " " +
                   spec.environments[at.environment].name + " run " + std::to_string(at.run + 1));
    }
    out.push_back(run_collision_unit(spec, u, threads));
    ++done;
  }
  if (progress) progress(done, mine, "done");
  return out;
}

std::string raw_collision_text(const CollisionStudySpec& spec, const Shard& shard,
                               const std::vector<CollisionUnit>& units) {
  json header = spec_json(spec);
  header["shard"] = std::to_string(shard.index) + "/" + std::to_string(shard.count);
  header["units"] = collision_unit_count(spec);
  std::string out = header.dump() + '\n';
  for (const auto& u : units) out += unit_json(u).dump() + '\n';
  return out;
}

bool is_collision_study(const std::string& text) {
  const std::string first = text.substr(0, text.find('\n'));
  try {
    // The strict reader: a hostile first line (nested 10^5 deep, say) is no collision study.
    const json j = parse_json(first, "header");
    return j.is_object() && j.contains("study") && j["study"] == "collision";
  } catch (const InputError&) {
    return false;
  }
}

RawCollisionStudy parse_raw_collision_study(const std::string& content, const std::string& file) {
  RawCollisionStudy raw_study;
  read_raw_lines(
      content, file, "collision-study",
      [&](const json& j) {
        raw_study.spec = spec_from(j);
        read_raw_header(raw_study, j, collision_unit_count(raw_study.spec));
      },
      [&](const json& j) { raw_study.units.push_back(unit_from(j, raw_study.spec)); });
  return raw_study;
}

CollisionStudy merge_collision_shards(std::vector<RawCollisionStudy> shards) {
  if (shards.empty()) throw InputError("merge: no study files given");
  CollisionStudy study{shards.front().spec, {}};
  study.units = merge_shard_units(shards, static_cast<std::size_t>(collision_unit_count(study.spec)));
  return study;
}

namespace {

// The study's units summed: per polygon, radius, environment, method and sd; per sd and kind
// of motion; the sampled roadmaps' edges per sd; the probes per sd and kind.
struct StudyTotals {
  // totals[polygon][radius][environment][method][sd]
  std::vector<std::vector<std::vector<std::vector<std::vector<Totals>>>>> totals;
  std::vector<std::array<MotionTally, kMotionCategories>> by_sd;  // everything, per sd and category
  std::vector<EdgeTally> edges_by_sd;
  std::vector<std::array<MotionTally, kMotionCategories>> probes_by_sd;
  std::int64_t exact_edges = 0;
};

StudyTotals study_totals(const CollisionStudy& study) {
  const CollisionStudySpec& spec = study.spec;
  const std::size_t methods = spec.methods.size(), sds = spec.sds.size();
  StudyTotals all;
  all.totals.assign(
      spec.polygons.size(),
      std::vector<std::vector<std::vector<std::vector<Totals>>>>(
          spec.radius_factors.size(),
          std::vector<std::vector<std::vector<Totals>>>(
              spec.environments.size(), std::vector<std::vector<Totals>>(methods, std::vector<Totals>(sds)))));
  all.by_sd.resize(sds), all.edges_by_sd.resize(sds), all.probes_by_sd.resize(sds);
  for (const CollisionUnit& u : study.units) {
    const UnitPlace at = place_of(spec, u.unit);
    for (std::size_t k = 0; k < sds; ++k)
      for (std::size_t q = 0; q < kMotionCategories; ++q) add(all.probes_by_sd[k][q], u.probes[k][q]);
    for (std::size_t m = 0; m < methods; ++m) {
      all.exact_edges += u.exact_edges[m];
      for (std::size_t k = 0; k < sds; ++k) {
        Totals& t = all.totals[at.polygon][at.radius][at.environment][m][k];
        for (std::size_t q = 0; q < kMotionCategories; ++q) {
          add(t.motions, u.motions[m][k][q]);
          add(t.by_category[q], u.motions[m][k][q]);
          add(all.by_sd[k][q], u.motions[m][k][q]);
        }
        t.edges.edges += u.edges[m][k].edges, t.edges.false_edges += u.edges[m][k].false_edges;
        t.edges.undecided += u.edges[m][k].undecided;
        all.edges_by_sd[k].edges += u.edges[m][k].edges, all.edges_by_sd[k].false_edges += u.edges[m][k].false_edges;
        all.edges_by_sd[k].undecided += u.edges[m][k].undecided;
        t.exact_edges += u.exact_edges[m];
      }
    }
  }
  return all;
}

// collision.csv, collision_by_motion.csv and collision_edges.csv.
std::array<std::string, 3> study_tables(const CollisionStudySpec& spec, const StudyTotals& all) {
  const std::size_t methods = spec.methods.size(), sds = spec.sds.size();
  std::ostringstream csv, by_motion, edges;
  csv << "polygon,radius_factor,environment,connection,method,sd,motions,false_free,false_collision,degenerate,"
         "colliding\n";
  by_motion
      << "polygon,radius_factor,environment,connection,method,sd,motion,motions,false_free,false_collision,degenerate,"
         "colliding\n";
  edges << "polygon,radius_factor,environment,connection,method,sd,sampled_edges,false_edges,undecided_edges,exact_"
           "edges\n";
  for (std::size_t p = 0; p < spec.polygons.size(); ++p)
    for (std::size_t r = 0; r < spec.radius_factors.size(); ++r)
      for (std::size_t e = 0; e < spec.environments.size(); ++e)
        for (std::size_t m = 0; m < methods; ++m)
          for (std::size_t k = 0; k < sds; ++k) {
            const Totals& t = all.totals[p][r][e][m][k];
            const std::string head = spec.polygons[p].name + "," + std::to_string(spec.radius_factors[r]) + "," +
                                     spec.environments[e].name + "," + std::string(to_string(spec.methods[m].first)) +
                                     "," + std::string(to_string(spec.methods[m].second)) + "," +
                                     number_text(spec.sds[k]) + ",";
            csv << head << t.motions.motions << ',' << t.motions.false_free << ',' << t.motions.false_collision << ','
                << t.motions.degenerate << ',' << t.motions.colliding << '\n';
            for (std::size_t q = 0; q < kMotionCategories; ++q) {
              const MotionTally& c = t.by_category[q];
              by_motion << head << to_string(kCategories[q]) << ',' << c.motions << ',' << c.false_free << ','
                        << c.false_collision << ',' << c.degenerate << ',' << c.colliding << '\n';
            }
            edges << head << t.edges.edges << ',' << t.edges.false_edges << ',' << t.edges.undecided << ','
                  << t.exact_edges << '\n';
          }
  for (std::size_t k = 0; k < sds; ++k)
    for (const MotionCategory c : {MotionCategory::rotation, MotionCategory::translation}) {
      const MotionTally& t = all.probes_by_sd[k][static_cast<std::size_t>(c)];
      by_motion << "all,all,all,probe,-," << number_text(spec.sds[k]) << ',' << to_string(c) << ',' << t.motions << ','
                << t.false_free << ',' << t.false_collision << ',' << t.degenerate << ',' << t.colliding << '\n';
    }
  return {csv.str(), by_motion.str(), edges.str()};
}

// report.md: every motion at each sd, by kind; the probes; the sampled roadmaps' false edges.
std::string study_report(const CollisionStudySpec& spec, const StudyTotals& all) {
  const std::size_t sds = spec.sds.size();
  std::ostringstream report;
  report << "# What sd misses: the collision study\n\n"
         << "Made by regrasp " << spec.program_version << " (commit " << spec.program_commit << "). "
         << spec.polygons.size() << " polygon(s), radius factors";
  for (int f : spec.radius_factors) report << ' ' << f;
  report << ", environment(s)";
  for (const auto& e : spec.environments) report << ' ' << e.name;
  report << "; " << spec.runs << " run(s) of " << spec.grasps << " grasps and " << spec.nodes << " nodes; methods";
  for (const auto& m : spec.methods) report << ' ' << method_label(m);
  report << "; seed " << spec.seed << ".\n\n"
         << "Every motion the exact roadmaps attempt (moves, regrasps at a placement, combined motions) is decided "
            "for every t by the exact backend and by the thesis's samples at each sd. *False free*: the samples "
            "call it collision-free, yet it collides (an obstacle between two samples). *False collision*: the "
            "samples find a collision the exact backend does not (a touch within rounding). The share is of the "
            "motions that truly collide: how often sampling at that sd lets a collision through.\n\n";
  TextTable motions_table(
      {"sd", "motion", "motions", "colliding", "false free", "share of colliding", "false collision", "degenerate"});
  for (std::size_t k = 0; k < sds; ++k)
    for (std::size_t q = 0; q <= kMotionCategories; ++q) {
      // The last row of each sd: every kind together.
      MotionTally t;
      if (q < kMotionCategories)
        t = all.by_sd[k][q];
      else
        for (const auto& c : all.by_sd[k]) add(t, c);
      motions_table.row(
          {number_text(spec.sds[k]), q < kMotionCategories ? std::string(to_string(kCategories[q])) : "all",
           std::to_string(t.motions), std::to_string(t.colliding), std::to_string(t.false_free),
           share(t.false_free, t.colliding), std::to_string(t.false_collision), std::to_string(t.degenerate)});
    }
  report << motions_table.markdown() << "\n";
  TextTable probe_table({"sd", "motion", "motions", "colliding", "false free", "share of colliding"});
  for (std::size_t k = 0; k < sds; ++k)
    for (const MotionCategory c : {MotionCategory::rotation, MotionCategory::translation}) {
      const MotionTally& t = all.probes_by_sd[k][static_cast<std::size_t>(c)];
      probe_table.row({number_text(spec.sds[k]), std::string(to_string(c)), std::to_string(t.motions),
                       std::to_string(t.colliding), std::to_string(t.false_free), share(t.false_free, t.colliding)});
    }
  report << "Between random nodes a move both turns and translates. To separate the two, between every two nodes "
            "i < j the pure rotation at node i to node j's angle and the pure translation from node i to node j's "
            "position are decided too (node i's grasp):\n\n"
         << probe_table.markdown() << "\n";
  TextTable edge_table({"sd", "sampled edges", "false edges", "share", "undecided"});
  for (std::size_t k = 0; k < sds; ++k)
    edge_table.row({number_text(spec.sds[k]), std::to_string(all.edges_by_sd[k].edges),
                    std::to_string(all.edges_by_sd[k].false_edges),
                    share(all.edges_by_sd[k].false_edges, all.edges_by_sd[k].edges),
                    std::to_string(all.edges_by_sd[k].undecided)});
  report
      << "The sampled roadmaps (the same nodes and grasp graph, motions checked at each sd), each edge's motions "
         "then decided exactly: a *false edge* passes through an obstacle. The exact roadmaps have "
      << all.exact_edges << " edges in all.\n\n"
      << edge_table.markdown() << "\n![false free motions against sd](false_free.svg)\n\n"
      << "Files: report.html (this report and its plot as one page), collision.csv (per polygon, radius, environment, "
      << "method and sd), collision_by_motion.csv (also per kind of motion), collision_edges.csv, collision.jsonl "
         "(raw), "
      << "false_free.svg.\n";
  return report.str();
}

// false_free.svg: false free motions per motion, against sd, one series per kind.
std::string false_free_plot(const CollisionStudySpec& spec, const StudyTotals& all) {
  const std::size_t sds = spec.sds.size();
  PlotPanel panel{"all polygons, radii, environments and methods", {}};
  const std::array<const char*, kMotionCategories> colours{"#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e"};
  // The roadmaps' motions by kind, and the probes' pure rotations and translations (dashed).
  for (std::size_t q = 0; q < kMotionCategories + 2; ++q) {
    const bool probe = q >= kMotionCategories;
    const std::size_t c = probe ? q - kMotionCategories : q;
    const auto& source = probe ? all.probes_by_sd : all.by_sd;
    PlotSeries s{
        probe ? "pure " + std::string(to_string(kCategories[c])) + " (probes)" : std::string(to_string(kCategories[c])),
        colours[c],
        probe,
        {}};
    for (std::size_t k = 0; k < sds; ++k)
      if (source[k][c].colliding > 0)
        s.points.emplace_back(std::log10(spec.sds[k]), static_cast<double>(source[k][c].false_free) /
                                                           static_cast<double>(source[k][c].colliding));
    if (!s.points.empty()) panel.series.push_back(std::move(s));
  }
  PlotLayout layout;
  layout.title = "False free motions against sd";
  layout.x_label = "sd (largest sample distance)";
  layout.y_label = "share of colliding motions the samples call free";
  layout.note = "the exact backend decides every t; the samples follow the thesis's sd rule";
  for (double sd : spec.sds) layout.x_ticks.emplace_back(std::log10(sd), number_text(sd));
  layout.columns = 1;
  return svg_panel_grid({panel}, layout);
}

}  // namespace

std::vector<std::pair<std::string, std::string>> collision_study_files(const CollisionStudy& study) {
  const CollisionStudySpec& spec = study.spec;
  const StudyTotals all = study_totals(study);
  const std::array<std::string, 3> tables = study_tables(spec, all);
  std::vector<std::pair<std::string, std::string>> files{
      {"collision.jsonl", raw_collision_text(spec, Shard{}, study.units)},
      {"collision.csv", tables[0]},
      {"collision_by_motion.csv", tables[1]},
      {"collision_edges.csv", tables[2]},
      {"report.md", study_report(spec, all)},
      {"false_free.svg", false_free_plot(spec, all)}};
  files.push_back({"report.html", report_html(files, {"report.md"})});
  return files;
}

}  // namespace regrasp::experiments
