// The roadmap of the thesis's chapter 4 (docs/model.md §10): nodes are placements with grasps, edges the
// collision-free ways to get from one to another by moving and regrasping, in one of the eight
// connection methods (S, E, M, C × M_p, M_s).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

#include "regrasp/plan/grasp_graph.hpp"
#include "regrasp/plan/motion_collision.hpp"
#include "regrasp/model/random.hpp"

namespace regrasp {

/// How two nodes are connected (thesis §4.1): regrasp at the Start then move; move then regrasp
/// at the End; move until the first collision, back off to where the regrasp is free, regrasp
/// there and move on (Midway); move and regrasp together (Continuous).
enum class Connection { start, end, midway, continuous };
std::string_view to_string(Connection c);
/// "S", "E", "M", "C" (or the words).
Connection parse_connection(std::string_view text, std::string_view what);

/// Which existing nodes a new node tries (thesis Algorithm 1's NEIGHBORHOOD).
enum class Neighbourhood {
  all,             ///< every existing node (the thesis's runs)
  skip_connected,  ///< every node not already in the new node's component (Algorithm 1 as written)
  nearest          ///< the k nearest by placement distance
};

/// How a new node's grasp is chosen (thesis §5.2's first improvement as an option).
enum class GraspChoice {
  random,           ///< uniformly from the grasp graph when the node is drawn (the thesis's runs)
  first_connection  ///< at the node's first connection: its drawn grasp, else the other node's
                    ///< grasp or one adjacent to it, whichever first makes a collision-free edge
};

struct RoadmapOptions {
  int nodes = 50;
  Connection connection = Connection::start;
  Method method = Method::parallel;
  double sd = 0.1;  ///< the largest sample distance (docs/model.md §10)
  Interpolation rotation = Interpolation::direct;
  Neighbourhood neighbourhood = Neighbourhood::all;
  int nearest = 10;
  /// The most regrasps one edge may make (thesis §5.2's second improvement): 1 is the thesis's
  /// rule (the grasps equal or adjacent); more lets an edge regrasp along a grasp-graph path.
  int regrasps = 1;
  /// With regrasps > 1: how many grasp-graph paths (fewest regrasps first) an attempt tries.
  int paths = 8;
  GraspChoice grasp_choice = GraspChoice::random;
  std::int64_t max_placement_draws = 1000000;  ///< per node
  int threads = 1;                             ///< 0: all cores; the roadmap does not depend on it
};

/// A node: a collision-free placement and a grasp (an index into the grasp graph's grasps).
struct RoadmapNode {
  Placement placement;
  int grasp = 0;
};

/// One regrasp in the direction it is walked: finger i of grasp `from` becomes finger
/// mapping[i] of grasp `to` (grasps are indices into the grasp graph); with M_s, `order` lists
/// the from grasp's fingers in the order they move.
struct RegraspHop {
  int from = 0, to = 0;
  Permutation mapping{0, 1, 2, 3};
  std::optional<Order> order;
  friend bool operator==(const RegraspHop&, const RegraspHop&) = default;
};
/// The hop from grasp `from` to grasp `to` (adjacent in `graph`) whose motion, taken in the grasp
/// graph's direction (graph_motion), moves its fingers in `motion_order`.
RegraspHop make_hop(const GraspGraph& graph, int from, int to, Method method, const std::optional<Order>& motion_order);
/// The same regrasp walked the other way.
RegraspHop reversed(const RegraspHop& hop);
/// The order of `hop`'s motion in the grasp graph's direction: what the checkers are asked.
std::optional<Order> motion_order(const RegraspHop& hop);

/// How an edge was made: from node `a` (the newer) to node `b`.
struct RoadmapEdge {
  int a = 0, b = 0;
  /// The regrasps from a's grasp to b's, in order: none when both hold the same grasp, one under
  /// the thesis's rule, up to RoadmapOptions::regrasps along a grasp-graph path.
  std::vector<RegraspHop> regrasps;
  /// S, E, M: where the regrasps happen. C: none; the k-th of n regrasps is made while moving
  /// over the k-th of n equal parts of the way.
  std::optional<Placement> regrasp_at;
};

/// What happened to one attempted connection.
enum class ConnectionOutcome { connected, not_adjacent, collision, undecided, skipped };

struct Roadmap {
  std::vector<RoadmapNode> nodes;  ///< with the grasps they ended up with
  std::vector<RoadmapEdge> edges;
  std::int64_t attempts = 0, not_adjacent = 0, collisions = 0, undecided = 0, skipped = 0;
  std::int64_t placement_draws = 0;  ///< placements drawn for all nodes (rejections included)
  std::int64_t regrasps = 0;         ///< regrasps on all edges together
  int changed_grasps = 0;            ///< GraspChoice::first_connection: nodes not keeping their drawn grasp
  ComponentSummary components;
};

/// One connection attempt from node `from` (the new one) to node `to`, for the grasp graph's
/// edges under `options.method`. With M_s the edge's valid orders are tried in lexicographic
/// order and the first collision-free one is used (reversed when the motion runs against the
/// grasp-graph edge's direction). With options.regrasps = k > 1, a connection the single regrasp
/// cannot make is tried along grasp-graph paths of at most k edges (the first options.paths,
/// fewest regrasps first), their regrasps made where the method makes its regrasp (S, E, M) or
/// each over its share of the way (C).
ConnectionOutcome connect_nodes(const MotionValidator& motions, const Environment& environment,
                                const GraspGraph& grasps, const RoadmapNode& from, const RoadmapNode& to,
                                const RoadmapOptions& options, RoadmapEdge* edge = nullptr);

/// Builds a roadmap: node i draws a grasp uniformly from the graph's grasps, then placements
/// uniformly in the rectangle × [0, 2π) until the body is certainly collision-free, and is then
/// connected to the existing nodes of its neighbourhood in index order (thesis Algorithm 1).
/// Under GraspChoice::first_connection the node's grasp is settled by its first connection.
/// The same generator state gives the same roadmap for any thread count. Every collision question
/// is `motions`'s, whose sd must be options.sd (InputError otherwise): the sampled backend's
/// samples, and the grid of midway placements for every backend.
Roadmap build_roadmap(const MotionValidator& motions, const Environment& environment, const GraspGraph& grasps,
                      const RoadmapOptions& options, Rng& rng,
                      const std::function<void(std::int64_t, std::int64_t)>& progress = {});
/// The same with `checker`'s motion validator at options.sd.
Roadmap build_roadmap(const Checker& checker, const Environment& environment, const GraspGraph& grasps,
                      const RoadmapOptions& options, Rng& rng,
                      const std::function<void(std::int64_t, std::int64_t)>& progress = {});

}  // namespace regrasp
