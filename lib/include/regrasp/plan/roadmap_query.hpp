// Queries on a roadmap (the step the thesis stops before, §4): connect a start and a goal
// (placement and grasp) to the roadmap and return the path as moves and regrasps.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "regrasp/plan/roadmap.hpp"

namespace regrasp {

/// One step of a path. A move keeps the grasp; a regrasp keeps the placement; a combined step
/// (method C) changes both over one t.
struct PathStep {
  using Kind = MotionKind;
  Kind kind = Kind::move;
  Placement from, to;
  int grasp_from = 0, grasp_to = 0;  ///< indices into the (extended) grasp graph's grasps
  Method method = Method::parallel;  ///< regrasp and combined steps
  std::optional<Order> order;        ///< M_s: the from grasp's fingers in the order they move
  Permutation mapping{0, 1, 2, 3};   ///< finger i of the from grasp becomes finger mapping[i] of the to grasp
};

/// The body during a step at t ∈ [0,1]: its placement and the parameters of the from grasp's
/// fingers (finger i ends as the to grasp's finger mapping[i]). Moves interpolate the placement;
/// regrasps follow the grasp graph's motion (its stages in equal shares of t, run backwards when
/// the step goes against the graph's direction); combined steps do both.
struct BodyState {
  Placement placement;
  std::array<double, 4> fingers{};
};
BodyState body_state(const GraspGraph& graph, const PathStep& step, double t,
                     Interpolation rotation = Interpolation::direct);

/// A state along a path, for pictures: `fingers[i]` is the state's finger i, `who[i]` which of
/// the start grasp's fingers it is (followed through the regrasps' mappings).
struct PathFrame {
  BodyState state;
  std::array<int, 4> who{0, 1, 2, 3};
  std::size_t step = 0;
};
/// The most frames path_frames gives for the distance moved (an animation of a path of length
/// 5·10^307, a start turned 10^308 radians, would otherwise be written frame by frame).
inline constexpr double kMaxDistanceFrames = 20000;

/// The path's states at every step's start and then evenly in t: at least `per_unit` per unit
/// of placement distance (fewer, evenly, where the whole path would take more than
/// kMaxDistanceFrames) and `per_regrasp` per regrasp; the last frame is the path's end.
std::vector<PathFrame> path_frames(const GraspGraph& graph, const std::vector<PathStep>& steps, double per_unit,
                                   int per_regrasp, Interpolation rotation = Interpolation::direct);

/// The steps of edge `e` made from node `a` to node `b`, in that direction: its move, regrasps
/// and move (S, E, M), or its combined steps (C).
std::vector<PathStep> edge_steps(const RoadmapEdge& e, const RoadmapNode& a, const RoadmapNode& b,
                                 const RoadmapOptions& options);
/// A step decided for collision as the motion it is (docs/model.md §10), by `motions`.
MotionClearance step_clearance(const MotionValidator& motions, const Environment& environment, const GraspGraph& graph,
                               const PathStep& step, Interpolation rotation = Interpolation::direct);

struct PlanResult {
  bool found = false;
  std::vector<int> nodes;       ///< the path's nodes: −1 the start, −2 the goal, else roadmap nodes
  std::vector<PathStep> steps;  ///< in order from the start
  double length = 0;            ///< the sum of the placement distances along the path
  int start_connections = 0, goal_connections = 0;  ///< roadmap nodes the start and goal reach
};

/// Connects `start` and `goal` (their grasps are indices into `graph`, which must hold them) to
/// every node of `map` with the roadmap's own connection method, then finds the shortest path by
/// placement distance (Dijkstra, ties by node order). InputError when the start or the goal is
/// not certainly collision-free, or when motions.sd() is not options.sd.
PlanResult plan_path(const MotionValidator& motions, const Environment& environment, const GraspGraph& graph,
                     const Roadmap& map, const RoadmapNode& start, const RoadmapNode& goal,
                     const RoadmapOptions& options);
/// The same with `checker`'s motion validator at options.sd.
PlanResult plan_path(const Checker& checker, const Environment& environment, const GraspGraph& graph,
                     const Roadmap& map, const RoadmapNode& start, const RoadmapNode& goal,
                     const RoadmapOptions& options);

}  // namespace regrasp
