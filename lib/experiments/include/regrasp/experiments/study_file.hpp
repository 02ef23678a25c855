// The sampling study's raw file, study.jsonl and its shards (docs/sampling-study.md): a header
// line (the spec, the shard and the number of units) and one line per unit. Written by `study
// sampling`, read back by `study merge`, which trusts nothing in it: every field of every line
// is checked against the header and against the invariants of the counts, so that a damaged or
// hand-edited file is refused with its file, line and field named, never merged into garbage.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "regrasp/experiments/sampling_study.hpp"

namespace regrasp::experiments {

/// The limits of a study, the same for `study sampling`'s options and for a file's header:
/// at least one polygon, names non-empty and distinct; radius factors 2–100000, distinct;
/// overlaps in [0, 1), increasing; interpolations distinct, at least one; 1–100000 runs;
/// 2–5000 grasps; at least one attempt; at most 10⁶ units. InputError naming the field.
void check_spec(const SamplingStudySpec& spec);

nlohmann::json spec_json(const SamplingStudySpec& spec);
/// The spec of a header line (its "shard" and "units" are read by parse_raw_study).
SamplingStudySpec spec_from_json(const nlohmann::json& header);
nlohmann::json unit_json(const UnitResult& r);
/// A unit line of a study with `spec`: shaped as the spec says (one tally per interpolation,
/// method and overlap), every count a whole number ≥ 0 and consistent (no more valid pairs than
/// pairs, no more false accepts than invalid pairs, …). InputError naming the field.
UnitResult unit_from_json(const nlohmann::json& line, const SamplingStudySpec& spec);

/// The raw file of `units` (a header line, then one line per unit).
std::string raw_study_text(const SamplingStudySpec& spec, const Shard& shard, const std::vector<UnitResult>& units);

/// A raw file read back: its spec, its shard and its units. InputError names the file and line.
struct RawStudy {
  SamplingStudySpec spec;
  nlohmann::json header;
  Shard shard;
  std::vector<UnitResult> units;
};
RawStudy parse_raw_study(const std::string& text, const std::string& file);

/// Combines shards into one study: every shard of one N, each once, with equal specs, and every
/// unit present exactly once. InputError says what is missing or inconsistent.
StudyData merge_shards(std::vector<RawStudy> shards);

}  // namespace regrasp::experiments
