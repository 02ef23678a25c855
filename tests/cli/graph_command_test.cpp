// End-to-end: `regrasp graph` is deterministic for any thread count, and its edge list recounts;
// `regrasp draw` draws what it is asked and says what the exact backend decides.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <numeric>
#include <set>
#include <sstream>

#include "component_search.hpp"
#include "run_program.hpp"
#include "text_count.hpp"

namespace regrasp {
namespace {

using nlohmann::json;
using test::run_regrasp;

TEST(GraphCommand, IsByteIdenticalAcrossRunsAndThreadCounts) {
  const std::string args = "graph --polygon P1 --radius-factor 25 --seed 7 --json";
  const auto a = run_regrasp(args), b = run_regrasp(args), one = run_regrasp(args + " --threads 1"),
             two = run_regrasp(args + " --threads 2");
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_EQ(a.out, one.out);
  EXPECT_EQ(a.out, two.out);
  const json j = json::parse(a.out);
  for (const char* key : {"attempts_per_grasp", "rejected", "parallel", "sequential", "combined"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* key : {"form_closure", "distance", "both"}) EXPECT_TRUE(j["rejected"].contains(key)) << key;
  for (const char* m : {"parallel", "sequential", "combined"})
    for (const char* key : {"edges", "components", "largest_component", "component_sizes"})
      EXPECT_TRUE(j[m].contains(key)) << m << ' ' << key;
  EXPECT_EQ(j["grasps"], 50);
  // A different seed gives a different graph.
  EXPECT_NE(run_regrasp("graph --polygon P1 --radius-factor 25 --seed 8 --json").out, a.out);
}

TEST(GraphCommand, TheExactBackendBuildsTheSameGraphForAnyThreadCount) {
  const std::string args = "graph --polygon P4 --radius-factor 75 --grasps 14 --seed 2 --json --backend exact";
  const auto one = run_regrasp(args + " --threads 1"), two = run_regrasp(args + " --threads 2");
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_EQ(one.out, two.out);
  EXPECT_EQ(json::parse(one.out)["backend"], "exact");
}

TEST(GraphCommand, EdgeListRecountsToTheReportedStatistics) {
  const auto dir = test::scratch("edges");
  const auto file = (dir / "edges.csv").string();
  const auto run = run_regrasp("graph --polygon P2 --radius-factor 75 --grasps 30 --seed 3 --json --edges " + file);
  ASSERT_EQ(run.status, 0) << run.err;
  const json j = json::parse(run.out);
  std::istringstream in(test::read_text(file));
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "i,j,parallel,sequential,orders");
  std::vector<std::pair<int, int>> par, seq, both;
  std::int64_t orders = 0;
  for (std::string l; std::getline(in, l);) {
    int i, j2, p, s;
    char o[512] = "";
    ASSERT_GE(std::sscanf(l.c_str(), "%d,%d,%d,%d,%511[0-9 ]", &i, &j2, &p, &s, o), 4) << l;
    ASSERT_LT(i, j2);
    if (p) par.emplace_back(i, j2);
    if (s) seq.emplace_back(i, j2);
    both.emplace_back(i, j2);
    std::istringstream os(o);
    std::int64_t here = 0;
    for (std::string w; os >> w;) {
      ++here;
      EXPECT_EQ(w.size(), 4u);
    }
    EXPECT_EQ(here > 0, s == 1) << l;
    orders += here;
  }
  EXPECT_EQ(j["parallel"]["edges"], par.size());
  EXPECT_EQ(j["sequential"]["edges"], seq.size());
  EXPECT_EQ(j["combined"]["edges"], both.size());
  EXPECT_EQ(j["parallel"]["component_sizes"].get<std::vector<std::int64_t>>(), test::component_sizes(30, par));
  EXPECT_EQ(j["sequential"]["component_sizes"].get<std::vector<std::int64_t>>(), test::component_sizes(30, seq));
  EXPECT_EQ(j["combined"]["component_sizes"].get<std::vector<std::int64_t>>(), test::component_sizes(30, both));
  EXPECT_EQ(j["combined"]["largest_component"], test::component_sizes(30, both).front());
  EXPECT_EQ(j["combined"]["components"], test::component_sizes(30, both).size());
  if (!seq.empty()) {
    EXPECT_DOUBLE_EQ(j["sequential"]["valid_orders_per_edge"].get<double>(),
                     static_cast<double>(orders) / static_cast<double>(seq.size()));
  }
  std::filesystem::remove_all(dir);
}

TEST(GraphCommand, PrintsAReadableTableByDefault) {
  const auto run = run_regrasp("graph --polygon P3 --grasps 10 --seed 1");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("attempts per grasp"), std::string::npos);
  EXPECT_NE(run.out.find("parallel"), std::string::npos);
  EXPECT_NE(run.out.find("combined"), std::string::npos);
}

TEST(GraphCommand, BadOptionsAreUsageErrorsAndABadPolygonFileIsAValidationError) {
  EXPECT_EQ(run_regrasp("graph --polygon P7").status, 2);
  EXPECT_EQ(run_regrasp("graph --radius 1 --radius-factor 25").status, 2);
  EXPECT_EQ(run_regrasp("graph --grasps 0").status, 2);
  EXPECT_EQ(run_regrasp("graph --interpolation sideways").status, 2);
  const auto dir = test::scratch("badpoly");
  std::ofstream(dir / "bowtie.json") << "[[0,0],[2,2],[2,0],[0,2]]";
  const auto bowtie = run_regrasp("graph --polygon " + (dir / "bowtie.json").string());
  EXPECT_EQ(bowtie.status, 1);
  EXPECT_NE(bowtie.err.find("edges 0 and 2 cross or touch"), std::string::npos) << bowtie.err;
  // A simple dart is a polygon: the exact backend builds its graph on Γ (docs/library.md).
  std::ofstream(dir / "dart.json") << "[[0,0],[4,0],[2,1],[2,4]]";
  const auto dart = run_regrasp("graph --polygon " + (dir / "dart.json").string());
  EXPECT_EQ(dart.status, 0) << dart.err;
  EXPECT_NE(dart.out.find("parallel"), std::string::npos) << dart.out;
  std::filesystem::remove_all(dir);
}

TEST(DrawCommand, WritesAnSvgWithFingersAndTracks) {
  const auto dir = test::scratch("draw");
  const auto file = (dir / "g.svg").string();
  const auto run = run_regrasp("draw --polygon P1 --grasp 0.05,0.3,0.55,0.8 --to 0.07,0.32,0.57,0.82 --out " + file);
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string svg = test::read_text(file);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_NE(svg.find("origin (s = 0)"), std::string::npos);
  EXPECT_EQ(std::count(svg.begin(), svg.end(), '\n') > 10, true);
  for (int i = 0; i < 4; ++i) EXPECT_NE(svg.find("finger " + std::to_string(i)), std::string::npos);
  EXPECT_NE(svg.find("<polyline"), std::string::npos);  // the tracks
  EXPECT_EQ(run_regrasp("draw --to 0.1,0.2,0.3,0.4").status, 2);
  EXPECT_EQ(run_regrasp("draw --grasp 0.1,0.2,0.3").status, 2);
  std::filesystem::remove_all(dir);
}

// On a simple polygon the picture marks Γ's notches, and a finger exactly at the origin's notch
// shows both its contacts' normals: the L listed from its reflex vertex (1, 1) at r = 1/5, whose
// origin is the notch (1.2, 1.2) (the grasp of NotchState's tests, valid only with both).
TEST(DrawCommand, MarksNotchesAndBothContactsOfAFingerAtOne) {
  const auto dir = test::scratch("draw_notch");
  std::ofstream(dir / "l.json") << "[[1,1],[1,3],[0,3],[0,0],[4,0],[4,1]]";
  const auto file = (dir / "l.svg").string();
  const std::string polygon = "draw --polygon " + (dir / "l.json").string() + " --radius 1/5 ";
  const auto run = run_regrasp(polygon + "--grasp 0,0.2773,0.4329,0.6457 --out " + file);
  ASSERT_EQ(run.status, 0) << run.err;
  // With both of finger 0's contacts counted: the grasp quality of QualityOfTheL's brute force.
  EXPECT_EQ(run.out.rfind("l, r = 1/5: exact: valid; grasp quality ε = 0.1725", 0), 0u) << run.out;
  const std::string svg = test::read_text(file);
  EXPECT_NE(svg.find("notch 0: touches edge 5 and edge 0"), std::string::npos) << svg;
  std::size_t normals = 0;
  for (std::size_t at = svg.find("<line"); at != std::string::npos; at = svg.find("<line", at + 1)) ++normals;
  EXPECT_EQ(normals, 5u);  // finger 0's two contacts, one each for the others
  // The left-side finger lower, at y ≈ 0.36 (below 6/5, NotchState.ALossNamesBothContactsAndTheSeparatingPair):
  // the caption names the separating pair.
  const auto lost = run_regrasp(polygon + "--grasp 0,0.4,0.4329,0.6457 --out " + file);
  EXPECT_EQ(lost.out,
            "l, r = 1/5: exact: invalid: not form closure (wrenches 0 and 1 separate); grasp quality ε = 0 (no form "
            "closure)\n");
  // A convex polygon has no notch to mark.
  ASSERT_EQ(run_regrasp("draw --polygon P1 --grasp 0.05,0.3,0.55,0.8 --out " + file).status, 0);
  EXPECT_EQ(test::read_text(file).find("class=\"notch\""), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(DrawCommand, SaysTheVerdictAndMarksAnInvalidRegraspsWitness) {
  const auto dir = test::scratch("draw_verdict");
  const auto file = (dir / "w.svg").string();
  // Every finger half-way round P1: the exact backend's witness, as `check` gives it.
  const auto run = run_regrasp("draw --polygon P1 --grasp 0.1,0.3,0.55,0.8 --to 0.6,0.85,0.1,0.35 --out " + file);
  ASSERT_EQ(run.status, 0) << run.err;
  const auto check = run_regrasp(
      "check",
      R"({"query":"regrasp","polygon":"P1","radius":{"factor":25},"method":"parallel","from":[0.1,0.3,0.55,0.8],"to":[0.6,0.85,0.1,0.35]})"
      "\n");
  const nlohmann::json witness = nlohmann::json::parse(check.lines().at(0))["witness"];
  char t[32];
  std::snprintf(t, sizeof t, "t = %.6g", witness["t"].get<double>());
  const std::string expected =
      "P1, r = d/25, parallel regrasp (shortest): exact: invalid: form closure fails (cofactor " +
      std::to_string(witness["cofactor"].get<int>()) + ") at stage 0, " + t +
      " (red); least grasp quality ε = 0: form closure is lost\n";
  EXPECT_EQ(run.out, expected);
  const std::string svg = test::read_text(file);
  EXPECT_NE(svg.find(">exact: invalid: form closure fails"), std::string::npos);
  std::size_t marks = 0;
  for (std::size_t at = svg.find("at the witness:"); at != std::string::npos; at = svg.find("at the witness:", at + 1))
    ++marks;
  EXPECT_EQ(marks, 4u);
  // The failing cofactor's finger ringed, the fingers numbered (the grasp's and the witness's),
  // and a legend that says what the ring is.
  const std::string cofactor = std::to_string(witness["cofactor"].get<int>());
  EXPECT_NE(svg.find("<title>cofactor " + cofactor + " (the wrenches of the other fingers)"), std::string::npos);
  std::size_t numbers = 0;
  for (std::size_t at = svg.find("class=\"finger-number\""); at != std::string::npos;
       at = svg.find("class=\"finger-number\"", at + 1))
    ++numbers;
  EXPECT_EQ(numbers, 8u);
  EXPECT_NE(svg.find("ringed finger i: cofactor i"), std::string::npos);
  // A valid regrasp: the verdict and its least grasp quality, reached at the start (cli.md's
  // example), whose fingers are drawn dashed orange; an invalid grasp: its failing condition; with
  // the SVG on stdout the line goes to stderr.
  const auto valid =
      run_regrasp("draw --polygon P1 --grasp 0.03,0.30,0.52,0.74 --to 0.08,0.34,0.55,0.80 --out " + file);
  EXPECT_EQ(valid.out,
            "P1, r = d/25, parallel regrasp (shortest): exact: valid; least grasp quality ε = 0.0498137 (certified "
            "within [0.0498137, 0.0498138]) at stage 0, t = 0 (orange)\n");
  const std::string drawn = test::read_text(file);
  EXPECT_EQ(drawn.find("at the witness"), std::string::npos);
  EXPECT_EQ(test::count(drawn, "class=\"weakest\""), 4u);
  EXPECT_NE(drawn.find("orange dashed outlines: the fingers where the least grasp quality is reached"),
            std::string::npos);
  const auto grasp = run_regrasp("draw --polygon P1 --grasp 0.1,0.11,0.55,0.8");
  EXPECT_EQ(grasp.out.rfind("<svg", 0), 0u);
  EXPECT_NE(grasp.err.find("P1, r = d/25: exact: invalid: "), std::string::npos) << grasp.err;
  std::filesystem::remove_all(dir);
}

TEST(DrawCommand, DrawsABodyInAWorkspaceWithTheExactCollisionAnswer) {
  const auto free =
      run_regrasp("draw --polygon P1 --environment narrow_passage --grasp 0.05,0.3,0.55,0.8 --placement 20,20,0");
  ASSERT_EQ(free.status, 0) << free.err;
  EXPECT_NE(free.out.find("<svg"), std::string::npos);
  EXPECT_NE(free.out.find("obstacle 1"), std::string::npos);  // both walls drawn
  EXPECT_NE(free.out.find("exact: collision-free"), std::string::npos);
  // In the lower wall (x 49-51, y 0-13.75).
  const auto hit =
      run_regrasp("draw --polygon P1 --environment narrow_passage --grasp 0.05,0.3,0.55,0.8 --placement 50,8,0");
  ASSERT_EQ(hit.status, 0) << hit.err;
  EXPECT_NE(hit.out.find("exact: collides with obstacle 0"), std::string::npos);
  // A body that is not convex among non-convex walls (`slot`): the upright L in the left room is
  // free; with its vertex mean at (13.5, 14.5) its foot, standing on end at x 13.83-14.83 and
  // y 12.83-16.83, crosses the upper wall's shelf (x 13-18.5, y 14-15).
  const std::string l = "draw --polygon L --environment slot --grasp 0.091,0.3959,0.6883,0.9931 --placement ";
  const auto l_free = run_regrasp(l + "8,13,1.5707963267948966");
  ASSERT_EQ(l_free.status, 0) << l_free.err;
  EXPECT_NE(l_free.out.find("obstacle 2"), std::string::npos);  // the cup drawn too
  EXPECT_NE(l_free.out.find("exact: collision-free"), std::string::npos);
  const auto l_hit = run_regrasp(l + "13.5,14.5,1.5707963267948966");
  ASSERT_EQ(l_hit.status, 0) << l_hit.err;
  EXPECT_NE(l_hit.out.find("exact: collides with obstacle 1"), std::string::npos) << l_hit.out.substr(0, 600);
  // Bad names are usage errors; a bad environment file is a validation error naming the obstacle.
  EXPECT_EQ(run_regrasp("draw --environment nowhere").status, 2);
  EXPECT_EQ(run_regrasp("draw --environment open --placement 1,2").status, 2);
  const auto dir = test::scratch("bad_env");
  {
    std::ofstream(dir / "bad.json")
        << R"({"bounds": [[0, 0], [10, 10]], "obstacles": [[[1, 1], [3, 3], [3, 1], [1, 3]]]})";
  }
  const auto bad = run_regrasp("draw --environment " + (dir / "bad.json").string());
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("obstacles[0]: edges 0 and 2 cross"), std::string::npos) << bad.err;
  std::filesystem::remove_all(dir);
}

TEST(RoadmapCommand, BuildsEveryMethodOnTheSameNodesWhateverTheThreadCount) {
  const std::string args =
      "roadmap --polygon P4 --grasps 10 --nodes 10 --environment open --sd 0.5 --methods Sp,Mp,Cs --json --seed 4";
  const auto one = run_regrasp(args + " --threads 1");
  const auto two = run_regrasp(args + " --threads 2");
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_EQ(one.out, two.out);
  const auto j = nlohmann::json::parse(one.out);
  ASSERT_EQ(j.at("roadmaps").size(), 3u);
  for (const auto& r : j.at("roadmaps")) {
    EXPECT_EQ(r.at("nodes"), 10);
    EXPECT_EQ(r.at("attempts"), 45);
    EXPECT_EQ(r.at("attempts").get<int>(), r.at("edges").get<int>() + r.at("collisions").get<int>() +
                                               r.at("not_adjacent").get<int>() + r.at("undecided").get<int>());
    EXPECT_EQ(r.at("placement_draws"), j.at("roadmaps")[0].at("placement_draws"));  // the same nodes
  }
  EXPECT_EQ(j.at("roadmaps")[2].at("method"), "Cs");
  const auto bad = run_regrasp("roadmap --methods Xp");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--methods"), std::string::npos);
  EXPECT_EQ(run_regrasp("roadmap --sd 0").status, 2);
  EXPECT_EQ(run_regrasp("roadmap --neighbourhood everyone").status, 2);
  // Thesis §5.2 as options: the same nodes, never fewer edges, the settings echoed.
  const auto more = run_regrasp(args + " --regrasps 3 --grasp-choice first-connection");
  ASSERT_EQ(more.status, 0) << more.err;
  const auto k = nlohmann::json::parse(more.out);
  EXPECT_EQ(k.at("max_regrasps"), 3);
  EXPECT_EQ(k.at("grasp_choice"), "first-connection");
  for (std::size_t m = 0; m < 3; ++m)
    EXPECT_EQ(k.at("roadmaps")[m].at("placement_draws"), j.at("roadmaps")[m].at("placement_draws"));
  EXPECT_EQ(run_regrasp("roadmap --regrasps 0").status, 2);
  EXPECT_EQ(run_regrasp("roadmap --grasp-choice best").status, 2);
}

TEST(RoadmapCommand, TheFullExportJoinsNodesEdgesAndTheGraspGraphsEdges) {
  const auto run =
      run_regrasp("roadmap --backend sampled --polygon P1 --grasps 12 --nodes 12 --methods Sp,Ms --json --full");
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::json r = nlohmann::json::parse(run.out);
  const nlohmann::json& graph = r["grasp_graph"];
  ASSERT_EQ(graph["grasp_list"].size(), 12u);
  // The grasp graph's edges by method, as (i, j) with i < j.
  std::set<std::pair<int, int>> parallel, sequential;
  for (const auto& e : graph["edge_list"]) {
    const std::pair<int, int> ij{e["i"].get<int>(), e["j"].get<int>()};
    if (e["parallel"].get<bool>()) parallel.insert(ij);
    if (e["sequential"].get<bool>()) sequential.insert(ij);
  }
  for (const auto& map : r["roadmaps"]) {
    const bool sequential_method = map["method"] == "Ms";
    ASSERT_EQ(map["edge_list"].size(), map["edges"].get<std::size_t>());
    ASSERT_EQ(map["node_list"].size(), map["nodes"].get<std::size_t>());
    for (const auto& e : map["edge_list"]) {
      // The hops lead from node a's grasp to node b's, each along a grasp-graph edge of the method.
      int grasp = map["node_list"][e["a"].get<std::size_t>()]["grasp"].get<int>();
      for (const auto& h : e["regrasps"]) {
        EXPECT_EQ(h["from"].get<int>(), grasp);
        const int to = h["to"].get<int>();
        const std::pair<int, int> ij{std::min(grasp, to), std::max(grasp, to)};
        EXPECT_TRUE((sequential_method ? sequential : parallel).count(ij)) << h.dump();
        EXPECT_EQ(h["order"].is_null(), !sequential_method);
        grasp = to;
      }
      EXPECT_EQ(grasp, map["node_list"][e["b"].get<std::size_t>()]["grasp"].get<int>()) << e.dump();
      EXPECT_EQ(e["regrasp_at"].is_null(), e["regrasps"].empty()) << e.dump();
    }
  }
  EXPECT_EQ(run_regrasp("roadmap --full").status, 2);
}

TEST(PlanCommand, FindsAPathAsStepsThatJoinUpAndDrawsIt) {
  const auto dir = test::scratch("plan");
  const std::string base =
      "plan --polygon P1 --environment open --nodes 30 --sd 0.5 --start-grasp 0.05,0.3,0.55,0.8 "
      "--goal-grasp 0.06,0.32,0.56,0.82 --start 30,60,0";
  const auto run = run_regrasp(base + " --goal 170,60,1 --svg " + (dir / "plan.svg").string());
  ASSERT_EQ(run.status, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  ASSERT_TRUE(j.at("found").get<bool>());
  const auto& steps = j.at("steps");
  ASSERT_FALSE(steps.empty());
  EXPECT_GE(j.at("regrasps").get<int>(), 1);  // the grasps differ
  // Consecutive steps join: where one ends (a move's "to", a regrasp's "at"), the next begins.
  auto end_of = [](const nlohmann::json& s) { return s.contains("at") ? s.at("at") : s.at("to"); };
  auto start_of = [](const nlohmann::json& s) { return s.contains("at") ? s.at("at") : s.at("from"); };
  EXPECT_EQ(start_of(steps.front()), nlohmann::json({30, 60, 0}));
  EXPECT_EQ(end_of(steps.back()), nlohmann::json({170, 60, 1}));
  for (std::size_t k = 1; k < steps.size(); ++k) EXPECT_EQ(start_of(steps[k]), end_of(steps[k - 1])) << k;
  const std::string svg = test::read_text(dir / "plan.svg");
  EXPECT_NE(svg.find("path with"), std::string::npos);
  EXPECT_NE(svg.find("<polyline"), std::string::npos);
  // A goal inside an obstacle (open's triangle) is refused as invalid input; a missing goal is usage.
  const auto inside = run_regrasp(base + " --goal 47,35,0");
  EXPECT_EQ(inside.status, 1);
  EXPECT_NE(inside.err.find("goal: the body is not collision-free"), std::string::npos) << inside.err;
  EXPECT_EQ(run_regrasp(base).status, 2);
  std::filesystem::remove_all(dir);
}

TEST(PlanCommand, AnswersQueriesOnASavedRoadmapAsIfItWereBuilt) {
  const auto dir = test::scratch("saved_roadmap");
  const std::string file = (dir / "map.json").string();
  const std::string build = "--backend sampled --environment narrow_passage --nodes 80 --grasps 20";
  ASSERT_EQ(run_regrasp("roadmap " + build + " --methods Mp --out " + file).status, 0);
  EXPECT_EQ(run_regrasp("roadmap " + build + " --out " + file).status, 2);  // several methods
  const std::string query =
      "--start 15,20,0 --goal 85,20,0 --start-grasp 0.1654,0.3491,0.5813,0.6663 "
      "--goal-grasp 0.1654,0.3491,0.5813,0.6663";
  const auto built = run_regrasp("plan " + build + " --method Mp " + query);
  const auto loaded = run_regrasp("plan --roadmap " + file + " " + query);
  ASSERT_EQ(built.status, 0) << built.err;
  ASSERT_EQ(loaded.status, 0) << loaded.err;
  EXPECT_EQ(loaded.out, built.out);  // the same path, step for step
  // Several queries in one run: each line answered as the single query is, errors by line.
  std::ofstream(dir / "q.jsonl")
      << R"({"id":"a","start":[15,20,0],"goal":[85,20,0],"start_grasp":[0.1654,0.3491,0.5813,0.6663],"goal_grasp":[0.1654,0.3491,0.5813,0.6663]})"
      << "\n"
      << R"({"id":"b","start":[15,20,0],"goal":[85,20,0],"start_grasp":[0.1,0.11,0.5,0.7],"goal_grasp":[0.1654,0.3491,0.5813,0.6663]})"
      << "\n{\"id\":\"c\",\"colour\":1}\n";
  const auto many = run_regrasp("plan --roadmap " + file + " --queries " + (dir / "q.jsonl").string());
  EXPECT_EQ(many.status, 1);
  const auto lines = many.lines();
  ASSERT_EQ(lines.size(), 3u) << many.out;
  nlohmann::json first = nlohmann::json::parse(lines[0]);
  EXPECT_EQ(first["id"], "a");
  first.erase("id");
  EXPECT_EQ(first, nlohmann::json::parse(built.out));
  EXPECT_EQ(nlohmann::json::parse(lines[1])["error"],
            "line 2: start_grasp: not a valid grasp (form closure and fingers apart) for the sampled backend");
  EXPECT_EQ(nlohmann::json::parse(lines[2])["error"], "line 3: unknown field \"colour\"");
  // The line loop of `check`: its limits and per-line errors, the queries read from stdin too.
  const std::string good =
      R"({"id":"a","start":[15,20,0],"goal":[85,20,0],"start_grasp":[0.1654,0.3491,0.5813,0.6663],"goal_grasp":[0.1654,0.3491,0.5813,0.6663]})";
  const auto limited =
      run_regrasp("plan --roadmap " + file + " --queries - --max-line-bytes 200",
                  good + "\n" + R"({"id":"long","start":[15,20,0)" + std::string(300, ' ') + "]}\n" +
                      R"({"id":"wide","start":[1,2,3,4,5,6,7,8,9]})" + "\n" + R"({"id":7})" + "\n[1,\n");
  EXPECT_EQ(limited.status, 1);
  const auto answers = limited.lines();
  ASSERT_EQ(answers.size(), 5u) << limited.out;
  EXPECT_EQ(nlohmann::json::parse(answers[0]), nlohmann::json::parse(lines[0]));
  EXPECT_EQ(nlohmann::json::parse(answers[1]),
            (nlohmann::json{{"id", nullptr}, {"error", "line 2: longer than 200 bytes (--max-line-bytes)"}}));
  EXPECT_EQ(nlohmann::json::parse(answers[2]),
            (nlohmann::json{{"id", nullptr}, {"error", "line 3: start: an array of more than 8 entries"}}));
  EXPECT_EQ(nlohmann::json::parse(answers[3]),
            (nlohmann::json{{"id", nullptr}, {"error", "line 4: id: expected a string"}}));
  EXPECT_EQ(nlohmann::json::parse(answers[4])["id"], nullptr);
  EXPECT_EQ(nlohmann::json::parse(answers[4])["error"].get<std::string>().rfind("line 5: ", 0), 0u);
  EXPECT_EQ(run_regrasp("plan --roadmap " + file + " --queries " + (dir / "missing.jsonl").string()).status, 2);
  // The file fixes the problem and the roadmap: options that would change them are refused.
  EXPECT_EQ(run_regrasp("plan --roadmap " + file + " --polygon P2 " + query).status, 2);
  EXPECT_EQ(run_regrasp("plan --roadmap " + file + " --queries " + (dir / "q.jsonl").string() + " --svg x.svg").status,
            2);
  // A tampered file is refused naming the field, not followed (a hop to grasp 99999999 crashed).
  nlohmann::json tampered = nlohmann::json::parse(test::read_text(file));
  tampered["roadmap"]["edge_list"].push_back(
      {{"a", 0},
       {"b", 1},
       {"regrasps", {{{"from", 99999999}, {"to", 1}, {"mapping", {0, 1, 2, 3}}, {"order", nullptr}}}},
       {"regrasp_at", nullptr}});
  std::ofstream(dir / "tampered.json") << tampered.dump();
  const auto hop = run_regrasp("plan --roadmap " + (dir / "tampered.json").string() + " " + query);
  EXPECT_EQ(hop.status, 1);
  EXPECT_NE(hop.err.find("roadmap.edge_list.regrasps.from: 99999999 is not in"), std::string::npos) << hop.err;
  std::ofstream(dir / "not.json") << "{\"format\": \"something else\"}";
  const auto bad = run_regrasp("plan --roadmap " + (dir / "not.json").string() + " " + query);
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("not a roadmap file"), std::string::npos) << bad.err;
  std::filesystem::remove_all(dir);
}

// The narrow-passage query of docs/roadmaps.md: the start and goal grasp is too wide to cross the
// gap level in any orientation (tests/unit/plan/narrow_passage_test.cpp); the path found regrasps
// before the wall, crosses it with another grasp and regrasps back.
TEST(PlanCommand, CrossesTheNarrowPassageWithAnotherGrasp) {
  const std::string grasp = "0.1654,0.3491,0.5813,0.6663";
  const auto dir = test::scratch("plan_passage");
  const auto run = run_regrasp("plan --backend sampled --start 15,20,0 --goal 85,20,0 --start-grasp " + grasp +
                               " --goal-grasp " + grasp + " --animate " + (dir / "path.svg").string());
  ASSERT_EQ(run.status, 0) << run.err;
  // The animation: one frame group per state, each switched on in turn, over and over.
  const std::string svg = test::read_text(dir / "path.svg");
  const auto frames = [&] {
    std::size_t n = 0;
    for (auto at = svg.find("<animate "); at != std::string::npos; at = svg.find("<animate ", at + 1)) ++n;
    return n;
  }();
  EXPECT_GT(frames, 100u);
  EXPECT_NE(svg.find("repeatCount=\"indefinite\""), std::string::npos);
  std::filesystem::remove_all(dir);
  const auto j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j.at("environment"), "narrow_passage");
  EXPECT_EQ(j.at("roadmap").at("nodes"), 200);
  ASSERT_TRUE(j.at("found").get<bool>());
  EXPECT_GE(j.at("regrasps").get<int>(), 2);
  int crossings = 0;
  for (const auto& s : j.at("steps")) {
    if (s.at("kind") != "move") continue;
    const double x0 = s.at("from")[0], x1 = s.at("to")[0];
    if (std::min(x0, x1) < 49 && std::max(x0, x1) > 51) {
      ++crossings;
      EXPECT_NE(s.at("grasp"), nlohmann::json::parse("[" + grasp + "]"));
    }
  }
  EXPECT_EQ(crossings, 1);
  // Regrasps say how the fingers map: a permutation of 0-3.
  for (const auto& s : j.at("steps"))
    if (s.at("kind") == "regrasp") {
      auto m = s.at("mapping").get<std::vector<int>>();
      std::sort(m.begin(), m.end());
      EXPECT_EQ(m, (std::vector<int>{0, 1, 2, 3}));
    }
}

// The L (not convex) from upright in the left room of `slot` to the right room (the README's
// plan). Upright it cannot cross without turning, and with the start grasp it cannot cross at
// all (tests/unit/plan/slot_test.cpp), so the path turns, leaves the start grasp and comes back
// to it (two regrasps at least); exactly one move crosses the wall, with another grasp; every
// move of the path, asked again as a `move` query of the exact backend in the slot's own
// environment, is valid.
TEST(PlanCommand, TurnsTheLThroughTheSlotBetweenNonConvexWalls) {
  const std::string grasp = "0.091,0.3959,0.6883,0.9931";
  const auto run = run_regrasp(
      "plan --polygon L --environment slot --start 8,13,1.5707963267948966 --goal 32,12,0 "
      "--start-grasp " +
      grasp + " --goal-grasp " + grasp);
  ASSERT_EQ(run.status, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  ASSERT_TRUE(j.at("found").get<bool>()) << run.out;
  EXPECT_GE(j.at("regrasps").get<int>(), 2);
  std::ifstream in(std::string(REGRASP_SOURCE_DIR) + "/examples/data/environments/slot.json");
  const nlohmann::json slot = nlohmann::json::parse(in);
  const nlohmann::json environment{{"bounds", slot.at("bounds")}, {"obstacles", slot.at("obstacles")}};
  int crossings = 0;
  bool turns = false;
  std::string queries;
  for (const auto& s : j.at("steps")) {
    if (s.at("kind") != "move") continue;
    const double x0 = s.at("from")[0], x1 = s.at("to")[0];
    const bool crosses = std::min(x0, x1) < 18.5 && std::max(x0, x1) > 21.5;
    crossings += crosses;
    if (crosses) {
      EXPECT_NE(s.at("grasp"), nlohmann::json::parse("[" + grasp + "]"));
    }
    turns |= s.at("from")[2] != s.at("to")[2];
    queries += nlohmann::json{{"query", "move"},
                              {"polygon", nlohmann::json::parse("[[0,0],[4,0],[4,1],[1,1],[1,3],[0,3]]")},
                              {"radius", {{"factor", 25}}},
                              {"grasp", s.at("grasp")},
                              {"environment", environment},
                              {"from", s.at("from")},
                              {"to", s.at("to")}}
                   .dump() +
               "\n";
  }
  EXPECT_EQ(crossings, 1);
  EXPECT_TRUE(turns);
  const auto checked = run_regrasp("check", queries);
  ASSERT_EQ(checked.status, 0) << checked.err;
  std::istringstream lines(checked.out);
  int answers = 0;
  for (std::string line; std::getline(lines, line); ++answers)
    EXPECT_EQ(nlohmann::json::parse(line).at("verdict"), "valid") << line;
  EXPECT_GE(answers, 2);
}

TEST(ReproduceCommand, WritesTheThreeTablesWithBothBackendsBesideTheThesisNumbers) {
  const auto dir = test::scratch("reproduce");
  const auto run = run_regrasp("reproduce --chapters 3 --runs 1 --grasps 8 --polygons P1 --out " + dir.string());
  ASSERT_EQ(run.status, 0) << run.err;
  for (const char* f : {"table_3_1.csv", "table_3_2.csv", "table_3_3.csv", "table_3_1.md", "table_3_2.md",
                        "table_3_3.md", "report.md", "comparison.md"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  // The thesis's P1 figures stand beside ours: Table 3.1 attempts 23.28 (d/25), Table 3.2
  // parallel edges 683.28 (d/25, o = 0.80), Table 3.3 largest component 49.12.
  const std::string t31 = test::read_text(dir / "table_3_1.csv"), t32 = test::read_text(dir / "table_3_2.csv"),
                    t33 = test::read_text(dir / "table_3_3.csv");
  EXPECT_NE(t31.find("23.28"), std::string::npos);
  EXPECT_NE(t32.find("683.28"), std::string::npos);
  EXPECT_NE(t33.find("49.12"), std::string::npos);
  // Tidy CSV, a value a row, both backends beside the thesis; the Markdown side by side.
  for (const std::string* t : {&t31, &t32, &t33})
    EXPECT_NE(t->substr(0, t->find('\n')).find(",quantity,source,value"), std::string::npos) << *t;
  EXPECT_NE(t31.find("P1,d/25,draws per valid grasp,thesis,23.28\n"), std::string::npos) << t31;
  EXPECT_NE(t31.find("P1,d/25,draws per valid grasp,exact,"), std::string::npos) << t31;
  EXPECT_NE(t32.find("P1,d/25,parallel,edges (o = 0.95),sampled,"), std::string::npos) << t32;
  EXPECT_NE(t32.find("P1,d/25,parallel,edges,exact,"), std::string::npos) << t32;
  EXPECT_NE(test::read_text(dir / "table_3_2.md").find("sampled o=0.95"), std::string::npos);
  EXPECT_NE(test::read_text(dir / "report.md").find("## Table 3.2"), std::string::npos);
  const std::string comparison = test::read_text(dir / "comparison.md");
  EXPECT_NE(comparison.find("twice the edges"), std::string::npos);
  EXPECT_NE(comparison.find("Smaller fingers"), std::string::npos);
  EXPECT_NE(comparison.find("overlap"), std::string::npos);
  // The tables do not depend on the thread count (no times in them).
  const auto again = test::scratch("reproduce_again");
  ASSERT_EQ(run_regrasp("reproduce --chapters 3 --runs 1 --grasps 8 --polygons P1 --threads 1 --out " + again.string())
                .status,
            0);
  for (const char* f : {"table_3_1.csv", "table_3_2.csv", "table_3_3.csv", "report.md", "comparison.md"})
    EXPECT_EQ(test::read_text(dir / f), test::read_text(again / f)) << f;
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(again);
}

// Chapter 4 for P3 only (Table 4.1, Table 4.5's P3 column), one run with both backends beside
// the thesis's numbers. (The §5.2 variants' roadmaps are tested in roadmap_test.cpp; measuring them here
// would take minutes.)
TEST(ReproduceCommand, WritesTheRoadmapTablesBesideTheThesisNumbers) {
  const auto dir = test::scratch("reproduce4");
  const auto run = run_regrasp(
      "reproduce --chapters 4 --runs 1 --exact-runs 1 --improvement-runs 0 --grasps 8 "
      "--polygons P3 --threads 2 --out " +
      dir.string());
  ASSERT_EQ(run.status, 0) << run.err;
  for (const char* f : {"table_4_1.md", "table_4_2.csv", "table_4_3.md", "table_4_4.csv", "table_4_5.csv",
                        "chapter4.md", "comparison_chapter4.md"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  EXPECT_FALSE(std::filesystem::exists(dir / "table_3_1.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "table_5_2.csv"));
  // Table 4.5 (tidy CSV, a value a row): the other polygons were not asked for, so only the
  // thesis's numbers stand there (P1's 200.56 edges for Sp), ours empty; P3's 135.88 has ours
  // beside it (sampled, exact).
  const std::string t45 = test::read_text(dir / "table_4_5.csv");
  EXPECT_EQ(t45.rfind("method,quantity,source,value\n", 0), 0u) << t45;
  EXPECT_NE(t45.find("Sp,P1 edges,thesis,200.56\nSp,P1 edges,sampled,\nSp,P1 edges,exact,\n"), std::string::npos)
      << t45;
  EXPECT_NE(t45.find("Sp,P3 edges,thesis,135.88\nSp,P3 edges,sampled,"), std::string::npos) << t45;
  EXPECT_EQ(t45.find("Sp,P3 edges,sampled,\n"), std::string::npos) << t45;
  EXPECT_EQ(t45.find("Sp,P3 edges,exact,\n"), std::string::npos) << t45;
  EXPECT_NE(test::read_text(dir / "table_4_1.csv").find("Sp,edges (sd 0.1),thesis,135.88\n"), std::string::npos);
  EXPECT_NE(test::read_text(dir / "table_4_1.md").find("| thesis: edges (sd 0.1) | sampled | exact |"),
            std::string::npos);
  const std::string compared = test::read_text(dir / "comparison_chapter4.md");
  EXPECT_NE(compared.find("about twice the edges"), std::string::npos);
  EXPECT_NE(compared.find("Sampling the regrasps"), std::string::npos);
  // Byte-identical on one thread.
  const auto again = test::scratch("reproduce4_again");
  ASSERT_EQ(run_regrasp("reproduce --chapters 4 --runs 1 --exact-runs 1 --improvement-runs 0 --grasps 8 --polygons P3 "
                        "--threads 1 --out " +
                        again.string())
                .status,
            0);
  for (const char* f : {"table_4_1.csv", "table_4_2.csv", "table_4_3.csv", "table_4_4.csv", "table_4_5.csv",
                        "chapter4.md", "comparison_chapter4.md"})
    EXPECT_EQ(test::read_text(dir / f), test::read_text(again / f)) << f;
  std::filesystem::remove_all(again);
  EXPECT_EQ(run_regrasp("reproduce --chapters 5").status, 2);
  EXPECT_EQ(run_regrasp("reproduce --exact-runs -1").status, 2);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace regrasp
