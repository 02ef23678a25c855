// End-to-end tests of `regrasp study sampling` and `regrasp study merge`.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>

#include "run_program.hpp"

namespace regrasp {
namespace {

using test::run_regrasp;

// A small study: two built-in polygons and a random one, one radius, three runs of eight grasps.
const std::string kStudy = "study sampling --polygons P1,P3 --random 1 --radius-factors 25 --runs 3 --grasps 8";
const std::string kSmall = kStudy + " --overlaps 0.5,0.9,0.99";

std::map<std::string, std::string> files_in(const std::filesystem::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) out[e.path().filename().string()] = test::read_text(e.path());
  return out;
}

// sampling.csv as rows of named cells.
std::vector<std::map<std::string, std::string>> csv_rows(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  auto split = [](const std::string& l) {
    std::vector<std::string> cells;
    std::stringstream s(l);
    for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
    return cells;
  };
  while (std::getline(in, line)) {
    if (header.empty()) {
      header = split(line);
      continue;
    }
    const auto cells = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t k = 0; k < header.size() && k < cells.size(); ++k) row[header[k]] = cells[k];
    rows.push_back(row);
  }
  return rows;
}

TEST(StudyCommand, TwoShardsMergedEqualOneRunByteForByte) {
  const auto one = test::scratch("study_one"), shards = test::scratch("study_shards"), merged = test::scratch("study_merged");
  ASSERT_EQ(run_regrasp(kSmall + " --no-timing --out " + one.string()).status, 0);
  // The shards run with different thread counts: the result may not depend on it.
  const auto s1 = run_regrasp(kSmall + " --no-timing --threads 1 --shard 1/2 --out " + shards.string());
  const auto s2 = run_regrasp(kSmall + " --no-timing --threads 2 --shard 2/2 --out " + shards.string());
  ASSERT_EQ(s1.status, 0) << s1.err;
  ASSERT_EQ(s2.status, 0) << s2.err;
  EXPECT_EQ(files_in(shards).size(), 2u);
  const auto m = run_regrasp("study merge --out " + merged.string() + " " + shards.string());
  ASSERT_EQ(m.status, 0) << m.err;

  const auto expected = files_in(one), got = files_in(merged);
  ASSERT_EQ(expected.size(), got.size());
  for (const char* f : {"study.jsonl", "sampling.csv", "graphs.csv", "report.md", "false_accepts.svg"})
    EXPECT_TRUE(expected.count(f)) << f;
  for (const auto& [name, content] : expected) {
    ASSERT_TRUE(got.count(name)) << name;
    EXPECT_EQ(got.at(name), content) << name << " differs between one run and the merged shards";
  }
  // Three shards named one by one, in another order, merge to the same bytes too.
  const auto three = test::scratch("study_three"), merged3 = test::scratch("study_merged3");
  for (int k = 1; k <= 3; ++k)
    ASSERT_EQ(run_regrasp(kSmall + " --no-timing --shard " + std::to_string(k) + "/3 --out " + three.string()).status, 0);
  const auto m3 = run_regrasp("study merge --out " + merged3.string() + " " + (three / "study-shard-3-of-3.jsonl").string() +
                              " " + (three / "study-shard-1-of-3.jsonl").string() + " " +
                              (three / "study-shard-2-of-3.jsonl").string());
  ASSERT_EQ(m3.status, 0) << m3.err;
  EXPECT_EQ(files_in(merged3), expected);
  for (const auto& d : {one, shards, merged, three, merged3}) std::filesystem::remove_all(d);
}

TEST(StudyCommand, WithTimingTheCountsStillMergeExactly) {
  const auto one = test::scratch("study_timed"), shards = test::scratch("study_timed_shards"),
             merged = test::scratch("study_timed_merged");
  ASSERT_EQ(run_regrasp(kSmall + " --out " + one.string()).status, 0);
  for (int k = 1; k <= 2; ++k)
    ASSERT_EQ(run_regrasp(kSmall + " --shard " + std::to_string(k) + "/2 --out " + shards.string()).status, 0);
  ASSERT_EQ(run_regrasp("study merge --out " + merged.string() + " " + shards.string()).status, 0);
  for (const char* f : {"sampling.csv", "graphs.csv", "false_accepts.svg"})
    EXPECT_EQ(test::read_text(one / f), test::read_text(merged / f)) << f;
  // Times are measured, so they differ; their table has a row per configuration all the same.
  const auto timing = csv_rows(test::read_text(merged / "timing.csv"));
  EXPECT_EQ(timing.size(), csv_rows(test::read_text(merged / "sampling.csv")).size());
  for (const auto& row : timing) EXPECT_GT(std::stod(row.at("exact_us")), 0.0);
  EXPECT_TRUE(std::filesystem::exists(merged / "time_per_decision.svg"));
  for (const auto& d : {one, shards, merged}) std::filesystem::remove_all(d);
}

TEST(StudyCommand, CountsAreConsistentAndNothingValidIsRejected) {
  const auto dir = test::scratch("study_counts");
  const auto run = run_regrasp(kStudy + " --no-timing --overlaps 0,0.5,0.9 --out " + dir.string());
  ASSERT_EQ(run.status, 0) << run.err;
  const auto rows = csv_rows(test::read_text(dir / "sampling.csv"));
  // 3 polygons × 1 radius × 2 methods × 2 interpolations × 3 overlaps.
  ASSERT_EQ(rows.size(), 36u);
  std::int64_t false_accepts = 0;
  std::map<std::string, std::string> exact_valid_of;  // per configuration without the overlap
  for (const auto& r : rows) {
    auto n = [&](const char* c) { return std::stoll(r.at(c)); };
    EXPECT_EQ(n("pairs"), 3 * 28);
    // Every sampled acceptance is a true one, a false accept, or one of a degenerate pair.
    EXPECT_GE(n("sampled_valid") - (n("exact_valid") - n("false_rejects") + n("false_accepts")), 0);
    EXPECT_LE(n("sampled_valid") - (n("exact_valid") - n("false_rejects") + n("false_accepts")), n("degenerate"));
    // docs/model.md §8 with proofs/exact_valid_implies_sampled_valid.md: every sample of a truly valid
    // motion is a valid state, so the sampled backend rejects nothing the exact one accepts.
    EXPECT_EQ(n("false_rejects"), 0) << r.at("polygon") << ' ' << r.at("method") << ' ' << r.at("overlap");
    EXPECT_EQ(n("order_false_rejects"), 0);
    // A missed failing interval lies strictly between two samples: shorter than one step.
    if (n("missed") > 0) {
      EXPECT_GT(std::stod(r.at("missed_max_steps")), 0.0);
      EXPECT_LT(std::stod(r.at("missed_max_steps")), 1.0);
      EXPECT_GT(std::stod(r.at("missed_max_radii")), 0.0);
    }
    // Parallel: one measured interval per false accept; sequential: one per falsely accepted order,
    // and a falsely accepted pair has at least one.
    if (r.at("method") == "parallel")
      EXPECT_EQ(n("missed"), n("false_accepts"));
    else
      EXPECT_GE(n("order_false_accepts"), n("false_accepts"));
    // The exact figures do not depend on the overlap.
    const std::string key = r.at("polygon") + r.at("method") + r.at("interpolation");
    const std::string exact = r.at("exact_valid") + "/" + r.at("degenerate");
    if (exact_valid_of.count(key))
      EXPECT_EQ(exact_valid_of[key], exact) << key;
    else
      exact_valid_of[key] = exact;
    false_accepts += n("false_accepts");
  }
  // At o = 0 the samples are a finger diameter apart: something is always missed.
  EXPECT_GT(false_accepts, 0);
  const std::string report = test::read_text(dir / "report.md");
  EXPECT_NE(report.find("## Findings"), std::string::npos);
  EXPECT_NE(report.find("False rejects"), std::string::npos);
  EXPECT_NE(test::read_text(dir / "false_accepts.svg").find("<svg"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(StudyCommand, MergeRefusesMissingRepeatedAndForeignShards) {
  const auto a = test::scratch("study_a"), b = test::scratch("study_b"), out = test::scratch("study_out");
  const std::string base = "study sampling --polygons P1 --radius-factors 25 --runs 2 --grasps 5 --overlaps 0.9 --no-timing";
  ASSERT_EQ(run_regrasp(base + " --shard 1/2 --out " + a.string()).status, 0);
  ASSERT_EQ(run_regrasp(base + " --seed 9 --shard 2/2 --out " + b.string()).status, 0);
  const auto s1 = (a / "study-shard-1-of-2.jsonl").string(), s2 = (b / "study-shard-2-of-2.jsonl").string();

  auto missing = run_regrasp("study merge --out " + out.string() + " " + s1);
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.err.find("shard 2/2 is missing"), std::string::npos) << missing.err;
  auto twice = run_regrasp("study merge --out " + out.string() + " " + s1 + " " + s1);
  EXPECT_EQ(twice.status, 1);
  EXPECT_NE(twice.err.find("given twice"), std::string::npos) << twice.err;
  auto foreign = run_regrasp("study merge --out " + out.string() + " " + s1 + " " + s2);
  EXPECT_EQ(foreign.status, 1);
  EXPECT_NE(foreign.err.find("different study"), std::string::npos) << foreign.err;
  // A damaged file is named with its line.
  { std::ofstream(a / "study-shard-2-of-2.jsonl") << "{not json\n"; }
  auto damaged = run_regrasp("study merge --out " + out.string() + " " + a.string());
  EXPECT_EQ(damaged.status, 1);
  EXPECT_NE(damaged.err.find("study-shard-2-of-2.jsonl line 1"), std::string::npos) << damaged.err;
  // Nothing was written by the refused merges.
  EXPECT_TRUE(std::filesystem::is_empty(out));
  for (const auto& d : {a, b, out}) std::filesystem::remove_all(d);
}

TEST(StudyCommand, BadOptionsAreUsageErrorsNamingTheOption) {
  const std::string base = "study sampling --runs 1 --grasps 4 --out /nonexistent-never";
  const std::vector<std::pair<std::string, std::string>> cases{
      {" --shard 3/2", "--shard"},          {" --shard two", "--shard"},
      {" --overlaps 0.5,1", "--overlaps"},  {" --overlaps 0.9,0.5", "--overlaps"},
      {" --radius-factors 0", "--radius-factors"}, {" --interpolations sideways", "--interpolations"},
      {" --polygons P9", "P9"},             {" --runs 0", "--runs"},
      {" --polygons \"\"", "no polygon"}};
  for (const auto& [extra, named] : cases) {
    const auto r = run_regrasp(base + extra);
    EXPECT_EQ(r.status, 2) << extra;
    EXPECT_NE(r.err.find(named), std::string::npos) << extra << ": " << r.err;
  }
  const auto kind = run_regrasp("study wander");
  EXPECT_EQ(kind.status, 2);
  EXPECT_NE(kind.err.find("unknown study"), std::string::npos);
  EXPECT_EQ(run_regrasp("study merge --out /tmp/x /nonexistent-file.jsonl").status, 2);
}

}  // namespace
}  // namespace regrasp
