// End-to-end: `regrasp check`, the oracle — one answer per line, in order, errors named.
#include <gtest/gtest.h>
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>
#include <nlohmann/json.hpp>

#include "run_program.hpp"

namespace regrasp {
namespace {

using nlohmann::json;
using test::run_regrasp;

const char* kRectangle = R"("polygon":[[0,0],[4,0],[4,2],[0,2]],"radius":0.1)";

std::string line(const std::string& body) { return "{" + body + "}\n"; }

// A grasp of the rectangle [0,4]×[0,2] with r = 0.1, one finger per edge: bottom at x_b,
// right at y_r, top at x_t, left at y_l (each quarter arc has length r·π/2).
std::string rectangle_grasp(double xb, double yr, double xt, double yl) {
  const double q = 3.141592653589793 / 20, L = 12 + 4 * q;
  std::ostringstream s;
  s.precision(17);
  s << '[' << xb / L << ',' << (4 + q + yr) / L << ',' << (6 + 2 * q + 4 - xt) / L << ',' << (10 + 3 * q + 2 - yl) / L
    << ']';
  return s.str();
}

// Good queries of every kind mixed with malformed ones (ids starting with "b").
std::string mixed_input() {
  const std::string r = kRectangle;
  std::string input;
  input += line(R"("id":"g1",)" + r + R"(,"query":"grasp","grasp":)" + rectangle_grasp(1, 1.5, 3, 0.5) + "");
  input += "this is not json\n";
  input += line(R"("id":"b1",)" + r + R"(,"query":"grasp","grasp":[0.1,0.2,0.3])");
  input += line(
      R"("id":"g2","polygon":"P1","radius":{"factor":25},"query":"regrasp","method":"parallel","from":[0.1,0.3,0.5,0.7],"to":["1/10","3/10","1/2","7/10"])");
  input +=
      line(R"("id":"b2","polygon":[[0,0],[1,0],[2,0],[1,1]],"radius":0.1,"query":"grasp","grasp":[0.1,0.2,0.3,0.4])");
  input += "\n";  // blank lines are skipped, not answered
  input += line(
      R"("id":"g3","polygon":"P2","radius":{"factor":75},"query":"regrasp","method":"sequential","from":[0.1,0.3,0.5,0.7],"to":[0.12,0.32,0.52,0.72],"order":[3,2,1,0],"mapping":"thesis","interpolation":"direct")");
  input += line(R"("id":"b3",)" + r + R"(,"query":"grasp","grasp":[0.1,0.2,0.3,1.0])");
  input += line(R"("id":"b4",)" + r +
                R"(,"query":"regrasp","method":"sideways","from":[0.1,0.2,0.3,0.4],"to":[0.1,0.2,0.3,0.4])");
  input += line(R"("id":"b5",)" + r + R"(,"query":"grasp","grasp":[0.1,0.2,0.3,0.4],"colour":"red")");
  input += line(R"("id":"g4",)" + r +
                R"(,"query":"regrasp","method":"sequential","from":[0.1,0.3,0.5,0.7],"to":[0.11,0.31,0.51,0.71])");
  input +=
      line(R"("id":"b6","polygon":[[0,0],[0,2],[4,2],[4,0]],"radius":0.1,"query":"grasp","grasp":[0.1,0.2,0.3,0.4])");
  input += line(
      R"("id":"b7",)" + r +
      R"(,"query":"regrasp","method":"sequential","from":[0.1,0.3,0.5,0.7],"to":[0.11,0.31,0.51,0.71],"order":[0,1,1,2])");
  input += line(R"("id":"b8","polygon":"P9","radius":0.1,"query":"grasp","grasp":[0.1,0.2,0.3,0.4])");
  input += line(R"("id":"b9",)" + std::string(R"("polygon":[[0,0],[4,0],[4,2],[0,2]],"radius":-1)") +
                R"(,"query":"grasp","grasp":[0.1,0.2,0.3,0.4])");
  input += line(R"("id":"b11",)" + r + R"(,"query":"grasp","grasp":[1e400,0.2,0.3,0.4])");
  input += line(
      R"("id":"b10",)" + r +
      R"(,"query":"regrasp","method":"parallel","from":[0.1,0.3,0.5,0.7],"to":[0.11,0.31,0.51,0.71],"order":[0,1,2,3])");

  return input;
}

TEST(CheckCommand, AnswersAFileMixingGoodAndMalformedLinesInOrder) {
  const std::string input = mixed_input();
  const auto run = run_regrasp("check --backend sampled", input);
  EXPECT_EQ(run.status, 1) << run.err;
  const auto lines = run.lines();
  const std::vector<std::string> ids{"g1", "",   "b1", "g2", "b2", "g3", "b3", "b4",
                                     "b5", "g4", "b6", "b7", "b8", "b9", "",   "b10"};
  ASSERT_EQ(lines.size(), ids.size()) << run.out;
  const std::map<std::string, std::string> errors{
      {"", "not valid JSON"},  // line 2, and line 16 (a number beyond the double range)
      {"b1", "grasp: expected an array of four finger parameters"},
      {"b2", "vertex 1 (1, 0) is collinear"},
      {"b3", "grasp[3]: finger parameter 1 is outside [0, 1)"},
      {"b4", "method: \"sideways\" is not a method"},
      {"b5", "unknown field \"colour\""},
      {"b6", "clockwise"},
      {"b7", "finger 1 appears twice"},
      {"b8", "\"P9\" is not a built-in polygon"},
      {"b9", "radius: must be positive"},
      {"b10", "only a sequential regrasp has an order"}};
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const json a = json::parse(lines[k]);
    const std::string id = a["id"].is_null() ? "" : a["id"].get<std::string>();
    EXPECT_EQ(id, ids[k]) << lines[k];
    if (auto e = errors.find(id); e != errors.end()) {
      ASSERT_TRUE(a.contains("error")) << lines[k];
      EXPECT_NE(a["error"].get<std::string>().find(e->second), std::string::npos) << lines[k];
      EXPECT_FALSE(a.contains("verdict"));
    } else {
      ASSERT_FALSE(a.contains("error")) << lines[k];
      EXPECT_EQ(a["backend"], "sampled");
      EXPECT_TRUE(a["verdict"] == "valid" || a["verdict"] == "invalid");
    }
  }
  const json g1 = json::parse(lines[0]);
  EXPECT_EQ(g1["verdict"], "valid");  // one finger per edge of the rectangle, in form closure
  EXPECT_EQ(g1["form_closure"], true);
  EXPECT_EQ(g1["feasible"], true);
  const json g2 = json::parse(lines[3]);
  EXPECT_EQ(g2["method"], "parallel");
  const json g4 = json::parse(lines[9]);
  ASSERT_TRUE(g4.contains("valid_orders"));
  if (g4["verdict"] == "invalid") {
    EXPECT_TRUE(g4["valid_orders"].empty());
    EXPECT_TRUE(g4.contains("witness"));
  }
}

TEST(CheckCommand, ExactAnswersTheMixedFileWithCertificatesAndWitnesses) {
  const auto run = run_regrasp("check --backend exact", mixed_input());
  EXPECT_EQ(run.status, 1) << run.err;
  const auto lines = run.lines();
  ASSERT_EQ(lines.size(), 16u) << run.out;
  int answered = 0;
  for (const auto& l : lines) {
    const json a = json::parse(l);
    const std::string id = a["id"].is_null() ? "" : a["id"].get<std::string>();
    if (id.empty() || id[0] == 'b') {
      EXPECT_TRUE(a.contains("error")) << l;
      continue;
    }
    ++answered;
    EXPECT_EQ(a["backend"], "exact") << l;
    if (a.contains("method") && a["verdict"] == "valid") {
      ASSERT_TRUE(a.contains("certificate")) << l;
      for (const auto& stage : a["certificate"]["stages"]) {
        ASSERT_FALSE(stage["ranges"].empty()) << l;
        EXPECT_EQ(stage["ranges"].front()[0], "0") << l;
        EXPECT_EQ(stage["ranges"].back()[1], "1") << l;
      }
    }
    if (a.contains("method") && a["verdict"] == "invalid") {
      ASSERT_TRUE(a.contains("witness")) << l;
      EXPECT_TRUE(a["witness"].contains("enclosure")) << l;
      EXPECT_TRUE(a["witness"].contains("precision")) << l;
    }
    EXPECT_NE(a["verdict"], "degenerate") << l;
  }
  EXPECT_EQ(answered, 4);
}

TEST(CheckCommand, AcceptsExactContactsInGraspQueries) {
  const std::string r = R"("polygon":[[0,0],[4,0],[4,2],[0,2]],"radius":"1/10","query":"grasp")";
  std::string input;
  input += line(
      R"("id":"fc",)" + r +
      R"(,"grasp":[{"edge":0,"lambda":"1/4"},{"edge":1,"lambda":"3/4"},{"edge":2,"lambda":"1/4"},{"edge":3,"lambda":"3/4"}])");
  input += line(
      R"("id":"touch",)" + r +
      R"(,"grasp":[{"edge":0,"lambda":"1/4"},{"edge":0,"lambda":"3/10"},{"edge":2,"lambda":"1/4"},{"edge":3,"lambda":"3/4"}])");
  input +=
      line(R"("id":"corner",)" + r +
           R"(,"grasp":[{"vertex":1,"direction":[1,-1]},{"edge":1,"lambda":"3/4"},{"edge":2,"lambda":"3/4"},0.9])");
  input +=
      line(R"("id":"cone",)" + r +
           R"(,"grasp":[{"vertex":1,"direction":[-1,-1]},{"edge":1,"lambda":"3/4"},{"edge":2,"lambda":"3/4"},0.9])");
  input +=
      line(R"("id":"shape",)" + r + R"(,"grasp":[{"edge":0},{"edge":1,"lambda":"3/4"},{"edge":2,"lambda":"3/4"},0.9])");
  input += line(
      R"("id":"moving","polygon":[[0,0],[4,0],[4,2],[0,2]],"radius":"1/10","query":"regrasp","method":"parallel","from":[{"edge":0,"lambda":"1/4"},0.3,0.5,0.8],"to":[0.1,0.3,0.5,0.8])");
  for (const char* backend : {"exact", "sampled"}) {
    const auto run = run_regrasp(std::string("check --backend ") + backend, input);
    EXPECT_EQ(run.status, 1);
    const auto lines = run.lines();
    ASSERT_EQ(lines.size(), 6u) << run.out;
    EXPECT_EQ(json::parse(lines[0])["verdict"], "valid") << lines[0];
    EXPECT_EQ(json::parse(lines[1])["feasible"], false) << lines[1];  // centres exactly 2r apart
    EXPECT_TRUE(json::parse(lines[2]).contains("verdict")) << lines[2];
    EXPECT_NE(json::parse(lines[3])["error"].get<std::string>().find("normal cone"), std::string::npos) << lines[3];
    EXPECT_NE(json::parse(lines[4])["error"].get<std::string>().find("an exact contact is"), std::string::npos)
        << lines[4];
    EXPECT_NE(json::parse(lines[5])["error"].get<std::string>().find("every finger given exactly"), std::string::npos)
        << lines[5];
  }
}

TEST(CheckCommand, AcceptsExactContactsInRegraspQueries) {
  // The touching cofactor of unit/exact_checker_test.cpp (ExactContactMotions): fingers 0 and
  // 1 push along one line at the end of stage 0 when finger 0 moves first.
  const std::string r = R"("polygon":[[0,0],[4,0],[4,2],[0,2]],"radius":"1/10","query":"regrasp",)";
  const std::string from =
      R"("from":[{"edge":0,"lambda":"1/4"},{"edge":2,"lambda":"1/2"},{"edge":1,"lambda":"3/4"},{"edge":3,"lambda":"3/4"}],)";
  const std::string to =
      R"("to":[{"edge":0,"lambda":"1/2"},{"edge":2,"lambda":"1/4"},{"edge":1,"lambda":"3/4"},{"edge":3,"lambda":"3/4"}])";
  std::string input;
  input += line(R"("id":"parallel",)" + r + R"("method":"parallel",)" + from + to);
  input += line(R"("id":"touch",)" + r + R"("method":"sequential","order":[0,1,2,3],)" + from + to);
  input += line(R"("id":"orders",)" + r + R"("method":"sequential",)" + from + to);
  input += line(R"("id":"thesis",)" + r + R"("method":"parallel","mapping":"thesis",)" + from + to);
  const std::string corner_to =
      R"("to":[{"edge":1,"lambda":"1/2"},{"edge":2,"lambda":"1/4"},{"edge":1,"lambda":"3/4"},{"edge":3,"lambda":"3/4"}])";
  input += line(R"("id":"corner",)" + r + R"("method":"parallel",)" + from + corner_to);
  // Finger 0 passes vertex 1 after finger 2 has moved (finger 2 is the one on edge 1 ahead of
  // it): a sequential regrasp across a vertex is decided (docs/model.md §6).
  input += line(R"("id":"corner order",)" + r + R"("method":"sequential","order":[1,0,2,3],)" + from + corner_to);
  const auto run = run_regrasp("check --backend exact", input);
  EXPECT_EQ(run.status, 1);
  const auto lines = run.lines();
  ASSERT_EQ(lines.size(), 6u) << run.out;
  const json parallel = json::parse(lines[0]), touch = json::parse(lines[1]), orders = json::parse(lines[2]);
  EXPECT_EQ(parallel["verdict"], "valid") << lines[0];
  EXPECT_EQ(parallel["certificate"]["stages"][0]["ranges"], json::parse(R"([["0","1"]])")) << lines[0];
  EXPECT_EQ(touch["verdict"], "invalid") << lines[1];
  EXPECT_EQ(touch["witness"]["stage"], 0) << lines[1];
  EXPECT_EQ(touch["witness"]["t_exact"], "1") << lines[1];
  EXPECT_EQ(touch["witness"]["enclosure"], "0") << lines[1];
  EXPECT_EQ(orders["verdict"], "valid") << lines[2];
  EXPECT_EQ(orders["valid_orders"].size(), 12u) << lines[2];
  EXPECT_NE(json::parse(lines[3])["error"].get<std::string>().find("given order"), std::string::npos) << lines[3];
  // Finger 0 round vertex 1 while finger 1 moves (decided, docs/model.md §6): at t = 1/3 finger
  // 0 pushes up at (4, 0) and finger 1 down at (7/3, 2), finger 2 left at (4, 3/2) and finger 3
  // right at (0, 1/2); both pairs turn the body the same way, so no opposite torque: not form
  // closure at that end of finger 0's first leg, which is the witness. (The loss begins at
  // t = 1/8, where the vertical pair's lever x_0 − x_1 = (1 + 9t) − (2 + t) vanishes; a witness
  // is an instant of failure, not the first.)
  const json corner_parallel = json::parse(lines[4]);
  EXPECT_EQ(corner_parallel["verdict"], "invalid") << lines[4];
  EXPECT_EQ(corner_parallel["witness"]["t_exact"], "1/3") << lines[4];
  EXPECT_EQ(corner_parallel["witness"]["reason"], "form_closure") << lines[4];
  const json corner = json::parse(lines[5]);
  EXPECT_FALSE(corner.contains("error")) << lines[5];
  EXPECT_TRUE(corner["verdict"] == "valid" || corner["verdict"] == "invalid") << lines[5];
}

TEST(CheckCommand, InvalidRegraspsCarryAWitness) {
  // Form closure is lost for t in [1/4, 1/2] (see unit/sampled_checker_test.cpp).
  const std::string query =
      line(R"("id":"w",)" + std::string(kRectangle) + R"(,"query":"regrasp","method":"parallel","from":)" +
           rectangle_grasp(1.5, 1.75, 2.5, 0.25) + R"(,"to":)" + rectangle_grasp(3.5, 0.25, 0.5, 1.75));
  const auto run = run_regrasp("check", query);
  ASSERT_EQ(run.status, 0) << run.err;
  const json a = json::parse(run.lines().at(0));
  EXPECT_EQ(a["verdict"], "invalid");
  ASSERT_TRUE(a.contains("witness"));
  EXPECT_EQ(a["witness"]["stage"], 0);
  EXPECT_EQ(a["witness"]["reason"], "form_closure");
  const double t = a["witness"]["t"].get<double>();
  EXPECT_GT(t, 0.24);
  EXPECT_LT(t, 0.51);
}

std::map<std::string, json> conformance_expectations(const std::string& set = "") {
  const std::string expected =
      test::read_text(std::string(REGRASP_TEST_DATA) + "/conformance/" + set + "expected.jsonl");
  std::map<std::string, json> want;
  std::istringstream in(expected);
  for (std::string l; std::getline(in, l);) {
    json e = json::parse(l);
    want[e["id"]] = e;
  }
  return want;
}

// Runs the conformance cases through one backend and compares each verdict with `field` of
// the independent reference ("sampled095" or "verdict", the truth for the continuum).
void expect_conformance(const std::string& backend_args, const char* field, const std::string& set = "") {
  const auto want = conformance_expectations(set);
  const std::string cases = test::read_text(std::string(REGRASP_TEST_DATA) + "/conformance/" + set + "cases.jsonl");
  const auto run = run_regrasp("check " + backend_args, cases);
  ASSERT_EQ(run.status, 0) << run.err;
  const auto lines = run.lines();
  ASSERT_EQ(lines.size(), want.size());
  for (const auto& l : lines) {
    const json a = json::parse(l);
    const json& e = want.at(a["id"]);
    EXPECT_EQ(a["verdict"], e[field]) << l;
    if (e.contains("kind") && e["kind"] == "grasp") {
      EXPECT_EQ(a["form_closure"], e["form_closure"]) << l;
      EXPECT_EQ(a["feasible"], e["feasible"]) << l;
    }
  }
}

// Motions among obstacles: the exact backend gives the continuum's verdict (the narrow cases,
// where samples at sd = 0.1 jump over a collision, included); the sampled one the samples'.
TEST(CheckCommand, MotionsAgreeWithTheConformanceCases) {
  expect_conformance("", "verdict", "motions_");
  expect_conformance("--backend sampled --sd 0.1", "sampled_sd01", "motions_");
  expect_conformance("", "verdict", "regrasps_among_obstacles_");
  expect_conformance("--backend sampled", "sampled_sd01", "regrasps_among_obstacles_");
}

// A move's answer: the exact witness names the instant, the part, the obstacle and the first
// contact's enclosure; the sampled one the sample, at its sd. The square [0,2]² (r = 1/4,
// fingers at the edge middles) moving right by 10 towards a wall at x = −1/2: finger 1's disc
// touches it at t = 3/10 exactly.
TEST(CheckCommand, MoveQueriesAnswerWithWitnessesAndCertificates) {
  const double arc = 3.141592653589793 / 8, L = 8 + 4 * arc;
  std::ostringstream grasp;
  grasp.precision(17);
  grasp << '[' << 1 / L << ',' << (3 + arc) / L << ',' << (5 + 2 * arc) / L << ',' << (7 + 3 * arc) / L << ']';
  const std::string square = R"("polygon":[[0,0],[2,0],[2,2],[0,2]],"radius":"1/4","grasp":)" + grasp.str();
  const std::string wall =
      R"("environment":{"bounds":[[-20,-20],[20,20]],"obstacles":[[[-0.5,-10],[10,-10],[10,10],[-0.5,10]]]})";
  const std::string input =
      line(R"("id":"hit","query":"move",)" + square + "," + wall + R"(,"from":[-5,1,0],"to":[5,1,0])") +
      line(R"("id":"short","query":"move",)" + square + "," + wall +
           R"(,"from":[-5,1,0],"to":[-2.2,1,0],"rotation":"shortest")");
  const auto exact = run_regrasp("check", input);
  ASSERT_EQ(exact.status, 0) << exact.err;
  const json hit = json::parse(exact.lines().at(0)), free = json::parse(exact.lines().at(1));
  EXPECT_EQ(hit["verdict"], "invalid");
  EXPECT_EQ(hit["witness"]["reason"], "collision");
  EXPECT_EQ(hit["witness"]["part"], "finger");
  EXPECT_EQ(hit["witness"]["finger"], 1);
  EXPECT_EQ(hit["witness"]["obstacle"], 0);
  EXPECT_GT(hit["witness"]["t"].get<double>(), 0.3);
  EXPECT_LT(hit["witness"]["t"].get<double>(), 0.31);
  EXPECT_LE(hit["witness"]["first_contact"][0].get<double>(), 0.3);
  EXPECT_FALSE(hit.contains("sd"));
  EXPECT_EQ(free["verdict"], "valid");
  EXPECT_GT(free["certificate"]["least_clearance"].get<double>(), 0);
  EXPECT_EQ(free["certificate"]["checks"].get<std::size_t>(), free["certificate"]["clearances"].size());
  const auto sampled = run_regrasp("check --backend sampled --sd 0.5", input);
  ASSERT_EQ(sampled.status, 0) << sampled.err;
  const json s = json::parse(sampled.lines().at(0));
  EXPECT_EQ(s["backend"], "sampled");
  EXPECT_EQ(s["sd"], 0.5);
  EXPECT_EQ(s["verdict"], "invalid");
  // N = 20 intervals of 1/2: the first sample at or beyond x = −2 is k = 6 (x = −2).
  EXPECT_EQ(s["witness"]["sample"], 6);
  EXPECT_EQ(s["witness"]["t"], 0.3);
}

// docs/model.md §11: among obstacles a regrasp is invalid when either the regrasp or its
// collision check fails, whatever the other says. The square's edge middles are no grasp (the
// cofactor 1 certainly negative, about −5e-17, at t = 0); turning every finger on to the next
// edge's middle takes finger 0 round the corner (2, 0), its disc sweeping within 2r = 1/2 of the
// corner. A triangle pointing at the corner from exactly 1/2 away, along (3/5, −4/5), is touched
// once, at an instant the finger's transcendental parameters leave undecided: the collision is
// degenerate, the answer invalid by form closure.
TEST(CheckCommand, AnInvalidRegraspStaysInvalidWhenItsCollisionIsDegenerate) {
  const double arc = 3.141592653589793 / 8, L = 8 + 4 * arc;
  auto grasp = [&](int shift) {
    const double at[4] = {1 / L, (3 + arc) / L, (5 + 2 * arc) / L, (7 + 3 * arc) / L};
    std::ostringstream g;
    g.precision(17);
    g << '[' << at[shift % 4] << ',' << at[(shift + 1) % 4] << ',' << at[(shift + 2) % 4] << ',' << at[(shift + 3) % 4]
      << ']';
    return g.str();
  };
  const std::string regrasp =
      R"("query":"regrasp","polygon":[[0,0],[2,0],[2,2],[0,2]],"radius":"1/4","from":)" + grasp(0) + R"(,"to":)" +
      grasp(1) +
      R"(,"environment":{"bounds":[[-20,-20],[20,20]],"obstacles":[[[2.3,-0.4],[2.56,-0.58],[2.4,-0.7]]]},"placement":[1,1,0])";
  const std::string input = line(R"("id":"p",)" + regrasp + R"(,"method":"parallel")") +
                            line(R"("id":"s",)" + regrasp + R"(,"method":"sequential","order":[0,1,2,3])") +
                            line(R"("id":"all",)" + regrasp + R"(,"method":"sequential")");
  const auto exact = run_regrasp("check", input);
  ASSERT_EQ(exact.status, 0) << exact.err;
  for (const std::string& l : exact.lines()) {
    const json a = json::parse(l);
    EXPECT_EQ(a["verdict"], "invalid") << l;
    if (a["id"] != "all") {
      // What makes the case: the collision check itself is degenerate.
      EXPECT_EQ(a["collision"]["verdict"], "degenerate") << l;
      EXPECT_EQ(a["witness"]["reason"], "form_closure") << l;
      EXPECT_EQ(a["witness"]["t_exact"], "0") << l;
    }
  }
}

// A regrasp at a placement of a body that is not convex: the built-in L ([0,4]×[0,1] ∪ [0,1]×[0,3],
// r = 1/5 at d/25, Γ of length L = 13.6 + π/2) at its own coordinates. Finger 1 goes from 0.3174
// (on S_1, x = 4.2, y = 0.501) round the arc at (4, 1) (π/10 long) and along the foot's top
// S_2 (centre y = 6/5) into the notch, to x = 3.0003. A post with its bottom at y = 1.35 over
// x ∈ [3.4, 3.6] is met once the disc's top (y = 1.4) comes within √(1/25 − 9/400) = 0.1323
// of its corner: centre x = 3.7323, 0.2677 along S_2, t = 1.0808 / 1.8129 = 0.5962; left at
// x = 3.2677, t = 0.8524. The post raised to y = 1.45 is clear of it. Both backends.
TEST(CheckCommand, ARegraspAtAPlacementOfTheLMeetsAPostInItsNotch) {
  auto query = [](const char* id, const char* bottom) {
    return line(std::string(R"("id":")") + id +
                R"(","query":"regrasp","polygon":[[0,0],[4,0],[4,1],[1,1],[1,3],[0,3]],"radius":{"factor":25},)"
                R"("method":"parallel","mapping":"given","from":[0.1318,0.3174,0.728,0.8806],)"
                R"("to":[0.1318,0.4369,0.6083,0.8806],"placement":[1.6666666666666667,1.3333333333333333,0],)"
                R"("environment":{"bounds":[[-10,-10],[20,20]],"obstacles":[[[3.4,)" +
                bottom + R"(],[3.6,)" + bottom + R"(],[3.6,1.6],[3.4,1.6]]]})");
  };
  const std::string input = query("hit", "1.35") + query("clear", "1.45");
  for (const char* backend : {"exact", "sampled"}) {
    const auto run = run_regrasp(std::string("check --backend ") + backend, input);
    ASSERT_EQ(run.status, 0) << run.err;
    const auto lines = run.lines();
    ASSERT_EQ(lines.size(), 2u);
    const json hit = json::parse(lines[0]), clear = json::parse(lines[1]);
    EXPECT_EQ(hit["verdict"], "invalid") << lines[0];
    EXPECT_EQ(hit["collision"]["witness"]["finger"], 1) << lines[0];
    const double t = hit["collision"]["witness"]["t"];
    EXPECT_GE(t, 0.5962) << lines[0];  // samples before the first contact are free
    EXPECT_LE(t, 0.8524) << lines[0];
    if (std::string(backend) == "exact") {
      EXPECT_LE(hit["collision"]["witness"]["first_contact"][0].get<double>(), 0.5962);
      EXPECT_GE(hit["collision"]["witness"]["first_contact"][1].get<double>(), 0.5962);
    }
    EXPECT_EQ(clear["verdict"], "valid") << lines[1];
  }
}

// Motion queries' errors name the field; nothing else on the line is answered.
TEST(CheckCommand, MotionQueryErrorsNameTheField) {
  const std::string p = R"("polygon":"P1","radius":{"factor":25})";
  const std::string g = R"("grasp":[0.1,0.3,0.55,0.8])";
  const std::string move = R"("query":"move",)" + p + "," + g;
  const std::string regrasp =
      R"("query":"regrasp",)" + p + R"(,"method":"parallel","from":[0.1,0.3,0.55,0.8],"to":[0.11,0.31,0.56,0.81])";
  const std::vector<std::pair<std::string, std::string>> cases{
      {move + R"(,"environment":"nowhere","from":[1,1,0],"to":[2,2,0])",
       "environment: \"nowhere\" is not a built-in environment"},
      {move + R"(,"environment":"open","from":[1,1],"to":[2,2,0])", "from: expected a placement [x, y, theta]"},
      {move + R"(,"environment":"open","from":[1,1,"0"],"to":[2,2,0])", "from.theta: expected a number, not a string"},
      {move + R"(,"environment":"open","from":[1,1,null],"to":[2,2,0])", "from.theta: expected a finite number"},
      {move + R"(,"environment":"open","from":[1,1,0],"to":[2,2,0],"rotation":"sideways")",
       "rotation: \"sideways\" is not a rotation"},
      {move + R"(,"from":[1,1,0],"to":[2,2,0])", "missing field \"environment\""},
      {move + R"(,"environment":{"bounds":[[0,0],[9,9]],"obstacles":[],"colour":1},"from":[1,1,0],"to":[2,2,0])",
       "colour"},
      {move + R"(,"environment":"open","from":[1,1,0],"to":[2,2,0],"placement":[1,1,0])",
       "unknown field \"placement\""},
      {R"("query":"move",)" + p +
           R"(,"grasp":[{"edge":0,"lambda":0.5},0.3,0.55,0.8],"environment":"open","from":[1,1,0],"to":[2,2,0])",
       "grasp: a move takes its fingers as parameters"},
      {regrasp + R"(,"environment":"open")", "missing field \"placement\""},
      {regrasp + R"(,"placement":[1,1,0])", "missing field \"environment\""},
  };
  std::string input;
  for (std::size_t k = 0; k < cases.size(); ++k)
    input += line(R"("id":"e)" + std::to_string(k) + R"(",)" + cases[k].first);
  const auto run = run_regrasp("check", input);
  EXPECT_EQ(run.status, 1);
  const auto lines = run.lines();
  ASSERT_EQ(lines.size(), cases.size());
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const json a = json::parse(lines[k]);
    ASSERT_TRUE(a.contains("error")) << lines[k];
    EXPECT_NE(a["error"].get<std::string>().find(cases[k].second), std::string::npos) << lines[k];
    EXPECT_EQ(a["error"].get<std::string>().rfind("line " + std::to_string(k + 1) + ": ", 0), 0u) << lines[k];
  }
}

TEST(CheckCommand, AgreesWithTheConformanceCasesAtOverlap095) {
  expect_conformance("--backend sampled --overlap 0.95", "sampled095");
}

TEST(CheckCommand, ExactAgreesWithTheConformanceTruthIncludingTheNarrowCases) {
  // Five cases lose form closure for less than one o = 0.95 step: sampled says valid, the
  // truth (and the exact backend) invalid.
  expect_conformance("--backend exact", "verdict");
}

// Simple polygons (docs/library.md, "Simple polygons"): the sampled backend reads them on Γ and
// agrees with the independent implementation wherever no finger is at or crosses a notch — grasps
// exactly, regrasps in the direction sampling allows (truly valid ⇒ sampled valid; sampled
// invalid ⇒ truly invalid); the exact backend refuses each line, naming why.
// The 51 simple-polygon cases (an independent reading of docs/model.md §2's note): the exact
// backend gives every verdict the suite expects — near notches, at the origin's notch with both
// contacts, and across notch crossings (certified side by side, "across_notch") — and sampling
// agrees where no finger is at a notch (grasps exactly; regrasps as sampling may).
TEST(CheckCommand, BothBackendsAnswerSimplePolygons) {
  const std::string cases = test::read_text(std::string(REGRASP_TEST_DATA) + "/conformance/nonconvex_cases.jsonl");
  const auto want = conformance_expectations("nonconvex_");
  const auto sampled = run_regrasp("check --backend sampled --overlap 0.999", cases);
  ASSERT_EQ(sampled.status, 0) << sampled.err;
  int grasps = 0, regrasps = 0;
  for (const auto& l : sampled.lines()) {
    const json a = json::parse(l);
    const json& e = want.at(a["id"]);
    ASSERT_TRUE(a.contains("verdict")) << l;
    if (e["notch"].get<bool>()) continue;
    if (e["kind"] == "grasp") {
      EXPECT_EQ(a["verdict"], e["verdict"]) << l;
      ++grasps;
    } else {
      if (e["verdict"] == "valid") {
        EXPECT_EQ(a["verdict"], "valid") << l;
      }
      if (a["verdict"] == "invalid") {
        EXPECT_EQ(e["verdict"], "invalid") << l;
      }
      ++regrasps;
    }
  }
  EXPECT_GE(grasps, 10);
  EXPECT_GE(regrasps, 10);
  const auto exact = run_regrasp("check --backend exact", cases);
  ASSERT_EQ(exact.status, 0) << exact.err;
  EXPECT_EQ(exact.lines().size(), want.size());
  int across = 0, notch_cases = 0;
  for (const auto& l : exact.lines()) {
    const json a = json::parse(l);
    const json& e = want.at(a["id"]);
    EXPECT_EQ(a["verdict"], e["verdict"]) << l;
    notch_cases += e["notch"].get<bool>();
    if (a.contains("certificate"))
      for (const json& s : a["certificate"]["stages"])
        if (s.contains("across_notch")) {
          EXPECT_EQ(s["cofactor_sign"], 0) << l;
          ++across;
        }
  }
  EXPECT_GE(notch_cases, 10);
  EXPECT_GE(across, 5);  // valid regrasps whose fingers pass notches
}

// One rule names the failing cofactor in every backend (docs/model.md §3): always a cofactor
// 0–3, also when the fingers overlap too, and the same one wherever both backends see the same
// cofactor signs. They see different signs only where a cofactor is exactly zero, which the
// exact backend certifies and doubles round to either sign.
TEST(CheckCommand, BothBackendsNameTheFailingCofactorByOneRule) {
  const std::string cases = test::read_text(std::string(REGRASP_TEST_DATA) + "/conformance/cases.jsonl");
  const auto exact = run_regrasp("check", cases).lines();
  const auto sampled = run_regrasp("check --backend sampled", cases).lines();
  ASSERT_EQ(exact.size(), sampled.size());
  int compared = 0, overlapping = 0;
  for (std::size_t i = 0; i < exact.size(); ++i) {
    const json e = json::parse(exact[i]), s = json::parse(sampled[i]);
    if (!e.contains("failing_cofactor")) continue;
    const int k = e["failing_cofactor"].get<int>();
    EXPECT_GE(k, 0) << exact[i];
    EXPECT_LE(k, 3) << exact[i];
    overlapping += e.contains("overlapping_fingers");
    // pg0: no form closure and fingers 0 and 1 overlapping; its cofactors have no zero.
    if (e["id"] == "pg0") {
      EXPECT_EQ(e["failing_cofactor"], s["failing_cofactor"]) << exact[i] << '\n' << sampled[i];
      ++compared;
    }
  }
  EXPECT_EQ(compared, 1);
  EXPECT_GE(overlapping, 5);
}

// The grasp quality is opt-in ("quality": true, docs/cli.md): certified bounds around ε, for a
// sequential regrasp in every order the quality of the first valid order; a wrong value, the
// sampled backend and a move query are refused, naming the field.
TEST(CheckCommand, TheGraspQualityIsOptIn) {
  const std::string p = R"("polygon":"P1","radius":{"factor":25})";
  const std::string g = R"("query":"grasp",)" + p + R"(,"grasp":[0.03,0.30,0.52,0.74])";
  const std::string r =
      R"("query":"regrasp",)" + p + R"(,"method":"sequential","from":[0.03,0.30,0.52,0.74],"to":[0.08,0.34,0.55,0.80])";
  const auto run = run_regrasp(
      "check",
      line(g) + line(g + R"(,"quality":true)") + line(g + R"(,"quality":false)") + line(r + R"(,"quality":true)") +
          line(g + R"(,"quality":"yes")") +
          line(R"("query":"move",)" + p +
               R"(,"grasp":[0.03,0.30,0.52,0.74],"environment":"open","from":[1,1,0],"to":[2,2,0],"quality":true)"));
  const auto lines = run.lines();
  ASSERT_EQ(lines.size(), 6u);
  EXPECT_FALSE(json::parse(lines[0]).contains("quality"));
  const json q = json::parse(lines[1])["quality"];
  EXPECT_LE(q["lower"].get<double>(), q["epsilon"].get<double>());
  EXPECT_LE(q["epsilon"].get<double>(), q["upper"].get<double>());
  EXPECT_GT(q["lower"].get<double>(), 0.04);
  EXPECT_FALSE(json::parse(lines[2]).contains("quality"));
  const json sequential = json::parse(lines[3]);
  ASSERT_EQ(sequential["verdict"], "valid") << lines[3];
  const json m = sequential["quality"];
  EXPECT_EQ(m["order"], sequential["valid_orders"][0]);
  EXPECT_TRUE(m["converged"].get<bool>());
  EXPECT_FALSE(m["form_closure_lost"].get<bool>());
  // The least ε of the motion is at most its start's.
  EXPECT_LE(m["lower"].get<double>(), q["upper"].get<double>());
  EXPECT_LE(m["upper"].get<double>(), q["upper"].get<double>());
  EXPECT_EQ(json::parse(lines[4])["error"], "line 5: quality: expected true or false");
  EXPECT_EQ(json::parse(lines[5])["error"], "line 6: unknown field \"quality\"");
  const auto sampled = run_regrasp("check --backend sampled", line(g + R"(,"quality":true)"));
  EXPECT_EQ(sampled.status, 1);
  EXPECT_NE(sampled.out.find("quality: the sampled backend does not certify"), std::string::npos) << sampled.out;
}

// `check --threads N` (docs/cli.md, "Answering in threads"): the answers of one thread, in the
// same order, whatever the count — errors, skipped blank lines and over-long lines included —
// with a slow line first, so that later lines are done before it.
TEST(CheckCommand, ThreadsAnswerInInputOrderAsOneThreadDoes) {
  std::string input = line(
      R"("id":"slow","polygon":"P1","radius":{"factor":25},"query":"regrasp","method":"sequential","from":[0.1,0.3,0.5,0.7],"to":[0.12,0.32,0.52,0.72],"quality":true)");
  for (int k = 0; k < 12; ++k) input += mixed_input();
  input += line(R"("id":"long","polygon":")" + std::string(3000, 'x') + R"(")");
  input += mixed_input();
  const auto one = run_regrasp("check --max-line-bytes 2000", input);
  EXPECT_EQ(one.status, 1) << one.err;
  ASSERT_EQ(one.lines().size(), 1 + 13 * 16 + 1u) << one.err;
  EXPECT_NE(one.out.find("longer than 2000 bytes (--max-line-bytes)"), std::string::npos);
  for (const char* threads : {"2", "3", "8", "0"}) {
    const auto many = run_regrasp(std::string("check --max-line-bytes 2000 --threads ") + threads, input);
    EXPECT_EQ(many.status, 1) << threads << many.err;
    EXPECT_EQ(many.out, one.out) << "--threads " << threads;
  }
  const auto good =
      run_regrasp("check --threads 2",
                  line(R"("id":"g","polygon":"P1","radius":{"factor":25},"query":"grasp","grasp":[0.1,0.3,0.6,0.8])"));
  EXPECT_EQ(good.status, 0) << good.err;
  EXPECT_EQ(good.lines().size(), 1u);
  for (const char* bad : {"-1", "1025", "two"}) {
    const auto refused = run_regrasp(std::string("check --threads ") + bad, "");
    EXPECT_EQ(refused.status, 2) << bad;
    EXPECT_NE(refused.err.find("--threads"), std::string::npos) << refused.err;
  }
}

// The program as a coprocess: a line written to its input, and its answer read back before the
// next line is written (a client that waits for each answer must not wait forever).
class Coprocess {
 public:
  explicit Coprocess(const std::vector<std::string>& args) {
    int in[2], out[2];
    if (::pipe(in) != 0 || ::pipe(out) != 0) throw std::runtime_error("pipe");
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(in[0], STDIN_FILENO), ::dup2(out[1], STDOUT_FILENO);
      ::close(in[0]), ::close(in[1]), ::close(out[0]), ::close(out[1]);
      std::vector<char*> argv{const_cast<char*>(REGRASP_PROGRAM)};
      for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      ::execv(REGRASP_PROGRAM, argv.data());
      ::_exit(127);
    }
    ::close(in[0]), ::close(out[1]);
    to_ = in[1], from_ = out[0];
  }
  ~Coprocess() {
    if (to_ >= 0) ::close(to_);
    ::close(from_);
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
  void write_line(const std::string& text) {
    const std::string l = text + "\n";
    ASSERT_EQ(::write(to_, l.data(), l.size()), static_cast<ssize_t>(l.size()));
  }
  // The next answer line, or "" if none comes within a minute.
  std::string read_line() {
    std::string l;
    for (char c = 0;;) {
      pollfd p{from_, POLLIN, 0};
      if (::poll(&p, 1, 60000) != 1 || ::read(from_, &c, 1) != 1) return "";
      if (c == '\n') return l;
      l += c;
    }
  }
  void close_input() {
    ::close(to_);
    to_ = -1;
  }

 private:
  pid_t pid_ = -1;
  int to_ = -1, from_ = -1;
};

TEST(CheckCommand, EachAnswerIsWrittenBeforeMoreInputComesInAnyThreadCount) {
  for (const char* threads : {"1", "3"}) {
    Coprocess check({"check", "--threads", threads});
    for (int k = 0; k < 3; ++k) {
      check.write_line(R"({"id":")" + std::to_string(k) +
                       R"(","polygon":"P1","radius":{"factor":25},"query":"grasp","grasp":[0.1,0.3,0.6,0.8]})");
      const std::string answer = check.read_line();
      ASSERT_FALSE(answer.empty()) << "no answer to line " << k + 1 << " with --threads " << threads;
      EXPECT_EQ(json::parse(answer)["id"], std::to_string(k));
    }
    check.close_input();
    EXPECT_EQ(check.read_line(), "");
  }
}

TEST(CheckCommand, UsageErrorsAndUnreadableInputExitWith2) {
  EXPECT_EQ(run_regrasp("check /no/such/file.jsonl").status, 2);
  EXPECT_EQ(run_regrasp("check --overlap 1.5", "").status, 2);
  EXPECT_EQ(run_regrasp("check --no-such-flag", "").status, 2);
  const auto unknown = run_regrasp("check --backend quantum", "");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.err.find("\"quantum\" is not a backend"), std::string::npos) << unknown.err;
  EXPECT_EQ(run_regrasp("frobnicate").status, 2);
  EXPECT_EQ(run_regrasp("").status, 2);
}

TEST(Program, VersionAndCommitAreRecordedInTheOutputs) {
  // `regrasp --version`: the version and the commit built from (40 hex digits, "-dirty" when
  // tracked files differed), the same that graph --json and a study file record.
  const auto v = run_regrasp("--version");
  ASSERT_EQ(v.status, 0);
  // (Read by hand: std::regex trips GCC 12's maybe-uninitialized warning under the sanitizers.)
  const std::string prefix = "regrasp ", middle = " (commit ";
  ASSERT_EQ(v.out.rfind(prefix, 0), 0u) << v.out;
  const std::size_t at = v.out.find(middle);
  ASSERT_NE(at, std::string::npos) << v.out;
  const std::string version = v.out.substr(prefix.size(), at - prefix.size());
  const std::string commit = v.out.substr(at + middle.size(), v.out.size() - at - middle.size() - 2);
  EXPECT_EQ(v.out.substr(v.out.size() - 2), ")\n");
  EXPECT_EQ(std::count(version.begin(), version.end(), '.'), 2) << version;
  EXPECT_EQ(version.find_first_not_of("0123456789."), std::string::npos) << version;
  const std::string hex = commit.size() > 40 ? commit.substr(0, 40) : commit;
  EXPECT_TRUE(commit == "unknown" ||
              (hex.size() == 40 && hex.find_first_not_of("0123456789abcdef") == std::string::npos &&
               (commit.size() == 40 || commit.substr(40) == "-dirty")))
      << commit;
  const json graph = json::parse(run_regrasp("graph --grasps 4 --json").out);
  EXPECT_EQ(graph["program"]["version"], version);
  EXPECT_EQ(graph["program"]["commit"], commit);
  const auto dir = test::scratch("version_study");
  ASSERT_EQ(
      run_regrasp(
          "study sampling --polygons P1 --radius-factors 25 --runs 1 --grasps 3 --overlaps 0.9 --no-timing --out " +
          dir.string())
          .status,
      0);
  const std::string raw = test::read_text(dir / "study.jsonl");
  const json header = json::parse(raw.substr(0, raw.find('\n')));
  EXPECT_EQ(header["program"]["commit"], commit);
  EXPECT_NE(test::read_text(dir / "report.md").find("Made by regrasp " + version + " (commit " + commit + ")"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Program, EverySubcommandHasHelp) {
  for (const char* cmd : {"check", "graph", "draw", "reproduce"}) {
    const auto run = run_regrasp(std::string(cmd) + " --help");
    EXPECT_EQ(run.status, 0) << cmd;
    EXPECT_NE(run.out.find(std::string("usage: regrasp ") + cmd), std::string::npos) << run.out;
  }
  EXPECT_EQ(run_regrasp("--help").status, 0);
  // The grasp quality is named where it is given (check's field, draw's picture).
  EXPECT_NE(run_regrasp("check --help").out.find("\"quality\": true"), std::string::npos);
  EXPECT_NE(run_regrasp("draw --help").out.find("certified grasp quality"), std::string::npos);
}

}  // namespace
}  // namespace regrasp
