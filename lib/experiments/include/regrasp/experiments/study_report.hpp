// What a sampling study writes: the raw file, the CSV tables, the Markdown report and the plots,
// all computed from the units alone (in unit order), so a merge of shards writes the same bytes
// as one run.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "regrasp/experiments/sampling_study.hpp"

namespace regrasp::experiments {

/// One configuration summed over its runs (polygon × radius × interpolation × method × overlap).
struct ConfigSummary {
  DecisionTally total;                     ///< counts summed, maxima taken
  std::vector<GraphFigures> sampled_runs;  ///< per run
  std::vector<GraphFigures> exact_runs;
};

/// summary[polygon][radius][interpolation][method][overlap], methods as in UnitResult.
using StudySummary = std::vector<std::vector<std::vector<std::array<std::vector<ConfigSummary>, 3>>>>;
StudySummary summarise(const StudyData& data);

/// Every file of a complete study, as (name, content): study.jsonl, sampling.csv, graphs.csv,
/// report.md, false_accepts.svg, and with timing timing.csv and time_per_decision.svg.
std::vector<std::pair<std::string, std::string>> study_files(const StudyData& data);

/// The largest component over runs: mean, smallest, largest (zeros for no runs).
struct LargestFigures {
  double mean = 0, min = 0, max = 0;
};
LargestFigures largest_figures(const std::vector<GraphFigures>& runs);

/// The mean of one figure over runs.
double mean_edges(const std::vector<GraphFigures>& runs);
double mean_largest(const std::vector<GraphFigures>& runs);

}  // namespace regrasp::experiments
