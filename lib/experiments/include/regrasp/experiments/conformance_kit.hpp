// The conformance kit (docs/conformance.md): a graded suite of oracle queries with the exact
// backend's answers, by category, for scoring another implementation (the scorecard:
// conformance_score.hpp), whole or a subset of its kinds and categories.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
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

/// What a case asks, for scoring a checker that answers some kinds only: "grasp", "parallel" or
/// "sequential" (a regrasp by its method, at a placement among obstacles too) or "move".
std::string conformance_kind(const nlohmann::json& query);
/// The kinds, in that order.
const std::vector<std::string>& conformance_kinds();

/// A part of a suite: its cases of these kinds and categories (an empty set takes every one).
struct ConformanceSubset {
  std::set<std::string> kinds, categories;
  bool whole() const { return kinds.empty() && categories.empty(); }
  bool holds(const ConformanceCase& c) const;
};
/// The subset named by two comma lists ("" for every kind or category), each name checked:
/// InputError naming the option, the name and the known ones otherwise.
ConformanceSubset conformance_subset(const std::string& kinds, const std::string& categories);
/// The cases of `suite` that `subset` holds, in order.
std::vector<ConformanceCase> cases_of(const std::vector<ConformanceCase>& suite, const ConformanceSubset& subset);

/// A suite's three files as texts: cases.jsonl (the queries), expected.jsonl ({"id", "category",
/// "verdict", "sampled095" or for a move "sampled_sd01", "answer"}) and manifest.json (program,
/// seed, size, the categories with their descriptions and counts, and for a suite drawn as a
/// subset its "subset": the kinds and categories named).
struct ConformanceSuiteFiles {
  std::string cases, expected, manifest;
};
ConformanceSuiteFiles conformance_suite_files(const std::vector<ConformanceCase>& suite, std::uint64_t seed, int size,
                                              const ConformanceSubset& subset = {});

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

}  // namespace regrasp
