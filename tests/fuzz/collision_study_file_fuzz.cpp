// Fuzz target: a collision study's shard, read and merged as `study merge` does, and its files
// written. A damaged file is an InputError; anything else (or a crash, a huge allocation) is a
// defect.
#include <string>

#include "fuzz_target.hpp"
#include "regrasp/experiments/collision_study.hpp"
#include "regrasp/model/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace regrasp::experiments;
  try {
    std::vector<RawCollisionStudy> shards;
    shards.push_back(parse_raw_collision_study(std::string(reinterpret_cast<const char*>(data), size), "fuzz"));
    (void)collision_study_files(merge_collision_shards(std::move(shards)));
  } catch (const regrasp::InputError&) {}
  return 0;
}
