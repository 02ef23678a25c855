// The conformance kit (docs/conformance.md): every generated case's expected answer re-checks in
// the independent re-checker, every category is filled, the suite repeats for a seed and reads
// back as written, and the scorecard counts hand-made disagreements exactly.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "recheck.hpp"
#include "regrasp/experiments/conformance_kit.hpp"

namespace regrasp {
namespace {

using nlohmann::json;

const std::vector<ConformanceCase>& suite() {
  static const std::vector<ConformanceCase> s = generate_conformance_suite(7, 4);
  return s;
}

TEST(ConformanceKit, EveryCategoryIsFilledAndEveryExpectedAnswerRechecks) {
  std::map<std::string, int> count;
  std::set<std::string> ids;
  for (const ConformanceCase& c : suite()) {
    ++count[c.category];
    EXPECT_TRUE(ids.insert(c.query["id"].get<std::string>()).second) << c.query["id"];
    EXPECT_NE(c.answer["verdict"], "degenerate") << c.query.dump();
    EXPECT_EQ(c.answer["backend"], "exact");
    const std::string recheck = c.query["query"] == "move"
                                    ? recheck::check_move_answer(c.query, c.answer)
                                    : recheck::check_answer(recheck::read_query(c.query), c.answer);
    EXPECT_EQ(recheck, "") << c.query.dump() << "\n" << c.answer.dump();
  }
  for (const auto& [name, what] : conformance_categories()) EXPECT_EQ(count[name], 4) << name;
  // What each category promises of its cases.
  for (const ConformanceCase& c : suite()) {
    if (c.category == "short_losses") {
      EXPECT_EQ(c.answer["verdict"], "invalid");
      EXPECT_EQ(c.sampled, "valid");
    }
    if (c.category == "clear_grasps" || c.category == "clear_regrasps") {
      EXPECT_EQ(c.answer["verdict"], c.sampled);
    }
    if (c.category == "sequential_order_sets") {
      const std::size_t n = c.answer["valid_orders"].size();
      EXPECT_TRUE(n > 0 && n < 24) << n;
    }
    if (c.category == "touching" || c.category == "parallel_edges") {
      EXPECT_EQ(c.answer["verdict"], "invalid");
    }
    if (c.category == "thin_obstacles") {
      EXPECT_EQ(c.query["query"], "move");
      EXPECT_EQ(c.sampled, "valid");  // the samples step over the sliver, through it or not
      EXPECT_TRUE(c.answer["verdict"] == "valid" || c.answer["witness"]["reason"] == "collision") << c.answer.dump();
    }
    if (c.category == "mapping_ties") {
      EXPECT_EQ(c.answer["mapping"], json::parse("[0,1,2,3]"));  // the tie's rule
    }
  }
}

TEST(ConformanceKit, TheSuiteRepeatsForASeedAndReadsBackAsWritten) {
  const auto dir = std::filesystem::temp_directory_path() / ("regrasp_kit_" + std::to_string(::getpid()));
  write_conformance_suite(suite(), dir / "a", 7, 4);
  write_conformance_suite(generate_conformance_suite(7, 4), dir / "b", 7, 4);
  auto text = [](const std::filesystem::path& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  };
  for (const char* f : {"cases.jsonl", "expected.jsonl", "manifest.json"})
    EXPECT_EQ(text(dir / "a" / f), text(dir / "b" / f)) << f;
  const auto back = read_conformance_suite(dir / "a");
  ASSERT_EQ(back.size(), suite().size());
  for (std::size_t k = 0; k < back.size(); ++k) {
    EXPECT_EQ(back[k].query, suite()[k].query);
    EXPECT_EQ(back[k].answer, suite()[k].answer);
  }
  EXPECT_NE(generate_conformance_suite(8, 4)[0].query, suite()[0].query);
  std::filesystem::remove_all(dir);
}

TEST(ConformanceKit, TheScorecardCountsEachKindOfDisagreement) {
  // The oracle's own answers agree; then a broken program: the first case's verdict flipped, the
  // second answered "degenerate", the third missing, the fourth malformed.
  std::vector<std::string> answers;
  for (const ConformanceCase& c : suite()) answers.push_back(c.answer.dump());
  EXPECT_TRUE(score_conformance(suite(), answers).all_agree());
  std::vector<std::string> broken = answers;
  json flipped = suite()[0].answer;
  flipped["verdict"] = flipped["verdict"] == "valid" ? "invalid" : "valid";
  broken[0] = flipped.dump();
  broken[1] = json{{"id", suite()[1].query["id"]}, {"verdict", "degenerate"}}.dump();
  broken[2] = "";
  broken[3] = json{{"id", suite()[3].query["id"]}, {"verdict", "maybe"}}.dump();
  broken.push_back("not json");
  const ConformanceScore s = score_conformance(suite(), broken);
  EXPECT_FALSE(s.all_agree());
  EXPECT_EQ(s.total.cases, static_cast<int>(suite().size()));
  EXPECT_EQ(s.total.agreed, s.total.cases - 4);
  EXPECT_EQ(s.total.false_accepts + s.total.false_rejects, 1);
  EXPECT_EQ(s.total.undecided, 1);
  EXPECT_EQ(s.total.missing, 1);
  EXPECT_EQ(s.total.malformed, 1);
  ASSERT_EQ(s.worst.size(), 4u);
  EXPECT_EQ(s.worst[0].id, suite()[0].query["id"]);  // the flipped verdict first
  EXPECT_EQ(json::parse(s.worst[0].line), suite()[0].query);
  const std::string md = scorecard_markdown(s);
  EXPECT_NE(md.find("4 of " + std::to_string(s.total.cases) + " verdicts disagree"), std::string::npos);
  EXPECT_NE(md.find(suite()[0].query.dump()), std::string::npos);
  const json j = scorecard_json(s);
  EXPECT_EQ(j["all_agree"], false);
  EXPECT_EQ(j["total"]["missing"], 1);
  EXPECT_EQ(j["disagreements"].size(), 4u);
}

}  // namespace
}  // namespace regrasp
