#include "regrasp/model/contact_motion.hpp"

#include <cmath>
#include <string>

#include "regrasp/model/input_error.hpp"

namespace regrasp {
namespace {

bool same_contact(const Contact& a, const Contact& b) {
  if (a.kind != b.kind || a.index != b.index) return false;
  if (a.kind == Contact::Kind::segment) return a.lambda == b.lambda;
  // Directions are equal as directions: parallel and pointing the same way.
  return a.dx * b.dy == a.dy * b.dx && sgn(a.dx * b.dx + a.dy * b.dy) > 0;
}

}  // namespace

ContactMotion ContactMotion::make(ContactGrasp from, ContactGrasp to, std::string_view what) {
  for (int i = 0; i < 4; ++i) {
    const std::string finger = std::string(what) + ": finger " + std::to_string(i);
    if (!from[i].exact() || !to[i].exact())
      throw InputError(finger + ": a regrasp between exact contacts needs every finger given exactly (or every "
                                "finger by parameter)");
    if (same_contact(from[i], to[i])) continue;
    if (from[i].kind != Contact::Kind::segment || to[i].kind != Contact::Kind::segment || from[i].index != to[i].index)
      throw InputError(finger + ": between exact contacts a finger stands or moves within one edge (both contacts on "
                                "the same edge); give the regrasp by parameters to pass a vertex");
  }
  return {std::move(from), std::move(to)};
}

bool ContactMotion::moves(int finger) const { return !same_contact(from[finger], to[finger]); }

Contact ContactMotion::at(int finger, const Rational& t) const {
  if (!moves(finger)) return from[finger];
  Contact c = from[finger];
  c.lambda = from[finger].lambda + t * (to[finger].lambda - from[finger].lambda);
  return c;
}

ContactGrasp ContactStage::at(const Rational& t) const {
  ContactGrasp out;
  for (int i = 0; i < 4; ++i) {
    switch (role[i]) {
      case StageFinger::Role::moving: out[i] = motion->at(i, t); break;
      case StageFinger::Role::at_start: out[i] = motion->from[i]; break;
      case StageFinger::Role::at_end: out[i] = motion->to[i]; break;
    }
  }
  return out;
}

ContactStage parallel_stage(const ContactMotion& motion) {
  ContactStage s{&motion, {}};
  s.role.fill(StageFinger::Role::moving);
  return s;
}

ContactStage sequential_stage(const ContactMotion& motion, int finger, unsigned moved_mask) {
  ContactStage s{&motion, {}};
  for (int i = 0; i < 4; ++i) s.role[i] = (moved_mask >> i) & 1u ? StageFinger::Role::at_end : StageFinger::Role::at_start;
  s.role[finger] = StageFinger::Role::moving;
  return s;
}

double approximate_parameter(const Problem& problem, const Contact& c) {
  if (!c.exact()) return c.parameter.value;
  const OffsetBoundary& b = problem.boundary;
  const std::size_t n = problem.polygon.size();
  double position;
  if (c.kind == Contact::Kind::segment) {
    const BoundaryFeature& f = b.features()[2 * c.index];
    position = f.start + to_double(c.lambda) * f.length;
  } else {
    // A_j is feature 2j − 1 (A_0 the last); it starts at o_{j−1}.
    const std::size_t m = c.index == 0 ? 2 * n - 1 : 2 * c.index - 1;
    const Vec2 o = b.outward_normal((c.index + n - 1) % n);
    const double dx = to_double(c.dx), dy = to_double(c.dy);
    position = b.features()[m].start + b.radius() * std::atan2(o.x * dy - o.y * dx, o.x * dx + o.y * dy);
  }
  const double s = position / b.length();
  return s >= 1.0 ? 0.0 : std::max(0.0, s);
}

RegraspMotion approximate_motion(const Problem& problem, const ContactMotion& motion) {
  Grasp from, to;
  for (int i = 0; i < 4; ++i) {
    from[i] = FingerParameter::make(approximate_parameter(problem, motion.from[i]), "from");
    to[i] = motion.moves(i) ? FingerParameter::make(approximate_parameter(problem, motion.to[i]), "to") : from[i];
  }
  return RegraspMotion::make(from, to, {0, 1, 2, 3}, Interpolation::shortest);
}

}  // namespace regrasp
