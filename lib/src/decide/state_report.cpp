// One state's quantities in double (state_report.hpp).
#include "regrasp/decide/state_report.hpp"

#include <cmath>
#include <tuple>
#include <utility>

#include "regrasp/model/feasibility.hpp"
#include "regrasp/model/finger_state.hpp"
#include "regrasp/model/form_closure.hpp"
#include "regrasp/model/wrench.hpp"

namespace regrasp {
namespace {

// The feature piece m of the offset boundary lies on: edge i or the arc of vertex j.
std::pair<bool, std::size_t> feature_of(const Problem& problem, int m) {
  const std::size_t n = problem.polygon.size();
  if (!problem.polygon.is_convex()) {
    const BoundaryFeature& f = problem.boundary.features()[static_cast<std::size_t>(m)];
    return {f.kind == BoundaryFeature::Kind::arc, f.index};
  }
  // A convex polygon's features alternate S_0, A_1, S_1, A_2, …: 2i is edge i, 2j − 1 vertex j's arc.
  if (m % 2 == 1) return {true, static_cast<std::size_t>((m + 1) / 2) % n};
  return {false, static_cast<std::size_t>(m / 2)};
}

}  // namespace

std::vector<StateReport::Finger::Contact> notch_report_contacts(const Problem& problem, std::size_t notch) {
  const FingerLocus& locus = problem.boundary.locus();
  const LocusState at = notch_state(problem.boundary.vertices(), problem.radius, locus, notch);
  const std::size_t m = locus.pieces.size(), k = locus.notches[notch];
  const std::array<const LocusPiece*, 2> pieces{&locus.pieces[(k + m - 1) % m], &locus.pieces[k]};
  std::vector<StateReport::Finger::Contact> out;
  for (std::size_t j = 0; j < at.contacts.size() && j < 2; ++j) {
    const LocusContact& both = at.contacts[j];
    StateReport::Finger::Contact c;
    c.on_arc = pieces[j]->kind == LocusPiece::Kind::arc;
    c.index = pieces[j]->feature;
    c.contact = {both.point.x, both.point.y};
    c.normal = {both.normal.x, both.normal.y};
    const Wrench w = make_wrench(both.point.x, both.point.y, both.normal.x, both.normal.y);
    c.wrench = {w.fx, w.fy, w.torque};
    out.push_back(std::move(c));
  }
  return out;
}

namespace {}  // namespace

StateReport approximate_report(const Problem& problem, const Grasp& grasp) {
  StateReport out;
  std::array<FingerState, 4> f;
  std::array<Wrench, 4> w;
  for (int i = 0; i < 4; ++i) {
    f[i] = approximate_state(problem, grasp[i]);
    w[i] = wrench(f[i]);
    StateReport::Finger& r = out.fingers[i];
    std::tie(r.on_arc, r.index) = feature_of(problem, f[i].feature);
    if (grasp[i].is_parameter()) r.parameter = grasp[i].parameter().value;
    r.contact = {f[i].contact.x, f[i].contact.y};
    r.normal = {f[i].normal.x, f[i].normal.y};
    r.centre = {f[i].centre.x, f[i].centre.y};
    r.wrench = {w[i].fx, w[i].fy, w[i].torque};
    if (const auto k = notch_at(problem, grasp[i])) r.contacts = notch_report_contacts(problem, *k);
  }
  out.cofactor = cofactors(w);
  for (int p = 0; p < 6; ++p)
    out.margin[p] = norm(f[kFingerPairs[p][0]].centre - f[kFingerPairs[p][1]].centre) - 2 * problem.radius;
  return out;
}

}  // namespace regrasp
