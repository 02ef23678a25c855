// `regrasp check`: the oracle. One JSON query per line in, one JSON answer per line out.
#include <fstream>
#include <iostream>
#include <map>
#include <set>

#include "cli_common.hpp"
#include "commands.hpp"
#include "regrasp/model/input_error.hpp"
#include "regrasp/io/builtin_data.hpp"
#include "regrasp/model/feasibility.hpp"
#include "regrasp/io/json_format.hpp"

namespace regrasp::cli {
namespace {

using nlohmann::json;

const std::set<std::string> kGraspFields{"id", "polygon", "radius", "query", "grasp"};
const std::set<std::string> kRegraspFields{"id", "polygon", "radius", "query", "method", "from", "to",
                                           "order", "mapping", "interpolation"};

const json& required(const json& q, const char* field) {
  if (!q.contains(field)) throw InputError(std::string("missing field \"") + field + "\"");
  return q[field];
}

std::string string_field(const json& q, const char* field, const char* fallback) {
  if (!q.contains(field)) return fallback;
  if (!q[field].is_string()) throw InputError(std::string(field) + ": expected a string");
  return q[field].get<std::string>();
}

// Problems are cached by their JSON text: a query file usually asks many questions of one polygon.
class ProblemCache {
 public:
  const Problem& get(const json& polygon, const json& radius) {
    std::string key = polygon.dump() + '|' + radius.dump();
    if (auto it = cache_.find(key); it != cache_.end()) return *it->second;
    if (cache_.size() > 64) cache_.clear();
    auto p = std::make_unique<Problem>(make(polygon, radius));
    return *cache_.emplace(std::move(key), std::move(p)).first->second;
  }

 private:
  static Problem make(const json& polygon, const json& radius) {
    ConvexPolygon poly = [&] {
      if (polygon.is_string()) {
        auto builtin = builtin_polygon(polygon.get<std::string>());
        if (!builtin) throw InputError("polygon: \"" + polygon.get<std::string>() + "\" is not a built-in polygon (P1-P4)");
        return std::move(*builtin);
      }
      return ConvexPolygon(vertices_from_json(polygon, "polygon"));
    }();
    if (radius.is_object()) {
      if (radius.size() != 1 || !radius.contains("factor"))
        throw InputError("radius: an object must be {\"factor\": K}, meaning r = d_P / K");
      return Problem(std::move(poly), FingerRadius::relative(rational_from_json(radius["factor"], "radius.factor")));
    }
    return Problem(std::move(poly), FingerRadius::absolute(rational_from_json(radius, "radius")));
  }
  std::map<std::string, std::unique_ptr<Problem>> cache_;
};

json witness_json(const Witness& w) {
  json out{{"stage", w.stage}, {"t", w.t}, {"t_exact", w.t_exact}, {"reason", to_string(w.reason)}};
  if (w.reason == FailureReason::form_closure)
    out["cofactor"] = w.cofactor;
  else
    out["fingers"] = w.fingers;
  if (w.order) out["order"] = *w.order;
  if (!w.enclosure.empty()) {
    out["enclosure"] = w.enclosure;
    out["precision"] = w.precision;
  }
  return out;
}

json certificate_json(const Certificate& c) {
  json stages = json::array();
  for (const CertifiedStage& s : c.stages) {
    json ranges = json::array();
    for (const auto& r : s.ranges) ranges.push_back({to_string(Rational(r[0])), to_string(Rational(r[1]))});
    stages.push_back({{"stage", s.stage}, {"cofactor_sign", s.cofactor_sign}, {"distances", "above 2r"},
                      {"precision", s.precision}, {"ranges", ranges}});
  }
  json out{{"stages", stages}};
  if (c.order) out["order"] = *c.order;
  return out;
}

json degeneracy_json(const Degeneracy& d) {
  json out{{"stage", d.stage}, {"t_range", {d.t0, d.t1}}, {"condition", d.condition}, {"precision", d.precision},
           {"enclosure", d.enclosure}};
  if (d.order) out["order"] = *d.order;
  out["zero_nearby"] = d.nearby_finger < 0 ? json()
                                           : json{{"finger", d.nearby_finger}, {"within", "2^-" + std::to_string(d.nearby_bits)}};
  return out;
}

// The certified backend's extra fields, shared by every kind of answer.
template <class Answer>
void add_proof(json& out, const Answer& a) {
  if (a.witness) out["witness"] = witness_json(*a.witness);
  if (a.certificate) out["certificate"] = certificate_json(*a.certificate);
  if (a.degeneracy) out["degenerate"] = degeneracy_json(*a.degeneracy);
}

void check_fields(const json& q, const std::set<std::string>& allowed) {
  for (const auto& [key, value] : q.items())
    if (!allowed.count(key)) throw InputError("unknown field \"" + key + "\"");
}

json answer(const json& q, const Checker& checker, ProblemCache& cache) {
  if (!q.is_object()) throw InputError("a query must be a JSON object");
  if (q.contains("id") && !q["id"].is_string()) throw InputError("id: expected a string");
  const std::string query = string_field(q, "query", "");
  if (query != "grasp" && query != "regrasp")
    throw InputError(q.contains("query") ? "query: \"" + query + "\" is not a query; use \"grasp\" or \"regrasp\""
                                         : "missing field \"query\" (\"grasp\" or \"regrasp\")");
  check_fields(q, query == "grasp" ? kGraspFields : kRegraspFields);
  const Problem& problem = cache.get(required(q, "polygon"), required(q, "radius"));
  json out{{"id", q.value("id", json())}, {"backend", checker.name()}};
  if (query == "grasp") {
    const json& fingers = required(q, "grasp");
    const GraspAnswer a = has_exact_contacts(fingers)
                              ? checker.check_contacts(problem, contacts_from_json(fingers, problem.polygon, "grasp"))
                              : checker.check_grasp(problem, grasp_from_json(fingers, "grasp"));
    out["verdict"] = to_string(a.verdict);
    out["form_closure"] = a.form_closure_decided ? json(a.form_closure) : json();
    out["feasible"] = a.feasible_decided ? json(a.feasible) : json();
    if (a.degeneracy) out["degenerate"] = degeneracy_json(*a.degeneracy);
    if (a.failing_cofactor >= 0) out["failing_cofactor"] = a.failing_cofactor;
    if (a.overlapping_pair >= 0) out["overlapping_fingers"] = kFingerPairs[a.overlapping_pair];
    return out;
  }
  const Method method = parse_method(string_field(q, "method", ""), "method");
  std::optional<Order> order;
  if (q.contains("order")) {
    if (method != Method::sequential) throw InputError("order: only a sequential regrasp has an order");
    order = permutation_from_json(q["order"], "order");
  }
  out["method"] = to_string(method);
  auto regrasp_output = [&](const RegraspAnswer& a) {
    out["verdict"] = to_string(a.verdict);
    if (order) out["order"] = *order;
    add_proof(out, a);
    return out;
  };
  if (has_exact_contacts(required(q, "from")) || has_exact_contacts(required(q, "to"))) {
    // Between exact contacts each finger stands or moves within one edge, to the target given
    // in its place (contact_motion.hpp).
    if (string_field(q, "mapping", "given") != "given")
      throw InputError("mapping: a regrasp between exact contacts takes its targets in the given order (\"given\")");
    if (string_field(q, "interpolation", "shortest") != "shortest")
      throw InputError("interpolation: between exact contacts a finger moves within one edge (\"shortest\")");
    const ContactMotion motion =
        ContactMotion::make(contacts_from_json(required(q, "from"), problem.polygon, "from"),
                            contacts_from_json(required(q, "to"), problem.polygon, "to"), "from/to");
    out["mapping"] = Permutation{0, 1, 2, 3};
    if (method == Method::parallel || order) return regrasp_output(checker.check_contact_regrasp(problem, motion, method, order));
    const SequentialAnswer a = checker.check_contact_all_orders(problem, motion);
    out["verdict"] = to_string(a.verdict);
    out["valid_orders"] = a.valid_orders;
    add_proof(out, a);
    return out;
  }
  const Grasp from = grasp_from_json(required(q, "from"), "from");
  const Grasp to = grasp_from_json(required(q, "to"), "to");
  const MappingRule rule = parse_mapping_rule(string_field(q, "mapping", "given"), "mapping");
  const Interpolation interpolation = parse_interpolation(string_field(q, "interpolation", "shortest"), "interpolation");
  const Permutation pi = choose_mapping(from, to, interpolation, method, rule);
  const RegraspMotion motion = RegraspMotion::make(from, to, pi, interpolation);
  out["mapping"] = pi;
  if (method == Method::parallel || order)
    return regrasp_output(method == Method::parallel ? checker.check_parallel(problem, motion)
                                                     : checker.check_sequential(problem, motion, *order));
  const SequentialAnswer a = checker.check_all_orders(problem, motion);
  out["verdict"] = to_string(a.verdict);
  out["valid_orders"] = a.valid_orders;
  add_proof(out, a);
  return out;
}

bool blank(const std::string& line) { return line.find_first_not_of(" \t\r") == std::string::npos; }

}  // namespace

int check_command(int argc, char** argv) {
  po::options_description options("check options");
  add_backend_options(options);
  options.add_options()("input", po::value<std::string>()->default_value("-"), "JSON-lines file of queries ('-': stdin)");
  po::positional_options_description positional;
  positional.add("input", 1);
  auto vm = parse_subcommand(
      argc, argv, options, "regrasp check [options] [FILE]",
      "Answers one JSON query per input line with one JSON line, in order (blank lines are skipped).\n"
      "A query: {\"id\", \"polygon\" ([[x,y],...] or \"P1\"), \"radius\" (r or {\"factor\": K}),\n"
      "  \"query\": \"grasp\", \"grasp\": [s1,s2,s3,s4]}  or\n"
      "  \"query\": \"regrasp\", \"method\": \"parallel\"|\"sequential\", \"from\", \"to\",\n"
      "  optional \"order\" [i,j,k,l], \"mapping\" (\"given\"|\"thesis\"), \"interpolation\" (\"shortest\"|\"direct\")}.\n"
      "A finger may be an exact contact, {\"edge\": i, \"lambda\": l} or {\"vertex\": j, \"direction\": [dx, dy]}\n"
      "  (in a regrasp all eight, each finger standing or moving within one edge).\n"
      "Numbers may be exact strings (\"1/3\", \"0.1\"). A line that cannot be decided is answered with\n"
      "{\"id\", \"error\"}. Exit status: 0 every line answered, 1 some line was an error, 2 usage or\n"
      "unreadable input.",
      &positional);
  if (!vm) return kExitOk;
  const auto checker = checker_from_options(*vm);
  const std::string input = (*vm)["input"].as<std::string>();
  std::ifstream file;
  if (input != "-") {
    file.open(input);
    if (!file) throw UsageError("cannot read " + input);
  }
  std::istream& in = input == "-" ? std::cin : file;
  ProblemCache cache;
  int status = kExitOk;
  std::string line;
  std::int64_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (blank(line)) continue;
    json out;
    json q;
    try {
      try {
        q = json::parse(line);
      } catch (const json::exception& e) {
        throw InputError("line " + std::to_string(number) + ": not valid JSON: " + e.what());
      }
      out = answer(q, *checker, cache);
    } catch (const json::exception& e) {
      out = {{"id", q.is_object() && q.contains("id") ? q["id"] : json()}, {"error", std::string("malformed query: ") + e.what()}};
      status = kExitInvalidInput;
    } catch (const InputError& e) {
      json id = q.is_object() && q.contains("id") ? q["id"] : json();
      out = {{"id", id}, {"error", e.what()}};
      status = kExitInvalidInput;
    }
    std::cout << out.dump() << '\n';
  }
  if (in.bad()) throw UsageError("error reading " + input);
  std::cout.flush();
  return status;
}

}  // namespace regrasp::cli
