// End-to-end: `regrasp conformance generate` and `score` — a suite written, the program's own
// exact answers scored as agreeing, the sampled backend's false accepts counted, usage errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_program.hpp"

namespace regrasp {
namespace {

using nlohmann::json;
using test::run_regrasp;

TEST(ConformanceCommand, GeneratesASuiteAndScoresBothBackendsAnswers) {
  const auto dir = test::scratch("kit");
  const std::string suite = (dir / "suite").string();
  const auto gen = run_regrasp("conformance generate --out " + suite + " --size 3 --seed 5");
  ASSERT_EQ(gen.status, 0) << gen.err;
  const json manifest = json::parse(test::read_text(dir / "suite" / "manifest.json"));
  EXPECT_EQ(manifest["seed"], 5);
  EXPECT_EQ(manifest["cases"], 48);  // 16 categories of 3
  EXPECT_EQ(manifest["suite"], "regrasp conformance suite");
  EXPECT_EQ(manifest["categories"]["short_losses"]["cases"], 3);
  for (const char* backend : {"exact", "sampled"}) {
    const auto answers = run_regrasp(std::string("check --backend ") + backend + " " + suite + "/cases.jsonl");
    ASSERT_EQ(answers.status, 0) << answers.err;
    const std::string file = (dir / (std::string(backend) + ".jsonl")).string();
    std::ofstream(file) << answers.out;
    const auto score = run_regrasp("conformance score " + suite + " " + file + " --out " + (dir / backend).string());
    const json card = json::parse(test::read_text(dir / backend / "scorecard.json"));
    EXPECT_EQ(test::read_text(dir / backend / "scorecard.md"), score.out);
    if (std::string(backend) == "exact") {
      EXPECT_EQ(score.status, 0) << score.out;
      EXPECT_EQ(card["all_agree"], true);
      EXPECT_EQ(card["total"]["agreed"], 48);
    } else {
      // The short losses are exactly what sampling at o = 0.95 accepts wrongly.
      EXPECT_EQ(score.status, 1) << score.out;
      EXPECT_EQ(card["categories"]["short_losses"]["false_accepts"], 3);
      EXPECT_EQ(card["disagreements"][0]["kind"], "false accept");
      EXPECT_NE(score.out.find("| short_losses | 3 | 0 | 3 |"), std::string::npos) << score.out;
      // And the moves through a sliver between its sd = 0.1 samples (two of the three; one clear).
      EXPECT_EQ(card["categories"]["thin_obstacles"]["false_accepts"], 2);
      EXPECT_EQ(card["categories"]["thin_obstacles"]["agreed"], 1);
      // The same with the non-convex bodies.
      EXPECT_EQ(card["categories"]["nonconvex_bodies"]["false_accepts"], 2);
      EXPECT_EQ(card["categories"]["nonconvex_bodies"]["agreed"], 1);
    }
  }
  // Unreadable inputs are usage errors.
  EXPECT_EQ(run_regrasp("conformance score " + (dir / "nowhere").string() + " " + suite + "/cases.jsonl").status, 2);
  const auto into_dir = run_regrasp("conformance score " + suite + " " + dir.string());
  EXPECT_EQ(into_dir.status, 2);  // the answers' path is a directory: not "every case missing"
  EXPECT_NE(into_dir.err.find("is a directory"), std::string::npos) << into_dir.err;
  // Answers given twice, the first wrong: not agreed; exit 1 with the case listed.
  {
    std::string twice = test::read_text(dir / "exact.jsonl");
    json first = json::parse(twice.substr(0, twice.find('\n')));
    first["verdict"] = first["verdict"] == "valid" ? "invalid" : "valid";
    std::ofstream(dir / "twice.jsonl") << first.dump() << '\n' << twice;
    const auto again = run_regrasp("conformance score " + suite + " " + (dir / "twice.jsonl").string() + " --out " +
                                   (dir / "t").string());
    EXPECT_EQ(again.status, 1);
    EXPECT_NE(again.out.find("answered more than once (counted malformed): " + first["id"].get<std::string>()),
              std::string::npos)
        << again.out;
  }
  EXPECT_EQ(run_regrasp("conformance generate").status, 2);
  EXPECT_EQ(run_regrasp("conformance judge").status, 2);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace regrasp
