#include "regrasp/experiments/sampling_study.hpp"

#include <algorithm>
#include <deque>
#include <chrono>
#include <cmath>
#include <optional>

#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/model/input_error.hpp"
#include "regrasp/io/json_format.hpp"
#include "regrasp/plan/parallel_for.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace regrasp::experiments {
namespace {

constexpr int kMethods = 3;  // parallel, sequential, combined (GraphKind)

// The rank of an order among the 24 in lexicographic order (the Lehmer code).
int order_rank(const Order& order) {
  static constexpr int kFactorial[4] = {6, 2, 1, 0};
  int rank = 0;
  for (int i = 0; i < 3; ++i) {
    int smaller = 0;
    for (int j = i + 1; j < 4; ++j) smaller += order[j] < order[i];
    rank += smaller * kFactorial[i];
  }
  return rank;
}

Order order_of_rank(int rank) {
  Order o{0, 1, 2, 3};
  for (int k = 0; k < rank; ++k) std::next_permutation(o.begin(), o.end());
  return o;
}

std::uint32_t order_mask(const std::vector<Order>& orders) {
  std::uint32_t m = 0;
  for (const auto& o : orders) m |= 1u << order_rank(o);
  return m;
}

// A clock that reads zero when timing is off, so untimed studies are reproducible.
class Stopwatch {
 public:
  explicit Stopwatch(bool on) : on_(on) {
    if (on_) start_ = std::chrono::steady_clock::now();
  }
  std::int64_t ns() const {
    if (!on_) return 0;
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  bool on_;
  std::chrono::steady_clock::time_point start_;
};

// The failing set's component around the exact witness t* between its two neighbouring samples
// (both valid, or the sampled backend would have said invalid). Its ends are found by bisection
// with the sampled backend's own state test, 60 halvings each; where that test cannot see the
// failure at t* (a violation below double resolution) the length comes out near zero.
MissedInterval missed_interval(const sampled::SampledChecker& sampled, const exact::ExactChecker& exact,
                               const Problem& problem, const Stage& stage, double t_star, double overlap) {
  const double travel = stage.travel_length(problem.boundary);
  const std::int64_t n = sampled::sample_intervals(travel, problem.radius, overlap);
  const double dn = static_cast<double>(n);
  const double gap = std::clamp(std::floor(t_star * dn), 0.0, dn - 1);
  const double lo = gap / dn, hi = (gap + 1) / dn;
  auto state = [&](double t) {
    Grasp g;
    for (int i = 0; i < 4; ++i) g[i] = FingerParameter::make(stage.parameter(i, t), "missed interval");
    return g;
  };
  auto fails = [&](double t) { return sampled.check_grasp(state(t)).verdict != Verdict::valid; };
  auto boundary = [&](double good, double bad) {
    for (int k = 0; k < 60; ++k) {
      const double mid = 0.5 * (good + bad);
      (fails(mid) ? bad : good) = mid;
    }
    return 0.5 * (good + bad);
  };
  const double t = std::clamp(t_star, lo, hi);
  const double length = std::max(0.0, boundary(hi, t) - boundary(lo, t));
  // The samples the sampled backend accepted on either side: their certified ε, the lesser.
  const double epsilon =
      std::min(exact.grasp_quality(state(lo))->epsilon.value(), exact.grasp_quality(state(hi))->epsilon.value());
  return {length * dn, length * travel / problem.radius, epsilon};
}

// Two motions between the same grasps are the same when the mapping and every finger's signed
// change agree exactly (the interpolation only chooses the changes).
bool same_motion(const RegraspMotion& x, const RegraspMotion& y) {
  if (x.mapping != y.mapping) return false;
  for (int i = 0; i < 4; ++i)
    if (x.fingers[i].delta != y.fingers[i].delta) return false;
  return true;
}

void add_missed(DecisionTally& t, const MissedInterval& m) {
  ++t.missed;
  t.missed_steps_sum += m.steps;
  t.missed_radii_sum += m.radii;
  t.missed_steps_max = std::max(t.missed_steps_max, m.steps);
  t.missed_radii_max = std::max(t.missed_radii_max, m.radii);
  if (m.epsilon < 0) return;
  ++t.missed_epsilon_count;
  t.missed_epsilon_sum += m.epsilon;
  t.missed_epsilon_max = std::max(t.missed_epsilon_max, m.epsilon);
}

// Everything decided for one pair, one interpolation and one method.
struct MethodOutcome {
  Verdict exact = Verdict::invalid;
  std::uint32_t exact_orders = 0;
  std::int64_t exact_ns = 0;
  struct AtOverlap {
    Verdict sampled = Verdict::invalid;
    std::uint32_t sampled_orders = 0;
    std::int64_t sampled_ns = 0;
    std::int64_t order_false_accepts = 0, order_degenerate = 0;
    std::vector<MissedInterval> missed;
  };
  std::vector<AtOverlap> at;  // per overlap
};

struct PairOutcome {
  std::vector<std::array<MethodOutcome, 2>> by_interpolation;
};

// Both backends bound to one unit's problem: the exact one and the sampled one at each overlap.
struct Backends {
  Backends(const Problem& problem, const std::vector<double>& overlaps) : exact(problem) {
    for (double o : overlaps) sampled.emplace_back(problem, o);
  }
  exact::ExactChecker exact;
  std::deque<sampled::SampledChecker> sampled;  // a deque: checkers are neither copied nor moved
};

MethodOutcome decide_parallel(const Backends& b, const Problem& problem, const RegraspMotion& motion,
                              PreparedEnds prepared, const std::vector<double>& overlaps, bool timing) {
  MethodOutcome out;
  // Timed as a grasp graph asks (the verdict alone, from prepared grasps); the witness only
  // where a false accept needs it, outside the timing.
  const Stopwatch clock(timing);
  out.exact = b.exact.parallel_verdict(motion, prepared);
  out.exact_ns = clock.ns();
  std::optional<RegraspAnswer> exact;
  for (std::size_t o = 0; o < overlaps.size(); ++o) {
    const Stopwatch c(timing);
    const Verdict v = b.sampled[o].check_parallel(motion).verdict;
    auto& here = out.at.emplace_back();
    here.sampled_ns = c.ns();
    here.sampled = v;
    if (v == Verdict::valid && out.exact == Verdict::invalid) {
      if (!exact) exact = b.exact.check_parallel(motion);
      here.missed.push_back(
          missed_interval(b.sampled[o], b.exact, problem, parallel_stage(motion), exact->witness->t, overlaps[o]));
    }
  }
  return out;
}

MethodOutcome decide_sequential(const Backends& b, const Problem& problem, const RegraspMotion& motion,
                                PreparedEnds prepared, const std::vector<double>& overlaps, bool timing) {
  MethodOutcome out;
  const Stopwatch clock(timing);
  const OrderVerdicts exact = b.exact.all_orders_verdicts(motion, prepared);
  out.exact_ns = clock.ns();
  out.exact = exact.verdict;
  out.exact_orders = order_mask(exact.valid_orders);
  // An order the sampled backend accepts and the exact one does not: its exact answer, asked
  // once for all overlaps.
  std::array<std::optional<RegraspAnswer>, 24> rejected;
  for (std::size_t o = 0; o < overlaps.size(); ++o) {
    const Stopwatch c(timing);
    const SequentialAnswer s = b.sampled[o].check_all_orders(motion);
    auto& here = out.at.emplace_back();
    here.sampled_ns = c.ns();
    here.sampled = s.verdict;
    const std::uint32_t mask = order_mask(s.valid_orders);
    here.sampled_orders = mask;
    for (int rank = 0; rank < 24; ++rank) {
      if (!(mask >> rank & 1u) || (out.exact_orders >> rank & 1u)) continue;
      const Order order = order_of_rank(rank);
      if (!rejected[rank]) rejected[rank] = b.exact.check_sequential(motion, order);
      const RegraspAnswer& e = *rejected[rank];
      if (e.verdict == Verdict::degenerate) {
        ++here.order_degenerate;
        continue;
      }
      ++here.order_false_accepts;
      const Stage stage = sequential_stages(motion, order)[static_cast<std::size_t>(e.witness->stage)];
      here.missed.push_back(missed_interval(b.sampled[o], b.exact, problem, stage, e.witness->t, overlaps[o]));
    }
  }
  return out;
}

// Draws random grasps until `count` are valid for the exact backend, classifying every draw
// with both backends (the thesis's Table 3.1 for each).
struct PairedGrasps {
  std::vector<Grasp> grasps;
  RejectionCounts exact, sampled;
  std::int64_t sampled_valid = 0, disagreements = 0;
};

PairedGrasps paired_grasps(const Backends& b, int count, Rng& rng, std::int64_t max_attempts) {
  PairedGrasps out;
  GeneratedGrasps drawn =
      generate_valid_grasps(b.exact, count, rng, max_attempts, [&](const Grasp& g, const GraspAnswer& e) {
        const GraspAnswer s = b.sampled.front().check_grasp(g);
        count_draw(out.sampled, s);
        out.sampled_valid += s.verdict == Verdict::valid;
        out.disagreements += e.verdict != s.verdict;
      });
  out.grasps = std::move(drawn.grasps);
  out.exact = drawn.counts;
  return out;
}

GraphFigures figures(int vertices, const std::vector<std::array<int, 2>>& edges) {
  const ComponentSummary s = summarise_components(vertices, edges);
  return {s.edges, s.components, s.largest};
}

}  // namespace

std::uint64_t stream_key(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used = 0;
    s.index = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("trailing text");
    const std::string count = text.substr(slash + 1);
    s.count = std::stoi(count, &used);
    if (used != count.size()) throw std::invalid_argument("trailing text");
  } catch (const std::logic_error&) {
    throw InputError("--shard: expected K/N (e.g. 2/8), got \"" + text + "\"");
  }
  if (s.count < 1 || s.index < 1 || s.index > s.count)
    throw InputError("--shard: K/N needs 1 <= K <= N, got \"" + text + "\"");
  return s;
}

std::vector<StudyUnit> study_units(const SamplingStudySpec& spec) {
  std::vector<StudyUnit> units;
  for (int p = 0; p < static_cast<int>(spec.polygons.size()); ++p)
    for (int r = 0; r < static_cast<int>(spec.radius_factors.size()); ++r)
      for (int run = 0; run < spec.runs; ++run) units.push_back({p, r, run});
  return units;
}

std::uint64_t unit_stream(const SamplingStudySpec& spec, const StudyUnit& unit) {
  return stream_key(spec.polygons[static_cast<std::size_t>(unit.polygon)].name + "/" +
                    std::to_string(spec.radius_factors[static_cast<std::size_t>(unit.radius)]) + "/" +
                    std::to_string(unit.run));
}

UnitResult run_unit(const SamplingStudySpec& spec, std::int64_t unit_index, int threads,
                    const std::function<void(std::int64_t, std::int64_t)>& progress) {
  const Stopwatch unit_clock(spec.timing);
  const StudyUnit unit = study_units(spec)[static_cast<std::size_t>(unit_index)];
  const Problem problem(spec.polygons[static_cast<std::size_t>(unit.polygon)].polygon,
                        FingerRadius::relative(Rational(spec.radius_factors[static_cast<std::size_t>(unit.radius)])));
  const Backends backends(problem, spec.overlaps);
  Rng rng = Rng::stream(spec.seed, unit_stream(spec, unit));
  const PairedGrasps drawn = paired_grasps(backends, spec.grasps, rng, spec.max_attempts);

  UnitResult result;
  result.unit = unit_index;
  result.exact_draws = drawn.exact;
  result.sampled_draws = drawn.sampled;
  result.sampled_valid_draws = drawn.sampled_valid;
  result.grasp_disagreements = drawn.disagreements;
  // The grasps' quality, the reference for the samples around the missed failures.
  for (const Grasp& g : drawn.grasps) result.grasp_epsilon_sum += backends.exact.grasp_quality(g)->epsilon.value();
  result.grasp_epsilon_count = static_cast<std::int64_t>(drawn.grasps.size());

  const int n = static_cast<int>(drawn.grasps.size());
  const std::vector<std::array<int, 2>> index = grasp_pairs(n);
  // The exact backend's prepared grasps, as a grasp graph makes them: their time is added in
  // full to every method's exact total below.
  std::vector<std::unique_ptr<const PreparedGrasp>> prepared;
  std::int64_t prepare_ns = 0;
  {
    const Stopwatch clock(spec.timing);
    for (const Grasp& g : drawn.grasps) prepared.push_back(backends.exact.prepare(g));
    prepare_ns = clock.ns();
  }
  std::vector<PairOutcome> outcomes(index.size());
  parallel_for(
      static_cast<std::int64_t>(index.size()), threads,
      [&](std::int64_t k) {
        const Grasp& a = drawn.grasps[static_cast<std::size_t>(index[k][0])];
        const Grasp& b = drawn.grasps[static_cast<std::size_t>(index[k][1])];
        const PreparedEnds ends{prepared[static_cast<std::size_t>(index[k][0])].get(),
                                prepared[static_cast<std::size_t>(index[k][1])].get()};
        PairOutcome& out = outcomes[static_cast<std::size_t>(k)];
        std::array<std::vector<RegraspMotion>, 2> motions;
        for (Interpolation interp : spec.interpolations) {
          auto& decided = out.by_interpolation.emplace_back();
          for (int m = 0; m < 2; ++m) {
            const Method method = m == 0 ? Method::parallel : Method::sequential;
            RegraspMotion motion =
                RegraspMotion::make(a, b, choose_mapping(a, b, interp, method, spec.mapping), interp);
            // Where no finger passes the origin the two interpolations give the same motion: its
            // decisions (and their measured times) are those already made.
            const auto same = std::find_if(motions[m].begin(), motions[m].end(),
                                           [&](const RegraspMotion& o) { return same_motion(o, motion); });
            if (same != motions[m].end())
              decided[m] = out.by_interpolation[static_cast<std::size_t>(same - motions[m].begin())][m];
            else
              decided[m] = m == 0 ? decide_parallel(backends, problem, motion, ends, spec.overlaps, spec.timing)
                                  : decide_sequential(backends, problem, motion, ends, spec.overlaps, spec.timing);
            motions[m].push_back(std::move(motion));
          }
        }
      },
      progress, 4);

  const std::size_t overlaps = spec.overlaps.size();
  for (std::size_t in = 0; in < spec.interpolations.size(); ++in) {
    auto& by_method = result.tallies.emplace_back();
    std::array<std::vector<std::vector<std::array<int, 2>>>, kMethods> sampled_edges;
    std::array<std::vector<std::array<int, 2>>, kMethods> exact_edges;
    for (auto& m : by_method) m.assign(overlaps, DecisionTally{});
    for (auto& e : sampled_edges) e.assign(overlaps, {});
    for (std::size_t k = 0; k < index.size(); ++k) {
      const auto& pair = outcomes[k].by_interpolation[in];
      const bool exact_combined = pair[0].exact == Verdict::valid || pair[1].exact == Verdict::valid;
      for (int m = 0; m < 2; ++m)
        if (pair[m].exact == Verdict::valid) exact_edges[m].push_back(index[k]);
      if (exact_combined) exact_edges[2].push_back(index[k]);
      for (std::size_t o = 0; o < overlaps; ++o) {
        for (int m = 0; m < 2; ++m) {
          const MethodOutcome& d = pair[m];
          DecisionTally& t = by_method[m][o];
          const auto& here = d.at[o];
          const bool sv = here.sampled == Verdict::valid, ev = d.exact == Verdict::valid;
          ++t.pairs;
          t.sampled_valid += sv;
          t.exact_valid += ev;
          if (d.exact == Verdict::degenerate)
            ++t.degenerate;
          else if (sv && !ev)
            ++t.false_accepts;
          else if (!sv && ev)
            ++t.false_rejects;
          t.order_false_accepts += here.order_false_accepts;
          t.order_degenerate += here.order_degenerate;
          t.order_false_rejects += std::popcount(d.exact_orders & ~here.sampled_orders);
          for (const auto& mi : here.missed) add_missed(t, mi);
          t.sampled_ns += here.sampled_ns;
          t.exact_ns += d.exact_ns;
          if (sv) sampled_edges[m][o].push_back(index[k]);
        }
        ++by_method[2][o].pairs;
        if (pair[0].at[o].sampled == Verdict::valid || pair[1].at[o].sampled == Verdict::valid)
          sampled_edges[2][o].push_back(index[k]);
      }
    }
    for (int m = 0; m < kMethods; ++m) {
      const GraphFigures exact_graph = figures(n, exact_edges[m]);
      for (std::size_t o = 0; o < overlaps; ++o) {
        by_method[m][o].sampled_graph = figures(n, sampled_edges[m][o]);
        by_method[m][o].exact_graph = exact_graph;
        if (m < 2) by_method[m][o].exact_ns += prepare_ns;
      }
    }
  }
  result.wall_ns = unit_clock.ns();
  result.threads = spec.timing ? resolve_thread_count(threads) : 0;
  return result;
}

std::vector<UnitResult> run_units(const SamplingStudySpec& spec, const Shard& shard, int threads,
                                  const std::function<void(std::int64_t, std::int64_t, const std::string&)>& progress) {
  const auto units = study_units(spec);
  std::vector<std::int64_t> mine;
  for (std::size_t u = 0; u < units.size(); ++u)
    if (shard.contains(static_cast<std::int64_t>(u))) mine.push_back(static_cast<std::int64_t>(u));
  const std::int64_t pairs_per_unit = static_cast<std::int64_t>(spec.grasps) * (spec.grasps - 1) / 2;
  const std::int64_t total = pairs_per_unit * static_cast<std::int64_t>(mine.size());
  std::vector<UnitResult> results;
  for (std::size_t k = 0; k < mine.size(); ++k) {
    const StudyUnit& u = units[static_cast<std::size_t>(mine[k])];
    const std::string detail = spec.polygons[static_cast<std::size_t>(u.polygon)].name + " d/" +
                               std::to_string(spec.radius_factors[static_cast<std::size_t>(u.radius)]) + " run " +
                               std::to_string(u.run + 1);
    const std::int64_t before = pairs_per_unit * static_cast<std::int64_t>(k);
    results.push_back(run_unit(spec, mine[k], threads, [&](std::int64_t done, std::int64_t) {
      if (progress) progress(before + done, total, detail);
    }));
  }
  return results;
}

}  // namespace regrasp::experiments
