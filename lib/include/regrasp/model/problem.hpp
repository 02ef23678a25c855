// One grasping problem: a polygon, a finger radius, and the offset boundary they make.
#pragma once

#include "regrasp/model/polygon.hpp"
#include "regrasp/model/finger_radius.hpp"
#include "regrasp/model/offset_boundary.hpp"

namespace regrasp {

/// The fixed data every question about grasps of one polygon shares.
struct Problem {
  /// Throws InputError when r, or the boundary length L, does not survive rounding to double.
  Problem(Polygon p, FingerRadius spec)
      : polygon(std::move(p)),
        radius_spec(std::move(spec)),
        radius(checked_radius(radius_spec, polygon)),
        boundary(polygon, radius) {}

  /// r² exactly: r is a rational, or d_P / K with d_P² rational.
  Rational squared_radius() const {
    const Rational& v = radius_spec.value();
    return radius_spec.is_relative() ? Rational(polygon.squared_diameter() / (v * v)) : Rational(v * v);
  }

  Polygon polygon;
  FingerRadius radius_spec;
  double radius;  ///< r, correctly rounded
  OffsetBoundary boundary;

 private:
  static double checked_radius(const FingerRadius& spec, const Polygon& polygon);
};

}  // namespace regrasp
