// The program's outputs against the golden files of tests/golden/ (cases.txt lists the runs):
// a change of the code that changes an output shows here, and is either a bug or is made on
// purpose together with new golden files (scripts/update-golden.sh).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "run_program.hpp"

namespace regrasp::test {
namespace {

namespace fs = std::filesystem;

struct GoldenCase {
  std::string name;
  bool compare_stdout = true;
  std::string arguments;
};

// Names the case in test listings (instead of its bytes).
void PrintTo(const GoldenCase& c, std::ostream* out) { *out << c.name; }

std::vector<GoldenCase> golden_cases() {
  std::vector<GoldenCase> cases;
  std::ifstream in(fs::path(REGRASP_GOLDEN_DIR) / "cases.txt");
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    GoldenCase c;
    std::string compare;
    if (!(fields >> c.name) || c.name[0] == '#') continue;
    fields >> compare;
    c.compare_stdout = compare == "all";
    std::getline(fields >> std::ws, c.arguments);
    cases.push_back(c);
  }
  return cases;
}

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

// The program's commit in an output, which changes with every commit, written as COMMIT:
// in JSON ("commit":"…") and in text ("(commit …)"). scripts/update-golden.sh writes the golden
// files so (its sed expressions are these).
std::string without_commit(std::string text) {
  // (By hand: std::regex trips GCC 12's maybe-uninitialized warning under the sanitizers.)
  const std::string key = "\"commit\":";
  for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + 1)) {
    const std::size_t open = text.find_first_not_of(' ', at + key.size());
    if (open == std::string::npos || text[open] != '"') continue;
    const std::size_t close = text.find('"', open + 1);
    if (close == std::string::npos) break;
    text.replace(open + 1, close - open - 1, "COMMIT");
  }
  const std::string prose = "(commit ";
  for (std::size_t at = text.find(prose); at != std::string::npos; at = text.find(prose, at + 1)) {
    const std::size_t close = text.find(')', at);
    if (close == std::string::npos) break;
    text.replace(at + prose.size(), close - at - prose.size(), "COMMIT");
  }
  return text;
}

// Every regular file under `root`, by its path relative to it.
std::map<std::string, std::string> files_under(const fs::path& root) {
  std::map<std::string, std::string> files;
  if (!fs::exists(root)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(root))
    if (entry.is_regular_file())
      files[fs::relative(entry.path(), root).string()] = without_commit(read_text(entry.path()));
  return files;
}

// The first line where two texts differ, for a readable failure.
std::string first_difference(const std::string& expected, const std::string& actual) {
  std::istringstream e(expected), a(actual);
  std::string le, la;
  for (int line = 1;; ++line) {
    const bool more_e = static_cast<bool>(std::getline(e, le));
    const bool more_a = static_cast<bool>(std::getline(a, la));
    if (!more_e && !more_a) return "no line differs (line endings or a final newline do)";
    if (!more_e || !more_a || le != la)
      return "line " + std::to_string(line) + ":\n  expected: " + (more_e ? le.substr(0, 300) : "<end>") +
             "\n  actual:   " + (more_a ? la.substr(0, 300) : "<end>");
  }
}

class GoldenOutput : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(GoldenOutput, IsByteIdenticalToTheGoldenFiles) {
  const GoldenCase& c = GetParam();
  const fs::path golden = fs::path(REGRASP_GOLDEN_DIR) / c.name;
  const fs::path dir = scratch("golden_" + c.name);
  fs::create_directories(dir / "out");
  const std::string arguments =
      replace_all(replace_all(c.arguments, "{data}", REGRASP_TEST_DATA), "{out}", (dir / "out").string());
  const ProgramRun run = run_regrasp(arguments);

  EXPECT_EQ(std::to_string(run.status) + "\n", read_text(golden / "status")) << run.err;
  if (c.compare_stdout) {
    const std::string expected = read_text(golden / "stdout"), actual = without_commit(run.out);
    EXPECT_TRUE(actual == expected) << "stdout differs at " << first_difference(expected, actual);
  }
  const auto expected_files = files_under(golden / "files");
  const auto actual_files = files_under(dir / "out");
  for (const auto& [name, text] : expected_files) {
    const auto it = actual_files.find(name);
    if (it == actual_files.end()) {
      ADD_FAILURE() << name << " was not written";
      continue;
    }
    EXPECT_TRUE(it->second == text) << name << " differs at " << first_difference(text, it->second);
  }
  for (const auto& [name, text] : actual_files)
    EXPECT_TRUE(expected_files.count(name)) << name << " was written but has no golden file";
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Cases, GoldenOutput, ::testing::ValuesIn(golden_cases()),
                         [](const ::testing::TestParamInfo<GoldenCase>& param) { return param.param.name; });

TEST(GoldenOutput, TheManifestListsCasesThatAllHaveGoldenFiles) {
  const auto cases = golden_cases();
  EXPECT_GE(cases.size(), 20u);
  for (const GoldenCase& c : cases) {
    EXPECT_TRUE(fs::exists(fs::path(REGRASP_GOLDEN_DIR) / c.name / "status")) << c.name;
    EXPECT_EQ(fs::exists(fs::path(REGRASP_GOLDEN_DIR) / c.name / "stdout"), c.compare_stdout) << c.name;
  }
}

}  // namespace
}  // namespace regrasp::test
