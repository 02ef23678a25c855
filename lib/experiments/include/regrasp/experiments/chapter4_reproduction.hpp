// The thesis's chapter 4 reproduced (Tables 4.1–4.5, roadmaps in a cluttered workspace) and its
// §5.2 improvements measured, for `regrasp reproduce` (docs/reproductions.md).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "regrasp/experiments/progress.hpp"
#include "regrasp/experiments/sampling_study.hpp"
#include "regrasp/plan/grasp_graph.hpp"

namespace regrasp::experiments {

struct RoadmapReproductionSpec {
  /// The polygons to cover, by the names of the thesis's tables (P1–P4); the settings of
  /// other polygons are left out.
  std::vector<StudyPolygon> polygons;
  int runs = 25;          ///< roadmaps per setting and method with the sampled backend (the thesis: 25)
  int exact_runs = 3;     ///< the first this many runs also with the exact backend, on the same grasps and nodes
  RandomGraphSpec graph;  ///< grasps per graph, seed, interpolation, mapping, threads
  std::string environment = "cluttered";  ///< a built-in workspace
  int improvement_runs = 3;               ///< the first this many runs also measure the §5.2 options (sampled backend)
};

/// Builds the roadmaps and returns the files to write, as (name, content): table_4_1 …
/// table_4_5 and table_5_2 as .md and .csv, chapter4.md (the tables with their settings) and
/// comparison_chapter4.md (the thesis's chapter-4 conclusions checked).
std::vector<std::pair<std::string, std::string>> reproduce_chapter4(const RoadmapReproductionSpec& spec,
                                                                    const ProgressCallback& progress = {});

}  // namespace regrasp::experiments
