// An independent ε in double for the tests (docs/model.md §15): every triple of wrenches whose
// plane has all the others on one side is a facet's, and ε is the least distance of the origin to
// one, or 0 when the origin is not strictly inside every one — the textbook brute force, sharing
// nothing with exact/src/epsilon_bounds.cpp.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace regrasp::test {

using Wrench3 = std::array<double, 3>;

/// The unit-force wrench of contact (px, py) with unit inward normal (nx, ny), torque about m over ρ.
inline Wrench3 unit_wrench(double px, double py, double nx, double ny, double mx, double my, double rho) {
  return {nx, ny, ((px - mx) * ny - (py - my) * nx) / rho};
}

inline double reference_epsilon(const std::vector<Wrench3>& w) {
  const auto sub = [](const Wrench3& a, const Wrench3& b) { return Wrench3{a[0] - b[0], a[1] - b[1], a[2] - b[2]}; };
  const auto dot = [](const Wrench3& a, const Wrench3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < w.size(); ++a)
    for (std::size_t b = a + 1; b < w.size(); ++b)
      for (std::size_t c = b + 1; c < w.size(); ++c) {
        const Wrench3 u = sub(w[b], w[a]), v = sub(w[c], w[a]);
        Wrench3 n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
        const double length = std::sqrt(dot(n, n));
        if (length < 1e-12) continue;
        for (double& x : n) x /= length;
        double above = 0, below = 0;
        for (std::size_t k = 0; k < w.size(); ++k) {
          const double side = dot(n, sub(w[k], w[a]));
          above = std::max(above, side);
          below = std::min(below, side);
        }
        if (above > 1e-12 && below < -1e-12) continue;  // not a facet
        const double outward = above > 1e-12 ? -1.0 : 1.0;
        least = std::min(least, outward * dot(n, w[a]));
      }
  return least > 0 ? least : 0.0;
}

}  // namespace regrasp::test
