// What sampling misses at notches (docs/sampling-study.md, "Simple polygons"): on the built-in
// non-convex shapes, parallel regrasps (shortest) between valid grasps, decided by the exact
// backend and by sampling at o = 0.95. A regrasp *crosses a notch* when some finger's parameter
// passes one of Γ's notches during it; a false accept lies *at a notch* when the exact witness's
// instant is within one sample step of such a crossing. Seeded: the same seed, the same table.
//   regrasp_notch_misses [RUNS [SEED]]   (defaults 6 runs of 50 grasps, seed 7)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/io/builtin_data.hpp"
#include "regrasp/model/random.hpp"
#include "regrasp/plan/random_grasps.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace {

using namespace regrasp;

constexpr double kOverlap = 0.95;

struct Counts {
  long pairs = 0, invalid = 0, invalid_crossing = 0, false_accepts = 0, crossing = 0, at_notch = 0;
};

// The instants at which a finger of the motion passes a notch.
std::vector<double> crossings(const RegraspMotion& m, const std::vector<double>& notches) {
  std::vector<double> out;
  for (const FingerTravel& f : m.fingers) {
    const double a = f.start.parameter().value, d = f.delta_value;
    if (d == 0) continue;
    for (const double n : notches)
      for (int wrap = -1; wrap <= 1; ++wrap) {
        const double t = (n + wrap - a) / d;
        if (t >= 0 && t <= 1) out.push_back(t);
      }
  }
  return out;
}

void count_pair(const Problem& p, const exact::ExactChecker& exact, const sampled::SampledChecker& sampled,
                const RegraspMotion& m, const std::vector<double>& notches, Counts& c) {
  ++c.pairs;
  const RegraspAnswer e = exact.check_parallel(m);
  if (e.verdict != Verdict::invalid) return;
  ++c.invalid;
  const std::vector<double> at = crossings(m, notches);
  c.invalid_crossing += !at.empty();
  if (sampled.check_parallel(m).verdict != Verdict::valid) return;
  ++c.false_accepts;
  c.crossing += !at.empty();
  // One sample step in t: the thesis's rule, (1 − o)·2r over the longest travel.
  const double step = (1 - kOverlap) * 2 * p.radius / parallel_stage(m).travel_length(p.boundary);
  bool near = false;
  for (const double t : at) near = near || std::fabs(t - e.witness->t) <= step;
  c.at_notch += near;
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::atoi(argv[1]) : 6;
  const std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 7;
  std::printf("| polygon | r | pairs | invalid | crossing a notch | false accepts | crossing | at a notch |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  int stream = 0;
  for (const char* name : {"L", "U", "star", "comb"})
    for (const long factor : {25L, 75L}) {
      const Problem p(*builtin_polygon(name), FingerRadius::relative(Rational(factor)));
      const exact::ExactChecker exact(p);
      const sampled::SampledChecker sampled(p, kOverlap);
      const std::vector<double> notches = notch_parameters(p.boundary.locus());
      // One stream per shape and radius (index 0–7), so a row does not depend on the others.
      Rng rng = Rng::stream(seed, static_cast<std::uint64_t>(stream++));
      Counts c;
      for (int run = 0; run < runs; ++run) {
        const std::vector<Grasp> g = generate_valid_grasps(exact, 50, rng, 1000000).grasps;
        for (std::size_t i = 0; i < g.size(); ++i)
          for (std::size_t j = i + 1; j < g.size(); ++j)
            count_pair(p, exact, sampled, RegraspMotion::make(g[i], g[j], {0, 1, 2, 3}, Interpolation::shortest),
                       notches, c);
      }
      std::printf("| %s | d/%ld | %ld | %ld | %ld | %ld | %ld | %ld |\n", name, factor, c.pairs, c.invalid,
                  c.invalid_crossing, c.false_accepts, c.crossing, c.at_notch);
    }
}
