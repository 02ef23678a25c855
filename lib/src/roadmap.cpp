#include "regrasp/roadmap.hpp"

#include <algorithm>
#include <numbers>
#include <string>

#include "regrasp/input_error.hpp"
#include "regrasp/parallel_for.hpp"

namespace regrasp {

std::string_view to_string(Connection c) {
  switch (c) {
    case Connection::start: return "S";
    case Connection::end: return "E";
    case Connection::midway: return "M";
    case Connection::continuous: return "C";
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

namespace {

// A motion's answer as a connection's: free, a certain collision, or an undecided sample.
ConnectionOutcome outcome_of(Verdict v) {
  return v == Verdict::valid ? ConnectionOutcome::connected
         : v == Verdict::invalid ? ConnectionOutcome::collision
                                 : ConnectionOutcome::undecided;
}

}  // namespace

ConnectionOutcome connect_nodes(const Checker& checker, const Problem& problem, const Environment& environment,
                                const GraspGraph& graph, const RoadmapNode& from, const RoadmapNode& to,
                                const RoadmapOptions& options, RoadmapEdge* edge) {
  const Grasp& g1 = graph.grasps[static_cast<std::size_t>(from.grasp)];
  const Grasp& g2 = graph.grasps[static_cast<std::size_t>(to.grasp)];
  const Placement& p1 = from.placement;
  const Placement& p2 = to.placement;
  RoadmapEdge made;
  auto move = [&](const Placement& a, const Placement& b, const Grasp& g) {
    return check_move(checker, problem, environment, a, b, parameter_values(g), options.sd, options.rotation);
  };
  auto done = [&](ConnectionOutcome o) {
    if (o == ConnectionOutcome::connected && edge) *edge = made;
    return o;
  };
  if (from.grasp == to.grasp) return done(outcome_of(move(p1, p2, g1).verdict));

  const GraspPair& pair = graph.pair(from.grasp, to.grasp);
  if ((options.method == Method::parallel ? pair.parallel : pair.sequential) != Verdict::valid)
    return ConnectionOutcome::not_adjacent;
  // The grasp graph decided the regrasp from its lower-numbered grasp to the higher one; going
  // the other way is the same motion run backwards (the same states, orders reversed).
  const bool backwards = from.grasp > to.grasp;
  const Grasp& low = backwards ? g2 : g1;
  const Grasp& high = backwards ? g1 : g2;
  const RegraspMotion motion = RegraspMotion::make(
      low, high, choose_mapping(low, high, graph.interpolation, options.method, graph.mapping), graph.interpolation);
  std::vector<std::optional<Order>> orders;
  if (options.method == Method::parallel)
    orders.push_back(std::nullopt);
  else
    for (const Order& o : pair.orders) orders.push_back(o);
  made.regrasp = true;
  auto regrasp_at = [&](const Placement& at, const std::optional<Order>& o) {
    return check_regrasp_at(checker, problem, environment, at, motion, options.method, o, options.sd).verdict;
  };
  auto used = [&](const std::optional<Order>& o) -> std::optional<Order> {
    if (!o || !backwards) return o;
    return Order{(*o)[3], (*o)[2], (*o)[1], (*o)[0]};
  };

  bool undecided = false;
  auto note = [&](Verdict v) { undecided |= v == Verdict::degenerate; };
  switch (options.connection) {
    case Connection::start:
    case Connection::end: {
      // S: regrasp at p1, then move with g2; E: move with g1, then regrasp at p2.
      const bool at_start = options.connection == Connection::start;
      const MotionCollision m = move(p1, p2, at_start ? g2 : g1);
      if (m.verdict != Verdict::valid) return done(outcome_of(m.verdict));
      for (const auto& o : orders) {
        const Verdict r = regrasp_at(at_start ? p1 : p2, o);
        note(r);
        if (r == Verdict::valid) {
          made.order = used(o), made.regrasp_at = at_start ? p1 : p2;
          return done(ConnectionOutcome::connected);
        }
      }
      break;
    }
    case Connection::midway: {
      // Move with g1 until the first sample that is not certainly free; step back sample by
      // sample to the first placement where the regrasp is free; regrasp; move on with g2.
      const MotionCollision m = move(p1, p2, g1);
      const std::int64_t n = move_intervals(placement_distance(p1, p2, options.rotation), options.sd);
      for (const auto& o : orders) {
        if (m.blocked < 0) {
          const Verdict r = regrasp_at(p2, o);
          note(r);
          if (r == Verdict::valid) {
            made.order = used(o), made.regrasp_at = p2;
            return done(ConnectionOutcome::connected);
          }
          continue;
        }
        for (std::int64_t k = m.blocked - 1; k >= 0; --k) {
          const Placement at = interpolate(p1, p2, static_cast<double>(k) / static_cast<double>(n), options.rotation);
          const Verdict r = regrasp_at(at, o);
          note(r);
          if (r != Verdict::valid) continue;
          const Verdict on = move(at, p2, g2).verdict;
          note(on);
          if (on == Verdict::valid) {
            made.order = used(o), made.regrasp_at = at;
            return done(ConnectionOutcome::connected);
          }
          break;  // regrasped at the first free placement; the rest of the way is blocked
        }
      }
      break;
    }
    case Connection::continuous: {
      for (const auto& o : orders) {
        const Verdict c = check_combined(checker, problem, environment, p1, p2, motion, options.method, o, options.sd,
                                         options.rotation, backwards)
                              .verdict;
        note(c);
        if (c == Verdict::valid) {
          made.order = used(o);
          return done(ConnectionOutcome::connected);
        }
      }
      break;
    }
  }
  return undecided ? ConnectionOutcome::undecided : ConnectionOutcome::collision;
}

Roadmap build_roadmap(const Checker& checker, const Problem& problem, const Environment& environment,
                      const GraspGraph& graph, const RoadmapOptions& options, Rng& rng,
                      const std::function<void(std::int64_t, std::int64_t)>& progress) {
  if (graph.grasps.empty()) throw InputError("roadmap: the grasp graph has no grasps");
  if (options.nodes < 1) throw InputError("roadmap: needs at least one node");
  Roadmap map;
  const auto b = environment.bounds_double();
  for (int i = 0; i < options.nodes; ++i) {
    RoadmapNode node;
    node.grasp = static_cast<int>(rng.uniform01() * static_cast<double>(graph.grasps.size()));
    const auto f = parameter_values(graph.grasps[static_cast<std::size_t>(node.grasp)]);
    for (std::int64_t draws = 0;; ++draws) {
      if (draws >= options.max_placement_draws)
        throw InputError("roadmap: no collision-free placement for node " + std::to_string(i) + " in " +
                         std::to_string(options.max_placement_draws) + " draws; is the workspace too full?");
      node.placement = {b[0] + (b[2] - b[0]) * rng.uniform01(), b[1] + (b[3] - b[1]) * rng.uniform01(),
                        2 * std::numbers::pi * rng.uniform01()};
      ++map.placement_draws;
      if (checker.check_body(problem, environment, node.placement, f).verdict == Verdict::valid) break;
    }
    map.nodes.push_back(node);
  }

  // The attempts, in Algorithm 1's order: node i tries nodes j < i.
  std::vector<std::array<int, 2>> attempts;
  for (int i = 1; i < options.nodes; ++i) {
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
    for (int j : js) attempts.push_back({i, j});
  }
  std::vector<ConnectionOutcome> outcomes(attempts.size(), ConnectionOutcome::skipped);
  std::vector<RoadmapEdge> made(attempts.size());
  auto attempt = [&](std::size_t k) {
    const auto [i, j] = attempts[k];
    outcomes[k] = connect_nodes(checker, problem, environment, graph, map.nodes[static_cast<std::size_t>(i)],
                                map.nodes[static_cast<std::size_t>(j)], options, &made[k]);
    made[k].a = i, made[k].b = j;
  };
  if (options.neighbourhood == Neighbourhood::skip_connected) {
    // Each attempt depends on the edges before it: in order, skipping nodes already connected.
    std::vector<int> parent(static_cast<std::size_t>(options.nodes));
    for (int v = 0; v < options.nodes; ++v) parent[static_cast<std::size_t>(v)] = v;
    auto find = [&](int v) {
      while (parent[static_cast<std::size_t>(v)] != v) v = parent[static_cast<std::size_t>(v)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(v)])];
      return v;
    };
    for (std::size_t k = 0; k < attempts.size(); ++k) {
      const auto [i, j] = attempts[k];
      if (find(i) != find(j)) {
        attempt(k);
        if (outcomes[k] == ConnectionOutcome::connected) parent[static_cast<std::size_t>(std::max(find(i), find(j)))] = std::min(find(i), find(j));
      }
      if (progress) progress(static_cast<std::int64_t>(k + 1), static_cast<std::int64_t>(attempts.size()));
    }
  } else {
    parallel_for(static_cast<std::int64_t>(attempts.size()), options.threads,
                 [&](std::int64_t k) { attempt(static_cast<std::size_t>(k)); }, progress, 4);
  }
  std::vector<std::array<int, 2>> edges;
  for (std::size_t k = 0; k < attempts.size(); ++k) {
    switch (outcomes[k]) {
      case ConnectionOutcome::connected:
        map.edges.push_back(made[k]);
        edges.push_back(attempts[k]);
        break;
      case ConnectionOutcome::not_adjacent: ++map.not_adjacent; break;
      case ConnectionOutcome::collision: ++map.collisions; break;
      case ConnectionOutcome::undecided: ++map.undecided; break;
      case ConnectionOutcome::skipped: ++map.skipped; break;
    }
    if (outcomes[k] != ConnectionOutcome::skipped) ++map.attempts;
  }
  map.components = summarise_components(options.nodes, edges);
  return map;
}

}  // namespace regrasp
