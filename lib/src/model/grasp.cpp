#include "regrasp/model/grasp.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "regrasp/model/input_error.hpp"

namespace regrasp {

FingerParameter FingerParameter::make(Rational s, std::string_view what) {
  if (sgn(s) < 0 || s >= 1)
    throw InputError(std::string(what) + ": finger parameter " + to_message_string(s) +
                     " is outside [0, 1); parameters are not wrapped");
  double d = to_double(s);
  // The nearest double of a value just below 1 can be 1.0; keep the double inside [0,1) too.
  if (d >= 1.0) d = std::nextafter(1.0, 0.0);
  return {std::move(s), d};
}

FingerParameter FingerParameter::make(double s, std::string_view what) {
  if (!std::isfinite(s)) throw InputError(std::string(what) + ": finger parameter is not a finite number");
  return make(exact_rational(s), what);
}

const std::array<Permutation, 24>& all_permutations() {
  static const std::array<Permutation, 24> perms = [] {
    std::array<Permutation, 24> out{};
    Permutation p{0, 1, 2, 3};
    for (auto& slot : out) {
      slot = p;
      std::next_permutation(p.begin(), p.end());
    }
    return out;
  }();
  return perms;
}

void check_permutation(const std::array<int, 4>& p, std::string_view what) {
  std::array<bool, 4> seen{};
  for (int k = 0; k < 4; ++k) {
    if (p[k] < 0 || p[k] > 3)
      throw InputError(std::string(what) + ": entry " + std::to_string(k) + " is " + std::to_string(p[k]) +
                       "; finger indices are 0-3");
    if (seen[p[k]])
      throw InputError(std::string(what) + ": finger " + std::to_string(p[k]) +
                       " appears twice; give each of 0-3 once");
    seen[p[k]] = true;
  }
}

}  // namespace regrasp
