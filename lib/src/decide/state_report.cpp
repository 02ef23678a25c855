// One state's quantities in double (state_report.hpp).
#include "regrasp/decide/state_report.hpp"

#include <cmath>

#include "regrasp/model/feasibility.hpp"
#include "regrasp/model/finger_state.hpp"
#include "regrasp/model/form_closure.hpp"
#include "regrasp/model/wrench.hpp"

namespace regrasp {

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
  }
  out.cofactor = cofactors(w);
  for (int p = 0; p < 6; ++p)
    out.margin[p] = norm(f[kFingerPairs[p][0]].centre - f[kFingerPairs[p][1]].centre) - 2 * problem.radius;
  return out;
}

}  // namespace regrasp
