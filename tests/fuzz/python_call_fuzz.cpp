// Fuzz target: what the Python module's calls do with a query's JSON text (examples/python/
// regrasp_module.cpp): the strict reader without `check`'s line pass (no shape limits, no line
// length), the oracle's answer and explanation with both backends, and the problem a graph or a
// sample of grasps is built on. Any text is answered or refused with InputError (ValueError in
// Python) or nlohmann's type errors; a crash, a hang or another exception is a defect.
#include <nlohmann/json.hpp>
#include <string_view>

#include "fuzz_target.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/io/json_input.hpp"
#include "regrasp/io/oracle.hpp"
#include "regrasp/model/input_error.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace regrasp;
  // Samples bounded as `check --max-samples` bounds them (the module's own bound is 10^9, with
  // Ctrl-C to stop a long call): a fuzzer's input of minutes is a time-out, not a finding.
  static const sampled::SampledBackend sampled(0.95, 1000000);
  static const exact::ExactBackend exact;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  nlohmann::json q;
  try {
    q = parse_json(text, "query");
  } catch (const InputError&) {
    return 0;
  }
  for (const Backend* backend : {static_cast<const Backend*>(&sampled), static_cast<const Backend*>(&exact)}) {
    Oracle oracle(*backend);
    for (const bool explain : {false, true}) try {
        (void)(explain ? oracle.explain(q) : oracle.answer(q)).dump();
      } catch (const InputError&) {
      } catch (const nlohmann::json::exception&) {}
  }
  // grasp_graph and sample_grasps: the polygon and radius alone.
  if (q.is_object() && q.contains("polygon") && q.contains("radius")) try {
      (void)problem_from_json(q["polygon"], q["radius"]);
    } catch (const InputError&) {
    } catch (const nlohmann::json::exception&) {}
  return 0;
}
