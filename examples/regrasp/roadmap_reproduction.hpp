// The thesis's chapter 4 reproduced (Tables 4.1–4.5, roadmaps in a cluttered workspace) and its
// §5.2 improvements measured, for `regrasp reproduce` (README "Reproducing the thesis (chapter 4)").
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "cli_common.hpp"
#include "graph_report.hpp"

namespace regrasp::cli {

struct RoadmapReproductionSpec {
  std::vector<std::string> polygons{"P1", "P2", "P3", "P4"};  ///< built-ins covered; other settings are left out
  int runs = 25;        ///< roadmaps per setting and method with the sampled backend (the thesis: 25)
  int exact_runs = 3;   ///< the first this many runs also with the exact backend, on the same grasps and nodes
  GraphSettings graph;  ///< grasps per graph, seed, interpolation, mapping, threads
  std::string environment = "cluttered";
  int improvement_runs = 3;  ///< the first this many runs also measure the §5.2 options (sampled backend)
};

/// Builds the roadmaps and returns the files to write, as (name, content): table_4_1 …
/// table_4_5 and table_5_2 as .md and .csv, chapter4.md (the tables with their settings) and
/// comparison_chapter4.md (the thesis's chapter-4 conclusions checked).
std::vector<std::pair<std::string, std::string>> reproduce_chapter4(const RoadmapReproductionSpec& spec,
                                                                    Progress& progress);

}  // namespace regrasp::cli
