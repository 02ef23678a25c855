// The two backends for value-parameterised tests: 0 the sampled one (o = 0.95), 1 the exact one.
#pragma once

#include <memory>

#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace regrasp::test {

/// Backend 0 (sampled, o = 0.95) or 1 (exact) bound to `problem`, which must outlive it.
inline std::unique_ptr<Checker> sampled_or_exact(int which, const Problem& problem) {
  if (which == 0) return std::make_unique<sampled::SampledChecker>(problem, 0.95);
  return std::make_unique<exact::ExactChecker>(problem);
}

}  // namespace regrasp::test
