// Fuzz target: another program's answers, scored as `conformance score` scores them against a
// small generated suite, and the scorecard written both ways. Any input is answered; a crash,
// a hang or an exception is a defect.
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_target.hpp"
#include "regrasp/experiments/conformance_kit.hpp"
#include "regrasp/experiments/conformance_score.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace regrasp;
  static const std::vector<ConformanceCase> suite = generate_conformance_suite(7, 1);
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  const ConformanceScore score = score_conformance(suite, lines);
  (void)scorecard_markdown(score);
  (void)scorecard_json(score).dump();
  return 0;
}
