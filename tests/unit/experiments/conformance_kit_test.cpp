// The conformance kit (docs/conformance.md): every generated case's expected answer re-checks in
// the independent re-checker, every category is filled, the suite repeats for a seed and reads
// back as written, and the scorecard counts hand-made disagreements exactly.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <set>
#include <sstream>

#include "recheck.hpp"
#include "regrasp/experiments/conformance_kit.hpp"
#include "regrasp/experiments/conformance_score.hpp"
#include "regrasp/model/input_error.hpp"

namespace regrasp {
namespace {

using nlohmann::json;

const std::vector<ConformanceCase>& suite() {
  static const std::vector<ConformanceCase> s = generate_conformance_suite(7, 4);
  return s;
}

bool nonconvex(const std::string& category) {
  return category == "notch_crossings" || category == "fingers_in_pockets" || category == "two_contact_grasps";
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
    EXPECT_EQ(recheck, "") << c.category << "\n" << c.query.dump() << "\n" << c.answer.dump();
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
    if (nonconvex(c.category)) {
      // Exact valid ⇒ sampled valid, sampled invalid ⇒ exact invalid (docs/model.md §8).
      if (c.answer["verdict"] == "valid") {
        EXPECT_EQ(c.sampled, "valid") << c.query.dump();
      }
      if (c.sampled == "invalid") {
        EXPECT_EQ(c.answer["verdict"], "invalid") << c.query.dump();
      }
    }
    if (c.category == "two_contact_grasps") {
      EXPECT_EQ(c.query["query"] == "grasp" ? c.query["grasp"][0] : c.query["from"][0], 0);
      if (c.query["query"] == "grasp") {
        EXPECT_EQ(c.answer["contacts"], json::array({2, 1, 1, 1}));
      }
    }
    if (c.category == "notch_crossings" && c.answer["verdict"] == "valid") {
      bool across = false;
      for (const json& part : c.answer["certificate"]["stages"]) across = across || part.value("across_notch", false);
      EXPECT_TRUE(across) << c.answer.dump();
    }
    if (c.category == "thin_obstacles" || c.category == "nonconvex_bodies") {
      EXPECT_EQ(c.query["query"], "move");
      EXPECT_EQ(c.sampled, "valid");  // the samples step over the sliver, through it or not
      EXPECT_TRUE(c.answer["verdict"] == "valid" || c.answer["witness"]["reason"] == "collision") << c.answer.dump();
    }
    if (c.category == "nonconvex_bodies") {
      EXPECT_GT(c.query["polygon"].size(), 4u);  // the L, U, star or comb, none convex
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
  // The missing case apart from the three disagreements, each labelled.
  ASSERT_EQ(s.worst.size(), 3u);
  ASSERT_EQ(s.missing.size(), 1u);
  EXPECT_EQ(s.missing[0].id, suite()[2].query["id"]);
  EXPECT_EQ(s.worst[0].id, suite()[0].query["id"]);  // the flipped verdict first
  EXPECT_EQ(json::parse(s.worst[0].line), suite()[0].query);
  EXPECT_EQ(s.worst[0].answered, flipped["verdict"]);
  EXPECT_EQ(s.worst[0].expected, suite()[0].answer["verdict"]);
  EXPECT_EQ(s.worst[0].query_kind, conformance_kind(suite()[0].query));
  EXPECT_EQ(s.worst[2].kind, "malformed");
  EXPECT_EQ(s.worst[2].answered, "");
  const std::string md = scorecard_markdown(s);
  const int n = s.total.cases;
  EXPECT_NE(
      md.find("Of " + std::to_string(n) + " cases, " + std::to_string(n - 4) + " agree with the oracle and 3 disagree"),
      std::string::npos)
      << md;
  EXPECT_NE(md.find("; 1 have no answer."), std::string::npos) << md;
  EXPECT_NE(md.find("   " + suite()[0].query.dump() + "\n"), std::string::npos);
  EXPECT_NE(md.find("1. **" + s.worst[0].kind + "** in `" + s.worst[0].category + "`"), std::string::npos) << md;
  EXPECT_NE(md.find(", expected `" + s.worst[0].expected + "`"), std::string::npos) << md;
  EXPECT_NE(md.find("1 cases have no answer"), std::string::npos) << md;
  EXPECT_NE(md.find("`" + s.missing[0].id + "`"), std::string::npos) << md;
  const json j = scorecard_json(s);
  EXPECT_EQ(j["all_agree"], false);
  EXPECT_EQ(j["total"]["missing"], 1);
  EXPECT_EQ(j["disagreements"].size(), 3u);
  EXPECT_EQ(j["missing"][0]["id"], s.missing[0].id);
  int kinds = 0;
  for (const auto& [kind, counts] : j["kinds"].items()) kinds += counts["cases"].get<int>();
  EXPECT_EQ(kinds, n);
}

// A checker that answers grasps and parallel regrasps only, scored on those: nothing missing,
// its answers to the other cases left aside; and a suite drawn as that part holds those alone.
TEST(ConformanceKit, APartOfTheSuiteIsScoredAndDrawnByKindAndCategory) {
  const ConformanceSubset part = conformance_subset("grasp,parallel", "");
  std::vector<std::string> answers;
  int held = 0;
  for (const ConformanceCase& c : suite()) {
    answers.push_back(c.answer.dump());
    held += part.holds(c);
    EXPECT_EQ(part.holds(c), c.query["query"] == "grasp" || c.query.value("method", "") == "parallel");
  }
  ASSERT_GT(held, 0);
  ASSERT_LT(held, static_cast<int>(suite().size()));
  const ConformanceScore s = score_conformance(suite(), answers, part);
  EXPECT_TRUE(s.all_agree());
  EXPECT_EQ(s.total.cases, held);
  EXPECT_EQ(s.outside_subset, static_cast<int>(suite().size()) - held);
  EXPECT_EQ(s.by_kind.count("move"), 0u);
  // The same answers against the whole suite: every case answered; only grasps, the rest missing.
  std::vector<std::string> grasps_only;
  for (const ConformanceCase& c : suite())
    if (c.query["query"] == "grasp") grasps_only.push_back(c.answer.dump());
  const ConformanceScore whole = score_conformance(suite(), grasps_only);
  EXPECT_EQ(whole.total.agreed, static_cast<int>(grasps_only.size()));
  EXPECT_EQ(whole.missing.size(), suite().size() - grasps_only.size());
  EXPECT_TRUE(whole.worst.empty());
  const ConformanceScore by_category = score_conformance(suite(), answers, conformance_subset("", "short_losses"));
  EXPECT_EQ(by_category.by_category.size(), 1u);
  EXPECT_TRUE(by_category.by_category.count("short_losses"));
  // Drawn: the manifest names the part, and it reads back as a suite.
  const std::vector<ConformanceCase> drawn = cases_of(suite(), part);
  EXPECT_EQ(static_cast<int>(drawn.size()), held);
  const ConformanceSuiteFiles files = conformance_suite_files(drawn, 7, 4, part);
  EXPECT_EQ(json::parse(files.manifest)["subset"], json::parse(R"({"kinds": ["grasp", "parallel"]})"));
  EXPECT_EQ(conformance_suite_from_files(files, "drawn").size(), drawn.size());
  EXPECT_FALSE(json::parse(conformance_suite_files(suite(), 7, 4).manifest).contains("subset"));
  // Unknown names are refused naming the known ones.
  try {
    conformance_subset("grasp,sliding", "");
    ADD_FAILURE() << "an unknown kind was taken";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "--kinds: \"sliding\" is none of grasp, parallel, sequential, move");
  }
  EXPECT_THROW(conformance_subset("", "short_losses,nowhere"), InputError);
}

// A suite tampered with line by line (issue 31's inputs): each refused naming its file, line and
// what is wrong, where a tampered answer read out of bounds and ended in an internal error.
TEST(ConformanceKit, ATamperedSuiteIsRefusedNamingTheLine) {
  const auto dir = std::filesystem::temp_directory_path() / ("regrasp_kit_tampered_" + std::to_string(::getpid()));
  write_conformance_suite(suite(), dir / "good", 7, 4);
  auto lines_of = [](const std::filesystem::path& p) {
    std::ifstream in(p);
    std::vector<std::string> out;
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
  };
  const std::vector<std::string> cases = lines_of(dir / "good" / "cases.jsonl");
  const std::vector<std::string> expected = lines_of(dir / "good" / "expected.jsonl");
  // The message of reading the suite with line 1 of `file` replaced by `line` (or the manifest gone).
  auto refusal = [&](const std::string& file, const std::function<void(json&)>& tamper) {
    const auto bad = dir / "bad";
    std::filesystem::remove_all(bad);
    std::filesystem::copy(dir / "good", bad);
    std::vector<std::string> lines = file == "cases.jsonl" ? cases : expected;
    json first = json::parse(lines[0]);
    tamper(first);
    lines[0] = first.dump();
    std::ofstream out(bad / file);
    for (const std::string& l : lines) out << l << '\n';
    out.close();
    try {
      (void)read_conformance_suite(bad);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  auto says = [](const std::string& message, const std::string& part) {
    return message.find(part) != std::string::npos;
  };
  EXPECT_TRUE(says(
      refusal("expected.jsonl", [](json& e) { e["answer"] = json::object(); }),
      "expected.jsonl: line 1: case \"" + suite()[0].query["id"].get<std::string>() + "\": the answer has no verdict"));
  EXPECT_TRUE(says(refusal("expected.jsonl", [](json& e) { e["category"] = 5; }), "\"category\" is not a string"));
  EXPECT_TRUE(
      says(refusal("expected.jsonl", [](json& e) { e["category"] = "colours"; }), "\"colours\" is not a category"));
  EXPECT_TRUE(says(refusal("expected.jsonl", [](json& e) { e["answer"]["verdict"] = "banana"; }), "has no verdict"));
  EXPECT_TRUE(says(refusal("cases.jsonl", [](json& q) { q.erase("id"); }), "the case has no string \"id\""));
  EXPECT_TRUE(says(refusal("expected.jsonl", [](json& e) { e["colour"] = 1; }), "unknown key \"colour\""));
  // The second case given the first's id (in both files): a case twice.
  {
    const auto bad = dir / "twice";
    std::filesystem::remove_all(bad);
    std::filesystem::copy(dir / "good", bad);
    std::vector<std::string> c = cases, e = expected;
    c[1] = c[0], e[1] = e[0];
    std::ofstream oc(bad / "cases.jsonl"), oe(bad / "expected.jsonl");
    for (const std::string& l : c) oc << l << '\n';
    for (const std::string& l : e) oe << l << '\n';
    oc.close(), oe.close();
    EXPECT_THROW(
        {
          try {
            (void)read_conformance_suite(bad);
          } catch (const InputError& x) {
            EXPECT_TRUE(says(x.what(), "is given twice")) << x.what();
            throw;
          }
        },
        InputError);
  }
  std::filesystem::remove(dir / "good" / "manifest.json");
  EXPECT_THROW((void)read_conformance_suite(dir / "good"), InputError);
  std::filesystem::remove_all(dir);
}

// Answers that must not score as agreed: one case answered twice (wrong, then right), a line
// with "verdict" twice, a verdict nested 200,000 deep (it overflowed the stack), an unknown id.
TEST(ConformanceKit, ConflictingAndHostileAnswersAreReportedNotScored) {
  std::vector<std::string> answers;
  for (const ConformanceCase& c : suite()) answers.push_back(c.answer.dump());
  json wrong = suite()[0].answer;
  wrong["verdict"] = wrong["verdict"] == "valid" ? "invalid" : "valid";
  answers.insert(answers.begin(), wrong.dump());  // then the right one, as before
  const std::string id1 = suite()[1].query["id"].get<std::string>();
  answers[2] = "{\"id\":\"" + id1 + "\",\"verdict\":\"invalid\",\"verdict\":\"valid\"}";
  answers.push_back("{\"id\":\"deep\",\"verdict\":" + std::string(200000, '[') + std::string(200000, ']') + "}");
  answers.push_back(json{{"id", "no-such-case"}, {"verdict", "valid"}}.dump());
  const ConformanceScore s = score_conformance(suite(), answers);
  EXPECT_FALSE(s.all_agree());
  EXPECT_EQ(s.repeated_ids, std::vector<std::string>{suite()[0].query["id"].get<std::string>()});
  EXPECT_EQ(s.malformed_lines, (std::vector<std::int64_t>{3, static_cast<std::int64_t>(answers.size() - 1)}));
  EXPECT_EQ(s.unknown_ids, std::vector<std::string>{"no-such-case"});
  EXPECT_EQ(s.total.malformed, 1);  // the case answered twice
  EXPECT_EQ(s.total.missing, 1);    // the case whose only line was refused
  EXPECT_EQ(s.total.agreed, s.total.cases - 2);
  const std::string md = scorecard_markdown(s);
  EXPECT_NE(md.find("cases answered more than once (counted malformed): " + suite()[0].query["id"].get<std::string>()),
            std::string::npos)
      << md;
  EXPECT_EQ(scorecard_json(s)["unknown_ids"], json::parse("[\"no-such-case\"]"));
}

}  // namespace
}  // namespace regrasp
