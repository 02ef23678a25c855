#include "regrasp/sampled/sampled_checker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "regrasp/decide/body_collision.hpp"
#include "regrasp/model/contact_route.hpp"
#include "regrasp/model/feasibility.hpp"
#include "regrasp/model/finger_state.hpp"
#include "regrasp/model/form_closure.hpp"
#include "regrasp/model/input_error.hpp"
#include "regrasp/model/positive_span.hpp"
#include "regrasp/model/interruption.hpp"

namespace regrasp::sampled {
namespace {

struct StateCheck {
  bool form_closure;
  bool feasible;
  int cofactor;  // a failing cofactor, or −1
  int pair;      // a failing pair (index into kFingerPairs), or −1
};

StateCheck check_state(const std::array<FingerState, 4>& fingers, double radius) {
  const std::array<Wrench, 4> w{wrench(fingers[0]), wrench(fingers[1]), wrench(fingers[2]), wrench(fingers[3])};
  const int cofactor = form_closure_failure(signs_of(cofactors(w)));
  const int pair =
      overlapping_pair({fingers[0].centre, fingers[1].centre, fingers[2].centre, fingers[3].centre}, radius);
  return {cofactor < 0, pair < 0, cofactor, pair};
}

}  // namespace

std::int64_t sample_intervals(double travel_length, double radius, double overlap, std::int64_t max_intervals) {
  const double n = std::ceil(travel_length / ((1.0 - overlap) * 2.0 * radius));
  if (!(n <= static_cast<double>(max_intervals))) {
    char buf[240];
    if (max_intervals == kMaxSampleIntervals)
      std::snprintf(buf, sizeof buf,
                    "overlap: the sampling rule asks for %.3g samples in one stage (travel %.6g, radius %.6g); "
                    "more than 10^9 is refused: lower the overlap or enlarge the radius",
                    n, travel_length, radius);
    else
      std::snprintf(buf, sizeof buf,
                    "overlap: the sampling rule asks for %.3g samples in one stage (travel %.6g, radius %.6g); "
                    "more than %lld is refused (--max-samples): lower the overlap or enlarge the radius",
                    n, travel_length, radius, static_cast<long long>(max_intervals));
    throw InputError(buf);
  }
  return n < 1 ? 1 : static_cast<std::int64_t>(n);
}

namespace {

double checked_overlap(double overlap) {
  if (!(overlap >= 0 && overlap < 1)) throw InputError("overlap: must be in [0, 1), got " + std::to_string(overlap));
  return overlap;
}

}  // namespace

SampledChecker::SampledChecker(const Problem& problem, double overlap, std::int64_t max_intervals)
    : StagewiseChecker(problem), overlap_(checked_overlap(overlap)), max_intervals_(max_intervals) {}

SampledBackend::SampledBackend(double overlap, std::int64_t max_intervals)
    : overlap_(checked_overlap(overlap)), max_intervals_(max_intervals) {
  if (max_intervals < 1 || max_intervals > kMaxSampleIntervals)
    throw InputError("max-samples: must be in [1, 10^9], got " + std::to_string(max_intervals));
}

std::unique_ptr<Checker> SampledBackend::checker(const Problem& problem) const {
  return std::make_unique<SampledChecker>(problem, overlap_, max_intervals_);
}

namespace {

GraspAnswer grasp_answer(const std::array<FingerState, 4>& f, double radius) {
  const StateCheck c = check_state(f, radius);
  GraspAnswer a;
  a.verdict = c.form_closure && c.feasible ? Verdict::valid : Verdict::invalid;
  a.form_closure = c.form_closure;
  a.feasible = c.feasible;
  a.failing_cofactor = c.cofactor;
  a.overlapping_pair = c.pair;
  return a;
}

// A grasp with a finger at a notch (notch_at: at exactly s = 0 where Γ's origin is one, given as
// a notch, or an exact contact there, docs/model.md §2's note): that finger has both
// contacts, and form closure is the positive span of every contact's wrench (positive_span.hpp,
// in double as this backend reads everything); none when no finger is at a notch.
std::optional<GraspAnswer> notch_grasp(const Problem& problem, const Grasp& grasp) {
  bool any = false;
  for (const FingerPosition& p : grasp) any = any || notch_at(problem, p);
  if (!any) return std::nullopt;
  std::vector<Wrench> wrenches;
  std::array<Vec2, 4> centres;
  GraspAnswer a;
  for (int i = 0; i < 4; ++i) {
    const std::vector<LocusContact> contacts = finger_contacts(problem, grasp[i]);
    for (const LocusContact& c : contacts)
      wrenches.push_back(make_wrench(c.point.x, c.point.y, c.normal.x, c.normal.y));
    centres[i] = approximate_state(problem, grasp[i]).centre;
    a.wrenches.contacts[i] = static_cast<int>(contacts.size());
  }
  const PositiveSpan<double> span = positive_span(wrenches);
  a.form_closure = span.spans;
  if (!span.spans) a.wrenches.separating_pair = span.pair;
  a.feasible = true;
  for (int q = 0; q < 6 && a.feasible; ++q)
    if (norm(centres[kFingerPairs[q][0]] - centres[kFingerPairs[q][1]]) <= 2 * problem.radius) {
      a.feasible = false;
      a.overlapping_pair = q;
    }
  a.verdict = a.form_closure && a.feasible ? Verdict::valid : Verdict::invalid;
  return a;
}

// A travel between exact contacts as the travel between their approximate parameters
// (`shortest`; a standing finger stands at its start's): what a double-precision backend
// can decide.
FingerTravel approximate_travel(const OffsetBoundary& b, const FingerTravel& travel) {
  const FingerParameter from = FingerParameter::make(approximate_parameter(b, travel.start), "from");
  if (!travel.moves()) return FingerTravel::standing(from);
  FingerTravel t = FingerTravel::between(from, FingerParameter::make(approximate_parameter(b, travel.end), "to"),
                                         Interpolation::shortest);
  if (travel.route) {
    // The way round is the route's (decided exactly); the doubles could take the other one
    // near a half-turn tie.
    const bool counter_clockwise = sgn(t.delta) > 0;
    if (counter_clockwise != travel.route->counter_clockwise) {
      t.delta += counter_clockwise ? -1 : 1;
      t.delta_value = to_double(t.delta);
    }
  }
  return t;
}

// The witness of sample k of n: the failing cofactor when form closure fails, else the pair.
Witness sample_witness(std::int64_t k, std::int64_t n, bool form_closure, int cofactor, int pair) {
  Witness w;
  w.t = static_cast<double>(k) / static_cast<double>(n);
  w.t_exact = ratio(k, n);
  w.sample = {{k, n}};
  if (!form_closure) {
    w.reason = FailureReason::form_closure;
    w.cofactor = cofactor;
  } else {
    w.reason = FailureReason::finger_overlap;
    w.fingers = kFingerPairs[pair];
  }
  return w;
}

// The samples after t = 0 in the thesis's order (coarse to fine: the far end, then the k whose
// lowest set bit is the largest power of two); the first failing one's answer, else valid.
template <class Fails>
RegraspAnswer coarse_to_fine(std::int64_t n, Fails&& fails) {
  if (auto r = fails(n)) return *r;
  std::int64_t step = 1;
  while (step * 2 < n) step *= 2;
  long polled = 0;
  for (; step >= 1; step /= 2)
    for (std::int64_t k = step; k < n; k += 2 * step) {
      if (auto r = fails(k)) return *r;
      poll_interrupt_every(polled, 4096);
    }
  return RegraspAnswer::valid();
}

// Whether a finger of the stage stands exactly at the origin's notch (notch_grasp).
bool stands_at_origin_notch(const Problem& problem, const Stage& stage) {
  for (const StageFinger& f : stage.fingers)
    if (!f.moves() && at_origin_notch(problem, f.start())) return true;
  return false;
}

// A stage with a finger standing exactly at the origin's notch: it has both contacts at every
// sample, so each sample is decided as such a grasp is (notch_grasp), in the same order.
template <class Parameter>
RegraspAnswer sample_notch_stage(const Problem& problem, const Stage& stage, std::int64_t n, Parameter&& parameter) {
  Grasp g;
  for (int i = 0; i < 4; ++i) g[i] = stage.fingers[i].start();
  auto fails = [&](std::int64_t k) -> std::optional<RegraspAnswer> {
    for (int i = 0; i < 4; ++i)
      if (stage.fingers[i].moves()) g[i] = FingerParameter::make(parameter(i, k), "s");
    const GraspAnswer a = *notch_grasp(problem, g);
    if (a.verdict == Verdict::valid) return std::nullopt;
    Witness w = sample_witness(k, n, a.form_closure, -1, a.overlapping_pair);
    w.wrenches = a.wrenches;
    return RegraspAnswer::invalid(std::move(w));
  };
  if (auto r = fails(0)) return *r;
  return coarse_to_fine(n, fails);
}

// A stage between exact contacts whose routes pass notches of Γ, several fingers moving: the
// model's own motion sampled at t = k/n, each position exact (a leg's notch end its nearest
// rationals), read in double; a sample at a notch instant has the crossing fingers' every
// contact (notch_grasp: docs/model.md §6, a finger at a notch touches both features).
RegraspAnswer sample_notch_route_stage(const Problem& problem, const Stage& stage, std::int64_t n) {
  auto fails = [&](std::int64_t k) -> std::optional<RegraspAnswer> {
    Grasp g;
    for (int i = 0; i < 4; ++i) g[i] = stage.fingers[i].at(Rational(k) / Rational(n));
    GraspAnswer a;
    if (auto at_notch = notch_grasp(problem, g)) {
      a = *at_notch;
    } else {
      std::array<FingerState, 4> f;
      for (int i = 0; i < 4; ++i) f[i] = approximate_state(problem, g[i]);
      a = grasp_answer(f, problem.radius);
    }
    if (a.verdict == Verdict::valid) return std::nullopt;
    Witness w = sample_witness(k, n, a.form_closure, a.failing_cofactor, a.overlapping_pair);
    w.wrenches = a.wrenches;
    return RegraspAnswer::invalid(std::move(w));
  };
  if (auto r = fails(0)) return *r;
  return coarse_to_fine(n, fails);
}

// Samples a stage at t = k/n (the far end first, then coarse to fine), finger i of a moving
// kind at the parameter parameter(i, k); the rest stand at their start's. The first failing
// sample is the witness.
template <class Parameter>
RegraspAnswer sample_stage(const Problem& problem, const Stage& stage, std::int64_t n, Parameter&& parameter) {
  const OffsetBoundary& b = problem.boundary;
  std::array<FingerState, 4> f;
  unsigned moving = 0;
  for (int i = 0; i < 4; ++i) {
    f[i] = b.state(stage.fingers[i].start().parameter().value);
    if (stage.fingers[i].moves()) moving |= 1u << i;
  }

  auto witness = [&](std::int64_t k, const StateCheck& c) {
    return RegraspAnswer::invalid(sample_witness(k, n, c.form_closure, c.cofactor, c.pair));
  };

  // The first sample is checked in full. After it, what involves only standing fingers is
  // known: a cofactor without any moving finger keeps its sign, and a pair of standing fingers
  // stays apart. Each sample then recomputes only the rest, through the same expressions as
  // check_state, so every sample's verdict and witness are those of the full check.
  if (const StateCheck c = check_state(f, problem.radius); !(c.form_closure && c.feasible)) return witness(0, c);
  std::array<Wrench, 4> w{wrench(f[0]), wrench(f[1]), wrench(f[2]), wrench(f[3])};
  std::array<Sign, 4> sign{};
  std::array<bool, 4> cofactor_moves{};
  for (int k = 0; k < 4; ++k) {
    cofactor_moves[k] = (moving & ~(1u << k)) != 0;
    if (!cofactor_moves[k]) sign[k] = sign_of(cofactor(w, k));
  }
  std::array<int, 6> moving_pairs{};
  int moving_pair_count = 0;
  for (int p = 0; p < 6; ++p)
    if (moving & ((1u << kFingerPairs[p][0]) | (1u << kFingerPairs[p][1]))) moving_pairs[moving_pair_count++] = p;
  const double per_diameter = 0.5 / problem.radius;

  auto sample_fails = [&](std::int64_t k) -> std::optional<RegraspAnswer> {
    for (int i = 0; i < 4; ++i)
      if (moving & (1u << i)) {
        f[i] = b.state(parameter(i, k));
        w[i] = wrench(f[i]);
      }
    for (int k2 = 0; k2 < 4; ++k2)
      if (cofactor_moves[k2]) sign[k2] = sign_of(cofactor(w, k2));
    StateCheck c{true, true, form_closure_failure(sign), -1};
    c.form_closure = c.cofactor < 0;
    for (int q = 0; q < moving_pair_count && c.pair < 0; ++q) {
      const auto& pr = kFingerPairs[moving_pairs[q]];
      if (!centres_apart(f[pr[0]].centre, f[pr[1]].centre, per_diameter)) c.pair = moving_pairs[q];
    }
    c.feasible = c.pair < 0;
    if (c.form_closure && c.feasible) return std::nullopt;
    return witness(k, c);
  };

  return coarse_to_fine(n, sample_fails);
}

// The fastest a finger's centre moves along its route per unit of stage time, under the model's
// timing (docs/model.md §6: leg k of m in [k/m, (k+1)/m]): m·|Δλ|·|e| on an edge leg; on an arc
// leg, with d(τ) = d0 + τ(d1 − d0), the angle's rate is |d0 × d1|/|d(τ)|², greatest where |d(τ)|
// is least.
double route_speed(const Problem& problem, const ContactRoute& route) {
  const double m = static_cast<double>(route.legs.size());
  const Polygon& p = problem.polygon;
  double fastest = 0;
  for (const ContactLeg& leg : route.legs) {
    double speed = 0;
    if (!leg.arc) {
      const RationalPoint& a = p.exact_vertex(leg.index);
      const RationalPoint& z = p.exact_vertex((leg.index + 1) % p.size());
      speed = std::fabs(to_double(leg.lambda1 - leg.lambda0)) * std::hypot(to_double(z.x - a.x), to_double(z.y - a.y));
    } else {
      const double x0 = to_double(leg.d0.x), y0 = to_double(leg.d0.y), x1 = to_double(leg.d1.x),
                   y1 = to_double(leg.d1.y);
      const double ex = x1 - x0, ey = y1 - y0;
      const double a = ex * ex + ey * ey, b = 2 * (x0 * ex + y0 * ey), c = x0 * x0 + y0 * y0;
      const double tau = a > 0 ? std::clamp(-b / (2 * a), 0.0, 1.0) : 0.0;
      const double least = (a * tau + b) * tau + c;
      speed = problem.radius * std::fabs(x0 * y1 - y0 * x1) / least;
    }
    fastest = std::max(fastest, m * speed);
  }
  return fastest;
}

}  // namespace

GraspAnswer SampledChecker::check_grasp(const Grasp& grasp) const {
  const Problem& problem = this->problem();
  if (!problem.polygon.is_convex())
    if (auto at_notch = notch_grasp(problem, grasp)) return *at_notch;
  std::array<FingerState, 4> f;
  for (int i = 0; i < 4; ++i) f[i] = approximate_state(problem, grasp[i]);
  return grasp_answer(f, problem.radius);
}

CollisionAnswer SampledMotionValidator::check_body(const Environment& environment, const Placement& placement,
                                                   const std::array<double, 4>& fingers) const {
  return double_body_collision(problem(), environment, placement, fingers);
}

std::unique_ptr<MotionValidator> SampledChecker::motion_validator(double sd) const {
  return std::make_unique<SampledMotionValidator>(problem(), sd);
}

RegraspAnswer SampledChecker::check_stage_validity(const Stage& stage) const {
  const Problem& problem = this->problem();
  const OffsetBoundary& b = problem.boundary;
  if (stage.between_contacts()) {
    // Exact contacts are sampled at their approximate parameters, stage by stage.
    std::array<FingerTravel, 4> travels;
    Stage approximate;
    int moving = 0;
    bool routed = false;
    for (int i = 0; i < 4; ++i) {
      travels[i] = approximate_travel(b, *stage.fingers[i].travel);
      approximate.fingers[i] = {&travels[i], stage.fingers[i].role};
      moving += stage.fingers[i].moves();
      routed = routed || (stage.fingers[i].moves() && stage.fingers[i].travel->route);
    }
    // One finger moving: its path alone decides, sampled at equal steps of arc length. A
    // finger passing a vertex while others move, or any through a notch: the timing matters, or
    // the notch instant does (a finger standing at a notch has its two contacts in every sample),
    // so the model's own motion is sampled, each position at t = k/n
    // exact, n from the fastest centre speed (the step rule of §7 for the fastest finger at its
    // fastest).
    if (!stage.meets_notch() && (!routed || moving < 2)) return check_stage_validity(approximate);
    double fastest = 0;
    for (int i = 0; i < 4; ++i)
      if (stage.fingers[i].moves())
        fastest =
            std::max(fastest, stage.fingers[i].travel->route ? route_speed(problem, *stage.fingers[i].travel->route)
                                                             : std::fabs(travels[i].delta_value) * b.length());
    const std::int64_t n = sample_intervals(fastest, problem.radius, overlap_, max_intervals_);
    if (stage.meets_notch()) return sample_notch_route_stage(problem, stage, n);
    return sample_stage(problem, approximate, n, [&](int i, std::int64_t k) {
      return approximate_parameter(b, stage.fingers[i].at(Rational(k) / Rational(n)));
    });
  }
  const std::int64_t n = sample_intervals(stage.travel_length(b), problem.radius, overlap_, max_intervals_);
  auto parameter = [&](int i, std::int64_t k) {
    return stage.parameter(i, static_cast<double>(k) / static_cast<double>(n));
  };
  if (stands_at_origin_notch(problem, stage)) return sample_notch_stage(problem, stage, n, parameter);
  return sample_stage(problem, stage, n, parameter);
}

}  // namespace regrasp::sampled
