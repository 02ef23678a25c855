// The finger radius of docs/model.md §1: absolute, or relative to the polygon's diameter.
#pragma once

#include "regrasp/model/polygon.hpp"
#include "regrasp/model/rational.hpp"

namespace regrasp {

/// A finger radius r > 0, either given absolutely or as r = d_P / k (the thesis uses k = 25, 75).
class FingerRadius {
 public:
  /// r itself; throws InputError unless r > 0.
  static FingerRadius absolute(Rational r);
  /// r = d_P / k; throws InputError unless k > 0.
  static FingerRadius relative(Rational k);

  bool is_relative() const { return relative_; }
  /// r (absolute) or k (relative), exactly as given.
  const Rational& value() const { return value_; }
  /// r for `polygon`, correctly rounded to double (d_P / k is irrational in general).
  double resolve(const Polygon& polygon) const;

 private:
  FingerRadius(bool relative, Rational value) : relative_(relative), value_(std::move(value)) {}
  bool relative_;
  Rational value_;
};

}  // namespace regrasp
