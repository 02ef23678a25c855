// The public conformance suite in tests/data/conformance/suite/ is the generator's own (seed 1,
// size 10) at the generator's version: an output that changes only on purpose, like the golden
// files (scripts/update-conformance-suite.sh rewrites it). Release builds only: bytes compared.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "run_program.hpp"

namespace regrasp::test {
namespace {

using nlohmann::json;

TEST(ConformanceSuite, TheCommittedSuiteIsWhatTheGeneratorWrites) {
  const auto dir = scratch("kit_public");
  const std::filesystem::path committed = std::filesystem::path(REGRASP_TEST_DATA) / "conformance" / "suite";
  const auto gen = run_regrasp("conformance generate --out " + dir.string() + " --size 10 --seed 1");
  ASSERT_EQ(gen.status, 0) << gen.err;
  for (const char* f : {"cases.jsonl", "expected.jsonl"})
    EXPECT_TRUE(read_text(committed / f) == read_text(dir / f))
        << f << " differs from the generator's: if on purpose, raise kConformanceSuiteVersion and run "
        << "scripts/update-conformance-suite.sh";
  json a = json::parse(read_text(committed / "manifest.json")), b = json::parse(read_text(dir / "manifest.json"));
  a.erase("program"), b.erase("program");  // the commit it was written at
  EXPECT_EQ(a, b);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace regrasp::test
