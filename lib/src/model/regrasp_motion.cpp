#include "regrasp/model/regrasp_motion.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "regrasp/model/input_error.hpp"

namespace regrasp {

namespace {

RegraspMotion make_motion(Grasp from, Grasp to, const Permutation& mapping, Interpolation interpolation,
                          std::string_view what, const Problem* problem) {
  const bool contacts = !all_parameters(from) || !all_parameters(to);
  const auto travel = [&](int i) {
    FingerPosition& a = from[i];
    FingerPosition& b = to[mapping[i]];
    // Between parameters a travel cannot fail: the finger's name, for a message, is not made.
    if (!contacts) return FingerTravel::between(std::move(a), std::move(b), interpolation);
    const std::string finger = std::string(what) + ": finger " + std::to_string(i);
    if (a.is_parameter() || b.is_parameter())
      throw InputError(finger +
                       ": a regrasp between exact contacts needs every finger given exactly (or every "
                       "finger by parameter)");
    if (problem && !problem->polygon.is_convex()) return FingerTravel::on_locus(a, b, finger, *problem);
    return problem ? FingerTravel::between(a, b, interpolation, finger, problem->polygon, problem->squared_radius())
                   : FingerTravel::between(std::move(a), std::move(b), interpolation, finger);
  };
  // Made in place, finger by finger (a default travel would hold exact numbers made only to be freed).
  return RegraspMotion{{travel(0), travel(1), travel(2), travel(3)}, mapping, interpolation};
}

}  // namespace

RegraspMotion RegraspMotion::make(const Grasp& from, const Grasp& to, const Permutation& mapping,
                                  Interpolation interpolation, std::string_view what) {
  return make_motion(from, to, mapping, interpolation, what, nullptr);
}

RegraspMotion RegraspMotion::make(Grasp&& from, Grasp&& to, const Permutation& mapping, Interpolation interpolation,
                                  std::string_view what) {
  return make_motion(std::move(from), std::move(to), mapping, interpolation, what, nullptr);
}

RegraspMotion RegraspMotion::make(const Grasp& from, const Grasp& to, const Permutation& mapping,
                                  Interpolation interpolation, std::string_view what, const Problem& problem) {
  return make_motion(from, to, mapping, interpolation, what, &problem);
}

Grasp RegraspMotion::start() const {
  Grasp g;
  for (int i = 0; i < 4; ++i) g[i] = fingers[i].start;
  return g;
}

Grasp RegraspMotion::end() const {
  Grasp g;
  for (int i = 0; i < 4; ++i) g[i] = fingers[i].end;
  return g;
}

Grasp RegraspMotion::target() const {
  Grasp g;
  for (int i = 0; i < 4; ++i) g[static_cast<std::size_t>(mapping[i])] = fingers[i].end;
  return g;
}

bool Stage::passes_notch() const {
  return std::any_of(fingers.begin(), fingers.end(), [](const StageFinger& f) {
    return f.moves() && f.travel->route && f.travel->route->meets_notch();
  });
}

bool Stage::stands_at_notch() const {
  return std::any_of(fingers.begin(), fingers.end(), [](const StageFinger& f) {
    return !f.moves() && f.travel->between_contacts() && f.start().is_notch();
  });
}

std::vector<Rational> Stage::leg_cuts() const {
  std::vector<Rational> out{Rational(0), Rational(1)};
  for (const StageFinger& f : fingers)
    if (f.moves() && f.travel->route) {
      const long m = static_cast<long>(f.travel->route->legs.size());
      for (long k = 1; k < m; ++k) out.push_back(Rational(k) / m);
    }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Grasp Stage::at(const Rational& t) const {
  Grasp g;
  for (int i = 0; i < 4; ++i) g[i] = fingers[i].at(t);
  return g;
}

double Stage::travel_length(const OffsetBoundary& boundary) const {
  double largest = 0;
  for (const auto& f : fingers) largest = std::max(largest, std::fabs(f.delta_value()));
  return largest * boundary.length();
}

Stage parallel_stage(const RegraspMotion& motion) {
  Stage s;
  for (int i = 0; i < 4; ++i) s.fingers[i] = {&motion.fingers[i], StageFinger::Role::moving};
  return s;
}

Stage sequential_stage(const RegraspMotion& motion, int finger, unsigned moved_mask) {
  Stage s;
  for (int i = 0; i < 4; ++i) {
    using Role = StageFinger::Role;
    const Role role = i == finger ? Role::moving : (moved_mask & (1u << i)) ? Role::at_end : Role::at_start;
    s.fingers[i] = {&motion.fingers[i], role};
  }
  return s;
}

std::array<Stage, 4> sequential_stages(const RegraspMotion& motion, const Order& order) {
  std::array<Stage, 4> stages;
  unsigned moved = 0;
  for (int k = 0; k < 4; ++k) {
    stages[k] = sequential_stage(motion, order[k], moved);
    moved |= 1u << order[k];
  }
  return stages;
}

std::vector<Stage> regrasp_stages(const RegraspMotion& motion, Method method, const std::optional<Order>& order) {
  if (method == Method::parallel) return {parallel_stage(motion)};
  if (!order) throw InputError("order: a sequential regrasp needs an order");
  const auto s = sequential_stages(motion, *order);
  return {s.begin(), s.end()};
}

std::vector<Piece> pieces(const Stage& stage, const OffsetBoundary& boundary) {
  std::vector<double> cuts{0.0, 1.0};
  const std::size_t features = boundary.features().size();
  for (const auto& f : stage.fingers) {
    if (!f.moves()) continue;
    const double delta = f.delta_value(), start = f.start().parameter().value;
    for (std::size_t m = 0; m < features; ++m) {
      const double sigma = boundary.feature_start_parameter(m);
      double gap = delta > 0 ? sigma - start : start - sigma;
      if (gap < 0) gap += 1;
      const double t = gap / std::fabs(delta);
      if (t > 0 && t < 1) cuts.push_back(t);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  std::vector<Piece> out;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    Piece p{cuts[k], cuts[k + 1], {}};
    const double mid = 0.5 * (p.t0 + p.t1);
    for (int i = 0; i < 4; ++i) p.feature[i] = static_cast<int>(boundary.feature_at(stage.parameter(i, mid)));
    out.push_back(p);
  }
  return out;
}

}  // namespace regrasp
