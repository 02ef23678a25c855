// Building a conformance suite (conformance_kit.cpp, docs/conformance.md): the cases kept with
// the exact answer and the sampled verdict, and the query forms the categories share. Private to
// lib/experiments (the non-convex categories live in conformance_nonconvex.cpp).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/experiments/conformance_kit.hpp"
#include "regrasp/io/builtin_data.hpp"
#include "regrasp/io/oracle.hpp"
#include "regrasp/model/input_error.hpp"
#include "regrasp/model/random.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace regrasp::conformance {

using nlohmann::json;

inline const char* const kBuiltins[] = {"P1", "P2", "P3", "P4"};

// A built-in polygon by its exact vertices: a suite is for other programs, which know no names.
inline json vertices_of(const char* name) {
  const Polygon polygon = *builtin_polygon(name);
  json out = json::array();
  for (const RationalPoint& v : polygon.exact_vertices()) out.push_back({to_string(v.x), to_string(v.y)});
  return out;
}

// The suite being built: each query answered by both backends, kept unless degenerate.
class SuiteBuilder {
 public:
  SuiteBuilder() : exact_oracle_(exact_), sampled_oracle_(sampled_) {}

  // A query's exact answer and sampled verdict, or nothing when it is refused as input.
  std::optional<std::pair<json, std::string>> answers(const json& query) {
    try {
      return std::pair<json, std::string>{exact_oracle_.answer(query),
                                          sampled_oracle_.answer(query)["verdict"].get<std::string>()};
    } catch (const InputError&) {
      return std::nullopt;
    }
  }
  // Keeps the case (named category-N) with its answers, unless degenerate; returns whether kept.
  bool keep(const std::string& category, json query, std::pair<json, std::string> answered) {
    // Compared as a string: GCC 12 sees a false array-bounds fault in json == const char* here.
    if (answered.first["verdict"].get<std::string>() == "degenerate") return false;
    query["id"] = answered.first["id"] = category + "-" + std::to_string(count_[category]++);
    cases_.push_back({category, std::move(query), std::move(answered.first), std::move(answered.second)});
    return true;
  }
  // Answers the query and keeps it (keep's rules).
  bool add(const std::string& category, const json& query) {
    auto answered = answers(query);
    return answered && keep(category, query, std::move(*answered));
  }
  int count(const std::string& category) { return count_[category]; }
  std::vector<ConformanceCase> take() { return std::move(cases_); }

 private:
  exact::ExactBackend exact_;
  sampled::SampledBackend sampled_{0.95};
  Oracle exact_oracle_, sampled_oracle_;
  std::map<std::string, int> count_;
  std::vector<ConformanceCase> cases_;
};

inline json grasp_query(const json& polygon, const json& radius, const json& grasp) {
  return {{"query", "grasp"}, {"polygon", polygon}, {"radius", radius}, {"grasp", grasp}};
}

inline json regrasp_query(const json& polygon, const json& radius, const json& from, const json& to,
                          const std::string& method, const std::string& mapping = "thesis") {
  return {{"query", "regrasp"}, {"polygon", polygon}, {"radius", radius},  {"method", method},
          {"from", from},       {"to", to},           {"mapping", mapping}};
}

// The categories of simple polygons (conformance_nonconvex.cpp), each as the others: up to `size`
// cases from the one stream.
void add_notch_crossings(SuiteBuilder& b, int size, Rng& rng);
void add_fingers_in_pockets(SuiteBuilder& b, int size, Rng& rng);
void add_two_contact_grasps(SuiteBuilder& b, int size, Rng& rng);

}  // namespace regrasp::conformance
