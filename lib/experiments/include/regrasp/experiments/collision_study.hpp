// The collision study (`regrasp study collision`, docs/sampling-study.md "What sd misses"): the
// twin of the sampling study for motions among obstacles. On the same roadmap attempts every
// motion is decided by the thesis's samples at each sd and for the whole continuum by the exact
// backend; the sampled roadmaps' edges are then decided exactly. Units (polygon × radius ×
// environment × run) are independent, so a study can be sharded and merged as the sampling one.
#pragma once

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "regrasp/experiments/progress.hpp"
#include "regrasp/experiments/sampling_study.hpp"
#include "regrasp/plan/roadmap.hpp"

namespace regrasp::experiments {

struct StudyEnvironment {
  std::string name;
  nlohmann::json json;  ///< {"bounds", "obstacles"}: what the header records and shards compare
};

/// The kinds of motion the study splits its counts by.
enum class MotionCategory { rotation, translation, both, regrasp, combined };
inline constexpr std::size_t kMotionCategories = 5;
std::string_view to_string(MotionCategory c);
/// A move is a rotation (x, y fixed), a translation (θ fixed) or both; the others by kind.
MotionCategory motion_category(const BodyMotion& motion);

struct CollisionStudySpec {
  std::vector<StudyPolygon> polygons;
  std::vector<int> radius_factors{25, 75};
  std::vector<StudyEnvironment> environments;
  std::vector<double> sds{0.9, 0.5, 0.1, 0.05, 0.01};
  std::vector<std::pair<Connection, Method>> methods;  ///< the roadmaps' connection methods
  int runs = 3, nodes = 20, grasps = 20;
  std::uint64_t seed = 1;
  std::int64_t max_attempts = 1000000;
  std::string program_version{regrasp::program_version()}, program_commit{regrasp::program_commit()};
};

/// The eight methods in the thesis's order (Sp, Ep, Mp, Cp, Ss, Es, Ms, Cs).
std::vector<std::pair<Connection, Method>> all_connection_methods();

/// Motions of one kind decided at one sd: how many, how many truly collide (exact), and how the
/// samples' verdict differs from the exact one (false_free: samples free, exact collides;
/// false_collision: the reverse; degenerate: exact undecided, not counted as either).
struct MotionTally {
  std::int64_t motions = 0, false_free = 0, false_collision = 0, degenerate = 0, colliding = 0;
};
/// A sampled roadmap's edges at one sd, each decided exactly step by step: false when a step
/// certainly collides, undecided when one is degenerate.
struct EdgeTally {
  std::int64_t edges = 0, false_edges = 0, undecided = 0;
};

/// One unit's counts: motions[method][sd][category], edges[method][sd], exact_edges[method], and
/// probes[sd][category]: between every two nodes i < j of the roadmap, the pure rotation at node
/// i to node j's angle and the pure translation from node i to node j's position (node i's grasp),
/// which the roadmap's own motions (between random placements: both at once) do not separate.
struct CollisionUnit {
  std::int64_t unit = 0;
  std::vector<std::vector<std::array<MotionTally, kMotionCategories>>> motions;
  std::vector<std::array<MotionTally, kMotionCategories>> probes;
  std::vector<std::vector<EdgeTally>> edges;
  std::vector<std::int64_t> exact_edges;
};

struct CollisionStudy {
  CollisionStudySpec spec;
  std::vector<CollisionUnit> units;
};

/// Units in order: polygon × radius × environment × run (the run fastest).
std::int64_t collision_unit_count(const CollisionStudySpec& spec);
/// Throws InputError naming the field unless the spec is within the study's limits: polygons
/// and environments named distinctly, radius factors 2–100000 distinct, sds positive and
/// distinct, methods distinct, 1–10000 runs, 2–100000 nodes, 2–5000 grasps, at most 10⁶ units.
void check_collision_spec(const CollisionStudySpec& spec);

/// Runs one unit on `threads` threads (results do not depend on the count).
CollisionUnit run_collision_unit(const CollisionStudySpec& spec, std::int64_t unit, int threads);
/// The units of `shard`, in order; progress counts units.
std::vector<CollisionUnit> run_collision_units(const CollisionStudySpec& spec, const Shard& shard, int threads,
                                               const ProgressCallback& progress = {});

/// The raw file (a header line with "study": "collision", then one line per unit).
std::string raw_collision_text(const CollisionStudySpec& spec, const Shard& shard,
                               const std::vector<CollisionUnit>& units);
/// Whether a raw file's first line is a collision study's header.
bool is_collision_study(const std::string& text);
/// A raw file read back, trusting nothing: every field against the header's shape and the
/// counts' invariants. InputError names the file, line and field.
struct RawCollisionStudy {
  CollisionStudySpec spec;
  nlohmann::json header;
  Shard shard;
  std::vector<CollisionUnit> units;
};
RawCollisionStudy parse_raw_collision_study(const std::string& text, const std::string& file);
/// All N shards of one study, each once, with equal specs, every unit present once.
CollisionStudy merge_collision_shards(std::vector<RawCollisionStudy> shards);

/// Every file of a complete study, as (name, content): collision.jsonl, collision.csv,
/// collision_by_motion.csv, collision_edges.csv, report.md, false_free.svg.
std::vector<std::pair<std::string, std::string>> collision_study_files(const CollisionStudy& study);

}  // namespace regrasp::experiments
