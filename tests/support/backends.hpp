// The two backends for value-parameterised tests: 0 the sampled one (o = 0.95), 1 the exact one.
#pragma once

#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace regrasp::test {

inline const Checker& sampled_or_exact(int which) {
  static const sampled::SampledChecker sampled(0.95);
  static const exact::ExactChecker exact;
  return which == 0 ? static_cast<const Checker&>(sampled) : exact;
}

}  // namespace regrasp::test
