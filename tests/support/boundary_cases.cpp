#include "boundary_cases.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "generators.hpp"
#include "regrasp/model/feasibility.hpp"
#include "regrasp/model/form_closure.hpp"
#include "regrasp/model/wrench.hpp"

namespace regrasp::test {
namespace {

double wrap(double s) {
  const double w = s - std::floor(s);
  return w >= 1.0 ? 0.0 : w;
}

std::array<double, 4> values(const Grasp& g) { return parameter_values(g); }

// The parallel motion of docs/model.md §6 in double (mapping given, shortest travel): finger i at
// a_i + t·d_i, d_i the signed travel in [−1/2, 1/2). Its half-turn tie is never reached by
// random doubles, and the exact backend decides the motion of the query, not this one.
struct DoubleMotion {
  std::array<double, 4> from{}, travel{};
  std::array<double, 4> at(double t) const {
    std::array<double, 4> s;
    for (int i = 0; i < 4; ++i) s[i] = wrap(from[i] + t * travel[i]);
    return s;
  }
};

DoubleMotion double_motion(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  DoubleMotion m{a, {}};
  for (int i = 0; i < 4; ++i) m.travel[i] = wrap(b[i] - a[i] + 0.5) - 0.5;
  return m;
}

// A condition's value at parameters s, relative to its scale, with the sign that makes it
// positive where it holds (cofactor: the sign `sigma` it has at the start).
struct ConditionValue {
  const Problem& p;
  Condition c;
  double sigma = 1, scale = 1;
  double operator()(const std::array<double, 4>& s) const {
    std::array<FingerState, 4> f;
    for (int i = 0; i < 4; ++i) f[i] = p.boundary.state(s[i]);
    if (c.kind == Condition::Kind::separation) {
      const auto& pr = kFingerPairs[static_cast<std::size_t>(c.index)];
      return norm(f[pr[0]].centre - f[pr[1]].centre) / (2 * p.radius) - 1;
    }
    const std::array<Wrench, 4> w{wrench(f[0]), wrench(f[1]), wrench(f[2]), wrench(f[3])};
    return sigma * cofactor(w, c.index) / scale;
  }
};

ConditionValue condition_value(const Problem& p, Condition c, const std::array<double, 4>& start) {
  ConditionValue v{p, c};
  if (c.kind == Condition::Kind::cofactor) {
    double m = 0;
    for (double s : start) {
      const FingerState f = p.boundary.state(s);
      m = std::max({m, std::fabs(f.contact.x), std::fabs(f.contact.y), std::fabs(f.centre.x), std::fabs(f.centre.y)});
    }
    v.scale = m;
    v.sigma = v(start) < 0 ? -1 : 1;
  }
  return v;
}

struct Least {
  double value = 0, t = 0;
};

// The least value over t ∈ [0, 1]: on a grid of 200 steps, then by golden-section search in
// the two steps around the grid's least (the conditions are smooth between feature junctions,
// and a graze away from one is what is wanted).
template <class F>
Least least_over_t(F&& f) {
  constexpr int kSteps = 200;
  Least best{f(0.0), 0.0};
  for (int k = 1; k <= kSteps; ++k) {
    const double t = static_cast<double>(k) / kSteps, v = f(t);
    if (v < best.value) best = {v, t};
  }
  double lo = std::max(0.0, best.t - 1.0 / kSteps), hi = std::min(1.0, best.t + 1.0 / kSteps);
  const double g = (std::sqrt(5.0) - 1) / 2;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = f(x1), f2 = f(x2);
  for (int step = 0; step < 100 && hi - lo > 1e-15; ++step) {
    if (f1 < f2) {
      hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = f(x1);
    } else {
      lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = f(x2);
    }
  }
  for (const Least& l : {Least{f1, x1}, Least{f2, x2}})
    if (l.value < best.value) best = l;
  return best;
}

// The least value of a condition over a motion made with some lever's value, and whether it
// lies strictly inside the motion with both ends clear.
struct Trial {
  Least least;
  bool inside = false;
};

Trial trial_of(const ConditionValue& value, const DoubleMotion& m, double margin) {
  Trial out{least_over_t([&](double t) { return value(m.at(t)); }), false};
  out.inside =
      out.least.t > 0.02 && out.least.t < 0.98 && value(m.at(0)) > margin + 1e-3 && value(m.at(1)) > margin + 1e-3;
  return out;
}

// The lever's value at which the least value is `margin`: the first step along `grid` over
// which it passes the margin (staying inside the motion), bisected to the last bit and taken on
// the side the margin asks for (just above a positive margin, just below a negative one).
template <class F>
std::optional<std::pair<double, Trial>> lever_for(F&& trial, const std::vector<double>& grid, double margin) {
  std::optional<std::pair<double, double>> bracket;  // (least > margin, least ≤ margin)
  Trial previous = trial(grid[0]);
  for (std::size_t q = 1; q < grid.size() && !bracket && previous.inside; ++q) {
    const Trial next = trial(grid[q]);
    if (next.inside && (previous.least.value > margin) != (next.least.value > margin))
      bracket = previous.least.value > margin ? std::pair{grid[q - 1], grid[q]} : std::pair{grid[q], grid[q - 1]};
    previous = next;
  }
  if (!bracket) return std::nullopt;
  auto [above, below] = *bracket;
  for (int step = 0; step < 80; ++step) {
    const double mid = above + (below - above) / 2;
    if (mid == above || mid == below) break;
    const Trial t = trial(mid);
    if (!t.inside) return std::nullopt;
    (t.least.value > margin ? above : below) = mid;
  }
  const double lever = margin > 0 ? above : below;
  const Trial t = trial(lever);
  if (!t.inside || std::fabs(t.least.value - margin) > 1e-3 * std::fabs(margin)) return std::nullopt;
  return std::pair{lever, t};
}

// A cofactor graze: finger k's whole path (k in cofactor j) shifted by a lever of at most 0.1,
// which moves the cofactor by about the lever times its derivative all along the motion, so that
// an interior least value reaches the margin before the ends do.
std::optional<Graze> cofactor_graze(const Problem& p, const Grasp& a, const Grasp& b, double margin) {
  const Condition c{Condition::Kind::cofactor, uniform(0, 4)};
  const int k = (c.index + uniform(1, 4)) % 4;
  const std::array<double, 4> sa = values(a), sb = values(b);
  auto shifted = [&](std::array<double, 4> s, double delta) {
    s[k] = wrap(s[k] + delta);
    return s;
  };
  auto trial = [&](double delta) {
    const std::array<double, 4> start = shifted(sa, delta);
    return trial_of(condition_value(p, c, start), double_motion(start, shifted(sb, delta)), margin);
  };
  const double direction = uniform(0, 2) == 0 ? 1 : -1;
  std::vector<double> grid;
  for (int q = 0; q <= 20; ++q) grid.push_back(direction * 0.005 * q);
  const auto lever = lever_for(trial, grid, margin);
  if (!lever) return std::nullopt;
  Graze g{a, b, c, lever->second.least.t};
  g.from[k] = FingerParameter::make(shifted(sa, lever->first)[k], "s");
  g.to[k] = FingerParameter::make(shifted(sb, lever->first)[k], "s");
  return g;
}

// A separation graze: finger j placed a parameter gap G ahead of finger i (its neighbour), and
// the two moved in lockstep (the gap constant) past the next vertex; the others stand. On an
// edge their centres are G·L apart (L the boundary's length); across the vertex's arc the chord is
// shorter, least when they straddle it near t = 1/2. The lever is G, from 2r/L upwards.
std::optional<Graze> separation_graze(const Problem& p, const Grasp& a, double margin) {
  const int i = uniform(0, 4), j = next_finger(a, i);
  const std::array<double, 4> sa = values(a);
  const double g0 = 2 * p.radius / p.boundary.length();
  // The first vertex's arc that starts beyond where finger j starts at the largest gap (2·g0).
  const auto& features = p.boundary.features();
  double ahead = 2;
  for (std::size_t m = 1; m < features.size(); m += 2) {
    const double start = wrap(p.boundary.feature_start_parameter(m) - sa[i]);
    if (start > 2 * g0 && start < ahead) ahead = start + 0.5 * features[m].length / p.boundary.length();
  }
  const double travel = 2 * (ahead - 0.75 * g0);  // the pair's midpoint on the arc's at t = 1/2, for G = 1.5·g0
  if (!(travel < 0.45)) return std::nullopt;
  const std::size_t pair = static_cast<std::size_t>(
      std::find(kFingerPairs.begin(), kFingerPairs.end(), std::array<int, 2>{std::min(i, j), std::max(i, j)}) -
      kFingerPairs.begin());
  const Condition c{Condition::Kind::separation, static_cast<int>(pair)};
  auto ends = [&](double gap) {
    std::array<double, 4> from = sa;
    from[j] = wrap(sa[i] + gap);
    std::array<double, 4> to = from;
    to[i] = wrap(from[i] + travel);
    to[j] = wrap(from[j] + travel);
    return std::pair{from, to};
  };
  auto trial = [&](double gap) {
    const auto [from, to] = ends(gap);
    return trial_of(condition_value(p, c, from), double_motion(from, to), margin);
  };
  std::vector<double> grid;
  for (int q = 1; q <= 50; ++q) grid.push_back(g0 * (1 + 0.02 * q));
  const auto lever = lever_for(trial, grid, margin);
  if (!lever) return std::nullopt;
  const auto [from, to] = ends(lever->first);
  Graze g{a, a, c, lever->second.least.t};
  for (int f = 0; f < 4; ++f) {
    g.from[f] = FingerParameter::make(from[f], "s");
    g.to[f] = FingerParameter::make(to[f], "s");
  }
  return g;
}

}  // namespace

Grasp onto_a_cofactor_zero(const Problem& p, Grasp g) {
  const int k = uniform(0, 4);
  const int j = (k + uniform(1, 4)) % 4;  // cofactor j leaves finger j out, so k is in it
  auto mu = [&](double s) {
    std::array<Wrench, 4> w;
    for (int i = 0; i < 4; ++i) w[i] = wrench(p.boundary.state(i == k ? s : g[i].parameter().value));
    return cofactor(w, j);
  };
  double lo = std::max(0.0, g[k].parameter().value - 0.05),
         hi = std::min(std::nextafter(1.0, 0.0), g[k].parameter().value + 0.05);
  if ((mu(lo) > 0) == (mu(hi) > 0)) return g;
  for (int step = 0; step < 80 && lo < hi; ++step) {
    const double mid = lo + (hi - lo) / 2;
    if (mid <= lo || mid >= hi) break;
    ((mu(mid) > 0) == (mu(lo) > 0) ? lo : hi) = mid;
  }
  g[k] = FingerParameter::make(lo, "s");
  return g;
}

int next_finger(const Grasp& g, int i) {
  const std::array<double, 4> s = values(g);
  int j = -1;
  for (int k = 0; k < 4; ++k) {
    if (k == i) continue;
    if (j < 0 || wrap(s[k] - s[i]) < wrap(s[j] - s[i])) j = k;
  }
  return j;
}

std::optional<Grasp> ending_at_separation(const Problem& p, const Grasp& a, int i, int j, double factor) {
  const std::array<double, 4> s = values(a);
  const double target = 2 * p.radius * factor;
  const Vec2 cj = p.boundary.state(s[j]).centre;
  const double way = wrap(s[j] - s[i]);
  auto gap_at = [&](double u) {  // u ∈ [0, 1]: the way from s_i to s_j
    return norm(p.boundary.state(wrap(s[i] + u * way)).centre - cj) - target;
  };
  if (!(gap_at(0) > 0)) return std::nullopt;
  double lo = 0, hi = 1;  // gap(lo) > 0 ≥ gap(hi): the centres meet at u = 1
  for (int step = 0; step < 200 && hi - lo > 0; ++step) {
    const double mid = lo + (hi - lo) / 2;
    if (mid <= lo || mid >= hi) break;
    (gap_at(mid) > 0 ? lo : hi) = mid;
  }
  Grasp b = a;
  b[i] = FingerParameter::make(wrap(s[i] + lo * way), "s");
  return b;
}

std::optional<Graze> grazing_mid_motion(const Problem& p, const Grasp& a, const Grasp& b, Condition::Kind kind,
                                        double margin) {
  for (int attempt = 0; attempt < 6; ++attempt) {
    std::optional<Graze> g =
        kind == Condition::Kind::separation ? separation_graze(p, a, margin) : cofactor_graze(p, a, b, margin);
    if (g) return g;
  }
  return std::nullopt;
}

}  // namespace regrasp::test
