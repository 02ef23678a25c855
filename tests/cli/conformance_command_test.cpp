// End-to-end: `regrasp conformance generate` and `score` — a suite written, the program's own
// exact answers scored as agreeing, the sampled backend's false accepts counted, usage errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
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

// A partial checker's view (issue: the scorecard of a checker that answers grasps and parallel
// regrasps only): scored on its part it agrees; scored whole, the other cases are counted as
// having no answer, apart from the disagreements; nothing is written without --out; each listed
// disagreement says what was answered and expected; `explain` takes a listed line as it is, at
// the witness's instant; `generate --kinds` draws the part alone.
TEST(ConformanceCommand, ScoresAPartLabelsEachLineAndWritesOnlyWhereAsked) {
  const auto dir = test::scratch("kit_part");
  const std::string suite = (dir / "suite").string();
  ASSERT_EQ(run_regrasp("conformance generate --out " + suite + " --size 3 --seed 5").status, 0);
  std::string partial;
  {
    std::istringstream cases(test::read_text(dir / "suite" / "cases.jsonl"));
    for (std::string line; std::getline(cases, line);) {
      const json q = json::parse(line);
      if (q["query"] == "grasp" || q.value("method", "") == "parallel") partial += line + "\n";
    }
  }
  const auto answered = run_regrasp("check --backend sampled", partial);
  ASSERT_EQ(answered.status, 0) << answered.err;
  std::ofstream(dir / "partial.jsonl") << answered.out;
  const std::string answers = (dir / "partial.jsonl").string();
  const auto whole = run_regrasp("conformance score " + suite + " " + answers);
  EXPECT_EQ(whole.status, 1);
  EXPECT_NE(whole.out.find(" cases have no answer (sequential: "), std::string::npos) << whole.out;
  EXPECT_NE(whole.out.find("| move | "), std::string::npos) << whole.out;
  const auto part = run_regrasp("conformance score " + suite + " " + answers + " --kinds grasp,parallel --out " +
                                (dir / "card").string());
  EXPECT_EQ(part.status, 1);  // the sampled backend's false accepts among them
  EXPECT_EQ(part.out.find("have no answer"), std::string::npos) << part.out;
  EXPECT_EQ(part.out.find("| move | "), std::string::npos) << part.out;
  EXPECT_NE(part.out.find("1. **false accept** in `short_losses` (parallel): answered `valid`, expected `invalid`"),
            std::string::npos)
      << part.out;
  // Nothing beside the suite; the scorecard where --out says.
  EXPECT_FALSE(std::filesystem::exists(dir / "suite" / "scorecard.md"));
  EXPECT_TRUE(std::filesystem::exists(dir / "card" / "scorecard.json"));
  const json card = json::parse(test::read_text(dir / "card" / "scorecard.json"));
  EXPECT_EQ(card["total"]["missing"], 0);
  EXPECT_EQ(card["disagreements"][0]["query_kind"], "parallel");
  // The listed line, as it is, explained at the witness's instant.
  const json listed = card["disagreements"][0]["query"];
  const auto explained = run_regrasp("explain", listed.dump() + "\n");
  ASSERT_EQ(explained.status, 0) << explained.out << explained.err;
  const json e = json::parse(explained.out);
  EXPECT_EQ(e["answer"]["verdict"], "invalid");
  EXPECT_EQ(e["t"], e["answer"]["witness"]["t_exact"]);
  EXPECT_EQ(e["stage"], e["answer"]["witness"]["stage"]);
  // A valid regrasp has no witness: without "t" it is refused, saying why.
  json valid = listed;
  valid["to"] = valid["from"];
  const auto refused = run_regrasp("explain", valid.dump() + "\n");
  EXPECT_EQ(refused.status, 1);
  EXPECT_NE(refused.out.find("the regrasp is valid, so there is no witness's instant to take"), std::string::npos)
      << refused.out;
  // The part drawn alone.
  ASSERT_EQ(run_regrasp("conformance generate --out " + (dir / "grasps").string() + " --size 3 --seed 5 --kinds grasp")
                .status,
            0);
  const json manifest = json::parse(test::read_text(dir / "grasps" / "manifest.json"));
  EXPECT_EQ(manifest["subset"]["kinds"], json::array({"grasp"}));
  std::istringstream drawn(test::read_text(dir / "grasps" / "cases.jsonl"));
  int grasps = 0;
  for (std::string line; std::getline(drawn, line); ++grasps) EXPECT_EQ(json::parse(line)["query"], "grasp");
  EXPECT_EQ(manifest["cases"], grasps);
  EXPECT_EQ(card["kinds"]["grasp"]["cases"], grasps);
  const auto bad = run_regrasp("conformance score " + suite + " " + answers + " --kinds grasp,slide");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--kinds: \"slide\" is none of grasp, parallel, sequential, move"), std::string::npos)
      << bad.err;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace regrasp
