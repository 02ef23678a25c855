#include "regrasp/io/oracle.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <string_view>

#include "regrasp/io/answer_json.hpp"
#include "regrasp/io/builtin_data.hpp"
#include "regrasp/io/json_format.hpp"
#include "regrasp/io/json_input.hpp"
#include "regrasp/io/json_lines.hpp"
#include "regrasp/model/feasibility.hpp"
#include "regrasp/model/finger_mapping.hpp"
#include "regrasp/model/input_error.hpp"

namespace regrasp {

using nlohmann::json;

Problem problem_from_json(const json& polygon, const json& radius, std::size_t max_digits) {
  Polygon poly = [&] {
    if (polygon.is_string()) {
      auto builtin = builtin_polygon(polygon.get<std::string>());
      if (!builtin)
        throw InputError("polygon: \"" + polygon.get<std::string>() +
                         "\" is not a built-in polygon (P1-P4, L, U, star, comb)");
      return std::move(*builtin);
    }
    std::vector<RationalPoint> vertices = polygon_from_json(polygon, "polygon");
    std::vector<const Rational*> coordinates;
    for (const RationalPoint& v : vertices) coordinates.insert(coordinates.end(), {&v.x, &v.y});
    if (const std::size_t digits = common_denominator_digits(coordinates, max_digits); digits > max_digits)
      throw InputError(
          "polygon: the vertices' common denominator (the vertex mean's, the centre of rotation) has "
          "more than " +
          std::to_string(max_digits) + " digits (--max-digits)");
    return Polygon(std::move(vertices));
  }();
  if (radius.is_object()) {
    if (radius.size() != 1 || !radius.contains("factor"))
      throw InputError("radius: an object must be {\"factor\": K}, meaning r = d_P / K");
    return Problem(std::move(poly), FingerRadius::relative(rational_from_json(radius["factor"], "radius.factor")));
  }
  return Problem(std::move(poly), FingerRadius::absolute(rational_from_json(radius, "radius")));
}

namespace {

// The fields each kind of query takes, sorted as a query's own keys are (nlohmann's objects are
// ordered maps): one merge checks them.
constexpr std::array<std::string_view, 6> kGraspFields{"grasp", "id", "polygon", "quality", "query", "radius"};
constexpr std::array<std::string_view, 13> kRegraspFields{
    "environment", "from",    "id",      "interpolation", "mapping", "method", "order",
    "placement",   "polygon", "quality", "query",         "radius",  "to"};
constexpr std::array<std::string_view, 9> kMoveFields{"environment", "from",   "grasp",    "id", "polygon",
                                                      "query",       "radius", "rotation", "to"};
static_assert(std::is_sorted(kGraspFields.begin(), kGraspFields.end()) &&
              std::is_sorted(kRegraspFields.begin(), kRegraspFields.end()) &&
              std::is_sorted(kMoveFields.begin(), kMoveFields.end()));

const json& required(const json& q, const char* field) {
  if (!q.contains(field)) throw InputError(std::string("missing field \"") + field + "\"");
  return q[field];
}

std::string string_field(const json& q, const char* field, const char* fallback) {
  if (!q.contains(field)) return fallback;
  if (!q[field].is_string()) throw InputError(std::string(field) + ": expected a string");
  return q[field].get<std::string>();
}

void check_fields(const json& q, std::span<const std::string_view> allowed) {
  auto next = allowed.begin();
  for (const auto& [key, value] : q.items()) {
    while (next != allowed.end() && *next < key) ++next;
    if (next == allowed.end() || *next != key) throw InputError("unknown field \"" + key + "\"");
    ++next;
  }
}

// Whether a query asks for the grasp quality ("quality": true, docs/cli.md).
bool wants_quality(const json& q) {
  if (!q.contains("quality")) return false;
  if (!q["quality"].is_boolean()) throw InputError("quality: expected true or false");
  return q["quality"].get<bool>();
}

[[noreturn]] void quality_not_certified(const Checker& checker) {
  throw InputError("quality: the " + checker.name() +
                   " backend does not certify the grasp quality; ask the exact one (--backend exact)");
}

json grasp_quality_json(const Checker& checker, const Grasp& grasp) {
  const std::optional<GraspQuality> quality = checker.grasp_quality(grasp);
  if (!quality) quality_not_certified(checker);
  return quality_to_json(*quality);
}

// A regrasp query's motion: method, order, the mapping and the motion, whose travels hold the
// fingers' ends (docs/cli.md), as `check` and `explain` read them.
struct RegraspRequest {
  Method method;
  std::optional<Order> order;
  bool contacts;
  MappingRule rule = MappingRule::given;
  Interpolation interpolation = Interpolation::shortest;
  Permutation mapping{0, 1, 2, 3};
  RegraspMotion motion;
};

RegraspRequest regrasp_request(const json& q, const Problem& problem, bool among_obstacles) {
  const Method method = parse_method(string_field(q, "method", ""), "method");
  std::optional<Order> order;
  if (q.contains("order")) {
    if (method != Method::sequential) throw InputError("order: only a sequential regrasp has an order");
    order = permutation_from_json(q["order"], "order");
  }
  const bool contacts = has_exact_contacts(required(q, "from")) || has_exact_contacts(required(q, "to"));
  if (contacts && among_obstacles)
    throw InputError("environment: a regrasp among obstacles takes its fingers as parameters, not exact contacts");
  if (contacts) {
    // Between exact contacts each finger stands or moves along the boundary, to the target
    // given in its place (regrasp_motion.hpp, contact_route.hpp).
    if (string_field(q, "mapping", "given") != "given")
      throw InputError("mapping: a regrasp between exact contacts takes its targets in the given order (\"given\")");
    if (string_field(q, "interpolation", "shortest") != "shortest")
      throw InputError("interpolation: between exact contacts a finger moves the shorter way round (\"shortest\")");
  }
  Grasp from = grasp_from_json(required(q, "from"), problem, "from");
  Grasp to = grasp_from_json(required(q, "to"), problem, "to");
  const MappingRule rule = parse_mapping_rule(string_field(q, "mapping", "given"), "mapping");
  const Interpolation interpolation =
      parse_interpolation(string_field(q, "interpolation", "shortest"), "interpolation");
  const Permutation mapping =
      contacts ? Permutation{0, 1, 2, 3} : choose_mapping(from, to, interpolation, method, rule);
  // Made in place, the grasps' exact numbers moved into the travels, not copied.
  return RegraspRequest{method,
                        order,
                        contacts,
                        rule,
                        interpolation,
                        mapping,
                        contacts
                            ? RegraspMotion::make(from, to, mapping, interpolation, "from/to", problem)
                            : RegraspMotion::make(std::move(from), std::move(to), mapping, interpolation, "from/to")};
}

// The least ε over the regrasp's stages in `order` (sequential), `lost` the witness of its answer.
json motion_quality_json(const Checker& checker, const RegraspRequest& r, const std::optional<Order>& order,
                         const std::optional<Witness>& lost) {
  const std::optional<MotionQuality> quality =
      checker.motion_quality(regrasp_stages(r.motion, r.method, order), lost ? &*lost : nullptr);
  if (!quality) quality_not_certified(checker);
  json out = quality_to_json(*quality);
  if (order) out["order"] = *order;
  return out;
}

// A sequential regrasp in every order: the quality of the order its answer shows (shown_order).
json all_orders_quality_json(const Checker& checker, const RegraspRequest& r, const SequentialAnswer& a) {
  return motion_quality_json(checker, r, shown_order(a), a.valid_orders.empty() ? a.witness : std::nullopt);
}

// The answer of a parallel regrasp or of one order: "verdict" (the stage's, or with a collision
// answer's), "order"?, and its witness, certificate or degeneracy.
void write_stage_answer(JsonSink& out, const RegraspRequest& r, const RegraspAnswer& a, Verdict verdict) {
  out.field("verdict", to_string(verdict));
  if (r.order) out.field("order", *r.order);
  write_proof(out, a);
}

}  // namespace

Oracle::Oracle(const Backend& backend, double sd, OracleLimits limits)
    : backend_(backend), sd_(sd), limits_(limits), problems_(limits.cache_bytes) {
  if (!(sd > 0 && std::isfinite(sd))) throw InputError("sd: the sample distance must be a positive finite number");
}

json Oracle::motion_json(const MotionClearance& m, const MotionCertificate& certificate) {
  json out{{"verdict", to_string(motion_verdict(m))}};
  add_motion_answer_to_json(out, m, &certificate);
  return out;
}

json Oracle::motion_answer(const MotionValidator& motions, const Environment& environment, const BodyMotion& motion) {
  MotionCertificate certificate;
  const MotionClearance m = motions.check_motion(environment, motion, &certificate);
  return motion_json(m, certificate);
}

namespace {

// A JSON value's cache key: an injective binary encoding (a tag byte, numbers as their 8 bytes,
// strings and lists with their lengths), so that equal values and only they share a key. Written
// as text, a polygon of 200 vertices cost 14 µs a line in shortest-double printing alone.
void append_key(std::string& out, const json& v) {
  const auto raw = [&](const auto& x) { out.append(reinterpret_cast<const char*>(&x), sizeof x); };
  const auto length = [&](char tag, std::size_t n) {
    out += tag;
    raw(static_cast<std::uint64_t>(n));
  };
  switch (v.type()) {
    case json::value_t::number_float:
      out += 'd', raw(v.get<double>());
      return;
    case json::value_t::number_integer:
      out += 'i', raw(v.get<std::int64_t>());
      return;
    case json::value_t::number_unsigned:
      out += 'u', raw(v.get<std::uint64_t>());
      return;
    case json::value_t::string:
      length('s', v.get_ref<const std::string&>().size());
      out += v.get_ref<const std::string&>();
      return;
    case json::value_t::array:
      length('[', v.size());
      for (const json& item : v) append_key(out, item);
      return;
    case json::value_t::object:
      length('{', v.size());
      for (auto it = v.begin(); it != v.end(); ++it) {
        length('s', it.key().size());
        out += it.key();
        append_key(out, it.value());
      }
      return;
    default:  // null, booleans (and nothing else a parsed query holds)
      out += v.dump();
  }
}

}  // namespace

ProblemCache::Entry& Oracle::entry(const json& polygon, const json& radius) {
  std::string key;
  append_key(key, polygon);
  append_key(key, radius);
  return problems_.find_or_build(key, [&] {
    Bound bound{std::make_unique<Problem>(problem_from_json(polygon, radius, limits_.max_digits)), nullptr, nullptr};
    bound.checker = backend_.checker(*bound.problem);
    bound.motions = bound.checker->motion_validator(sd_);
    return bound;
  });
}

json Oracle::answer(const json& q) {
  JsonValueSink out;
  answer_into(q, out);
  return out.take();
}

void Oracle::answer_into(const json& q, JsonSink& out) {
  if (!q.is_object()) throw InputError("a query must be a JSON object");
  if (q.contains("id") && !q["id"].is_string()) throw InputError("id: expected a string");
  const std::string query = string_field(q, "query", "");
  if (query != "grasp" && query != "regrasp" && query != "move")
    throw InputError(q.contains("query")
                         ? "query: \"" + query + "\" is not a query; use \"grasp\", \"regrasp\" or \"move\""
                         : "missing field \"query\" (\"grasp\", \"regrasp\" or \"move\")");
  check_fields(q, query == "grasp"  ? std::span<const std::string_view>(kGraspFields)
                  : query == "move" ? std::span<const std::string_view>(kMoveFields)
                                    : std::span<const std::string_view>(kRegraspFields));
  check_number_sizes(q, limits_.max_digits);
  ProblemCache::Entry& entry = this->entry(required(q, "polygon"), required(q, "radius"));
  // A checker builds some of its parts when first asked a kind of query: what that kept is
  // measured once per kind (ProblemCache).
  const unsigned kind = query == "grasp" ? 1u : query == "move" ? 2u : q.contains("environment") ? 4u : 8u;
  if (entry.measured & kind) return answer_checked(q, query, entry.bound, out);
  const std::size_t before = ProblemCache::heap_bytes();
  answer_checked(q, query, entry.bound, out);
  problems_.grew(entry, kind,
                 static_cast<std::ptrdiff_t>(ProblemCache::heap_bytes()) - static_cast<std::ptrdiff_t>(before));
}

void Oracle::answer_checked(const json& q, const std::string& query, const Bound& bound, JsonSink& out) {
  const Checker& checker = *bound.checker;
  const Problem& problem = checker.problem();
  out.begin_object();
  out.key("id");
  if (q.contains("id"))
    out.string(q["id"].get_ref<const std::string&>());
  else
    out.null();
  out.field("backend", checker.name());
  if (query == "move" || q.contains("environment")) {
    if (!bound.motions->continuous()) out.field("sd", sd_);
  }
  if (query == "grasp") {
    const bool quality = wants_quality(q);
    const Grasp grasp = grasp_from_json(required(q, "grasp"), problem, "grasp");
    write_grasp_answer(out, checker.check_grasp(grasp));
    if (quality) out.field("quality", grasp_quality_json(checker, grasp));
  } else if (query == "move")
    answer_move(q, *bound.motions, out);
  else
    answer_regrasp(q, bound, out);
  out.end_object();
}

void Oracle::answer_move(const json& q, const MotionValidator& motions, JsonSink& out) {
  const Grasp grasp = grasp_from_json(required(q, "grasp"), motions.problem().polygon, "grasp");
  if (!all_parameters(grasp)) throw InputError("grasp: a move takes its fingers as parameters, not exact contacts");
  const Environment environment = environment_from_query(required(q, "environment"), "environment");
  const std::string rotation = string_field(q, "rotation", "direct");
  if (rotation != "direct" && rotation != "shortest")
    throw InputError("rotation: \"" + rotation + "\" is not a rotation; use \"direct\" or \"shortest\"");
  const BodyMotion motion =
      BodyMotion::move(placement_from_json(required(q, "from"), "from"), placement_from_json(required(q, "to"), "to"),
                       parameter_values(grasp), rotation == "direct" ? Interpolation::direct : Interpolation::shortest);
  const json answer = motion_answer(motions, environment, motion);
  for (const auto& [key, value] : answer.items()) out.field(key, value);
}

void Oracle::answer_regrasp(const json& q, const Bound& bound, JsonSink& out) {
  const Checker& checker = *bound.checker;
  // Among obstacles a regrasp is asked at a placement; both fields or neither.
  std::optional<Environment> environment;
  std::optional<Placement> placement;
  if (q.contains("environment") != q.contains("placement"))
    throw InputError(q.contains("environment")
                         ? "missing field \"placement\" (a regrasp among obstacles is made at one)"
                         : "missing field \"environment\" (a placement places the body among obstacles)");
  if (q.contains("environment")) {
    environment.emplace(environment_from_query(q["environment"], "environment"));
    placement = placement_from_json(q["placement"], "placement");
  }
  const bool quality = wants_quality(q);
  const RegraspRequest r = regrasp_request(q, checker.problem(), environment.has_value());
  out.field("method", to_string(r.method));
  out.field("mapping", r.mapping);
  if (r.method == Method::parallel || r.order) {
    const RegraspAnswer a =
        r.method == Method::parallel ? checker.check_parallel(r.motion) : checker.check_sequential(r.motion, *r.order);
    if (quality) out.field("quality", motion_quality_json(checker, r, r.order, a.witness));
    Verdict verdict = a.verdict;
    if (environment) {
      MotionCertificate certificate;
      const MotionClearance m = bound.motions->check_motion(
          *environment, BodyMotion::regrasp(*placement, regrasp_stages(r.motion, r.method, r.order)), &certificate);
      out.field("collision", motion_json(m, certificate));
      verdict = both_hold(a.verdict, motion_verdict(m));
    }
    write_stage_answer(out, r, a, verdict);
    return;
  }
  const SequentialAnswer a = checker.check_all_orders(r.motion);
  write_proof(out, a);
  if (quality) out.field("quality", all_orders_quality_json(checker, r, a));
  if (environment) return answer_orders(*bound.motions, *environment, *placement, r.motion, a, out);
  out.field("verdict", to_string(a.verdict));
  out.field("valid_orders", a.valid_orders);
}

void Oracle::answer_orders(const MotionValidator& motions, const Environment& environment, const Placement& placement,
                           const RegraspMotion& motion, const SequentialAnswer& a, JsonSink& out) {
  // The orders' collisions decided together (the parts' sweeps do not depend on the order).
  std::vector<Order> free_orders;
  bool undecided = false;
  json per_order = json::array();
  std::vector<MotionCertificate> certificates;
  const std::vector<MotionClearance> answers =
      motions.check_orders_motion(environment, placement, motion, a.valid_orders, &certificates);
  for (std::size_t k = 0; k < a.valid_orders.size(); ++k) {
    const Verdict v = motion_verdict(answers[k]);
    if (v == Verdict::valid) free_orders.push_back(a.valid_orders[k]);
    undecided |= v == Verdict::degenerate;
    json c = motion_json(answers[k], certificates[k]);
    c["order"] = a.valid_orders[k];
    per_order.push_back(std::move(c));
  }
  out.field("collision", json{{"orders", per_order}});
  out.field("valid_orders", free_orders);
  out.field("verdict", to_string(a.verdict != Verdict::valid ? a.verdict
                                 : !free_orders.empty()      ? Verdict::valid
                                 : undecided                 ? Verdict::degenerate
                                                             : Verdict::invalid));
}

namespace {

// A quantity as {"value", "enclosure"}; the enclosure only where the checker gives one.
json quantity(double value, const std::string& enclosure) {
  json out{{"value", value}};
  if (!enclosure.empty()) out["enclosure"] = enclosure;
  return out;
}
json point(const std::array<double, 2>& value, const std::array<std::string, 2>& enclosure) {
  json out{{"value", value}};
  if (!enclosure[0].empty()) out["enclosure"] = enclosure;
  return out;
}

json report_to_json(const StateReport& r, const Problem& problem) {
  json out;
  out["radius"] = quantity(problem.radius, r.radius_enclosure);
  out["L"] = quantity(problem.boundary.length(), r.length_enclosure);
  if (r.precision > 0) out["precision"] = r.precision;
  json fingers = json::array();
  for (int i = 0; i < 4; ++i) {
    const StateReport::Finger& f = r.fingers[i];
    json one{{"finger", i}, {"feature", (f.on_arc ? "arc " : "edge ") + std::to_string(f.index)}};
    if (f.parameter) one["parameter"] = *f.parameter;
    one["contact"] = point(f.contact, f.contact_enclosure);
    one["normal"] = point(f.normal, f.normal_enclosure);
    one["centre"] = point(f.centre, f.centre_enclosure);
    one["wrench"] = f.wrench;
    if (!f.contacts.empty()) {
      json contacts = json::array();
      for (const StateReport::Finger::Contact& c : f.contacts)
        contacts.push_back({{"feature", (c.on_arc ? "arc " : "edge ") + std::to_string(c.index)},
                            {"contact", point(c.contact, c.contact_enclosure)},
                            {"normal", point(c.normal, c.normal_enclosure)},
                            {"wrench", c.wrench}});
      one["contacts"] = std::move(contacts);
    }
    fingers.push_back(std::move(one));
  }
  out["fingers"] = std::move(fingers);
  json mu = json::array(), margins = json::array();
  for (int k = 0; k < 4; ++k) mu.push_back(quantity(r.cofactor[k], r.cofactor_enclosure[k]));
  for (int p = 0; p < 6; ++p) {
    json m = quantity(r.margin[p], r.margin_enclosure[p]);
    m["fingers"] = kFingerPairs[p];
    margins.push_back(std::move(m));
  }
  out["cofactors"] = std::move(mu);
  out["margins"] = std::move(margins);
  return out;
}

// The thesis rule's key for each of the 24 mappings (docs/model.md §6): the largest and the
// summed travel |δ_i| (exact, shown in double) and whether the cyclic order is kept.
json mapping_candidates(const RegraspRequest& r) {
  const Grasp from = r.motion.start(), to = r.motion.target();
  json out = json::array();
  for (const Permutation& pi : all_permutations()) {
    Rational largest(0), sum(0);
    for (int i = 0; i < 4; ++i) {
      const Rational d = abs(signed_travel(from[i].parameter().exact, to[pi[i]].parameter().exact, r.interpolation));
      largest = std::max(largest, d);
      sum += d;
    }
    out.push_back({{"mapping", pi},
                   {"largest", to_double(largest)},
                   {"sum", to_double(sum)},
                   {"keeps_cyclic_order", keeps_cyclic_order(from, to, pi)}});
  }
  return out;
}

// Where an invalid regrasp's failure lies, around its witness (`regrasp explain`, docs/cli.md):
// bisected from the witness's failing instant towards each end of its stage, 20 halvings each,
// every instant decided as a static grasp by the checker. The state is valid at `holds` and
// invalid at `fails`, which bracket the witness's instant: the stretch of failure that holds it
// lies inside the `holds` instants, each of its ends within 2^-20 of the stage of a `fails`
// instant (exact texts, and as doubles). `holds` is null where the stage's end itself fails
// (`fails` is then that end), or where the end is undecided (`fails` is then the witness's
// instant). A sign-change witness whose own state is valid brackets its zero by its two
// instants instead; a touch at an irrational instant (`root_of`) is given as that instant.
json failing_interval(const Checker& checker, const Stage& stage, const Witness& witness) {
  const Rational& at = witness.t_exact;
  auto verdict = [&](const Rational& u) { return checker.check_grasp(stage.at(u)).verdict; };
  json out{{"stage", witness.stage}};
  if (verdict(at) != Verdict::invalid) {
    if (witness.sign_change) out["zero_between"] = {to_string(witness.sign_change->t_exact), to_string(at)};
    if (witness.root_of) out["touch_at"] = witness_to_json(witness)["root_of"];
    return out;
  }
  json holds = json::array(), fails = json::array(), holds_t = json::array(), fails_t = json::array();
  for (const Rational& end : {Rational(0), Rational(1)}) {
    if (const Verdict v = verdict(end); v != Verdict::valid) {
      const Rational& failing = v == Verdict::invalid ? end : at;
      holds.push_back(nullptr), holds_t.push_back(nullptr);
      fails.push_back(to_string(failing)), fails_t.push_back(failing.get_d());
      continue;
    }
    Rational valid = end, invalid = at;
    for (int k = 0; k < 20; ++k) {
      const Rational middle = (valid + invalid) / 2;
      const Verdict v = verdict(middle);
      if (v == Verdict::degenerate) break;
      (v == Verdict::valid ? valid : invalid) = middle;
    }
    holds.push_back(to_string(valid)), holds_t.push_back(valid.get_d());
    fails.push_back(to_string(invalid)), fails_t.push_back(invalid.get_d());
  }
  out["holds"] = std::move(holds);
  out["fails"] = std::move(fails);
  out["holds_t"] = std::move(holds_t);  // the same instants as doubles, to read
  out["fails_t"] = std::move(fails_t);
  return out;
}

}  // namespace

json Oracle::explain_grasp(const json& q, const json& plain) {
  json answer = this->answer(plain);
  const Checker& checker = *bound(q["polygon"], q["radius"]).checker;
  const Problem& problem = checker.problem();
  json out{{"id", q.value("id", json())}, {"backend", checker.name()}, {"query", "grasp"}};
  const Grasp grasp = grasp_from_json(q["grasp"], problem, "grasp");
  out.update(report_to_json(checker.explain_state(grasp), problem));
  if (const std::optional<GraspQuality> quality = checker.grasp_quality(grasp))
    out["quality"] = quality_to_json(*quality);
  answer.erase("id");
  answer.erase("backend");
  out["answer"] = std::move(answer);
  return out;
}

json Oracle::explain(const json& q) {
  if (!q.is_object()) throw InputError("a query must be a JSON object");
  const std::string query = string_field(q, "query", "");
  if (query != "grasp" && query != "regrasp")
    throw InputError(q.contains("query")
                         ? "query: explain takes a \"grasp\" or a \"regrasp\" query, not \"" + query + "\""
                         : "missing field \"query\" (\"grasp\" or \"regrasp\")");
  if (q.contains("environment") || q.contains("placement"))
    throw InputError("environment: explain takes a regrasp without obstacles");
  check_number_sizes(q, limits_.max_digits);
  // The query itself, answered as `check` answers it (every field checked there), then its
  // state; `t` and `stage` belong to explain alone.
  json plain = q;
  plain.erase("t");
  plain.erase("stage");
  if (query == "grasp" && (q.contains("t") || q.contains("stage")))
    throw InputError(std::string(q.contains("t") ? "t" : "stage") + ": a grasp has no instant");
  if (query == "grasp") return explain_grasp(q, plain);
  if (!q.contains("t")) return explain_regrasp(at_witness(q, plain), plain);
  return explain_regrasp(q, plain);
}

json Oracle::at_witness(const json& q, const json& plain) {
  if (q.contains("stage")) throw InputError("stage: give the instant \"t\" with it");
  const json decided = answer(plain);
  const std::string verdict = decided.value("verdict", "");
  if (verdict != "invalid" || !decided.contains("witness"))
    throw InputError("missing field \"t\" (the instant of the stage to explain, in [0, 1]): the regrasp is " + verdict +
                     ", so there is no witness's instant to take");
  const json& w = decided["witness"];
  json at = q;
  at["t"] = w["t_exact"];
  at["stage"] = w["stage"];
  if (!q.contains("order") && w.contains("order")) at["order"] = w["order"];
  return at;
}

json Oracle::explain_regrasp(const json& q, const json& plain) {
  // A regrasp: checked as `check` checks it and decided once; its answer is written as `check`
  // writes it, and its witness bounds the failing interval.
  const std::string query = "regrasp";
  if (q.contains("id") && !q["id"].is_string()) throw InputError("id: expected a string");
  check_fields(plain, kRegraspFields);
  const Checker& checker = *bound(required(q, "polygon"), required(q, "radius")).checker;
  const Problem& problem = checker.problem();
  json out{{"id", q.value("id", json())}, {"backend", checker.name()}, {"query", query}};
  const RegraspRequest r = regrasp_request(q, problem, false);
  if (r.method == Method::sequential && !r.order)
    throw InputError("order: explain takes a sequential regrasp in one order (its stages depend on it)");
  const RegraspAnswer decided =
      r.method == Method::parallel ? checker.check_parallel(r.motion) : checker.check_sequential(r.motion, *r.order);
  json answer{{"method", to_string(r.method)}, {"mapping", r.mapping}};
  JsonValueSink into_answer(answer);
  write_stage_answer(into_answer, r, decided, decided.verdict);
  if (wants_quality(q)) answer["quality"] = motion_quality_json(checker, r, r.order, decided.witness);
  const Rational t = rational_from_json(q["t"], "t");
  if (sgn(t) < 0 || t > 1) throw InputError("t: " + to_string(t) + " is not in [0, 1]");
  long stage_index = 0;
  if (q.contains("stage")) {
    stage_index = static_cast<long>(integer_from_json(q["stage"], "stage", "an integer"));
    const long stages = r.method == Method::parallel ? 1 : 4;
    if (stage_index < 0 || stage_index >= stages)
      throw InputError("stage: " + std::to_string(stage_index) + " is not a stage of this regrasp (" +
                       (stages > 1 ? "a sequential one has stages 0-3" : "a parallel one has stage 0 only") + ")");
  }
  const std::vector<Stage> stages = regrasp_stages(r.motion, r.method, r.order);
  const Grasp state = stages[static_cast<std::size_t>(stage_index)].at(t);
  out["method"] = to_string(r.method);
  if (r.order) out["order"] = *r.order;
  out["stage"] = stage_index;
  out["t"] = to_string(t);
  out.update(report_to_json(checker.explain_state(state), problem));
  if (const std::optional<GraspQuality> quality = checker.grasp_quality(state))
    out["quality"] = quality_to_json(*quality);
  json mapping{{"rule", to_string(r.contacts ? MappingRule::given : r.rule)}, {"chosen", r.mapping}};
  if (!r.contacts) mapping["candidates"] = mapping_candidates(r);
  out["mapping"] = std::move(mapping);
  if (decided.verdict == Verdict::invalid && decided.witness)
    // The witness's stage is one of the stages above: a sequential query here gives its order.
    out["failing_interval"] =
        failing_interval(checker, stages.at(static_cast<std::size_t>(decided.witness->stage)), *decided.witness);
  out["answer"] = std::move(answer);
  return out;
}

LineAnswer Oracle::line(std::string_view text, std::int64_t number, const SinkResponder& respond) {
  LineAnswer answer = answer_json_line(text, number, respond);
  if (answer.out_of_memory && problems_.size() > 0) {
    // The kept problems may be what left too little: a line that fits alone is answered.
    problems_.clear();
    answer = answer_json_line(text, number, respond);
  }
  return answer;
}

LineAnswer Oracle::answer_line(std::string_view text, std::int64_t number) {
  // The answer written as text as it is made (json_sink.hpp), not as a JSON value first.
  return line(text, number, [this](const json& query, JsonSink& out) { answer_into(query, out); });
}

LineAnswer Oracle::explain_line(std::string_view text, std::int64_t number) {
  return line(text, number, [this](const json& query, JsonSink& out) { out.value(explain(query)); });
}

}  // namespace regrasp
