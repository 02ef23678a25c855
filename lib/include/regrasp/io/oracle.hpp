// The oracle in JSON: one query object in, one answer object out (the lines of `regrasp check`;
// docs/cli.md gives the schema). Grasp and regrasp queries, fingers as parameters or exact
// contacts, polygons given or built in.
#pragma once

#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "regrasp/decide/checker.hpp"

namespace regrasp {

class Oracle {
 public:
  explicit Oracle(const Checker& checker);
  /// The answer to one query: {"id", "backend", "verdict", ...}. A query that cannot be
  /// answered throws InputError (or nlohmann::json::exception for a field of the wrong type).
  nlohmann::json answer(const nlohmann::json& query);

 private:
  /// The problem of a query's polygon and radius. Kept by their JSON text: a query file usually
  /// asks many questions of one polygon (at most 65 are kept).
  const Problem& problem(const nlohmann::json& polygon, const nlohmann::json& radius);

  const Checker& checker_;
  std::map<std::string, std::unique_ptr<Problem>> problems_;
};

}  // namespace regrasp
