#include "regrasp/sampled/locus_sampling.hpp"

#include <algorithm>
#include <cmath>

#include "regrasp/model/finger_travel.hpp"
#include "regrasp/model/interruption.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace regrasp::sampled {

LocusSampling sample_locus_parallel_regrasp(const std::vector<Vec2>& vertices, double r, const FingerLocus& locus,
                                            const std::array<double, 4>& from, const std::array<double, 4>& to,
                                            Interpolation interpolation, double overlap) {
  std::array<double, 4> delta{};
  double longest = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    delta[i] = to_double(signed_travel(exact_rational(from[i]), exact_rational(to[i]), interpolation));
    longest = std::max(longest, std::fabs(delta[i]) * locus.length);
  }
  LocusSampling out;
  out.samples = sample_intervals(longest, r, overlap);
  long polled = 0;
  for (std::int64_t k = 0; k <= out.samples; ++k) {
    poll_interrupt_every(polled);
    const double t = static_cast<double>(k) / static_cast<double>(out.samples);
    std::array<double, 4> s{};
    for (std::size_t i = 0; i < 4; ++i) {
      s[i] = from[i] + t * delta[i];
      s[i] -= std::floor(s[i]);
    }
    const LocusGrasp g = locus_grasp(vertices, r, locus, s);
    if (!(g.form_closure && g.feasible)) {
      out.failed_at = k;
      return out;
    }
  }
  out.valid = true;
  return out;
}

}  // namespace regrasp::sampled
