// The conformance kit (docs/conformance.md): a graded suite of oracle queries with the exact
// backend's answers, by category, for scoring another implementation; and the scorecard of
// another program's answers to it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace regrasp {

/// One case: its category, the query (a `check` line, with its "id") and the exact backend's
/// answer to it, and the sampled backend's verdict (what the thesis's sampling says: at overlap
/// o = 0.95, or for a move among obstacles at sample distance sd = 0.1).
struct ConformanceCase {
  std::string category;
  nlohmann::json query;
  nlohmann::json answer;
  std::string sampled;
};

/// The suite's version, in its manifest: raised whenever a category is added or a seed's cases
/// change, so that a suite on disk says which generator it is (tests/data/conformance/suite/ is
/// the committed one, and a test fails when the generator no longer makes it).
inline constexpr int kConformanceSuiteVersion = 6;

/// The categories, in the order the suite holds them, each with what it tests.
const std::vector<std::pair<std::string, std::string>>& conformance_categories();

/// Up to `size` cases of every category from `seed` (a category built from a fixed construction
/// may give fewer; the manifest says how many). No case's exact answer is `degenerate`. The
/// same seed and size give the same suite. `progress(done, total)` counts categories.
std::vector<ConformanceCase> generate_conformance_suite(std::uint64_t seed, int size,
                                                        const std::function<void(int, int)>& progress = {});

/// A suite's three files as texts: cases.jsonl (the queries), expected.jsonl ({"id", "category",
/// "verdict", "sampled095" or for a move "sampled_sd01", "answer"}) and manifest.json (program,
/// seed, size, the categories with their descriptions and counts).
struct ConformanceSuiteFiles {
  std::string cases, expected, manifest;
};
ConformanceSuiteFiles conformance_suite_files(const std::vector<ConformanceCase>& suite, std::uint64_t seed, int size);

/// Writes the suite's files into DIR (created), each whole or not at all (the program writes the
/// three as one set: output_files.hpp).
void write_conformance_suite(const std::vector<ConformanceCase>& suite, const std::filesystem::path& dir,
                             std::uint64_t seed, int size);

/// The suite of `files`, read by the strict reader and validated: every case's query and expected
/// answer, no id twice, the manifest's counts those of the cases. InputError naming the file
/// (under `dir`, for messages) and line otherwise.
std::vector<ConformanceCase> conformance_suite_from_files(const ConformanceSuiteFiles& files,
                                                          const std::filesystem::path& dir);

/// The suite in DIR, read back as conformance_suite_from_files reads it (InputError also for a
/// file that cannot be read: missing, a directory, a read error).
std::vector<ConformanceCase> read_conformance_suite(const std::filesystem::path& dir);

/// How another program's answers compare, per category and in all.
struct ConformanceScore {
  struct Counts {
    int cases = 0, agreed = 0, false_accepts = 0, false_rejects = 0, undecided = 0, missing = 0, malformed = 0;
  };
  std::map<std::string, Counts> by_category;
  Counts total;
  /// The disagreements, false accepts first, each with its query as a ready `check` line.
  struct Disagreement {
    std::string id, category, kind, expected, answered, line;
  };
  std::vector<Disagreement> worst;
  /// Answer lines that could not be scored: not readable by the strict reader or not an object
  /// with a string "id" (their numbers, 1-based), an id no case has, an id answered more than
  /// once (its case counts as malformed, the answers being in conflict).
  std::vector<std::int64_t> malformed_lines;
  std::vector<std::string> unknown_ids, repeated_ids;
  /// Every case agreed, and every answer line was one case's only answer.
  bool all_agree() const {
    return total.agreed == total.cases && malformed_lines.empty() && unknown_ids.empty() && repeated_ids.empty();
  }
};

/// Scores `answers` (the lines of the other program's output: JSON objects with "id" and
/// "verdict", in any order, each read by the strict reader of `check`) against the suite. A
/// verdict is "valid" or "invalid" ("degenerate" counts as undecided, anything else as
/// malformed); a case without an answer is missing; lines that name no case, or a case twice,
/// are reported (ConformanceScore's malformed_lines, unknown_ids, repeated_ids).
ConformanceScore score_conformance(const std::vector<ConformanceCase>& suite, const std::vector<std::string>& answers);

/// The scorecard as Markdown (a table per category, then at most `worst` disagreements as
/// `check` lines) and as JSON.
std::string scorecard_markdown(const ConformanceScore& score, int worst = 20);
nlohmann::json scorecard_json(const ConformanceScore& score);

}  // namespace regrasp
