#include "regrasp/plan/motion_collision.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "regrasp/model/input_error.hpp"

namespace regrasp {
namespace {

// More samples than this in one motion are refused (a too small sd for the distance).
constexpr std::int64_t kMaxIntervals = 100000000;

std::int64_t intervals(double length, double sd, const char* what) {
  if (!(sd > 0)) throw InputError("sd: the sample distance must be positive");
  const double n = std::ceil(length / sd);
  if (!(n <= static_cast<double>(kMaxIntervals)))
    throw InputError(std::string(what) + ": the sd rule asks for more than 10^8 samples; enlarge sd");
  return n < 1 ? 1 : static_cast<std::int64_t>(n);
}

// Walks samples k = 0..n in order; `sample(k)` gives the body's parameters and placement.
template <class Sample>
MotionClearance walk(const Checker& checker, const Environment& environment, std::int64_t n,
                     Sample&& sample) {
  MotionClearance out;
  for (std::int64_t k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) / static_cast<double>(n);
    std::array<double, 4> fingers;
    Placement placement;
    sample(k, t, fingers, placement);
    const CollisionAnswer a = checker.check_body(environment, placement, fingers);
    ++out.samples;
    if (a.clearance != Clearance::free && out.blocked < 0) out.blocked = k;
    if (a.clearance == Clearance::collides) {
      out.clearance = Clearance::collides, out.at = k, out.t = t, out.answer = a;
      return out;
    }
    if (a.clearance == Clearance::undecided && out.clearance == Clearance::free) {
      out.clearance = Clearance::undecided, out.at = k, out.t = t, out.answer = a;
    }
  }
  return out;
}

}  // namespace

std::int64_t move_intervals(double distance, double sd) { return intervals(distance, sd, "move"); }

MotionClearance move_clearance(const Checker& checker, const Environment& environment,
                           const Placement& a, const Placement& b, const std::array<double, 4>& fingers, double sd,
                           Rotation rotation) {
  const std::int64_t n = move_intervals(placement_distance(a, b, rotation), sd);
  return walk(checker, environment, n, [&](std::int64_t, double t, std::array<double, 4>& f, Placement& p) {
    f = fingers;
    p = interpolate(a, b, t, rotation);
  });
}

MotionClearance stage_clearance_at(const Checker& checker, const Environment& environment,
                               const Placement& at, const Stage& stage, double sd) {
  const std::int64_t n = intervals(stage.travel_length(checker.problem().boundary), sd, "regrasp");
  return walk(checker, environment, n, [&](std::int64_t, double t, std::array<double, 4>& f, Placement& p) {
    for (int i = 0; i < 4; ++i) f[i] = stage.parameter(i, t);
    p = at;
  });
}

MotionClearance regrasp_clearance_at(const Checker& checker, const Environment& environment,
                                 const Placement& at, const RegraspMotion& motion, Method method,
                                 const std::optional<Order>& order, double sd) {
  MotionClearance total;
  for (const Stage& stage : regrasp_stages(motion, method, order)) {
    const MotionClearance m = stage_clearance_at(checker, environment, at, stage, sd);
    if (m.blocked >= 0 && total.blocked < 0) total.blocked = total.samples + m.blocked;
    if (m.clearance == Clearance::collides || (m.clearance == Clearance::undecided && total.clearance == Clearance::free)) {
      total.clearance = m.clearance, total.at = total.samples + m.at, total.t = m.t, total.answer = m.answer;
    }
    total.samples += m.samples;
    if (total.clearance == Clearance::collides) return total;
  }
  return total;
}

MotionClearance combined_clearance(const Checker& checker, const Environment& environment,
                               const Placement& a, const Placement& b, const RegraspMotion& motion, Method method,
                               const std::optional<Order>& order, double sd, Rotation rotation, bool backwards) {
  const std::vector<Stage> stages = regrasp_stages(motion, method, order);
  std::int64_t regrasp = 0;
  for (const Stage& s : stages) regrasp = std::max(regrasp, intervals(s.travel_length(checker.problem().boundary), sd, "regrasp"));
  const std::int64_t parts = static_cast<std::int64_t>(stages.size());
  std::int64_t n = std::max(move_intervals(placement_distance(a, b, rotation), sd), parts * regrasp);
  n = (n + parts - 1) / parts * parts;
  const std::int64_t per_part = n / parts;
  return walk(checker, environment, n, [&](std::int64_t k, double t, std::array<double, 4>& f, Placement& p) {
    // The regrasp's own sample j lies in stage ⌊j / per_part⌋ (the last sample ends the last stage).
    const std::int64_t j = backwards ? n - k : k;
    const std::int64_t s = std::min(parts - 1, j / per_part);
    const double local = static_cast<double>(j - s * per_part) / static_cast<double>(per_part);
    for (int i = 0; i < 4; ++i) f[i] = stages[static_cast<std::size_t>(s)].parameter(i, local);
    p = interpolate(a, b, t, rotation);
  });
}

}  // namespace regrasp
