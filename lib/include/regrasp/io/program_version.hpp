// The program that made an output: its version and the git commit it was built from, recorded in
// `regrasp --version`, `graph --json`, study files and reports, so that an answer can be traced
// to the program that gave it (docs/cli.md).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace regrasp {

/// The project's version (CMakeLists.txt), e.g. "0.1.0".
std::string_view program_version();
/// The commit built from: 40 hex digits, "-dirty" appended when tracked files differed from it;
/// "unknown" when built outside a git checkout.
std::string_view program_commit();

/// {"name": "regrasp", "version": …, "commit": …}.
inline nlohmann::json program_json() {
  return {{"name", "regrasp"}, {"version", std::string(program_version())}, {"commit", std::string(program_commit())}};
}
/// "regrasp 0.1.0 (commit …)".
inline std::string program_text() {
  return "regrasp " + std::string(program_version()) + " (commit " + std::string(program_commit()) + ")";
}

}  // namespace regrasp
