#include "regrasp/plan/random_grasps.hpp"

#include <algorithm>
#include <string>

#include "regrasp/model/input_error.hpp"

namespace regrasp {

Grasp random_grasp(Rng& rng) {
  std::array<double, 4> s{};
  for (auto& v : s) v = rng.uniform01();
  std::sort(s.begin(), s.end());
  Grasp g;
  for (int i = 0; i < 4; ++i) g[i] = FingerParameter::make(s[i], "random grasp");
  return g;
}

void count_draw(RejectionCounts& c, const GraspAnswer& a) {
  ++c.attempts;
  if (a.verdict == Verdict::valid) return;
  if (a.verdict == Verdict::degenerate)
    ++c.undecided;
  else if (!a.form_closure && !a.feasible)
    ++c.both;
  else if (!a.form_closure)
    ++c.form_closure;
  else
    ++c.distance;
}

GeneratedGrasps generate_valid_grasps(const Checker& checker, int count, Rng& rng, std::int64_t max_attempts,
                                      const std::function<void(const Grasp&, const GraspAnswer&)>& observe) {
  GeneratedGrasps out;
  out.grasps.reserve(static_cast<std::size_t>(std::max(count, 0)));
  while (static_cast<int>(out.grasps.size()) < count) {
    if (out.counts.attempts >= max_attempts)
      throw InputError("grasps: only " + std::to_string(out.grasps.size()) + " of " + std::to_string(count) +
                       " valid grasps found in " + std::to_string(max_attempts) +
                       " random draws; is the radius too large for this polygon?");
    Grasp g = random_grasp(rng);
    const GraspAnswer a = checker.check_grasp(g);
    count_draw(out.counts, a);
    if (observe) observe(g, a);
    if (a.verdict == Verdict::valid) out.grasps.push_back(std::move(g));
  }
  return out;
}

}  // namespace regrasp
