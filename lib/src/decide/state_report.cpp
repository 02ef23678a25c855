// One state's quantities in double (state_report.hpp).
#include "regrasp/decide/state_report.hpp"

#include <cmath>

#include "regrasp/model/feasibility.hpp"
#include "regrasp/model/finger_state.hpp"
#include "regrasp/model/form_closure.hpp"
#include "regrasp/model/wrench.hpp"

namespace regrasp {
namespace {

// The two contacts of a finger at the origin's notch: the last piece of Γ's and the first's.
std::vector<StateReport::Finger::Contact> notch_contacts(const Problem& problem) {
  const FingerLocus& locus = problem.boundary.locus();
  const std::vector<LocusContact> both = notch_state(problem.boundary.vertices(), problem.radius, locus, 0).contacts;
  const std::array<const LocusPiece*, 2> pieces{&locus.pieces.back(), &locus.pieces.front()};
  std::vector<StateReport::Finger::Contact> out;
  for (std::size_t k = 0; k < both.size() && k < 2; ++k) {
    StateReport::Finger::Contact c;
    c.on_arc = pieces[k]->kind == LocusPiece::Kind::arc;
    c.index = pieces[k]->feature;
    c.contact = {both[k].point.x, both[k].point.y};
    c.normal = {both[k].normal.x, both[k].normal.y};
    const Wrench w = make_wrench(both[k].point.x, both[k].point.y, both[k].normal.x, both[k].normal.y);
    c.wrench = {w.fx, w.fy, w.torque};
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace

StateReport approximate_report(const Problem& problem, const Grasp& grasp) {
  StateReport out;
  std::array<FingerState, 4> f;
  std::array<Wrench, 4> w;
  const std::size_t n = problem.polygon.size();
  for (int i = 0; i < 4; ++i) {
    f[i] = approximate_state(problem, grasp[i]);
    w[i] = wrench(f[i]);
    StateReport::Finger& r = out.fingers[i];
    // Features alternate S_0, A_1, S_1, A_2, …: feature 2i is edge i, 2j − 1 the arc at vertex j.
    r.on_arc = f[i].feature % 2 == 1;
    r.index =
        r.on_arc ? static_cast<std::size_t>((f[i].feature + 1) / 2) % n : static_cast<std::size_t>(f[i].feature / 2);
    if (grasp[i].is_parameter()) r.parameter = grasp[i].parameter().value;
    r.contact = {f[i].contact.x, f[i].contact.y};
    r.normal = {f[i].normal.x, f[i].normal.y};
    r.centre = {f[i].centre.x, f[i].centre.y};
    r.wrench = {w[i].fx, w[i].fy, w[i].torque};
    if (at_origin_notch(problem, grasp[i])) r.contacts = notch_contacts(problem);
  }
  out.cofactor = cofactors(w);
  for (int p = 0; p < 6; ++p)
    out.margin[p] = norm(f[kFingerPairs[p][0]].centre - f[kFingerPairs[p][1]].centre) - 2 * problem.radius;
  return out;
}

}  // namespace regrasp
