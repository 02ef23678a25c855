// A finger's state in double (finger_state.hpp).
#include "regrasp/model/finger_state.hpp"

#include "regrasp/model/finger_position.hpp"
#include "regrasp/model/problem.hpp"

namespace regrasp {

FingerState approximate_state(const Problem& p, const FingerPosition& c) {
  if (c.is_parameter()) return p.boundary.state(c.parameter().value);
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

std::vector<LocusContact> finger_contacts(const Problem& p, const FingerPosition& c) {
  if (at_origin_notch(p, c)) return notch_state(p.boundary.vertices(), p.radius, p.boundary.locus(), 0).contacts;
  const FingerState st = approximate_state(p, c);
  return {LocusContact{st.contact, st.normal}};
}

}  // namespace regrasp
