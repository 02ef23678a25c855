// The wrench of a frictionless point contact (docs/model.md §3, thesis §2.2.1).
#pragma once

#include "regrasp/model/finger_state.hpp"

namespace regrasp {

/// A planar wrench (force x, force y, torque about the origin), over any number type.
template <class T>
struct WrenchT {
  T fx, fy, torque;
};

using Wrench = WrenchT<double>;

/// w = (n_x, n_y, c_x n_y − c_y n_x) for contact c and inward normal n.
template <class T>
WrenchT<T> make_wrench(const T& cx, const T& cy, const T& nx, const T& ny) {
  return {nx, ny, cx * ny - cy * nx};
}

inline Wrench wrench(const FingerState& f) { return make_wrench(f.contact.x, f.contact.y, f.normal.x, f.normal.y); }

}  // namespace regrasp
