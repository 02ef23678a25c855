// A decision backend chosen by its name, as the program's `--backend`, the Python module's
// `backend=` and a saved roadmap's "backend" name it: the one mapping from names to backends.
#pragma once

#include <cstdint>
#include <memory>
#include <string_view>

#include "regrasp/decide/checker.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace regrasp {

/// "exact" (certified, with `limits`) or "sampled" (the thesis's, at sample overlap `overlap`).
/// InputError for another name ("backend: \"…\" is not a backend; …") or, for "sampled", an
/// overlap outside [0, 1). A sampled stage asks for at most `max_sample_intervals` intervals
/// (sampled::sample_intervals; `check --max-samples`).
std::unique_ptr<Backend> make_backend(std::string_view name, double overlap = 0.95,
                                      const exact::ExactOptions& limits = {},
                                      std::int64_t max_sample_intervals = sampled::kMaxSampleIntervals);

}  // namespace regrasp
