#include "regrasp/sampled/locus_sampling.hpp"

#include <algorithm>
#include <cmath>

#include "regrasp/model/finger_travel.hpp"
#include "regrasp/model/interruption.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace regrasp::sampled {

namespace {

// One stage: finger i at start[i] + t·delta[i] (wrapped into [0, 1)) for t in [0, 1].
struct LocusStage {
  std::array<double, 4> start{}, delta{};
};

// Each finger's exact signed change under `interpolation`, in double.
std::array<double, 4> travel_deltas(const std::array<double, 4>& from, const std::array<double, 4>& to,
                                    Interpolation interpolation) {
  std::array<double, 4> delta{};
  for (std::size_t i = 0; i < 4; ++i)
    delta[i] = to_double(signed_travel(exact_rational(from[i]), exact_rational(to[i]), interpolation));
  return delta;
}

// The stages walked in order, each at its own N (§7, from its largest travel along Γ), samples
// in order within each; the first failure ends the walk.
LocusSampling sample_stages(const std::vector<Vec2>& vertices, double r, const FingerLocus& locus,
                            const std::vector<LocusStage>& stages, double overlap) {
  LocusSampling out;
  long polled = 0;
  for (std::size_t stage = 0; stage < stages.size(); ++stage) {
    const LocusStage& st = stages[stage];
    double longest = 0;
    for (const double d : st.delta) longest = std::max(longest, std::fabs(d) * locus.length);
    const std::int64_t n = sample_intervals(longest, r, overlap);
    out.samples += n;
    for (std::int64_t k = 0; k <= n; ++k) {
      poll_interrupt_every(polled);
      const double t = static_cast<double>(k) / static_cast<double>(n);
      std::array<double, 4> s{};
      for (std::size_t i = 0; i < 4; ++i) {
        s[i] = st.start[i] + t * st.delta[i];
        s[i] -= std::floor(s[i]);
      }
      const LocusGrasp g = locus_grasp(vertices, r, locus, s);
      if (!(g.form_closure && g.feasible)) {
        out.failed_stage = static_cast<int>(stage);
        out.failed_at = k;
        return out;
      }
    }
  }
  out.valid = true;
  return out;
}

}  // namespace

LocusSampling sample_locus_parallel_regrasp(const std::vector<Vec2>& vertices, double r, const FingerLocus& locus,
                                            const std::array<double, 4>& from, const std::array<double, 4>& to,
                                            Interpolation interpolation, double overlap) {
  return sample_stages(vertices, r, locus, {{from, travel_deltas(from, to, interpolation)}}, overlap);
}

LocusSampling sample_locus_sequential_regrasp(const std::vector<Vec2>& vertices, double r, const FingerLocus& locus,
                                              const std::array<double, 4>& from, const std::array<double, 4>& to,
                                              Interpolation interpolation, const Order& order, double overlap) {
  const std::array<double, 4> delta = travel_deltas(from, to, interpolation);
  std::vector<LocusStage> stages;
  std::array<double, 4> at = from;
  for (const int moving : order) {
    const std::size_t i = static_cast<std::size_t>(moving);
    LocusStage stage{at, {}};
    stage.delta[i] = delta[i];
    stages.push_back(stage);
    at[i] = to[i];  // standing at its target in the stages after
  }
  return sample_stages(vertices, r, locus, stages, overlap);
}

}  // namespace regrasp::sampled
