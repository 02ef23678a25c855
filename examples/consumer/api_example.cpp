// The smallest use of the library: is this grasp of a rectangle valid, and can it be regrasped?
#include <iostream>

#include "regrasp/checker.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

int main() {
  using namespace regrasp;
  const ConvexPolygon rectangle({{Rational(0), Rational(0)}, {Rational(4), Rational(0)},
                                 {Rational(4), Rational(2)}, {Rational(0), Rational(2)}});
  const Problem problem(rectangle, FingerRadius::absolute(Rational(1, 10)));
  const sampled::SampledChecker checker(0.95);
  auto grasp = [](double a, double b, double c, double d) {
    return Grasp{FingerParameter::make(a, "s1"), FingerParameter::make(b, "s2"), FingerParameter::make(c, "s3"),
                 FingerParameter::make(d, "s4")};
  };
  const Grasp from = grasp(0.05, 0.30, 0.55, 0.80), to = grasp(0.07, 0.32, 0.57, 0.82);
  std::cout << "grasp: " << to_string(checker.check_grasp(problem, from).verdict) << '\n';
  const RegraspMotion motion = RegraspMotion::make(from, to, {0, 1, 2, 3}, Interpolation::shortest);
  std::cout << "parallel regrasp: " << to_string(checker.check_parallel(problem, motion).verdict) << '\n';
  return 0;
}
