// Fuzz target: a polygon file, read as `--polygon FILE` reads it, made a problem at d/25 and a
// grasp decided by the sampled backend. Bad input is an InputError; anything else is a defect.
#include <string_view>

#include "fuzz_target.hpp"
#include "regrasp/io/json_format.hpp"
#include "regrasp/io/json_input.hpp"
#include "regrasp/model/input_error.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace regrasp;
  try {
    const auto vertices =
        polygon_from_json(parse_json(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz"), "fuzz");
    const Problem problem(Polygon(vertices), FingerRadius::relative(Rational(25)));
    const sampled::SampledChecker checker(problem, 0.95);
    (void)checker.check_grasp({FingerParameter::make(0.1, "s"), FingerParameter::make(0.35, "s"),
                               FingerParameter::make(0.6, "s"), FingerParameter::make(0.85, "s")});
  } catch (const InputError&) {}
  return 0;
}
