// The built-in data files (examples/data: polygons, environments) as JSON, for the unit tests
// that check what a built-in's description says. REGRASP_DATA_DIR is set by tests/CMakeLists.txt.
#pragma once

#include <nlohmann/json.hpp>

#include <fstream>
#include <string>

namespace regrasp::test {

inline nlohmann::json builtin_data(const std::string& file) {
  std::ifstream in(std::string(REGRASP_DATA_DIR) + "/" + file);
  return nlohmann::json::parse(in);
}

}  // namespace regrasp::test
