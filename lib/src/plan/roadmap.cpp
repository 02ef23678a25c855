// The roadmap (docs/model.md §10, thesis §4.1 and Algorithm 1): nodes, and the connection of two
// nodes by the eight methods with the §5.2 options. Somewhat over 500 lines because the four
// connection methods share one connector's state (the grasp graph's hops, the stage answers at
// each placement, the undecided flag) and differ only in where they regrasp.
#include "regrasp/plan/roadmap.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <numbers>
#include <string>

#include "regrasp/model/input_error.hpp"
#include "regrasp/plan/parallel_for.hpp"
#include "regrasp/plan/union_find.hpp"

namespace regrasp {

std::string_view to_string(Connection c) {
  switch (c) {
    case Connection::start:
      return "S";
    case Connection::end:
      return "E";
    case Connection::midway:
      return "M";
    case Connection::continuous:
      return "C";
  }
  return "?";
}

Connection parse_connection(std::string_view text, std::string_view what) {
  if (text == "S" || text == "start") return Connection::start;
  if (text == "E" || text == "end") return Connection::end;
  if (text == "M" || text == "midway") return Connection::midway;
  if (text == "C" || text == "continuous") return Connection::continuous;
  throw InputError(std::string(what) + ": \"" + std::string(text) + "\" is not a connection method (S, E, M or C)");
}

RegraspHop make_hop(const GraspGraph& graph, int from, int to, Method method,
                    const std::optional<Order>& motion_order) {
  // The graph's motion runs from the lower-numbered grasp to the higher: finger j of the lower
  // becomes finger π(j) of the higher, and moves k-th under motion_order.
  const Permutation pi = graph_motion(graph, from, to, method).mapping;
  const RegraspHop forwards{std::min(from, to), std::max(from, to), pi, motion_order};
  return from < to ? forwards : reversed(forwards);
}

RegraspHop reversed(const RegraspHop& hop) {
  // Walked back, the fingers move in the reverse order, named as in the other grasp.
  RegraspHop back{hop.to, hop.from, {}, std::nullopt};
  for (int i = 0; i < 4; ++i) back.mapping[static_cast<std::size_t>(hop.mapping[static_cast<std::size_t>(i)])] = i;
  if (hop.order) {
    Order o;
    for (int k = 0; k < 4; ++k)
      o[static_cast<std::size_t>(k)] =
          hop.mapping[static_cast<std::size_t>((*hop.order)[static_cast<std::size_t>(3 - k)])];
    back.order = o;
  }
  return back;
}

std::optional<Order> motion_order(const RegraspHop& hop) { return hop.from < hop.to ? hop.order : reversed(hop).order; }

namespace {

// A motion's answer as a connection's: free, a certain collision, or an undecided sample.
ConnectionOutcome outcome_of(Clearance c) {
  return c == Clearance::free       ? ConnectionOutcome::connected
         : c == Clearance::collides ? ConnectionOutcome::collision
                                    : ConnectionOutcome::undecided;
}

// Grasp-graph distances in regrasps under `method` to grasp `target` (−1: unreachable), and
// each grasp's neighbours in index order.
struct GraspHops {
  std::vector<std::vector<int>> neighbours;
  std::vector<int> distance;
  GraspHops(const GraspGraph& graph, Method method, int target)
      : neighbours(graph.grasps.size()), distance(graph.grasps.size(), -1) {
    for (const GraspPair& p : graph.pairs)
      if ((method == Method::parallel ? p.parallel : p.sequential) == Verdict::valid) {
        neighbours[static_cast<std::size_t>(p.i)].push_back(p.j);
        neighbours[static_cast<std::size_t>(p.j)].push_back(p.i);
      }
    for (auto& n : neighbours) std::sort(n.begin(), n.end());
    std::vector<int> queue{target};
    distance[static_cast<std::size_t>(target)] = 0;
    for (std::size_t k = 0; k < queue.size(); ++k)
      for (int v : neighbours[static_cast<std::size_t>(queue[k])])
        if (distance[static_cast<std::size_t>(v)] < 0) {
          distance[static_cast<std::size_t>(v)] = distance[static_cast<std::size_t>(queue[k])] + 1;
          queue.push_back(v);
        }
  }
};

// One connection attempt (docs/model.md §10), with the thesis §5.2 extension to several regrasps.
class Connector {
 public:
  Connector(const MotionValidator& motions, const Environment& environment, const GraspGraph& graph,
            const RoadmapOptions& options)
      : motions_(motions), environment_(environment), graph_(graph), options_(options) {}

  ConnectionOutcome connect(const RoadmapNode& from, const RoadmapNode& to, RoadmapEdge& made) {
    const int g1 = from.grasp, g2 = to.grasp;
    const Placement& p1 = from.placement;
    const Placement& p2 = to.placement;
    if (g1 == g2) return outcome_of(move(p1, p2, g1).clearance);
    const GraspPair& pair = graph_.pair(g1, g2);
    const bool adjacent = (options_.method == Method::parallel ? pair.parallel : pair.sequential) == Verdict::valid;
    // Several regrasps (thesis §5.2) are tried where the single one cannot connect, along
    // grasp-graph paths of at most options.regrasps edges.
    std::optional<GraspHops> hops;
    if (options_.regrasps > 1) {
      hops.emplace(graph_, options_.method, g2);
      const int needed = hops->distance[static_cast<std::size_t>(g1)];
      if (needed < 0 || needed > options_.regrasps) hops.reset();
    }
    if (!adjacent && !hops) return ConnectionOutcome::not_adjacent;
    auto connected = [&](std::vector<RegraspHop> path, std::optional<Placement> at) {
      made.regrasps = std::move(path), made.regrasp_at = at;
      return ConnectionOutcome::connected;
    };
    switch (options_.connection) {
      case Connection::start:
      case Connection::end: {
        // S: regrasp at p1, then move with g2; E: move with g1, then regrasp at p2.
        const bool at_start = options_.connection == Connection::start;
        const MotionClearance m = move(p1, p2, at_start ? g2 : g1);
        if (m.clearance != Clearance::free) return outcome_of(m.clearance);
        const Placement& at = at_start ? p1 : p2;
        if (adjacent)
          if (const auto hop = hop_at(at, g1, g2)) return connected({*hop}, at);
        if (hops && several(p1, p2, g1, g2, nullptr, *hops, made)) return ConnectionOutcome::connected;
        return failed();
      }
      case Connection::midway: {
        const MotionClearance m = move(p1, p2, g1);
        if (adjacent && midway_single(p1, p2, g1, g2, m, made)) return ConnectionOutcome::connected;
        if (hops && several(p1, p2, g1, g2, &m, *hops, made)) return ConnectionOutcome::connected;
        return failed();
      }
      case Connection::continuous: {
        if (adjacent)
          if (const auto hop = hop_moving(p1, p2, g1, g2)) return connected({*hop}, std::nullopt);
        if (hops && several(p1, p2, g1, g2, nullptr, *hops, made)) return ConnectionOutcome::connected;
        return failed();
      }
    }
    return failed();
  }

 private:
  MotionClearance move(const Placement& a, const Placement& b, int grasp) {
    const MotionClearance m =
        move_clearance(motions_, environment_, a, b, parameter_values(graph_.grasps[static_cast<std::size_t>(grasp)]),
                       options_.rotation);
    note(m.clearance);
    return m;
  }
  void note(Clearance c) { undecided_ |= c == Clearance::undecided; }
  ConnectionOutcome failed() const { return undecided_ ? ConnectionOutcome::undecided : ConnectionOutcome::collision; }

  // The orders the regrasp between adjacent grasps u and v may use, in the graph's direction.
  std::vector<std::optional<Order>> orders(int u, int v) const {
    if (options_.method == Method::parallel) return {std::nullopt};
    const std::vector<Order> valid = graph_.pair(u, v).orders.list();
    return {valid.begin(), valid.end()};
  }

  // Stage answers at one placement: a sequential stage depends on the order only through the
  // moving finger and the fingers moved before it, so the 24 orders share 32 stages (docs/model.md §6).
  // The stages' collision answers at one placement, shared by the orders (sequential_orders.hpp).
  using StageClearances = StageAnswers<Clearance>;

  // What regrasp_clearance_at answers for (motion, o) at `at`, from the stages' answers.
  Clearance regrasp_clearance(const Placement& at, const RegraspMotion& motion, const std::optional<Order>& o,
                              StageClearances& known) {
    auto clearance = [&](const Stage& stage) {
      return stage_clearance_at(motions_, environment_, at, stage).clearance;
    };
    auto noted = [&](Clearance c) {
      note(c);
      return c;
    };
    if (!o) return noted(known.parallel([&] { return clearance(parallel_stage(motion)); }));
    Clearance total = Clearance::free;
    unsigned moved = 0;
    for (int k = 0; k < 4; ++k) {
      const int finger = (*o)[static_cast<std::size_t>(k)];
      const Clearance c =
          noted(known.sequential(finger, moved, [&] { return clearance(sequential_stage(motion, finger, moved)); }));
      if (c == Clearance::collides) return c;
      if (c == Clearance::undecided) total = c;
      moved |= 1u << finger;
    }
    return total;
  }

  // The regrasp u → v at a fixed placement with its first collision-free order.
  std::optional<RegraspHop> hop_at(const Placement& at, int u, int v) {
    const RegraspMotion motion = graph_motion(graph_, u, v, options_.method);
    StageClearances known;
    for (const auto& o : orders(u, v))
      if (regrasp_clearance(at, motion, o, known) == Clearance::free) return make_hop(graph_, u, v, options_.method, o);
    return std::nullopt;
  }

  // The regrasp u → v made while moving from a to b, with its first collision-free order.
  std::optional<RegraspHop> hop_moving(const Placement& a, const Placement& b, int u, int v) {
    const RegraspMotion motion = graph_motion(graph_, u, v, options_.method);
    for (const auto& o : orders(u, v)) {
      const Clearance c =
          combined_clearance(motions_, environment_, a, b, motion, options_.method, o, options_.rotation, u > v)
              .clearance;
      note(c);
      if (c == Clearance::free) return make_hop(graph_, u, v, options_.method, o);
    }
    return std::nullopt;
  }

  // M's step back, for one regrasp and for several alike: for each candidate in turn (an order
  // of the regrasp, or a grasp-graph path), where the move from p1 with g1 is blocked at sample
  // m.blocked, step back sample by sample to the first placement where `regrasp(candidate, k,
  // at)` gives free regrasps, and connect there if the move on to p2 with g2 is free; where the
  // move is not blocked, regrasp at p2 (k = n). The moves on are shared by the candidates.
  // A continuous decision certified the move up to its first contact's enclosure on the line
  // from p1 to p2; the edge goes to `at` as rounded to doubles, so that move is decided itself.
  template <class Candidate, class Regrasp>
  bool step_back(const std::vector<Candidate>& candidates, const Placement& p1, const Placement& p2, int g1, int g2,
                 const MotionClearance& m, Regrasp&& regrasp, RoadmapEdge& made) {
    const std::int64_t n = move_intervals(placement_distance(p1, p2, options_.rotation), motions_.sd());
    auto connected = [&](std::vector<RegraspHop> chain, const Placement& at) {
      made.regrasps = std::move(chain), made.regrasp_at = at;
      return true;
    };
    std::map<std::int64_t, Clearance> move_on;
    for (const Candidate& c : candidates) {
      if (m.blocked < 0) {
        if (auto chain = regrasp(c, n, p2)) return connected(std::move(*chain), p2);
        continue;
      }
      for (std::int64_t k = m.blocked - 1; k >= 0; --k) {
        const Placement at = interpolate(p1, p2, static_cast<double>(k) / static_cast<double>(n), options_.rotation);
        auto chain = regrasp(c, k, at);
        if (!chain) continue;
        const auto [on, fresh] = move_on.try_emplace(k, Clearance::free);
        if (fresh) {
          on->second = move(at, p2, g2).clearance;
          if (on->second == Clearance::free && k > 0 && motions_.continuous()) on->second = move(p1, at, g1).clearance;
        }
        if (on->second == Clearance::free) return connected(std::move(*chain), at);
        break;  // regrasped at the first free placement; the rest of the way is blocked
      }
    }
    return false;
  }

  // M with one regrasp: move with g1 until the first sample that is not certainly free; step
  // back to the first placement where the regrasp is free; regrasp; move on with g2. With M_s
  // each order is tried so in turn; the orders share the stages' answers at each placement.
  bool midway_single(const Placement& p1, const Placement& p2, int g1, int g2, const MotionClearance& m,
                     RoadmapEdge& made) {
    const RegraspMotion motion = graph_motion(graph_, g1, g2, options_.method);
    std::map<std::int64_t, StageClearances> stages_at;
    return step_back(
        orders(g1, g2), p1, p2, g1, g2, m,
        [&](const std::optional<Order>& o, std::int64_t k,
            const Placement& at) -> std::optional<std::vector<RegraspHop>> {
          if (regrasp_clearance(at, motion, o, stages_at[k]) != Clearance::free) return std::nullopt;
          return std::vector<RegraspHop>{make_hop(graph_, g1, g2, options_.method, o)};
        },
        made);
  }

  // The grasp-graph paths from g1 to g2 tried for several regrasps: the first options.paths
  // simple paths found by depth-first search in index order, shortest first, of at most
  // options.regrasps edges. Trying a bounded number keeps an attempt's cost a small multiple of
  // the single regrasp's (a search over every path at every placement M steps back to is not).
  std::vector<std::vector<int>> candidate_paths(int g1, int g2, const GraspHops& hops) const {
    std::vector<std::vector<int>> found;
    std::vector<int> path{g1};
    std::function<void(int)> extend = [&](int length) {
      if (static_cast<int>(found.size()) >= options_.paths) return;
      const int u = path.back();
      const int left = length - static_cast<int>(path.size()) + 1;
      if (left == 0) {
        if (u == g2) found.push_back(path);
        return;
      }
      for (int v : hops.neighbours[static_cast<std::size_t>(u)]) {
        const int d = hops.distance[static_cast<std::size_t>(v)];
        if (d < 0 || d > left - 1 || std::find(path.begin(), path.end(), v) != path.end()) continue;
        path.push_back(v);
        extend(length);
        path.pop_back();
      }
    };
    for (int length = hops.distance[static_cast<std::size_t>(g1)]; length <= options_.regrasps; ++length)
      extend(length);
    return found;
  }

  // The hops of `path` made one after another by `hop(k, u, v)`; nothing if one is not free.
  template <class Hop>
  static std::optional<std::vector<RegraspHop>> walk_path(const std::vector<int>& path, Hop&& hop) {
    std::vector<RegraspHop> out;
    for (std::size_t k = 0; k + 1 < path.size(); ++k) {
      const std::optional<RegraspHop> h = hop(k, path[k], path[k + 1]);
      if (!h) return std::nullopt;
      out.push_back(*h);
    }
    return out;
  }

  // Several regrasps (thesis §5.2) along the candidate paths in turn: S and E make them at their
  // placement; M steps back from the first blocked sample to the first placement where the
  // path's regrasps are free, as for the orders of one regrasp; C makes the k-th of n over the
  // k-th of n equal parts of the way. Each regrasp takes its first collision-free order.
  bool several(const Placement& p1, const Placement& p2, int g1, int g2, const MotionClearance* move_first,
               const GraspHops& hops, RoadmapEdge& made) {
    const auto paths = candidate_paths(g1, g2, hops);
    auto connected = [&](std::vector<RegraspHop> chain, std::optional<Placement> at) {
      made.regrasps = std::move(chain), made.regrasp_at = at;
      return true;
    };
    // Hop answers at placement index k (−1: p1; n: p2), shared by the paths.
    std::map<std::tuple<std::int64_t, int, int>, std::optional<RegraspHop>> known;
    auto hop_at_index = [&](std::int64_t k, const Placement& at) {
      return [&, k](std::size_t, int u, int v) {
        const auto [it, fresh] = known.try_emplace({k, u, v});
        if (fresh) it->second = hop_at(at, u, v);
        return it->second;
      };
    };
    const std::int64_t n = move_intervals(placement_distance(p1, p2, options_.rotation), motions_.sd());
    switch (options_.connection) {
      case Connection::start:
      case Connection::end: {
        const bool at_start = options_.connection == Connection::start;
        const Placement& at = at_start ? p1 : p2;
        for (const auto& path : paths)
          if (auto chain = walk_path(path, hop_at_index(at_start ? -1 : n, at)))
            return connected(std::move(*chain), at);
        return false;
      }
      case Connection::midway:
        return step_back(
            paths, p1, p2, g1, g2, *move_first,
            [&](const std::vector<int>& path, std::int64_t k, const Placement& at) {
              return walk_path(path, hop_at_index(k, at));
            },
            made);
      case Connection::continuous: {
        std::map<std::array<int, 4>, std::optional<RegraspHop>> moving;
        for (const auto& path : paths) {
          const int length = static_cast<int>(path.size()) - 1;
          auto chain = walk_path(path, [&](std::size_t depth, int u, int v) {
            const auto [it, fresh] = moving.try_emplace({static_cast<int>(depth), length, u, v});
            if (fresh) {
              const double l = length;
              it->second = hop_moving(interpolate(p1, p2, static_cast<double>(depth) / l, options_.rotation),
                                      interpolate(p1, p2, static_cast<double>(depth + 1) / l, options_.rotation), u, v);
            }
            return it->second;
          });
          if (chain) return connected(std::move(*chain), std::nullopt);
        }
        return false;
      }
    }
    return false;
  }

  const MotionValidator& motions_;
  const Environment& environment_;
  const GraspGraph& graph_;
  const RoadmapOptions& options_;
  bool undecided_ = false;
};

}  // namespace

ConnectionOutcome connect_nodes(const MotionValidator& motions, const Environment& environment, const GraspGraph& graph,
                                const RoadmapNode& from, const RoadmapNode& to, const RoadmapOptions& options,
                                RoadmapEdge* edge) {
  RoadmapEdge made;
  const ConnectionOutcome o = Connector(motions, environment, graph, options).connect(from, to, made);
  if (o == ConnectionOutcome::connected && edge) {
    made.a = edge->a, made.b = edge->b;
    *edge = std::move(made);
  }
  return o;
}

namespace {

// Whether the body with grasp `grasp` is certainly free at p.
bool body_free(const MotionValidator& motions, const Environment& environment, const GraspGraph& graph,
               const Placement& p, int grasp) {
  return motions.check_body(environment, p, parameter_values(graph.grasps[static_cast<std::size_t>(grasp)]))
             .clearance == Clearance::free;
}

// The nodes (docs/model.md §10): a grasp drawn from the graph, then placements until the body is
// certainly free.
void draw_nodes(const MotionValidator& motions, const Environment& environment, const GraspGraph& graph,
                const RoadmapOptions& options, Rng& rng, Roadmap& map) {
  const auto b = environment.bounds_double();
  for (int i = 0; i < options.nodes; ++i) {
    RoadmapNode node;
    node.grasp = static_cast<int>(rng.uniform01() * static_cast<double>(graph.grasps.size()));
    for (std::int64_t draws = 0;; ++draws) {
      if (draws >= options.max_placement_draws)
        throw InputError("roadmap: no collision-free placement for node " + std::to_string(i) + " in " +
                         std::to_string(options.max_placement_draws) + " draws; is the workspace too full?");
      node.placement = {b[0] + (b[2] - b[0]) * rng.uniform01(), b[1] + (b[3] - b[1]) * rng.uniform01(),
                        2 * std::numbers::pi * rng.uniform01()};
      ++map.placement_draws;
      if (body_free(motions, environment, graph, node.placement, node.grasp)) break;
    }
    map.nodes.push_back(node);
  }
}

// The attempts, in Algorithm 1's order: node i tries nodes j < i (its nearest, with that
// neighbourhood); node i's attempts begin at first_of[i].
struct Attempts {
  std::vector<std::array<int, 2>> pairs;
  std::vector<std::size_t> first_of;
};

Attempts attempts_of(const Roadmap& map, const RoadmapOptions& options) {
  Attempts out;
  out.first_of.assign(static_cast<std::size_t>(options.nodes) + 1, 0);
  for (int i = 1; i < options.nodes; ++i) {
    out.first_of[static_cast<std::size_t>(i)] = out.pairs.size();
    std::vector<int> js(static_cast<std::size_t>(i));
    for (int j = 0; j < i; ++j) js[static_cast<std::size_t>(j)] = j;
    if (options.neighbourhood == Neighbourhood::nearest && static_cast<int>(js.size()) > options.nearest) {
      std::stable_sort(js.begin(), js.end(), [&](int x, int y) {
        return placement_distance(map.nodes[i].placement, map.nodes[x].placement, options.rotation) <
               placement_distance(map.nodes[i].placement, map.nodes[y].placement, options.rotation);
      });
      js.resize(static_cast<std::size_t>(options.nearest));
      std::sort(js.begin(), js.end());
    }
    for (int j : js) out.pairs.push_back({i, j});
  }
  out.first_of[static_cast<std::size_t>(options.nodes)] = out.pairs.size();
  return out;
}

// The attempts made, each's outcome and edge, independent ones on the worker threads.
class AttemptRun {
 public:
  AttemptRun(const MotionValidator& motions, const Environment& environment, const GraspGraph& graph,
             const RoadmapOptions& options, Roadmap& map, const Attempts& attempts,
             const std::function<void(std::int64_t, std::int64_t)>& progress)
      : motions_(motions),
        environment_(environment),
        graph_(graph),
        options_(options),
        map_(map),
        attempts_(attempts),
        progress_(progress),
        outcomes_(attempts.pairs.size(), ConnectionOutcome::skipped),
        made_(attempts.pairs.size()) {}

  void run() {
    const bool choose = options_.grasp_choice == GraspChoice::first_connection;
    if (!choose && options_.neighbourhood != Neighbourhood::skip_connected)
      parallel_for(
          static_cast<std::int64_t>(attempts_.pairs.size()), options_.threads,
          [&](std::int64_t k) { attempt(static_cast<std::size_t>(k)); }, progress_, 4);
    else
      in_order(choose);
  }
  // The counts, the edges made and their components, into the map.
  void tally();

 private:
  void attempt(std::size_t k) {
    const auto [i, j] = attempts_.pairs[k];
    made_[k].a = i, made_[k].b = j;
    outcomes_[k] = connect_nodes(motions_, environment_, graph_, map_.nodes[static_cast<std::size_t>(i)],
                                 map_.nodes[static_cast<std::size_t>(j)], options_, &made_[k]);
  }
  void tick(std::int64_t more) {
    done_ += more;
    if (progress_) progress_(done_, static_cast<std::int64_t>(attempts_.pairs.size()));
  }
  // Thesis §5.2: node i's grasp is settled by its first connection, tried in order with its
  // drawn grasp, then node j's, then the grasps adjacent to node j's (each where the body is free).
  bool settle_grasp(int i, std::size_t k);
  // Each node's attempts depend on the ones before: its grasp is settled by the first
  // connection, and skip-connected skips nodes already in its component.
  void in_order(bool choose);

  const MotionValidator& motions_;
  const Environment& environment_;
  const GraspGraph& graph_;
  const RoadmapOptions& options_;
  Roadmap& map_;
  const Attempts& attempts_;
  const std::function<void(std::int64_t, std::int64_t)>& progress_;
  std::vector<ConnectionOutcome> outcomes_;
  std::vector<RoadmapEdge> made_;
  std::int64_t done_ = 0;
};

bool AttemptRun::settle_grasp(int i, std::size_t k) {
  const int j = attempts_.pairs[k][1];
  const int drawn = map_.nodes[static_cast<std::size_t>(i)].grasp;
  const int theirs = map_.nodes[static_cast<std::size_t>(j)].grasp;
  std::vector<int> candidates{drawn};
  if (theirs != drawn) candidates.push_back(theirs);
  const GraspHops around(graph_, options_.method, theirs);
  for (int v : around.neighbours[static_cast<std::size_t>(theirs)])
    if (v != drawn) candidates.push_back(v);
  // The candidates are tried at once; the first in this order that connects is taken, as if
  // they were tried one after another.
  const RoadmapNode& node = map_.nodes[static_cast<std::size_t>(i)];
  std::vector<ConnectionOutcome> tried(candidates.size(), ConnectionOutcome::skipped);
  RoadmapEdge blank;
  blank.a = i, blank.b = j;
  std::vector<RoadmapEdge> edges(candidates.size(), blank);
  parallel_for(
      static_cast<std::int64_t>(candidates.size()), options_.threads,
      [&](std::int64_t q) {
        const int c = candidates[static_cast<std::size_t>(q)];
        if (c != drawn && !body_free(motions_, environment_, graph_, node.placement, c)) return;
        tried[static_cast<std::size_t>(q)] =
            connect_nodes(motions_, environment_, graph_, {node.placement, c}, map_.nodes[static_cast<std::size_t>(j)],
                          options_, &edges[static_cast<std::size_t>(q)]);
      },
      {}, 1);
  for (std::size_t q = 0; q < candidates.size(); ++q)
    if (tried[q] == ConnectionOutcome::connected) {
      map_.nodes[static_cast<std::size_t>(i)].grasp = candidates[q];
      outcomes_[k] = tried[q], made_[k] = edges[q];
      return true;
    }
  outcomes_[k] = tried[0];  // the drawn grasp's answer
  return false;
}

void AttemptRun::in_order(bool choose) {
  UnionFind components(options_.nodes);
  for (int i = 1; i < options_.nodes; ++i) {
    std::size_t k = attempts_.first_of[static_cast<std::size_t>(i)];
    const std::size_t end = attempts_.first_of[static_cast<std::size_t>(i) + 1];
    bool settled = !choose;
    const int drawn = map_.nodes[static_cast<std::size_t>(i)].grasp;
    for (; k < end && (!settled || options_.neighbourhood == Neighbourhood::skip_connected); ++k) {
      const int j = attempts_.pairs[k][1];
      if (options_.neighbourhood == Neighbourhood::skip_connected && components.connected(i, j)) {
        tick(1);
        continue;
      }
      if (settled)
        attempt(k);
      else
        settled = settle_grasp(i, k);
      if (outcomes_[k] == ConnectionOutcome::connected) components.unite(i, j);
      tick(1);
    }
    if (map_.nodes[static_cast<std::size_t>(i)].grasp != drawn) ++map_.changed_grasps;
    // Settled, the rest of node i's attempts are independent of each other.
    const std::size_t rest = k;
    parallel_for(static_cast<std::int64_t>(end - rest), options_.threads,
                 [&](std::int64_t q) { attempt(rest + static_cast<std::size_t>(q)); });
    tick(static_cast<std::int64_t>(end - rest));
  }
}

void AttemptRun::tally() {
  std::vector<std::array<int, 2>> edges;
  for (std::size_t k = 0; k < attempts_.pairs.size(); ++k) {
    switch (outcomes_[k]) {
      case ConnectionOutcome::connected:
        map_.regrasps += static_cast<std::int64_t>(made_[k].regrasps.size());
        map_.edges.push_back(made_[k]);
        edges.push_back(attempts_.pairs[k]);
        break;
      case ConnectionOutcome::not_adjacent:
        ++map_.not_adjacent;
        break;
      case ConnectionOutcome::collision:
        ++map_.collisions;
        break;
      case ConnectionOutcome::undecided:
        ++map_.undecided;
        break;
      case ConnectionOutcome::skipped:
        ++map_.skipped;
        break;
    }
    if (outcomes_[k] != ConnectionOutcome::skipped) ++map_.attempts;
  }
  map_.components = summarise_components(options_.nodes, edges);
}

}  // namespace

Roadmap build_roadmap(const MotionValidator& motions, const Environment& environment, const GraspGraph& graph,
                      const RoadmapOptions& options, Rng& rng,
                      const std::function<void(std::int64_t, std::int64_t)>& progress) {
  if (graph.grasps.empty()) throw InputError("roadmap: the grasp graph has no grasps");
  if (options.nodes < 1) throw InputError("roadmap: needs at least one node");
  if (options.regrasps < 1) throw InputError("roadmap: an edge needs to allow at least one regrasp");
  if (motions.sd() != options.sd) throw InputError("roadmap: options.sd differs from the motion validator's sd");
  Roadmap map;
  draw_nodes(motions, environment, graph, options, rng, map);
  const Attempts attempts = attempts_of(map, options);
  AttemptRun run(motions, environment, graph, options, map, attempts, progress);
  run.run();
  run.tally();
  return map;
}

Roadmap build_roadmap(const Checker& checker, const Environment& environment, const GraspGraph& graph,
                      const RoadmapOptions& options, Rng& rng,
                      const std::function<void(std::int64_t, std::int64_t)>& progress) {
  return build_roadmap(*checker.motion_validator(options.sd), environment, graph, options, rng, progress);
}

}  // namespace regrasp
