// One state's quantities enclosed (ExactChecker::explain_state, for `regrasp explain`): the
// fingers' contacts, unit normals and centres (docs/model.md §2), the wrenches and cofactors of
// §3 and the margins |c_i − c_j| − 2r of §4, in Arb balls at rising precision until every
// cofactor's and margin's sign is certain (or the highest precision is reached).
#include <algorithm>
#include <optional>
#include <string>

#include <CGAL/mpq_class.h>

#include "ball.hpp"
#include "certified_boundary.hpp"
#include "contact_placement.hpp"
#include "notch_state.hpp"
#include "problem_geometry.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/model/feasibility.hpp"
#include "regrasp/model/form_closure.hpp"
#include "regrasp/model/wrench.hpp"

namespace regrasp::exact {

StateReport ExactChecker::explain_state(const Grasp& grasp) const {
  const Problem& problem = this->problem();
  StateReport out = approximate_report(problem, grasp);
  // Which fingers are at a notch (the feature that starts there): a parameter at the origin's,
  // or an exact contact placed at one — whose contacts the double report may not list.
  std::array<std::optional<std::size_t>, 4> notch;
  for (int i = 0; i < 4; ++i) {
    if (grasp[i].is_parameter()) {
      if (at_origin_notch(geometry(), grasp[i].parameter().exact)) notch[i] = 0;
    } else if (!problem.polygon.is_convex()) {
      notch[i] = place_contact(geometry(), grasp[i], "grasp[" + std::to_string(i) + "]", options_).notch;
    }
    const std::vector<std::size_t>& notches = geometry().source().notches();
    if (notch[i] && out.fingers[i].contacts.empty())
      out.fingers[i].contacts = notch_report_contacts(
          problem, static_cast<std::size_t>(std::find(notches.begin(), notches.end(), *notch[i]) - notches.begin()));
  }
  const std::vector<long> precisions = options_.precisions();
  for (const long bits : precisions) {
    const slong prec = bits;
    const CertifiedBoundary& b = geometry().boundary(prec);
    const Ball& r = b.radius();
    // The boundary's positions are relative to its origin v_0; reported absolutely.
    const BallPoint origin{Ball::of(b.origin().x, prec), Ball::of(b.origin().y, prec)};
    std::array<FingerEnclosure, 4> f;
    for (int i = 0; i < 4; ++i) {
      const FingerPosition& g = grasp[i];
      if (notch[i] || g.is_parameter()) {
        // A finger at a notch is reported by its contact on the piece after it (docs/cli.md).
        f[i] = notch[i] ? b.notch_contacts(*notch[i])[1] : b.enclose(g.parameter().exact, g.parameter().exact);
        f[i].contact = {add(f[i].contact.x, origin.x, prec), add(f[i].contact.y, origin.y, prec)};
        f[i].centre = {add(f[i].centre.x, origin.x, prec), add(f[i].centre.y, origin.y, prec)};
        continue;
      }
      // An exact contact: rational contact and normal direction, the unit normal and the
      // centre through one square root.
      const RationalPoint c = exact_contact_point(problem.polygon, g), n = exact_inward_normal(problem.polygon, g);
      const Ball length = sqrt(Ball::of(n.x * n.x + n.y * n.y, prec), prec);
      const BallPoint unit{div(Ball::of(n.x, prec), length, prec), div(Ball::of(n.y, prec), length, prec)};
      f[i].contact = {Ball::of(c.x, prec), Ball::of(c.y, prec)};
      f[i].normal = unit;
      f[i].centre = {sub(f[i].contact.x, mul(r, unit.x, prec), prec), sub(f[i].contact.y, mul(r, unit.y, prec), prec)};
    }
    std::array<WrenchT<Ball>, 4> w;
    for (int i = 0; i < 4; ++i) w[i] = make_wrench(f[i].contact.x, f[i].contact.y, f[i].normal.x, f[i].normal.y);
    const std::array<Ball, 4> mu = cofactors(w);
    std::array<Ball, 6> margin;
    bool certain = true;
    for (int k = 0; k < 4; ++k) certain = certain && (mu[k].positive() || mu[k].negative());
    for (int p = 0; p < 6; ++p) {
      const FingerEnclosure &a = f[kFingerPairs[p][0]], &c = f[kFingerPairs[p][1]];
      const Ball dx = sub(a.centre.x, c.centre.x, prec), dy = sub(a.centre.y, c.centre.y, prec);
      margin[p] = sub(sqrt(add(mul(dx, dx, prec), mul(dy, dy, prec), prec), prec), mul(Ball(2), r, prec), prec);
      certain = certain && (margin[p].positive() || margin[p].negative());
    }
    if (!certain && bits != precisions.back()) continue;
    constexpr slong kDigits = 17;
    for (int i = 0; i < 4; ++i) {
      StateReport::Finger& o = out.fingers[i];
      o.contact_enclosure = {f[i].contact.x.text(kDigits), f[i].contact.y.text(kDigits)};
      o.normal_enclosure = {f[i].normal.x.text(kDigits), f[i].normal.y.text(kDigits)};
      o.centre_enclosure = {f[i].centre.x.text(kDigits), f[i].centre.y.text(kDigits)};
      if (!notch[i]) continue;
      const auto both = b.notch_contacts(*notch[i]);
      for (std::size_t k = 0; k < o.contacts.size(); ++k) {
        const Ball x = add(both[k].contact.x, origin.x, prec), y = add(both[k].contact.y, origin.y, prec);
        o.contacts[k].contact_enclosure = {x.text(kDigits), y.text(kDigits)};
        o.contacts[k].normal_enclosure = {both[k].normal.x.text(kDigits), both[k].normal.y.text(kDigits)};
      }
    }
    for (int k = 0; k < 4; ++k) out.cofactor_enclosure[k] = mu[k].text(kDigits);
    for (int p = 0; p < 6; ++p) out.margin_enclosure[p] = margin[p].text(kDigits);
    out.radius_enclosure = r.text(kDigits);
    out.length_enclosure = b.length().text(kDigits);
    out.precision = bits;
    break;
  }
  return out;
}

}  // namespace regrasp::exact
