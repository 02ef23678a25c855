// Fuzz target: a conformance suite's three files (`conformance score` reads them before it scores
// anything), read strictly and validated as read_conformance_suite reads a suite's folder. The
// input is the three texts one after another, each ended by a form feed (\f) — cases.jsonl,
// expected.jsonl, manifest.json — so that the fuzzer can tamper with any of them and with how
// they fit together. Any input is read or refused with InputError; a crash, a hang or another
// exception is a defect.
#include <string>

#include "fuzz_target.hpp"
#include "regrasp/experiments/conformance_kit.hpp"
#include "regrasp/experiments/conformance_score.hpp"
#include "regrasp/model/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace regrasp;
  const std::string input(reinterpret_cast<const char*>(data), size);
  ConformanceSuiteFiles files;
  std::string* parts[] = {&files.cases, &files.expected, &files.manifest};
  std::size_t at = 0;
  for (std::string* part : parts) {
    const std::size_t end = input.find('\f', at);
    *part = input.substr(at, end == std::string::npos ? std::string::npos : end - at);
    at = end == std::string::npos ? input.size() : end + 1;
  }
  try {
    const std::vector<ConformanceCase> suite = conformance_suite_from_files(files, "suite");
    (void)score_conformance(suite, {});
  } catch (const InputError&) {}
  return 0;
}
