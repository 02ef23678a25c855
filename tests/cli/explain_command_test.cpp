// End-to-end: `regrasp explain` — one state's quantities, in double and certified, checked
// against hand-computed values, the state's own `check` answer and each other.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "run_program.hpp"

namespace regrasp {
namespace {

using nlohmann::json;
using test::run_regrasp;

// Whether an Arb enclosure "[m +/- r]" ("[+/- r]" about 0, or an exact "m") holds the double v.
bool holds(const json& enclosure, double v) {
  const std::string e = enclosure.get<std::string>();
  if (e.front() != '[') return std::stod(e) == v;
  const std::size_t pm = e.find("+/-");
  const double mid = pm == 1 ? 0.0 : std::stod(e.substr(1, pm - 1)), rad = std::stod(e.substr(pm + 3));
  return std::fabs(v - mid) <= rad + 4e-16 * std::max(1.0, std::fabs(v));
}

json explain_one(const std::string& backend, const std::string& query) {
  const auto run = run_regrasp("explain --backend " + backend, query + "\n");
  EXPECT_EQ(run.status, 0) << run.out << run.err;
  return json::parse(run.lines().at(0));
}

// The rectangle [0,4] × [0,2], r = 1/10, fingers at (199/50, 0), (4, 3/50), (1, 2), (0, 1): the
// first two centres are (3.98, −0.1) and (4.1, 0.06), (0.12, 0.16) apart, exactly 2r.
const char* kTouching =
    R"({"id":"F2","query":"grasp","polygon":[[0,0],[4,0],[4,2],[0,2]],"radius":"1/10","grasp":[{"edge":0,"lambda":"199/200"},{"edge":1,"lambda":"3/100"},{"edge":2,"lambda":"3/4"},{"edge":3,"lambda":"1/2"}]})";

TEST(ExplainCommand, AGraspsQuantitiesAreTheHandComputedOnesAndHoldTheirDoubles) {
  const json e = explain_one("exact", kTouching);
  EXPECT_EQ(e["id"], "F2");
  EXPECT_EQ(e["answer"]["verdict"], "invalid");
  EXPECT_EQ(e["answer"]["overlapping_fingers"], json::parse("[0,1]"));
  EXPECT_DOUBLE_EQ(e["radius"]["value"].get<double>(), 0.1);
  EXPECT_NEAR(e["L"]["value"].get<double>(), 12 + std::acos(-1.0) / 5, 1e-12);  // 12 + 2πr
  const json& f = e["fingers"];
  ASSERT_EQ(f.size(), 4u);
  const double centres[4][2] = {{3.98, -0.1}, {4.1, 0.06}, {1, 2.1}, {-0.1, 1}};
  const double normals[4][2] = {{0, 1}, {-1, 0}, {0, -1}, {1, 0}};
  const char* features[4] = {"edge 0", "edge 1", "edge 2", "edge 3"};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(f[i]["feature"], features[i]);
    EXPECT_FALSE(f[i].contains("parameter"));
    for (int k = 0; k < 2; ++k) {
      EXPECT_NEAR(f[i]["centre"]["value"][k].get<double>(), centres[i][k], 1e-15) << i;
      EXPECT_NEAR(f[i]["normal"]["value"][k].get<double>(), normals[i][k], 1e-15) << i;
      for (const char* q : {"contact", "normal", "centre"})
        EXPECT_TRUE(holds(f[i][q]["enclosure"][k], f[i][q]["value"][k].get<double>())) << i << q << k;
    }
    // w = (n, c × n).
    const json& c = f[i]["contact"]["value"];
    const json& n = f[i]["normal"]["value"];
    EXPECT_NEAR(f[i]["wrench"][2].get<double>(),
                c[0].get<double>() * n[1].get<double>() - c[1].get<double>() * n[0].get<double>(), 1e-14);
  }
  // The pair (0, 1) is exactly 2r apart: its margin is 0, enclosed about 0 however fine; the
  // others are apart, e.g. fingers 1 and 3 by |(4.2, −0.94)| − 0.2.
  const json& m = e["margins"];
  EXPECT_EQ(m[0]["fingers"], json::parse("[0,1]"));
  EXPECT_NEAR(m[0]["value"].get<double>(), 0, 1e-15);
  EXPECT_TRUE(holds(m[0]["enclosure"], 0.0));
  EXPECT_EQ(m[4]["fingers"], json::parse("[1,3]"));
  EXPECT_NEAR(m[4]["value"].get<double>(), std::hypot(4.2, -0.94) - 0.2, 1e-14);
  for (int p = 0; p < 6; ++p) EXPECT_TRUE(holds(m[p]["enclosure"], m[p]["value"].get<double>())) << p;
  // In form closure: the four cofactors share a sign, certainly.
  for (int k = 0; k < 4; ++k) {
    EXPECT_LT(e["cofactors"][k]["value"].get<double>(), 0) << k;
    EXPECT_TRUE(holds(e["cofactors"][k]["enclosure"], e["cofactors"][k]["value"].get<double>())) << k;
  }
  EXPECT_EQ(e["answer"]["form_closure"], true);
  // The sampled backend: the same doubles, no enclosures.
  const json s = explain_one("sampled", kTouching);
  EXPECT_EQ(s["backend"], "sampled");
  EXPECT_FALSE(s["fingers"][0]["centre"].contains("enclosure"));
  EXPECT_EQ(s["fingers"][0]["centre"]["value"], f[0]["centre"]["value"]);
  EXPECT_EQ(s["cofactors"][2]["value"], e["cofactors"][2]["value"]);
}

TEST(ExplainCommand, ARegraspAtAnInstantIsTheStateOfThatStageAndItsMappingsAreListed) {
  // Sequential on P1 in order (0, 1, 2, 3), stage 1 at t = 1/2: finger 0 already at 0.15,
  // finger 1 halfway from 0.3 to 0.35, fingers 2 and 3 at their starts.
  const std::string q =
      R"({"query":"regrasp","polygon":"P1","radius":{"factor":25},"method":"sequential","order":[0,1,2,3],"mapping":"thesis","from":["1/10","3/10","11/20","4/5"],"to":["3/20","7/20","3/5","17/20"],"t":"1/2","stage":1})";
  const json e = explain_one("exact", q);
  EXPECT_EQ(e["stage"], 1);
  EXPECT_EQ(e["t"], "1/2");
  const double expected[4] = {0.15, 0.325, 0.55, 0.8};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(e["fingers"][i]["parameter"].get<double>(), expected[i], 1e-16) << i;
  // The same state asked as a grasp: the same quantities.
  const json g = explain_one(
      "exact", R"({"query":"grasp","polygon":"P1","radius":{"factor":25},"grasp":["3/20","13/40","11/20","4/5"]})");
  EXPECT_EQ(g["fingers"], e["fingers"]);
  EXPECT_EQ(g["cofactors"], e["cofactors"]);
  EXPECT_EQ(g["margins"], e["margins"]);
  // The answer is the regrasp's own (check's), and the mapping the thesis rule's: of the 24
  // candidates, the chosen one has the least sum of travels (sequential: sum first).
  EXPECT_EQ(e["answer"]["method"], "sequential");
  EXPECT_TRUE(e["answer"].contains("verdict"));
  const json& cand = e["mapping"]["candidates"];
  ASSERT_EQ(cand.size(), 24u);
  EXPECT_EQ(e["mapping"]["rule"], "thesis");
  double least = 1e9;
  json best;
  for (const json& c : cand)
    if (c["sum"].get<double>() < least) least = c["sum"].get<double>(), best = c["mapping"];
  EXPECT_EQ(best, e["mapping"]["chosen"]);
  EXPECT_EQ(best, json::parse("[0,1,2,3]"));
  EXPECT_NEAR(least, 0.2, 1e-15);  // four travels of 1/20
}

// Finger 1 slides down the right edge of the rectangle into F2's touch: its centre (4.1, 0.2 −
// 0.14t) is more than 2r from finger 0's (3.98, −0.1) until t = 1 exactly, form closure holding
// throughout. So the regrasp fails at t = 1 alone: the bisection from the stage's valid start
// halves towards 1 twenty times, and the stage's end fails.
TEST(ExplainCommand, AnInvalidRegraspsFailingIntervalIsBracketedByCheckedStates) {
  const std::string touch_at_the_end =
      R"({"id":"T","query":"regrasp","polygon":[[0,0],[4,0],[4,2],[0,2]],"radius":"1/10","method":"parallel",)"
      R"("from":[{"edge":0,"lambda":"199/200"},{"edge":1,"lambda":"1/10"},{"edge":2,"lambda":"3/4"},{"edge":3,"lambda":"1/2"}],)"
      R"("to":[{"edge":0,"lambda":"199/200"},{"edge":1,"lambda":"3/100"},{"edge":2,"lambda":"3/4"},{"edge":3,"lambda":"1/2"}],"t":"1/2"})";
  for (const char* backend : {"exact", "sampled"}) {
    const json e = explain_one(backend, touch_at_the_end);
    EXPECT_EQ(e["failing_interval"], json::parse(R"({"stage":0,"holds":["1048575/1048576",null],"fails":["1","1"],)"
                                                 R"("holds_t":[0.9999990463256836,null],"fails_t":[1.0,1.0]})"))
        << backend;
  }
  // Lost mid-turn (docs/cli.md's example): the states at the `holds` instants are valid (four
  // cofactors of one sign, every margin positive), those at the `fails` instants are not, and
  // they bracket the witness.
  std::ifstream in(std::string(REGRASP_SOURCE_DIR) + "/examples/queries/parallel_contact_routes.jsonl");
  std::string line;
  std::getline(in, line), std::getline(in, line);
  json q = json::parse(line);
  q["t"] = "1/2";
  const json e = explain_one("exact", q.dump());
  const json& f = e["failing_interval"];
  const double t = e["answer"]["witness"]["t"].get<double>();
  ASSERT_TRUE(f["holds"][0].is_string() && f["holds"][1].is_string()) << f;
  EXPECT_LT(f["holds_t"][0].get<double>(), f["fails_t"][0].get<double>());
  EXPECT_LE(f["fails_t"][0].get<double>(), t);
  EXPECT_LE(t, f["fails_t"][1].get<double>());
  EXPECT_LT(f["fails_t"][1].get<double>(), f["holds_t"][1].get<double>());
  auto valid_state = [&](const json& at) {
    json s = q;
    s["t"] = at;
    const json state = explain_one("exact", s.dump());
    bool positive = true, negative = true, apart = true;
    for (const json& c : state["cofactors"]) positive &= c["value"] > 0.0, negative &= c["value"] < 0.0;
    for (const json& m : state["margins"]) apart &= m["value"] > 0.0;
    return (positive || negative) && apart;
  };
  for (int k = 0; k < 2; ++k) {
    EXPECT_TRUE(valid_state(f["holds"][k])) << f["holds"][k];
    EXPECT_FALSE(valid_state(f["fails"][k])) << f["fails"][k];
  }
}

TEST(ExplainCommand, BadQueriesAreNamedAndTheOthersStillExplained) {
  const std::string p = R"("polygon":"P1","radius":{"factor":25},)";
  const std::string r = p + R"("query":"regrasp","from":[0.1,0.3,0.55,0.8],"to":[0.15,0.35,0.6,0.85],)";
  std::string input;
  input += "{" + r + R"("method":"sequential","t":"1/2"})" + "\n";
  input += "{" + p + R"("query":"grasp","grasp":[0.1,0.3,0.55,0.8],"t":1})" + "\n";
  input += "{" + r + R"("method":"parallel","t":"3/2"})" + "\n";
  input += "{" + r + R"("method":"parallel"})" + "\n";
  input += "{" + r + R"("method":"parallel","t":0.5,"stage":2})" + "\n";
  input += "{" + p + R"("query":"move"})" + "\n";
  input += "{" + r + R"("method":"parallel","t":0.5})" + "\n";
  const auto run = run_regrasp("explain", input);
  EXPECT_EQ(run.status, 1);
  const auto lines = run.lines();
  ASSERT_EQ(lines.size(), 7u) << run.out;
  const char* expected[6] = {"line 1: order: explain takes a sequential regrasp in one order",
                             "line 2: t: a grasp has no instant",
                             "line 3: t: 3/2 is not in [0, 1]",
                             "line 4: missing field \"t\"",
                             "line 5: stage: 2 is not a stage of this regrasp",
                             "line 6: query: explain takes a \"grasp\" or a \"regrasp\" query"};
  for (int k = 0; k < 6; ++k)
    EXPECT_EQ(json::parse(lines[k])["error"].get<std::string>().rfind(expected[k], 0), 0u) << lines[k];
  EXPECT_EQ(json::parse(lines[6])["stage"], 0);
  // In threads (docs/cli.md, "Answering in threads"): the same lines, the same bytes, in order.
  std::string many;
  for (int k = 0; k < 8; ++k) many += input;
  const auto one = run_regrasp("explain", many);
  const auto three = run_regrasp("explain --threads 3", many);
  EXPECT_EQ(three.status, 1);
  EXPECT_EQ(three.out, one.out);
  EXPECT_EQ(one.lines().size(), 56u);
}

}  // namespace
}  // namespace regrasp
