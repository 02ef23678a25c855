#include "regrasp/experiments/backend_by_name.hpp"

#include <string>

#include "regrasp/model/input_error.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace regrasp {

std::unique_ptr<Backend> make_backend(std::string_view name, double overlap, const exact::ExactOptions& limits,
                                      std::int64_t max_sample_intervals) {
  if (name == "exact") return std::make_unique<exact::ExactBackend>(limits);
  if (name == "sampled") return std::make_unique<sampled::SampledBackend>(overlap, max_sample_intervals);
  throw InputError("backend: \"" + std::string(name) + "\" is not a backend; use \"exact\" or \"sampled\"");
}

}  // namespace regrasp
