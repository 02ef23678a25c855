// Fuzz target: a study shard's lines, read and merged as `study merge` does, and its report
// written. A damaged file is an InputError; anything else (or a crash, a huge allocation) is a
// defect.
#include <string>

#include "fuzz_target.hpp"
#include "regrasp/experiments/study_file.hpp"
#include "regrasp/experiments/study_report.hpp"
#include "regrasp/model/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace regrasp::experiments;
  try {
    std::vector<RawStudy> shards;
    shards.push_back(parse_raw_study(std::string(reinterpret_cast<const char*>(data), size), "fuzz"));
    (void)study_files(merge_shards(std::move(shards)));
  } catch (const regrasp::InputError&) {}
  return 0;
}
