// End-to-end tests of `regrasp study sampling` and `regrasp study merge`.
#include <gtest/gtest.h>

#include <cmath>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <functional>
#include <set>
#include <sstream>
#include <tuple>

#include <nlohmann/json.hpp>

#include "run_program.hpp"

namespace regrasp {
namespace {

using test::run_regrasp;

// A small study: two built-in polygons and a random one, one radius, three runs of eight grasps.
const std::string kStudy = "study sampling --polygons P1,P3 --random 1 --radius-factors 25 --runs 3 --grasps 8";
const std::string kSmall = kStudy + " --overlaps 0.5,0.9,0.99";

std::map<std::string, std::string> files_in(const std::filesystem::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    out[e.path().filename().string()] = test::read_text(e.path());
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
    // getline drops a last empty cell ("…,0,"): the columns past the cells are empty.
    for (std::size_t k = 0; k < header.size(); ++k) row[header[k]] = k < cells.size() ? cells[k] : "";
    rows.push_back(row);
  }
  return rows;
}

TEST(StudyCommand, TwoShardsMergedEqualOneRunByteForByte) {
  const auto one = test::scratch("study_one"), shards = test::scratch("study_shards"),
             merged = test::scratch("study_merged");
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
    ASSERT_EQ(run_regrasp(kSmall + " --no-timing --shard " + std::to_string(k) + "/3 --out " + three.string()).status,
              0);
  const auto m3 =
      run_regrasp("study merge --out " + merged3.string() + " " + (three / "study-shard-3-of-3.jsonl").string() + " " +
                  (three / "study-shard-1-of-3.jsonl").string() + " " + (three / "study-shard-2-of-3.jsonl").string());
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
      // The samples around a missed interval were accepted, so their ε is a grasp's: in [0, √2].
      EXPECT_LE(std::stod(r.at("missed_epsilon_mean")), std::stod(r.at("missed_epsilon_max")));
      EXPECT_LE(std::stod(r.at("missed_epsilon_max")), std::sqrt(2.0));
    } else {
      EXPECT_EQ(r.at("missed_epsilon_mean"), "");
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
  EXPECT_NE(report.find("**Grasp quality where sampling misses.**"), std::string::npos);
  EXPECT_NE(test::read_text(dir / "false_accepts.svg").find("<svg"), std::string::npos);
  std::filesystem::remove_all(dir);
}

// Simple polygons are studied as convex ones are: a built-in L and two random simple polygons
// (S1, S2: star-shaped, with a reflex vertex), both radii. Nothing the exact backend accepts is
// rejected by sampling, and the exact backend leaves nothing undecided here.
TEST(StudyCommand, SimplePolygonsAreStudiedByBothBackends) {
  const auto dir = test::scratch("study_simple");
  const auto run = run_regrasp(
      "study sampling --polygons L --random 2 --random-shape simple --runs 2 --grasps 8 --no-timing --overlaps "
      "0.5,0.95 --out " +
      dir.string());
  ASSERT_EQ(run.status, 0) << run.err;
  const auto rows = csv_rows(test::read_text(dir / "sampling.csv"));
  // 3 polygons × 2 radii × 2 methods × 2 interpolations × 2 overlaps.
  ASSERT_EQ(rows.size(), 48u);
  std::set<std::string> names;
  for (const auto& r : rows) {
    names.insert(r.at("polygon"));
    EXPECT_EQ(r.at("false_rejects"), "0") << r.at("polygon");
    EXPECT_EQ(r.at("degenerate"), "0") << r.at("polygon");
    EXPECT_EQ(r.at("pairs"), std::to_string(2 * 28));
  }
  EXPECT_EQ(names, (std::set<std::string>{"L", "S1", "S2"}));
  // Each polygon in the raw file's header has a right turn (a reflex vertex).
  const std::string raw = test::read_text(dir / "study.jsonl");
  const nlohmann::json header = nlohmann::json::parse(raw.substr(0, raw.find('\n')));
  auto value = [](const nlohmann::json& text) {
    const std::string t = text.get<std::string>();
    const std::size_t slash = t.find('/');
    return slash == std::string::npos ? std::stod(t) : std::stod(t.substr(0, slash)) / std::stod(t.substr(slash + 1));
  };
  for (const auto& p : header.at("polygons")) {
    const auto& v = p.at("vertices");
    bool reflex = false;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const auto &a = v[i], &b = v[(i + 1) % v.size()], &c = v[(i + 2) % v.size()];
      const double turn = (value(b[0]) - value(a[0])) * (value(c[1]) - value(b[1])) -
                          (value(b[1]) - value(a[1])) * (value(c[0]) - value(b[0]));
      reflex = reflex || turn < 0;
    }
    EXPECT_TRUE(reflex) << p.at("name");
  }
  std::filesystem::remove_all(dir);
}

TEST(StudyCommand, MergeRefusesMissingRepeatedAndForeignShards) {
  const auto a = test::scratch("study_a"), b = test::scratch("study_b"), out = test::scratch("study_out");
  const std::string base =
      "study sampling --polygons P1 --radius-factors 25 --runs 2 --grasps 5 --overlaps 0.9 --no-timing";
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
      {" --shard 3/2", "--shard"},
      {" --shard two", "--shard"},
      {" --overlaps 0.5,1", "--overlaps"},
      {" --overlaps 0.9,0.5", "--overlaps"},
      {" --radius-factors 0", "--radius-factors"},
      {" --interpolations sideways", "--interpolations"},
      {" --polygons P9", "P9"},
      {" --runs 0", "--runs"},
      {" --polygons \"\"", "no polygon"},
      {" --radius-factors 25,25", "--radius-factors: the value at 2 repeats"},
      {" --interpolations shortest,shortest", "--interpolations: the value at 2 repeats"},
      {" --polygons P1,P1", "--polygons (names): the value at 2 repeats"},
      {" --threads 5000", "--threads"},
      {" --random 1 --random-shape oval", "--random-shape"}};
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

// One shard file's lines as JSON, to damage one field at a time.
std::vector<nlohmann::json> shard_lines(const std::filesystem::path& file) {
  std::vector<nlohmann::json> out;
  std::istringstream in(test::read_text(file));
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) out.push_back(nlohmann::json::parse(l));
  return out;
}

TEST(StudyCommand, MergeRefusesEveryDamagedFieldNamingFileLineAndField) {
  const auto dir = test::scratch("study_damage"), out = dir / "merged";
  ASSERT_EQ(run_regrasp("study sampling --polygons P1 --radius-factors 25 --runs 1 --grasps 5 --overlaps 0.5,0.9 "
                        "--interpolations shortest --no-timing --out " +
                        dir.string())
                .status,
            0);
  const auto good = shard_lines(dir / "study.jsonl");
  ASSERT_EQ(good.size(), 2u);
  using Edit = std::function<void(std::vector<nlohmann::json>&)>;
  // The parallel method's first tally.
  const auto t = [](std::vector<nlohmann::json>& l) -> nlohmann::json& { return l[1]["tallies"][0][0][0]; };
  const std::vector<std::tuple<std::string, Edit, std::string>> cases{
      {"empty tallies", [](auto& l) { l[1]["tallies"] = nlohmann::json::array(); },
       "line 2: tallies: expected 1 entries"},
      {"empty overlaps", [](auto& l) { l[0]["overlaps"] = nlohmann::json::array(); },
       "line 1: overlaps: give at least one"},
      {"a unit with fewer overlaps", [](auto& l) { l[1]["tallies"][0][1].erase(1); },
       "line 2: tallies[0][1]: expected 2 entries"},
      {"two billion runs", [](auto& l) { l[0]["runs"] = 2000000000; }, "line 1: runs: must be between 1 and 100000"},
      {"a negative count", [&](auto& l) { t(l)[1] = -3; }, "line 2: tallies[0][0][0] sampled_valid: -3 is negative"},
      {"false accepts above the invalid pairs", [&](auto& l) { t(l)[3] = 11; },
       "tallies[0][0][0] false_accepts: 11 is more than"},
      {"an overlap outside [0, 1)", [](auto& l) { l[0]["overlaps"][1] = 1.5; },
       "line 1: overlaps: 1.5 is not an overlap in [0, 1)"},
      {"radius factor 0", [](auto& l) { l[0]["radius_factors"][0] = 0; },
       "line 1: radius_factors: 0 is not a whole number in [2, 100000]"},
      {"negative grasps", [](auto& l) { l[0]["grasps"] = -5; }, "line 1: grasps: -5 is negative"},
      {"a fractional unit", [](auto& l) { l[1]["unit"] = 0.5; }, "line 2: unit: expected a whole number, got 0.5"},
      {"an unknown field", [](auto& l) { l[1]["colour"] = "red"; }, "line 2: unit line: unknown key \"colour\""},
      {"a units count the spec does not make", [](auto& l) { l[0]["units"] = 7; },
       "line 1: units: 7, but the spec makes 1"},
      {"more measured grasp qualities than missed intervals", [&](auto& l) { t(l)[22] = 99; },
       "tallies[0][0][0] missed_epsilon_count: 99 is more than the missed intervals"},
      {"more grasps measured than drawn", [](auto& l) { l[1]["grasp_epsilon"][0] = 6; },
       "line 2: grasp_epsilon[0]: 6 is more than the grasps"},
      {"a tally of 23 fields",
       [&](auto& l) {
         t(l).erase(24);
         t(l).erase(23);
       },
       "tallies[0][0][0]: expected 25 entries"}};
  for (const auto& [name, edit, expected] : cases) {
    auto lines = good;
    edit(lines);
    const auto file = dir / "damaged.jsonl";
    {
      std::ofstream f(file);
      for (const auto& l : lines) f << l.dump() << '\n';
    }
    const auto r = run_regrasp("study merge --out " + out.string() + " " + file.string());
    EXPECT_EQ(r.status, 1) << name << ": " << r.err;
    EXPECT_NE(r.err.find(file.string() + " "), std::string::npos) << name << ": " << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << name << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << name;
  }
  std::filesystem::remove_all(dir);
}

// A study file from before the grasp quality (tallies of 22 fields, no "grasp_epsilon") still
// merges: its counts are the same, the quality columns empty.
TEST(StudyCommand, AFileFromBeforeTheGraspQualityStillMerges) {
  const auto dir = test::scratch("study_before_quality");
  ASSERT_EQ(run_regrasp("study sampling --polygons P1 --radius-factors 25 --runs 1 --grasps 6 --overlaps 0,0.9 "
                        "--interpolations shortest --no-timing --out " +
                        (dir / "now").string())
                .status,
            0);
  auto lines = shard_lines(dir / "now" / "study.jsonl");
  for (std::size_t k = 1; k < lines.size(); ++k) {
    lines[k].erase("grasp_epsilon");
    for (auto& by_method : lines[k]["tallies"])
      for (auto& by_overlap : by_method)
        for (auto& tally : by_overlap) tally.erase(tally.begin() + 22, tally.end());
  }
  {
    std::ofstream f(dir / "before.jsonl");
    for (const auto& l : lines) f << l.dump() << '\n';
  }
  const auto merged =
      run_regrasp("study merge --out " + (dir / "merged").string() + " " + (dir / "before.jsonl").string());
  ASSERT_EQ(merged.status, 0) << merged.err;
  const auto now = csv_rows(test::read_text(dir / "now" / "sampling.csv"));
  const auto before = csv_rows(test::read_text(dir / "merged" / "sampling.csv"));
  ASSERT_EQ(now.size(), before.size());
  bool measured = false;
  for (std::size_t k = 0; k < now.size(); ++k) {
    EXPECT_EQ(before[k].at("false_accepts"), now[k].at("false_accepts"));
    EXPECT_EQ(before[k].at("missed_max_steps"), now[k].at("missed_max_steps"));
    EXPECT_EQ(before[k].at("missed_epsilon_max"), "");
    measured = measured || !now[k].at("missed_epsilon_max").empty();
  }
  EXPECT_TRUE(measured);  // at o = 0 something is missed, and its samples' ε measured
  EXPECT_EQ(test::read_text(dir / "merged" / "report.md").find("Grasp quality where sampling misses"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(StudyCommand, TwoPolygonFilesWithOneStemGetDistinctLabels) {
  const auto dir = test::scratch("study_stems");
  for (const char* sub : {"a", "b"}) {
    std::filesystem::create_directories(dir / sub);
    std::ofstream(dir / sub / "p.json") << (sub[0] == 'a' ? "[[0,0],[4,0],[4,2],[0,2]]" : "[[0,0],[3,0],[0,3]]");
  }
  const auto a = (dir / "a" / "p.json").string(), b = (dir / "b" / "p.json").string();
  const auto r = run_regrasp(
      "study sampling --polygons " + a + "," + b +
      " --radius-factors 25 --runs 1 --grasps 4 --overlaps 0.9 --interpolations shortest --no-timing --out " +
      (dir / "s").string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::set<std::string> labels;
  for (const auto& row : csv_rows(test::read_text(dir / "s" / "sampling.csv"))) labels.insert(row.at("polygon"));
  EXPECT_EQ(labels, (std::set<std::string>{a, b}));
  std::filesystem::remove_all(dir);
}

// ---- study collision ----

// A small collision study: P1 at d/25 in the cluttered workspace, two runs of 8 nodes, three sds,
// two methods.
const std::string kCollision =
    "study collision --polygons P1 --radius-factors 25 --runs 2 --nodes 8 --grasps 8 --sds 0.9,0.5,0.1 --methods Sp,Ms";

TEST(CollisionStudy, TwoShardsMergedEqualOneRunByteForByte) {
  const auto one = test::scratch("coll_one"), shards = test::scratch("coll_shards"),
             merged = test::scratch("coll_merged");
  const auto r = run_regrasp(kCollision + " --threads 2 --out " + one.string());
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(run_regrasp(kCollision + " --threads 1 --shard 1/2 --out " + shards.string()).status, 0);
  ASSERT_EQ(run_regrasp(kCollision + " --threads 2 --shard 2/2 --out " + shards.string()).status, 0);
  const auto m = run_regrasp("study merge --out " + merged.string() + " " + shards.string());
  ASSERT_EQ(m.status, 0) << m.err;
  const auto expected = files_in(one), got = files_in(merged);
  for (const char* f : {"collision.jsonl", "collision.csv", "collision_by_motion.csv", "collision_edges.csv",
                        "report.md", "false_free.svg"})
    EXPECT_TRUE(expected.count(f)) << f;
  EXPECT_EQ(got, expected);
  // The counts' invariants, and the columns the study promises.
  const auto rows = csv_rows(expected.at("collision.csv"));
  ASSERT_EQ(rows.size(), 2u * 3u);  // two methods × three sds
  for (const auto& row : rows) {
    for (const char* c : {"polygon", "radius_factor", "environment", "connection", "method", "sd", "motions",
                          "false_free", "false_collision", "degenerate"})
      EXPECT_TRUE(row.count(c)) << c;
    const long motions = std::stol(row.at("motions")), ff = std::stol(row.at("false_free")),
               colliding = std::stol(row.at("colliding"));
    EXPECT_GT(motions, 0);
    EXPECT_LE(ff, colliding);
    EXPECT_LE(colliding, motions);
    EXPECT_EQ(row.at("degenerate"), "0");
  }
  // The false free motions at the finest sd no more than at the coarsest (the samples at 0.1 are
  // not a superset of those at 0.9, so the totals are compared).
  long coarse = 0, fine = 0;
  for (const auto& row : rows) {
    if (row.at("sd") == "0.9") coarse += std::stol(row.at("false_free"));
    if (row.at("sd") == "0.1") fine += std::stol(row.at("false_free"));
  }
  EXPECT_LE(fine, coarse);
  for (const auto& d : {one, shards, merged}) std::filesystem::remove_all(d);
}

// A body that is not convex (the L20, P1's size) in the study: every motion decided (none
// degenerate), never a false collision, false free at most the colliding motions.
TEST(CollisionStudy, TakesABodyThatIsNotConvex) {
  const auto out = test::scratch("coll_l20");
  const auto r = run_regrasp(
      "study collision --polygons L20 --radius-factors 25 --runs 1 --nodes 8 --grasps 8 --sds 0.9,0.1 --methods Sp,Cs "
      "--out " +
      out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = csv_rows(files_in(out).at("collision.csv"));
  ASSERT_EQ(rows.size(), 2u * 2u);
  long motions = 0;
  for (const auto& row : rows) {
    EXPECT_EQ(row.at("polygon"), "L20");
    EXPECT_EQ(row.at("degenerate"), "0");
    EXPECT_EQ(row.at("false_collision"), "0");
    EXPECT_LE(std::stol(row.at("false_free")), std::stol(row.at("colliding")));
    motions += std::stol(row.at("motions"));
  }
  EXPECT_GT(motions, 0);
  std::filesystem::remove_all(out);
}

TEST(CollisionStudy, BadOptionsAndDamagedShardsAreRefused) {
  const auto out = test::scratch("coll_bad");
  const std::vector<std::pair<std::string, std::string>> bad{{"--sds 0.1,0", "--sds"},
                                                             {"--sds 0.1,0.1", "--sds"},
                                                             {"--methods Sp,Xq", "--methods"},
                                                             {"--runs 0", "--runs"},
                                                             {"--environments nowhere", "nowhere"},
                                                             {"--nodes 1", "--nodes"}};
  for (const auto& [args, named] : bad) {
    const auto r = run_regrasp("study collision --polygons P1 --radius-factors 25 " + args + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    EXPECT_NE(r.err.find(named), std::string::npos) << args << ": " << r.err;
  }
  const auto shards = test::scratch("coll_bad_shards"), merged = test::scratch("coll_bad_merged");
  ASSERT_EQ(run_regrasp(kCollision + " --shard 1/2 --out " + shards.string()).status, 0);
  const std::filesystem::path file = shards / "collision-shard-1-of-2.jsonl";
  const std::string good = test::read_text(file);
  // A missing shard; then a count made inconsistent (false free above the colliding motions).
  auto m = run_regrasp("study merge --out " + merged.string() + " " + file.string());
  EXPECT_EQ(m.status, 1) << m.err;
  EXPECT_NE(m.err.find("shard 2/2 is missing"), std::string::npos) << m.err;
  std::string damaged = good;
  const std::size_t at = damaged.find("\"motions\":[[[[");
  ASSERT_NE(at, std::string::npos);
  damaged.replace(at, 14, "\"motions\":[[[[9,9,");
  {
    std::ofstream f(file);
    f << damaged;
  }
  m = run_regrasp("study merge --out " + merged.string() + " " + file.string());
  EXPECT_EQ(m.status, 1) << m.err;
  EXPECT_NE(m.err.find("line 2"), std::string::npos) << m.err;
  EXPECT_NE(m.err.find("motions[0][0][0]"), std::string::npos) << m.err;
  for (const auto& d : {out, shards, merged}) std::filesystem::remove_all(d);
}

}  // namespace
}  // namespace regrasp
