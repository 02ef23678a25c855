// The scorecard of another program's answers to a conformance suite (docs/conformance.md,
// `regrasp conformance score`): per category and per kind of query, agreed, false accepts, false
// rejects, undecided, malformed; the cases without an answer apart; of the whole suite or of a
// subset (a checker that answers some kinds only is scored on those).
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "regrasp/experiments/conformance_kit.hpp"

namespace regrasp {

/// How another program's answers compare, per category, per kind and in all.
struct ConformanceScore {
  struct Counts {
    int cases = 0, agreed = 0, false_accepts = 0, false_rejects = 0, undecided = 0, missing = 0, malformed = 0;
  };
  std::map<std::string, Counts> by_category, by_kind;
  Counts total;
  /// A case not agreed: its id, category and kind of query (conformance_kind), what went wrong
  /// ("false accept", "false reject", "undecided", "malformed" or "missing"), the verdict
  /// expected and the one answered ("" for none, or one that is not a verdict), and its query
  /// as a ready `check` line.
  struct Disagreement {
    std::string id, category, query_kind, kind, expected, answered, line;
  };
  /// The disagreements, false accepts first, then false rejects, undecided and malformed.
  std::vector<Disagreement> worst;
  /// The cases without an answer, in the suite's order: counted apart from the disagreements.
  std::vector<Disagreement> missing;
  /// Answer lines that could not be scored: not readable by the strict reader or not an object
  /// with a string "id" (their numbers, 1-based), an id no case has, an id answered more than
  /// once (its case counts as malformed, the answers being in conflict).
  std::vector<std::int64_t> malformed_lines;
  std::vector<std::string> unknown_ids, repeated_ids;
  /// Answers to cases of the suite outside the subset scored: not scored, not an error.
  int outside_subset = 0;
  /// Every case agreed, and every answer line was one case's only answer.
  bool all_agree() const {
    return total.agreed == total.cases && malformed_lines.empty() && unknown_ids.empty() && repeated_ids.empty();
  }
};

/// Scores `answers` (the lines of the other program's output: JSON objects with "id" and
/// "verdict", in any order, each read by the strict reader of `check`) against the cases of
/// `suite` that `subset` holds. A verdict is "valid" or "invalid" ("degenerate" counts as
/// undecided, anything else as malformed); a case without an answer is missing; lines that name
/// no case of the suite, or a case twice, are reported (ConformanceScore's malformed_lines,
/// unknown_ids, repeated_ids), and answers to the suite's other cases counted as outside_subset.
ConformanceScore score_conformance(const std::vector<ConformanceCase>& suite, const std::vector<std::string>& answers,
                                   const ConformanceSubset& subset = {});

/// The scorecard as Markdown (a table per category and per kind, then at most `worst`
/// disagreements, each labelled with what was answered and expected and given as a `check`
/// line, then the cases without an answer and the lines not scored) and as JSON.
std::string scorecard_markdown(const ConformanceScore& score, int worst = 20);
nlohmann::json scorecard_json(const ConformanceScore& score);

}  // namespace regrasp
