// Fuzz target: an environment file, read as `--environment FILE` reads it. Bad input is an
// InputError; anything else escaping (or a crash) is a defect.
#include <string_view>

#include "fuzz_target.hpp"
#include "regrasp/io/json_format.hpp"
#include "regrasp/io/json_input.hpp"
#include "regrasp/model/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const regrasp::Environment e = regrasp::environment_from_json(
        regrasp::parse_json(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz"), "fuzz");
    (void)e.bounds_double();
  } catch (const regrasp::InputError&) {}
  return 0;
}
