// The paired sampling study (`regrasp study sampling`): the same regrasp pairs decided by the
// sampled backend at every overlap and by the exact backend, for chosen polygons and radii.
//
// The thesis (§3.7.2) drew new grasps for every overlap and could not separate the overlap's
// effect from that noise. Here one unit of work — a polygon, a radius and a run — generates one
// set of grasps and decides every pair with every overlap, both methods, both interpolations
// and the exact oracle. Units are independent (each has its own random stream, keyed by the
// polygon's name, the radius and the run), so a study can be cut into shards and merged into
// exactly what one run gives.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "regrasp/decide/checker.hpp"
#include "regrasp/model/finger_mapping.hpp"
#include "regrasp/plan/grasp_graph.hpp"
#include "regrasp/plan/random_grasps.hpp"
#include "regrasp/experiments/progress.hpp"
#include "regrasp/io/program_version.hpp"

namespace regrasp::experiments {

/// The name of a study's method index (GraphKind's order: parallel, sequential, combined).
inline std::string_view method_name(std::size_t m) { return to_string(kGraphKinds[m]); }

struct StudyPolygon {
  std::string name;
  Polygon polygon;
};

/// What a study decides. Everything here goes into the raw file's header; shards must agree on
/// all of it.
struct SamplingStudySpec {
  std::vector<StudyPolygon> polygons;
  std::vector<int> radius_factors{25, 75};
  std::vector<double> overlaps{0.5, 0.8, 0.9, 0.95, 0.97, 0.99, 0.999};
  std::vector<Interpolation> interpolations{Interpolation::shortest, Interpolation::direct};
  int runs = 25;
  int grasps = 50;
  std::uint64_t seed = 1;
  std::int64_t max_attempts = 1000000;
  MappingRule mapping = MappingRule::thesis;
  bool timing = true;  ///< measure time per decision (the only output that is not reproducible)
  /// The program that ran the study (this one, unless read from a file): a merge of shards
  /// records theirs.
  std::string program_version{regrasp::program_version()}, program_commit{regrasp::program_commit()};
};

/// Part K of N (1-based) of a study's units: unit u belongs to shard (u mod N) + 1.
struct Shard {
  int index = 1, count = 1;
  bool contains(std::int64_t unit) const { return unit % count == index - 1; }
};
/// Parses "K/N" (1 ≤ K ≤ N); InputError (naming --shard) otherwise.
Shard parse_shard(const std::string& text);

/// One unit: polygon × radius × run, numbered in that order (the run varies fastest).
struct StudyUnit {
  int polygon = 0, radius = 0, run = 0;
};
std::vector<StudyUnit> study_units(const SamplingStudySpec& spec);

/// A missed failing interval: the part of the failing set around the exact witness that lies
/// between two samples, as a fraction of the sample step and as the fastest finger's travel
/// over it in units of the finger radius r; and the lesser grasp quality ε (docs/model.md §15) of
/// the two samples around it, which the sampled backend accepted (−1 where not measured).
struct MissedInterval {
  double steps = 0, radii = 0, epsilon = -1;
};

/// A grasp graph's component figures.
struct GraphFigures {
  std::int64_t edges = 0, components = 0, largest = 0;
};

/// The decisions of one unit for one interpolation, method and overlap. Counts are of pairs;
/// the `order_` counts are of (pair, order) decisions of the sequential method.
struct DecisionTally {
  std::int64_t pairs = 0, sampled_valid = 0, exact_valid = 0;
  std::int64_t false_accepts = 0;  ///< sampled valid, exact invalid
  std::int64_t false_rejects = 0;  ///< sampled invalid, exact valid
  std::int64_t degenerate = 0;     ///< exact degenerate (neither of the above)
  std::int64_t order_false_accepts = 0, order_false_rejects = 0, order_degenerate = 0;
  std::int64_t missed = 0;  ///< false accepts measured (of pairs, or of orders for M_s)
  double missed_steps_sum = 0, missed_steps_max = 0, missed_radii_sum = 0, missed_radii_max = 0;
  GraphFigures sampled_graph, exact_graph;
  /// The missed intervals whose bracketing samples' ε was measured, and its sum and largest
  /// (MissedInterval::epsilon): how close to losing form closure sampling saw a missed failure.
  std::int64_t missed_epsilon_count = 0;
  double missed_epsilon_sum = 0, missed_epsilon_max = 0;
  /// Time deciding the pairs (0 without timing). A decision the two interpolations share (no
  /// finger passes the origin) is made once and its time counted for both.
  std::int64_t sampled_ns = 0, exact_ns = 0;
};

/// What one unit produced. `tallies` is indexed [interpolation][method (0 parallel, 1
/// sequential, 2 combined: the union graph M_p + M_s; GraphKind's order)][overlap]; for method 2 only the graphs and
/// the pair counts are filled.
struct UnitResult {
  std::int64_t unit = 0;
  RejectionCounts exact_draws, sampled_draws;  ///< the same draws, classified by each backend
  std::int64_t sampled_valid_draws = 0;
  std::int64_t grasp_disagreements = 0;  ///< draws the two backends classify differently
  /// The grasp quality ε of the unit's grasps (exact, docs/model.md §15): how many were measured
  /// (0 in a study file from before it was) and their sum, the reference for the missed ones.
  std::int64_t grasp_epsilon_count = 0;
  double grasp_epsilon_sum = 0;
  std::int64_t wall_ns = 0;  ///< the unit's wall time (0 without timing)
  int threads = 0;           ///< the threads it ran on (0 without timing)
  std::vector<std::array<std::vector<DecisionTally>, 3>> tallies;
};

/// A complete study: its spec and every unit's result, in unit order.
struct StudyData {
  SamplingStudySpec spec;
  std::vector<UnitResult> units;
};

/// Runs one unit on `threads` threads; `progress(done, total)` counts its pairs.
UnitResult run_unit(const SamplingStudySpec& spec, std::int64_t unit, int threads,
                    const std::function<void(std::int64_t, std::int64_t)>& progress = {});

/// Runs the units of `shard` in unit order; `progress(done, total, detail)` counts pairs.
std::vector<UnitResult> run_units(const SamplingStudySpec& spec, const Shard& shard, int threads,
                                  const std::function<void(std::int64_t, std::int64_t, const std::string&)>& progress);

/// A random stream's key from a text (64-bit FNV-1a).
std::uint64_t stream_key(const std::string& text);
/// The stream key of a unit: of "name/radius/run", so a polygon's results do not depend on
/// which other polygons are in the study.
std::uint64_t unit_stream(const SamplingStudySpec& spec, const StudyUnit& unit);

}  // namespace regrasp::experiments
