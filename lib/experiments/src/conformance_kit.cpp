// The conformance kit (conformance_kit.hpp, docs/conformance.md): categories of hard cases, each
// drawn or built from the seed and answered by the exact backend, and the scorecard.
#include "regrasp/experiments/conformance_kit.hpp"

#include "suite_builder.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/io/builtin_data.hpp"
#include "regrasp/io/json_format.hpp"
#include "regrasp/io/json_input.hpp"
#include "regrasp/io/oracle.hpp"
#include "regrasp/io/program_version.hpp"
#include "regrasp/model/input_error.hpp"
#include "regrasp/model/placement.hpp"
#include "regrasp/model/random.hpp"
#include "regrasp/plan/random_grasps.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace regrasp {
namespace {

using conformance::grasp_query;
using conformance::kBuiltins;
using conformance::regrasp_query;
using conformance::SuiteBuilder;
using conformance::vertices_of;
using nlohmann::json;

json parameters(const Grasp& g) {
  json out = json::array();
  for (const FingerPosition& f : g) out.push_back(f.parameter().value);
  return out;
}

// Valid grasps of a built-in polygon at d/25, drawn as `graph` draws them.
std::vector<Grasp> valid_grasps(const char* name, int count, Rng& rng) {
  const Problem problem(*builtin_polygon(name), FingerRadius::relative(Rational(25)));
  const exact::ExactChecker checker(problem);
  return generate_valid_grasps(checker, count, rng, 1000000).grasps;
}

std::string text(const Rational& q) { return to_string(q); }

// Random regrasps between valid grasps of the built-in polygons, kept by `keep(exact answer,
// sampled verdict)`; at most `attempts` tried.
void regrasps_where(SuiteBuilder& b, const std::string& category, int size, Rng& rng, int attempts,
                    const std::function<bool(const json&, const std::string&)>& keep, bool sequential_orders) {
  for (int k = 0; k < attempts && b.count(category) < size; ++k) {
    const char* name = kBuiltins[k % 4];
    const std::vector<Grasp> g = valid_grasps(name, 2, rng);
    json q = regrasp_query(vertices_of(name), {{"factor", 25}}, parameters(g[0]), parameters(g[1]),
                           sequential_orders || (k / 4) % 2 ? "sequential" : "parallel");
    if (!sequential_orders && q["method"] == "sequential") q["order"] = json::array({0, 1, 2, 3});
    auto answered = b.answers(q);
    if (answered && answered->first["verdict"] != "degenerate" && keep(answered->first, answered->second))
      b.keep(category, q, std::move(*answered));
  }
}

// The rectangle [0, w] × [0, h]'s exact contacts: edge 0 bottom (from (0,0)), 1 right, 2 top
// (from (w,h)), 3 left (from (0,h)).
json contact(int edge, const Rational& lambda) { return {{"edge", edge}, {"lambda", text(lambda)}}; }

// The expected answer's key for the sampled verdict, named for the sampling it used: the thesis's
// overlap 0.95 for grasps and regrasps, its sample distance 0.1 for motions among obstacles.
std::string sampled_key(const json& query) {
  return query.value("query", "") == "move" ? "sampled_sd01" : "sampled095";
}

// A number rounded to 6 decimals, as a JSON number: the suite's obstacles and placements are
// short decimals a person can read (each taken as the double it is, docs/model.md §10).
double decimal6(double v) { return std::round(v * 1e6) / 1e6; }

// A move of a built-in polygon at d/25 held by a valid grasp, past a thin sliver whose tip is a
// hair inside (`through`) or outside the path of one body point (a vertex, or a disc's outermost
// point) at an instant midway between two of the thesis's sd = 0.1 samples (docs/model.md §10):
// the samples step over it either way, so only the continuum tells the two apart.
json thin_obstacle_move(const char* name, Rng& rng, bool through) {
  const Problem problem(*builtin_polygon(name), FingerRadius::relative(Rational(25)));
  const Grasp grasp = valid_grasps(name, 1, rng)[0];
  std::array<double, 4> fingers{};
  for (int i = 0; i < 4; ++i) fingers[i] = grasp[i].parameter().value;
  const double r = problem.radius, pi = std::acos(-1.0);
  // A turn in place, a translation, or both (the thesis's three motion kinds).
  const int kind = static_cast<int>(rng.next() % 3);
  const Placement from{decimal6(50 * rng.uniform01()), decimal6(50 * rng.uniform01()),
                       decimal6(2 * pi * rng.uniform01())};
  const double heading = 2 * pi * rng.uniform01(), length = kind == 0 ? 0 : 2 + 4 * rng.uniform01();
  // (Each draw its own statement: the order of two draws in one expression is unspecified.)
  const double sense = kind == 1 ? 0 : rng.next() % 2 ? 1 : -1;
  const double turn = kind == 1 ? 0 : sense * (0.3 + 0.9 * rng.uniform01());
  const Placement to{decimal6(from.x + length * std::cos(heading)), decimal6(from.y + length * std::sin(heading)),
                     decimal6(from.theta + turn)};
  const int n = std::max(1, static_cast<int>(std::ceil(placement_distance(from, to) / 0.1)));
  const double t = (static_cast<double>(rng.next() % static_cast<unsigned>(n)) + 0.5) / n;
  const Placement at = interpolate(from, to, t);
  const PlacedBody body = place_body(problem, fingers, at);
  // The body point: a polygon vertex or a finger's outermost point, away from the centre.
  const std::size_t pick = rng.next() % (body.polygon.size() + 4);
  Vec2 point = pick < body.polygon.size() ? body.polygon[pick] : body.centres[pick - body.polygon.size()];
  Vec2 out{point.x - at.x, point.y - at.y};
  const double norm = std::hypot(out.x, out.y);
  out = {out.x / norm, out.y / norm};
  if (pick >= body.polygon.size()) point = {point.x + r * out.x, point.y + r * out.y};
  // A sliver r/50 wide and 3r long pointing at the body, its tip r/20 inside or outside.
  const double depth = (through ? -1 : 1) * r / 20, width = r / 50, reach = 3 * r;
  const Vec2 tip{point.x + depth * out.x, point.y + depth * out.y}, across{-out.y * width / 2, out.x * width / 2};
  const Vec2 base{tip.x + reach * out.x, tip.y + reach * out.y};
  const json sliver{{decimal6(tip.x), decimal6(tip.y)},
                    {decimal6(base.x - across.x), decimal6(base.y - across.y)},
                    {decimal6(base.x + across.x), decimal6(base.y + across.y)}};
  return {{"query", "move"},
          {"polygon", vertices_of(name)},
          {"radius", {{"factor", 25}}},
          {"grasp", fingers},
          {"environment", {{"bounds", {{-20, -20}, {80, 80}}}, {"obstacles", {sliver}}}},
          {"from", {from.x, from.y, from.theta}},
          {"to", {to.x, to.y, to.theta}}};
}

}  // namespace

const std::vector<std::pair<std::string, std::string>>& conformance_categories() {
  static const std::vector<std::pair<std::string, std::string>> categories{
      {"clear_grasps", "static grasps of P1-P4 at d/25, half valid, half not, both backends agreeing"},
      {"clear_regrasps",
       "regrasps between valid grasps of P1-P4 (parallel, and sequential in order 0123), both backends agreeing"},
      {"short_losses",
       "regrasps that lose form closure or touch for less than one o = 0.95 step: exact invalid, sampled valid"},
      {"sequential_order_sets", "sequential regrasps over all 24 orders whose valid orders are some but not all"},
      {"half_turn_ties",
       "regrasps in which a finger travels exactly half the boundary (the shortest interpolation's tie)"},
      {"extreme_scales", "P1 scaled by 1e-12 and 1e12 (exact vertices): grasps and regrasps, verdicts as unscaled"},
      {"exact_contacts",
       "grasps and regrasps given by exact contacts on a quadrilateral, within edges and round vertices"},
      {"touching", "fingers exactly 2r apart: statically, and at the end of a regrasp (a touch is invalid)"},
      {"junction_zeros", "a cofactor exactly zero at a stage end or where a finger passes a vertex, translated copies"},
      {"parallel_edges", "rectangles held at opposite points of parallel edges: cofactors exactly zero"},
      {"mapping_ties", "equally spaced grasps of a square moved by an eighth: two mappings tie, the rule decides"},
      {"thin_obstacles",
       "moves past a thin sliver between two sd = 0.1 samples: half sweep through it (exact invalid, sampled valid), "
       "half pass it clear"},
      {"notch_crossings",
       "parallel regrasps of the non-convex L, U, star and comb in which a finger passes a notch of the finger "
       "locus, at d/25 and d/75"},
      {"fingers_in_pockets", "grasps and regrasps with fingers in the U's slot or the comb's narrow gap, open at d/75"},
      {"two_contact_grasps",
       "a finger exactly at the origin's notch (the vertex list started at a reflex vertex): both its contacts count, "
       "in grasps and in regrasps where it stands"},
      {"nonconvex_bodies",
       "moves of the non-convex L, U, star and comb past a thin sliver between two sd = 0.1 samples: half sweep "
       "through it (exact invalid, sampled valid), half pass it clear"}};
  return categories;
}

namespace {

// The radius of most drawn cases: r = d_P / 25.
const json& d25() {
  static const json radius{{"factor", 25}};
  return radius;
}

// clear_grasps: random draws, kept while their kind (valid or not) is short of half.
void add_clear_grasps(SuiteBuilder& b, int size, Rng& rng) {
  int valid = 0, invalid = 0;
  for (int k = 0; k < 1000 * size && valid + invalid < size; ++k) {
    std::array<double, 4> s{rng.uniform01(), rng.uniform01(), rng.uniform01(), rng.uniform01()};
    std::sort(s.begin(), s.end());
    const json q = grasp_query(vertices_of(kBuiltins[k % 4]), d25(), s);
    auto answered = b.answers(q);
    if (!answered) continue;
    const std::string e = answered->first["verdict"].get<std::string>();
    if (e != answered->second || e == "degenerate") continue;
    int& kind = e == "valid" ? valid : invalid;
    if (kind >= (size + 1) / 2) continue;
    if (b.keep("clear_grasps", q, std::move(*answered))) ++kind;
  }
}

// half_turn_ties: one finger sent to the antipode of its parameter, exactly (s + 1/2 mod 1).
void add_half_turn_ties(SuiteBuilder& b, int size, Rng& rng) {
  for (int k = 0; k < 20 * size && b.count("half_turn_ties") < size; ++k) {
    const char* name = kBuiltins[k % 4];
    const Grasp g = valid_grasps(name, 1, rng)[0];
    json from = json::array(), to = json::array();
    const int moved = static_cast<int>(rng.next() % 4);
    for (int i = 0; i < 4; ++i) {
      const Rational s = g[i].parameter().exact;
      Rational t = s + Rational(1, 2);
      if (t >= 1) t -= 1;
      from.push_back(text(s));
      to.push_back(text(i == moved ? t : s));
    }
    b.add("half_turn_ties",
          regrasp_query(vertices_of(name), d25(), from, to, k % 2 ? "sequential" : "parallel", "given"));
  }
}

// extreme_scales: P1's vertices times 10^-12 and 10^12, as exact texts.
void add_extreme_scales(SuiteBuilder& b, int size, Rng& rng) {
  const Polygon p1 = *builtin_polygon("P1");
  for (int k = 0; b.count("extreme_scales") < size && k < 10 * size; ++k) {
    const Rational scale =
        k % 2 ? Rational(mpz_class("1000000000000")) : Rational(1) / Rational(mpz_class("1000000000000"));
    json polygon = json::array();
    for (const RationalPoint& v : p1.exact_vertices()) polygon.push_back({text(v.x * scale), text(v.y * scale)});
    const std::vector<Grasp> g = valid_grasps("P1", 2, rng);
    if (k % 4 < 2)
      b.add("extreme_scales", grasp_query(polygon, d25(), parameters(g[0])));
    else
      b.add("extreme_scales", regrasp_query(polygon, d25(), parameters(g[0]), parameters(g[1]), "parallel"));
  }
}

// exact_contacts: one finger per edge of a quadrilateral on a 1/16 grid; the target moves
// some fingers within their edge or onto the next one.
void add_exact_contacts(SuiteBuilder& b, int size, Rng& rng) {
  const json quad = json::parse("[[0,0],[4,1],[3,3],[0,2]]");
  for (int k = 0; k < 40 * size && b.count("exact_contacts") < size; ++k) {
    json from = json::array(), to = json::array();
    for (int i = 0; i < 4; ++i) from.push_back(contact(i, Rational(1 + static_cast<long>(rng.next() % 15), 16)));
    to = from;
    const int moved = 1 + static_cast<int>(rng.next() % 2);
    for (int m = 0; m < moved; ++m) {
      const int i = static_cast<int>(rng.next() % 4);
      const bool next_edge = rng.next() % 3 == 0;
      to[i] = contact(next_edge ? (i + 1) % 4 : i, Rational(1 + static_cast<long>(rng.next() % 15), 16));
    }
    const json q = k % 3 == 0 ? grasp_query(quad, "1/10", from)
                              : regrasp_query(quad, "1/10", from, to, k % 3 == 1 ? "parallel" : "sequential", "given");
    b.add("exact_contacts", q);
  }
}

// touching: two fingers on the bottom edge of [0,4] × [0,2] (r = 1/10) exactly 2r = λ-gap
// 1/20 apart, statically and at the end of a regrasp; and two on either side of a corner.
void add_touching(SuiteBuilder& b, int size, Rng& rng) {
  const json rect = json::parse("[[0,0],[4,0],[4,2],[0,2]]");
  for (int k = 0; b.count("touching") < size && k < 4 * size; ++k) {
    const Rational a(1 + static_cast<long>(rng.next() % 24), 32);
    const json others{contact(2, Rational(1, 2)), contact(3, Rational(1, 2))};
    const json touch{contact(0, a), contact(0, a + Rational(1, 20)), others[0], others[1]};
    json apart = touch;
    apart[1] = contact(0, a + Rational(1, 10));
    if (k % 3 == 0)
      b.add("touching", grasp_query(rect, "1/10", touch));
    else if (k % 3 == 1)
      b.add("touching", regrasp_query(rect, "1/10", apart, touch, "parallel", "given"));
    else
      b.add("touching", grasp_query(rect, "1/10",
                                    json{contact(0, Rational(199, 200)), contact(1, Rational(3, 100)),
                                         contact(2, Rational(3, 4)), contact(3, Rational(1, 2))}));
  }
}

// junction_zeros: a cofactor touching zero at the end of stage 0 (two fingers pushing along
// one line), and exactly at a route's vertex junction (docs/cli.md's examples), translated.
void add_junction_zeros(SuiteBuilder& b, int size, Rng& rng) {
  for (int k = 0; b.count("junction_zeros") < size && k < 4 * size; ++k) {
    const long dx = static_cast<long>(rng.next() % 101) - 50, dy = static_cast<long>(rng.next() % 101) - 50;
    auto moved = [&](const json& poly) {
      json out = json::array();
      for (const json& v : poly) out.push_back({v[0].get<long>() + dx, v[1].get<long>() + dy});
      return out;
    };
    // The rectangle's zero at stage 0's end, or the quadrilateral's at a vertex junction.
    struct Zero {
      const char* polygon;
      std::array<std::array<long, 3>, 4> from, to;  // (edge, λ's numerator, its denominator)
    };
    static const std::array<Zero, 2> zeros{{{"[[0,0],[4,0],[4,2],[0,2]]",
                                             {{{0, 1, 4}, {2, 1, 2}, {1, 3, 4}, {3, 3, 4}}},
                                             {{{0, 1, 2}, {2, 1, 4}, {1, 3, 4}, {3, 3, 4}}}},
                                            {"[[0,0],[4,1],[3,3],[0,2]]",
                                             {{{0, 1, 2}, {1, 7, 8}, {2, 1, 2}, {3, 7, 8}}},
                                             {{{0, 1, 2}, {1, 1, 2}, {2, 3, 8}, {2, 3, 4}}}}}};
    auto contacts = [](const std::array<std::array<long, 3>, 4>& list) {
      json out = json::array();
      for (const auto& c : list) out.push_back(contact(static_cast<int>(c[0]), Rational(c[1], c[2])));
      return out;
    };
    const Zero& z = zeros[static_cast<std::size_t>(k % 2)];
    json q =
        regrasp_query(moved(json::parse(z.polygon)), "1/10", contacts(z.from), contacts(z.to), "sequential", "given");
    q["order"] = k % 2 == 0 ? json::array({0, 1, 2, 3}) : json::array({3, 2, 1, 0});
    b.add("junction_zeros", q);
  }
}

// parallel_edges: [0, w] × [0, h], fingers at (x, 0) and (x, h), (0, y) and (w, y).
void add_parallel_edges(SuiteBuilder& b, int size, Rng& rng) {
  for (int k = 0; b.count("parallel_edges") < size && k < 4 * size; ++k) {
    const long w = 2 + static_cast<long>(rng.next() % 5), h = 2 + static_cast<long>(rng.next() % 5);
    const Rational x(1 + static_cast<long>(rng.next() % 7), 8), y(1 + static_cast<long>(rng.next() % 7), 8);
    const json rect{{0, 0}, {w, 0}, {w, h}, {0, h}};
    b.add("parallel_edges", grasp_query(rect, {{"factor", 25}},
                                        json{contact(0, x), contact(1, y), contact(2, 1 - x), contact(3, 1 - y)}));
  }
}

// mapping_ties: s_i = a + i/4 on the square [0,4]², to s_i + 1/8: the identity and the
// shift by one finger both travel 1/8 per finger.
void add_mapping_ties(SuiteBuilder& b, int size, Rng& rng) {
  for (int k = 0; b.count("mapping_ties") < size && k < 4 * size; ++k) {
    const Rational a(static_cast<long>(rng.next() % 64), 256);
    json from = json::array(), to = json::array();
    for (int i = 0; i < 4; ++i) {
      from.push_back(text(a + Rational(i, 4)));
      to.push_back(text(a + Rational(i, 4) + Rational(1, 8)));
    }
    b.add("mapping_ties",
          regrasp_query(json::parse("[[0,0],[4,0],[4,4],[0,4]]"), d25(), from, to, k % 2 ? "sequential" : "parallel"));
  }
}

// thin_obstacles: as clear_grasps, half of each kind, each kind only where the samples miss it;
// the bodies are `names` taken in turn.
void add_thin_obstacles(SuiteBuilder& b, const std::string& category, const char* const (&names)[4], int size,
                        Rng& rng) {
  int hit = 0, clear = 0;
  for (int k = 0; k < 200 * size && hit + clear < size; ++k) {
    const bool through = hit <= clear;
    const json q = thin_obstacle_move(names[k % 4], rng, through);
    auto answered = b.answers(q);
    if (!answered || answered->second != "valid" || answered->first["verdict"] != (through ? "invalid" : "valid"))
      continue;
    if (b.keep(category, q, std::move(*answered))) ++(through ? hit : clear);
  }
}

// The non-convex built-ins moved past thin slivers (docs/model.md §10 for a simple-polygon body):
// a sliver aimed at a reflex vertex from the vertex mean lies in the body at the start, so the
// samples see it and the draw is not kept.
const char* const kNonConvexBodies[] = {"L", "U", "star", "comb"};

}  // namespace

std::vector<ConformanceCase> generate_conformance_suite(std::uint64_t seed, int size,
                                                        const std::function<void(int, int)>& progress) {
  if (size < 1) throw InputError("size: at least 1 case per category");
  SuiteBuilder b;
  Rng rng = Rng::stream(seed, 0);
  // The categories in the suite's order, each drawing from the one stream in turn.
  using Category = std::function<void(SuiteBuilder&, int, Rng&)>;
  const std::vector<Category> categories{
      add_clear_grasps,
      [](SuiteBuilder& s, int n, Rng& r) {
        regrasps_where(
            s, "clear_regrasps", n, r, 50 * n, [](const json& a, const std::string& v) { return a["verdict"] == v; },
            false);
      },
      [](SuiteBuilder& s, int n, Rng& r) {
        regrasps_where(
            s, "short_losses", n, r, 3000 * n,
            [](const json& a, const std::string& v) { return a["verdict"] == "invalid" && v == "valid"; }, false);
      },
      [](SuiteBuilder& s, int n, Rng& r) {
        regrasps_where(
            s, "sequential_order_sets", n, r, 100 * n,
            [](const json& a, const std::string&) {
              const std::size_t orders = a.value("valid_orders", json::array()).size();
              return orders > 0 && orders < 24;
            },
            true);
      },
      add_half_turn_ties,
      add_extreme_scales,
      add_exact_contacts,
      add_touching,
      add_junction_zeros,
      add_parallel_edges,
      add_mapping_ties,
      [](SuiteBuilder& s, int n, Rng& r) { add_thin_obstacles(s, "thin_obstacles", kBuiltins, n, r); },
      conformance::add_notch_crossings,
      conformance::add_fingers_in_pockets,
      conformance::add_two_contact_grasps,
      [](SuiteBuilder& s, int n, Rng& r) { add_thin_obstacles(s, "nonconvex_bodies", kNonConvexBodies, n, r); }};
  const int total = static_cast<int>(conformance_categories().size());
  int done = 0;
  for (const Category& category : categories) {
    category(b, size, rng);
    if (progress) progress(++done, total);
  }
  return b.take();
}

std::string conformance_kind(const json& query) {
  const std::string asked = query.value("query", "");
  return asked == "regrasp" ? query.value("method", "parallel") : asked;
}

const std::vector<std::string>& conformance_kinds() {
  static const std::vector<std::string> kinds{"grasp", "parallel", "sequential", "move"};
  return kinds;
}

bool ConformanceSubset::holds(const ConformanceCase& c) const {
  return (kinds.empty() || kinds.count(conformance_kind(c.query))) &&
         (categories.empty() || categories.count(c.category));
}

namespace {

// The names of a comma list, each one of `known`.
std::set<std::string> names_of(const std::string& list, const std::vector<std::string>& known, const char* option) {
  std::set<std::string> names;
  std::istringstream in(list);
  for (std::string name; std::getline(in, name, ',');) {
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      std::string all;
      for (const std::string& k : known) all += (all.empty() ? "" : ", ") + k;
      throw InputError(std::string(option) + ": \"" + name + "\" is none of " + all);
    }
    names.insert(name);
  }
  return names;
}

}  // namespace

ConformanceSubset conformance_subset(const std::string& kinds, const std::string& categories) {
  std::vector<std::string> category_names;
  for (const auto& [name, what] : conformance_categories()) category_names.push_back(name);
  return {names_of(kinds, conformance_kinds(), "--kinds"), names_of(categories, category_names, "--categories")};
}

std::vector<ConformanceCase> cases_of(const std::vector<ConformanceCase>& suite, const ConformanceSubset& subset) {
  std::vector<ConformanceCase> out;
  std::copy_if(suite.begin(), suite.end(), std::back_inserter(out),
               [&](const ConformanceCase& c) { return subset.holds(c); });
  return out;
}

ConformanceSuiteFiles conformance_suite_files(const std::vector<ConformanceCase>& suite, std::uint64_t seed, int size,
                                              const ConformanceSubset& subset) {
  std::ostringstream cases, expected;
  json counts = json::object();
  for (const auto& [name, what] : conformance_categories()) counts[name] = {{"description", what}, {"cases", 0}};
  for (const ConformanceCase& c : suite) {
    cases << c.query.dump() << '\n';
    expected << json{{"id", c.query["id"]},
                     {"category", c.category},
                     {"verdict", c.answer["verdict"]},
                     {sampled_key(c.query), c.sampled},
                     {"answer", c.answer}}
                    .dump()
             << '\n';
    counts[c.category]["cases"] = counts[c.category]["cases"].get<int>() + 1;
  }
  json manifest{{"suite", "regrasp conformance suite"},
                {"version", kConformanceSuiteVersion},
                {"program", program_json()},
                {"seed", seed},
                {"size", size},
                {"cases", suite.size()},
                {"categories", counts}};
  if (!subset.kinds.empty()) manifest["subset"]["kinds"] = subset.kinds;
  if (!subset.categories.empty()) manifest["subset"]["categories"] = subset.categories;
  return {cases.str(), expected.str(), manifest.dump(2) + "\n"};
}

void write_conformance_suite(const std::vector<ConformanceCase>& suite, const std::filesystem::path& dir,
                             std::uint64_t seed, int size) {
  std::filesystem::create_directories(dir);
  const ConformanceSuiteFiles files = conformance_suite_files(suite, seed, size);
  // Each file whole or not at all: written beside, then renamed.
  for (const auto& [name, body] : {std::pair<std::string, const std::string*>{"cases.jsonl", &files.cases},
                                   {"expected.jsonl", &files.expected},
                                   {"manifest.json", &files.manifest}}) {
    const std::filesystem::path path = dir / name, part = dir / (name + ".part");
    {
      std::ofstream out(part, std::ios::binary);
      out << *body;
      if (!out.flush()) throw InputError("cannot write " + path.string());
    }
    std::filesystem::rename(part, path);
  }
}

namespace {

// The lines of one of the suite's files, each read by the strict reader.
std::vector<json> suite_lines(const std::string& text, const std::filesystem::path& file) {
  std::vector<json> out;
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (!line.empty()) out.push_back(parse_json(line, file.string() + ": line " + std::to_string(n)));
  return out;
}

// A suite file's text; InputError when it cannot be read (missing, a directory, a read error).
std::string suite_file_text(const std::filesystem::path& file, const char* missing) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw InputError("cannot read " + file.string() + ": it is a directory");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("cannot read " + file.string() + missing);
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError("error reading " + file.string());
  return text.str();
}

// A verdict a case may expect: a suite holds no degenerate answer.
bool settled_verdict(const json& v) { return v.is_string() && (v == "valid" || v == "invalid"); }

// One case from its query and its line of expected.jsonl, every field checked.
ConformanceCase suite_case(const json& query, const json& e, const std::string& where) {
  if (!query.is_object() || !query.contains("id") || !query["id"].is_string())
    throw InputError(where + ": the case has no string \"id\"");
  const std::string id = query["id"].get<std::string>();
  if (!e.is_object()) throw InputError(where + ": expected an object");
  check_keys(e, {"id", "category", "verdict", "sampled095", "sampled_sd01", "answer"}, where);
  if (!e.contains("id") || e["id"] != id) throw InputError(where + ": not the expected answer of case \"" + id + "\"");
  if (!e.contains("category") || !e["category"].is_string())
    throw InputError(where + ": case \"" + id + "\": \"category\" is not a string");
  const std::string category = e["category"].get<std::string>();
  const auto& known = conformance_categories();
  if (std::none_of(known.begin(), known.end(), [&](const auto& c) { return c.first == category; }))
    throw InputError(where + ": case \"" + id + "\": \"" + category + "\" is not a category");
  if (!e.contains("answer") || !e["answer"].is_object() || !settled_verdict(e["answer"].value("verdict", json())))
    throw InputError(where + ": case \"" + id + "\": the answer has no verdict \"valid\" or \"invalid\"");
  if (e.contains("verdict") && e["verdict"] != e["answer"]["verdict"])
    throw InputError(where + ": case \"" + id + "\": \"verdict\" is not the answer's");
  const std::string key = sampled_key(query);
  if (e.contains(key) && !settled_verdict(e[key]))
    throw InputError(where + ": case \"" + id + "\": \"" + key + "\" is not \"valid\" or \"invalid\"");
  return {category, query, e["answer"], e.contains(key) ? e[key].get<std::string>() : ""};
}

// The manifest must be the suite's own: its version, and its counts those of the cases.
void check_manifest(const std::string& text, const std::filesystem::path& file,
                    const std::vector<ConformanceCase>& cases) {
  const json m = parse_json(text, file.string());
  if (!m.is_object() || m.value("suite", json()) != "regrasp conformance suite")
    throw InputError(file.string() + ": not a conformance suite's manifest");
  if (m.value("version", json()) != kConformanceSuiteVersion)
    throw InputError(file.string() + ": suite version " + m.value("version", json()).dump() + ", this program reads " +
                     std::to_string(kConformanceSuiteVersion));
  std::map<std::string, int> counted;
  for (const ConformanceCase& c : cases) ++counted[c.category];
  const json categories = m.value("categories", json());
  if (!categories.is_object()) throw InputError(file.string() + ": no \"categories\"");
  for (const auto& [name, count] : counted)
    if (!categories.contains(name) || categories[name].value("cases", json()) != count)
      throw InputError(file.string() + ": category \"" + name + "\" holds " + std::to_string(count) +
                       " cases, not the manifest's");
  if (m.value("cases", json()) != cases.size())
    throw InputError(file.string() + ": " + std::to_string(cases.size()) + " cases, not the manifest's");
}

}  // namespace

std::vector<ConformanceCase> conformance_suite_from_files(const ConformanceSuiteFiles& files,
                                                          const std::filesystem::path& dir) {
  const std::vector<json> queries = suite_lines(files.cases, dir / "cases.jsonl"),
                          expected = suite_lines(files.expected, dir / "expected.jsonl");
  if (queries.size() != expected.size())
    throw InputError((dir / "expected.jsonl").string() + ": " + std::to_string(expected.size()) + " lines for " +
                     std::to_string(queries.size()) + " cases");
  std::vector<ConformanceCase> out;
  std::set<std::string> ids;
  for (std::size_t k = 0; k < queries.size(); ++k) {
    out.push_back(
        suite_case(queries[k], expected[k], (dir / "expected.jsonl").string() + ": line " + std::to_string(k + 1)));
    if (!ids.insert(out.back().query["id"].get<std::string>()).second)
      throw InputError((dir / "cases.jsonl").string() + ": line " + std::to_string(k + 1) + ": case \"" +
                       out.back().query["id"].get<std::string>() + "\" is given twice");
  }
  check_manifest(files.manifest, dir / "manifest.json", out);
  return out;
}

std::vector<ConformanceCase> read_conformance_suite(const std::filesystem::path& dir) {
  const ConformanceSuiteFiles files{suite_file_text(dir / "cases.jsonl", ""),
                                    suite_file_text(dir / "expected.jsonl", ""),
                                    suite_file_text(dir / "manifest.json", " (a suite has its manifest)")};
  return conformance_suite_from_files(files, dir);
}

}  // namespace regrasp
