// The thesis's chapter 3 reproduced: Tables 3.1 (tries per valid grasp), 3.2 (grasp-graph edges
// per overlap) and 3.3 (largest component at o = 0.95) with both backends beside the thesis's
// numbers, and its conclusions of §3.7–3.8 checked (`regrasp reproduce`).
//
// It runs the paired sampling study (sampling_study.hpp) at the thesis's overlaps: for every
// polygon, radius and run one set of grasps serves every overlap and the exact backend (the
// thesis drew new grasps for each overlap, §3.7.2, and could not separate the overlap's effect
// from that noise).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "regrasp/experiments/progress.hpp"
#include "regrasp/experiments/sampling_study.hpp"
#include "regrasp/plan/grasp_graph.hpp"

namespace regrasp::experiments {

/// The study behind the chapter-3 tables: the thesis's radii (d/25, d/75) and overlaps (0.80,
/// 0.90, 0.95, 0.97), `graph`'s grasps, seed, draws, mapping and interpolation, no timing (the
/// tables are reproducible byte for byte).
SamplingStudySpec chapter3_study_spec(std::vector<StudyPolygon> polygons, int runs, const RandomGraphSpec& graph);

/// What the reproduction writes: the files as (name, content) — table_3_1 … table_3_3 as .md
/// and .csv, report.md, comparison.md — and the report and comparison texts themselves.
struct Chapter3Reproduction {
  std::vector<std::pair<std::string, std::string>> files;
  std::string report, comparison;
};

/// Runs the study of `spec` (from chapter3_study_spec) on `threads` threads and writes the
/// tables; `progress` counts decided pairs.
Chapter3Reproduction reproduce_chapter3(const SamplingStudySpec& spec, int threads,
                                        const ProgressCallback& progress = {});

}  // namespace regrasp::experiments
