// The grasp graph over any checker (docs/model.md §9, thesis §3.4).
#pragma once

#include <cstdint>
#include <functional>
#include <string_view>
#include <vector>

#include "regrasp/decide/checker.hpp"
#include "regrasp/plan/random_grasps.hpp"

namespace regrasp {

/// The three graphs over a grasp graph's vertices: M_p's, M_s's, and their union M_p + M_s,
/// called `combined` everywhere (JSON fields, tables, reports).
enum class GraphKind { parallel = 0, sequential = 1, combined = 2 };
inline constexpr std::array<GraphKind, 3> kGraphKinds{GraphKind::parallel, GraphKind::sequential, GraphKind::combined};
/// "parallel", "sequential", "combined".
std::string_view to_string(GraphKind kind);

/// The edge decisions between grasps i < j (in generation order), from i to j.
struct GraspPair {
  int i = 0, j = 0;
  Verdict parallel = Verdict::invalid;
  Verdict sequential = Verdict::invalid;
  OrderSet orders;  ///< the valid sequential orders (the thesis's edge label)
};

/// Components of one graph: edge count, the component sizes (largest first), the largest.
struct ComponentSummary {
  std::int64_t edges = 0;
  std::int64_t components = 0;
  std::int64_t largest = 0;
  std::vector<std::int64_t> sizes;
};

/// Every pair (i, j), i < j < n, ordered by i then j: the order of a grasp graph's pairs.
std::vector<std::array<int, 2>> grasp_pairs(int n);

/// Connected components of a graph on `vertices` vertices with the given edges (union–find).
ComponentSummary summarise_components(int vertices, const std::vector<std::array<int, 2>>& edges);

struct GraspGraphOptions {
  Interpolation interpolation = Interpolation::shortest;
  MappingRule mapping = MappingRule::thesis;
  int threads = 1;  ///< 0 = all hardware threads
  /// Called with (pairs done, pairs in all) from the calling thread, for progress display.
  std::function<void(std::int64_t, std::int64_t)> progress;
};

/// A grasp graph: the grasps, their generation statistics, every pair's decisions, and the
/// summaries for M_p, M_s and their union.
struct GraspGraph {
  std::vector<Grasp> grasps;
  Interpolation interpolation = Interpolation::shortest;  ///< as built (the motions' travels)
  MappingRule mapping = MappingRule::thesis;              ///< as built (the motions' mappings)
  RejectionCounts counts;
  std::vector<GraspPair> pairs;  ///< all N(N−1)/2 pairs, ordered by (i, j)
  ComponentSummary parallel, sequential, combined;
  /// The pair of grasps i ≠ j (either order).
  const GraspPair& pair(int i, int j) const;
  /// Edges of one kind (`combined`: either method's), as (i, j) with i < j in pair order.
  std::vector<std::array<int, 2>> edges(GraphKind kind) const;
  /// `parallel`, `sequential` and `combined` summarised from the pairs.
  void summarise();
};

/// Decides every pair of `grasps` with `checker` on `options.threads` threads. The result does
/// not depend on the thread count: each pair's answer is stored at the pair's own index.
GraspGraph build_grasp_graph(const Checker& checker, GeneratedGrasps grasps, const GraspGraphOptions& options);

/// A grasp graph over seeded random grasps: how many valid grasps, drawn how, decided how.
struct RandomGraphSpec {
  int grasps = 50;
  std::uint64_t seed = 1;
  std::int64_t max_attempts = 1000000;  ///< give up after this many draws (InputError)
  GraspGraphOptions options;
};

/// Generates `spec.grasps` grasps valid for `checker` from Rng(spec.seed) and decides every
/// pair; `progress(done, total)` counts pairs.
GraspGraph build_random_grasp_graph(const Checker& checker, const RandomGraphSpec& spec,
                                    std::function<void(std::int64_t, std::int64_t)> progress = {});

/// The regrasp between grasps i ≠ j as the graph decided it: from the lower-numbered grasp to the
/// higher one, with the graph's interpolation and `method`'s mapping. Going from the higher to
/// the lower is this motion run backwards (the same states; orders reversed).
RegraspMotion graph_motion(const GraspGraph& graph, int i, int j, Method method);

/// The graph with `extra` grasps appended as vertices n, n+1, … (a query's start and goal): the
/// pairs among the existing grasps are copied, those with a new grasp decided by `checker` with
/// the graph's interpolation and mapping.
GraspGraph extend_grasp_graph(const Checker& checker, const GraspGraph& graph, const std::vector<Grasp>& extra,
                              int threads = 1);

}  // namespace regrasp
