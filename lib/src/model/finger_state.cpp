// A finger's state in double (finger_state.hpp).
#include "regrasp/model/finger_state.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "regrasp/model/finger_position.hpp"
#include "regrasp/model/input_error.hpp"
#include "regrasp/model/problem.hpp"

namespace regrasp {

namespace {

// An edge or vertex contact's state from its exact data, each rounded, its feature numbered as a
// convex polygon's (before it is placed on a simple polygon's Γ).
FingerState contact_state(const Problem& p, const FingerPosition& c) {
  FingerState st;
  const std::size_t n = p.polygon.size();
  Vec2 o;
  if (c.kind() == FingerPosition::Kind::edge) {
    const Vec2 v = p.polygon.vertex(c.index()), w = p.polygon.vertex((c.index() + 1) % n);
    st.contact = v + to_double(c.lambda()) * (w - v);
    o = p.boundary.outward_normal(c.index());
    st.feature = static_cast<int>(2 * c.index());
  } else {
    const Vec2 d{to_double(c.dx()), to_double(c.dy())};
    o = (1 / norm(d)) * d;
    st.contact = p.polygon.vertex(c.index());
    st.feature = static_cast<int>((2 * c.index() + 2 * n - 1) % (2 * n));
  }
  st.normal = {-o.x, -o.y};
  st.centre = st.contact + p.radius * o;
  return st;
}

}  // namespace

FingerState approximate_state(const Problem& p, const FingerPosition& c) {
  if (c.is_parameter()) return p.boundary.state(c.parameter().value);
  if (c.is_notch()) {
    // The notch's centre, and the contact of the piece that starts there (the state just after).
    const LocusState at =
        notch_state(p.boundary.vertices(), p.radius, p.boundary.locus(), locus_notch(p.boundary.locus(), c, "notch"));
    return {at.contacts.back().point, at.contacts.back().normal, at.centre, static_cast<int>(at.piece)};
  }
  FingerState st = contact_state(p, c);
  // On a simple polygon the piece of Γ that holds it (and InputError when none does).
  if (!p.polygon.is_convex())
    st.feature = static_cast<int>(p.boundary.feature_at(approximate_parameter(p.boundary, c)));
  return st;
}

bool at_origin_notch(const Problem& p, const FingerPosition& c) {
  const FingerLocus& locus = p.boundary.locus();
  return !p.polygon.is_convex() && c.is_parameter() && sgn(c.parameter().exact) == 0 && !locus.notches.empty() &&
         locus.notches.front() == 0;
}

std::optional<std::size_t> notch_at(const Problem& p, const FingerPosition& c) {
  if (p.polygon.is_convex()) return std::nullopt;
  if (at_origin_notch(p, c)) return 0;
  if (c.is_notch()) return locus_notch(p.boundary.locus(), c, "notch");
  if (c.is_parameter()) return std::nullopt;
  const double s = approximate_parameter(p.boundary, c);
  const std::vector<double> at = notch_parameters(p.boundary.locus());
  for (std::size_t k = 0; k < at.size(); ++k) {
    const double d = std::fabs(s - at[k]);
    if (std::min(d, 1 - d) <= 1e-12) return k;
  }
  return std::nullopt;
}

std::vector<LocusContact> finger_contacts(const Problem& p, const FingerPosition& c) {
  if (const auto k = notch_at(p, c))
    return notch_state(p.boundary.vertices(), p.radius, p.boundary.locus(), *k).contacts;
  const FingerState st = approximate_state(p, c);
  return {LocusContact{st.contact, st.normal}};
}

void require_on_locus(const Problem& p, const std::array<FingerPosition, 4>& grasp, std::string_view what) {
  if (p.polygon.is_convex()) return;
  for (std::size_t i = 0; i < 4; ++i) {
    const FingerPosition& c = grasp[i];
    const std::string here = std::string(what) + "[" + std::to_string(i) + "]";
    if (c.is_notch()) {
      locus_notch(p.boundary.locus(), c, here);
      continue;
    }
    if (!c.is_contact()) continue;
    try {
      approximate_parameter(p.boundary, c);
    } catch (const InputError&) {
      const Vec2 centre = contact_state(p, c).centre;
      throw InputError(
          here + ": the finger is not on the finger locus: " + locus_miss(p.boundary.vertices(), p.radius, centre));
    }
  }
}

}  // namespace regrasp
