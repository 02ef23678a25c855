#include "regrasp/decide/body_motion.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "regrasp/decide/motion_validator.hpp"
#include "regrasp/model/input_error.hpp"
#include "regrasp/model/interruption.hpp"

namespace regrasp {

std::string_view to_string(MotionKind kind) {
  switch (kind) {
    case MotionKind::move:
      return "move";
    case MotionKind::regrasp:
      return "regrasp";
    case MotionKind::combined:
      return "combined";
  }
  return "?";
}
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

// The body at one sample: where it is, its fingers, and the motion's t (with the stage and the
// stage's own t, for motions with stages).
struct Sample {
  Placement placement;
  std::array<double, 4> fingers;
  double t = 0;
  int stage = -1;
  double stage_t = 0;
};

// Walks samples k = 0..n in order, `sample(k)` giving each; `out` gathers them (samples, the
// first blocked sample and the first collision, numbered from `first`). True when the walk met
// a certain collision (and stopped there).
template <class SampleAt>
bool walk(const MotionValidator& validator, const Environment& environment, std::int64_t n, std::int64_t first,
          SampleAt&& sample, MotionClearance& out) {
  long polled = 0;
  for (std::int64_t k = 0; k <= n; ++k) {
    poll_interrupt_every(polled);
    const Sample s = sample(k);
    const CollisionAnswer a = validator.check_body(environment, s.placement, s.fingers);
    ++out.samples;
    if (a.clearance == Clearance::free) continue;
    if (out.blocked < 0) out.blocked = first + k;
    if (a.clearance == Clearance::collides || out.clearance == Clearance::free) {
      out.clearance = a.clearance, out.at = first + k, out.t = s.t, out.answer = a;
      out.stage = s.stage, out.stage_t = s.stage_t;
    }
    if (a.clearance == Clearance::collides) return true;
  }
  return false;
}

double fraction(std::int64_t k, std::int64_t n) { return static_cast<double>(k) / static_cast<double>(n); }

// The fingers of `stage` at its own time u.
std::array<double, 4> stage_fingers(const Stage& stage, double u) {
  std::array<double, 4> f;
  for (int i = 0; i < 4; ++i) f[i] = stage.parameter(i, u);
  return f;
}

}  // namespace

BodyMotion BodyMotion::move(const Placement& from, const Placement& to, const std::array<double, 4>& fingers,
                            Interpolation rotation) {
  BodyMotion m;
  m.kind = Kind::move, m.from = from, m.to = to, m.rotation = rotation, m.fingers = fingers;
  return m;
}

BodyMotion BodyMotion::regrasp(const Placement& at, std::vector<Stage> stages, bool backwards) {
  BodyMotion m;
  m.kind = Kind::regrasp, m.from = at, m.to = at, m.stages = std::move(stages), m.backwards = backwards;
  return m;
}

BodyMotion BodyMotion::combined(const Placement& from, const Placement& to, std::vector<Stage> stages,
                                Interpolation rotation, bool backwards) {
  BodyMotion m;
  m.kind = Kind::combined, m.from = from, m.to = to, m.rotation = rotation, m.stages = std::move(stages);
  m.backwards = backwards;
  return m;
}

std::pair<int, double> BodyMotion::stage_at(double t) const {
  const int n = static_cast<int>(stages.size());
  // Stage k of the walk covers [k/n, (k+1)/n]; the walk's k-th is stage n−1−k when backwards.
  // n ≤ 4 is a power of two or 3, and n·t is exact for n a power of two.
  const double nt = t * n;
  const int k = std::min(n - 1, static_cast<int>(std::floor(nt)));
  const double local = std::clamp(nt - k, 0.0, 1.0);
  return backwards ? std::pair{n - 1 - k, 1.0 - local} : std::pair{k, local};
}

std::array<double, 4> BodyMotion::fingers_at(double t) const {
  if (stages.empty()) return fingers;
  const auto [k, local] = stage_at(t);
  std::array<double, 4> f;
  for (int i = 0; i < 4; ++i) f[i] = stages[static_cast<std::size_t>(k)].parameter(i, local);
  return f;
}

Verdict motion_verdict(const MotionClearance& m) {
  return m.clearance == Clearance::free       ? Verdict::valid
         : m.clearance == Clearance::collides ? Verdict::invalid
                                              : Verdict::degenerate;
}

std::int64_t move_intervals(double distance, double sd) { return intervals(distance, sd, "move"); }
std::int64_t regrasp_intervals(double travel_length, double sd) { return intervals(travel_length, sd, "regrasp"); }

MotionClearance sampled_motion_clearance(const MotionValidator& validator, const Environment& environment,
                                         const BodyMotion& motion) {
  MotionClearance out;
  const double sd = validator.sd();
  const OffsetBoundary& boundary = validator.problem().boundary;
  const double distance = placement_distance(motion.from, motion.to, motion.rotation);
  const auto parts = static_cast<std::int64_t>(motion.stages.size());
  switch (motion.kind) {
    case BodyMotion::Kind::move: {
      const std::int64_t n = move_intervals(distance, sd);
      walk(
          validator, environment, n, 0,
          [&](std::int64_t k) {
            const double t = fraction(k, n);
            return Sample{motion.placement(t), motion.fingers, t};
          },
          out);
      return out;
    }
    case BodyMotion::Kind::regrasp: {
      // Each stage on its own grid, walked in the motion's order.
      for (std::int64_t w = 0; w < parts; ++w) {
        const std::int64_t k = motion.backwards ? parts - 1 - w : w;
        const Stage& stage = motion.stages[static_cast<std::size_t>(k)];
        const std::int64_t n = regrasp_intervals(stage.travel_length(boundary), sd);
        auto sample = [&](std::int64_t j) {
          const double u = fraction(motion.backwards ? n - j : j, n);
          return Sample{motion.from, stage_fingers(stage, u), fraction(w * n + j, parts * n), static_cast<int>(k), u};
        };
        if (walk(validator, environment, n, out.samples, sample, out)) return out;
      }
      return out;
    }
    case BodyMotion::Kind::combined: {
      std::int64_t regrasp = 0;
      for (const Stage& s : motion.stages)
        regrasp = std::max(regrasp, regrasp_intervals(s.travel_length(boundary), sd));
      std::int64_t n = std::max(move_intervals(distance, sd), parts * regrasp);
      n = (n + parts - 1) / parts * parts;
      const std::int64_t per_part = n / parts;
      walk(
          validator, environment, n, 0,
          [&](std::int64_t k) {
            // The regrasp's own sample j lies in stage ⌊j / per_part⌋ (the last sample ends the last stage).
            const std::int64_t j = motion.backwards ? n - k : k;
            const std::int64_t s = std::min(parts - 1, j / per_part);
            const double u = fraction(j - s * per_part, per_part);
            const double t = fraction(k, n);
            return Sample{motion.placement(t), stage_fingers(motion.stages[static_cast<std::size_t>(s)], u), t,
                          static_cast<int>(s), u};
          },
          out);
      return out;
    }
  }
  return out;
}

}  // namespace regrasp
