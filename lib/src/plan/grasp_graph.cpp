#include "regrasp/plan/grasp_graph.hpp"

#include <algorithm>

#include "regrasp/plan/parallel_for.hpp"
#include "regrasp/plan/union_find.hpp"

namespace regrasp {

std::string_view to_string(GraphKind kind) {
  switch (kind) {
    case GraphKind::parallel:
      return "parallel";
    case GraphKind::sequential:
      return "sequential";
    default:
      return "combined";
  }
}

ComponentSummary summarise_components(int vertices, const std::vector<std::array<int, 2>>& edges) {
  UnionFind sets(vertices);
  for (const auto& e : edges) sets.unite(e[0], e[1]);
  std::vector<std::int64_t> size(static_cast<std::size_t>(vertices), 0);
  for (int v = 0; v < vertices; ++v) ++size[static_cast<std::size_t>(sets.find(v))];
  ComponentSummary out;
  out.edges = static_cast<std::int64_t>(edges.size());
  for (auto s : size)
    if (s > 0) out.sizes.push_back(s);
  std::sort(out.sizes.begin(), out.sizes.end(), std::greater<>());
  out.components = static_cast<std::int64_t>(out.sizes.size());
  out.largest = out.sizes.empty() ? 0 : out.sizes.front();
  return out;
}

std::vector<std::array<int, 2>> grasp_pairs(int n) {
  std::vector<std::array<int, 2>> out;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) out.push_back({i, j});
  return out;
}

const GraspPair& GraspGraph::pair(int i, int j) const {
  if (i > j) std::swap(i, j);
  const std::int64_t n = static_cast<std::int64_t>(grasps.size());
  return pairs[static_cast<std::size_t>(i * n - static_cast<std::int64_t>(i) * (i + 1) / 2 + (j - i - 1))];
}

std::vector<std::array<int, 2>> GraspGraph::edges(GraphKind kind) const {
  const bool parallel_edges = kind != GraphKind::sequential, sequential_edges = kind != GraphKind::parallel;
  std::vector<std::array<int, 2>> out;
  for (const auto& p : pairs)
    if ((parallel_edges && p.parallel == Verdict::valid) || (sequential_edges && p.sequential == Verdict::valid))
      out.push_back({p.i, p.j});
  return out;
}

void GraspGraph::summarise() {
  const int n = static_cast<int>(grasps.size());
  parallel = summarise_components(n, edges(GraphKind::parallel));
  sequential = summarise_components(n, edges(GraphKind::sequential));
  combined = summarise_components(n, edges(GraphKind::combined));
}

namespace {

// Each grasp's prepared form (Checker::prepare), made once for its n − 1 pairs.
using PreparedGrasps = std::vector<std::unique_ptr<const PreparedGrasp>>;

PreparedGrasps prepared_grasps(const Checker& checker, const std::vector<Grasp>& grasps, int threads) {
  PreparedGrasps out(grasps.size());
  parallel_for(static_cast<std::int64_t>(grasps.size()), threads, [&](std::int64_t k) {
    out[static_cast<std::size_t>(k)] = checker.prepare(grasps[static_cast<std::size_t>(k)]);
  });
  return out;
}

GraspPair decide_pair(const Checker& checker, const std::vector<Grasp>& grasps, const PreparedGrasps& prepared, int i,
                      int j, const GraspGraphOptions& options) {
  GraspPair p{i, j, Verdict::invalid, Verdict::invalid, {}};
  const Grasp& a = grasps[i];
  const Grasp& b = grasps[j];
  const PreparedEnds ends{prepared[static_cast<std::size_t>(i)].get(), prepared[static_cast<std::size_t>(j)].get()};
  const Permutation par = choose_mapping(a, b, options.interpolation, Method::parallel, options.mapping);
  p.parallel = checker.parallel_verdict(RegraspMotion::make(a, b, par, options.interpolation), ends);
  const Permutation seq = choose_mapping(a, b, options.interpolation, Method::sequential, options.mapping);
  OrderVerdicts s = checker.all_orders_verdicts(RegraspMotion::make(a, b, seq, options.interpolation), ends);
  p.sequential = s.verdict;
  p.orders = OrderSet(s.valid_orders);
  return p;
}

}  // namespace

RegraspMotion graph_motion(const GraspGraph& graph, int i, int j, Method method) {
  const Grasp& low = graph.grasps[static_cast<std::size_t>(std::min(i, j))];
  const Grasp& high = graph.grasps[static_cast<std::size_t>(std::max(i, j))];
  return RegraspMotion::make(low, high, choose_mapping(low, high, graph.interpolation, method, graph.mapping),
                             graph.interpolation);
}

GraspGraph extend_grasp_graph(const Checker& checker, const GraspGraph& graph, const std::vector<Grasp>& extra,
                              int threads) {
  GraspGraph g;
  g.grasps = graph.grasps;
  g.grasps.insert(g.grasps.end(), extra.begin(), extra.end());
  g.counts = graph.counts;
  g.interpolation = graph.interpolation;
  g.mapping = graph.mapping;
  const int old_n = static_cast<int>(graph.grasps.size()), n = static_cast<int>(g.grasps.size());
  GraspGraphOptions options;
  options.interpolation = graph.interpolation;
  options.mapping = graph.mapping;
  const std::vector<std::array<int, 2>> index = grasp_pairs(n);
  g.pairs.resize(index.size());
  const PreparedGrasps prepared = prepared_grasps(checker, g.grasps, threads);
  parallel_for(static_cast<std::int64_t>(index.size()), threads, [&](std::int64_t k) {
    const auto [i, j] = index[static_cast<std::size_t>(k)];
    g.pairs[static_cast<std::size_t>(k)] =
        j < old_n ? graph.pair(i, j) : decide_pair(checker, g.grasps, prepared, i, j, options);
  });
  g.summarise();
  return g;
}

GraspGraph build_grasp_graph(const Checker& checker, GeneratedGrasps generated, const GraspGraphOptions& options) {
  GraspGraph g;
  g.grasps = std::move(generated.grasps);
  g.counts = generated.counts;
  g.interpolation = options.interpolation;
  g.mapping = options.mapping;
  const int n = static_cast<int>(g.grasps.size());
  const std::vector<std::array<int, 2>> index = grasp_pairs(n);
  g.pairs.resize(index.size());

  // A checker may refuse a pair (InputError, e.g. too many samples): parallel_for stops every
  // worker and rethrows it here.
  const PreparedGrasps prepared = prepared_grasps(checker, g.grasps, options.threads);
  parallel_for(
      static_cast<std::int64_t>(index.size()), options.threads,
      [&](std::int64_t k) { g.pairs[k] = decide_pair(checker, g.grasps, prepared, index[k][0], index[k][1], options); },
      options.progress);

  g.summarise();
  return g;
}

GraspGraph build_random_grasp_graph(const Checker& checker, const RandomGraphSpec& spec,
                                    std::function<void(std::int64_t, std::int64_t)> progress) {
  Rng rng(spec.seed);
  GeneratedGrasps grasps = generate_valid_grasps(checker, spec.grasps, rng, spec.max_attempts);
  GraspGraphOptions options = spec.options;
  options.progress = std::move(progress);
  return build_grasp_graph(checker, std::move(grasps), options);
}

}  // namespace regrasp
