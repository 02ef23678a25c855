// A saved roadmap read back (io/roadmap_report.hpp): exactly what was written, and every field of
// a tampered file refused with a message naming the file and the field.
#include "regrasp/io/roadmap_report.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "regrasp/io/builtin_data.hpp"
#include "regrasp/io/json_format.hpp"
#include "regrasp/model/input_error.hpp"
#include "regrasp/plan/grasp_graph.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace regrasp {
namespace {

using nlohmann::json;

// A small saved roadmap of P1 among the `open` workspace's bounds: 8 grasps, 6 nodes, M_s with
// up to two regrasps an edge (so that hops carry orders).
class SavedRoadmapFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const Problem problem(*builtin_polygon("P1"), FingerRadius::relative(Rational(25)));
    const sampled::SampledChecker checker(problem, 0.95);
    RandomGraphSpec spec;
    spec.grasps = 8, spec.seed = 3;
    SavedRoadmap s;
    s.graph = build_random_grasp_graph(checker, spec);
    const Environment environment = *builtin_environment("open");
    s.options.nodes = 6, s.options.method = Method::sequential, s.options.regrasps = 2;
    Rng rng = Rng::stream(3, 1);
    s.roadmap = build_roadmap(checker, environment, s.graph, s.options, rng);
    s.polygon = vertices_to_json(problem.polygon.exact_vertices()), s.radius = json{{"factor", "25"}};
    s.polygon_name = "P1", s.radius_label = "d/25", s.backend = "sampled", s.environment_name = "open";
    s.environment = environment_to_json(environment), s.method = "Ss";
    file = saved_roadmap_json(s);
  }
  // The message of reading `tampered` (empty when it is read).
  static std::string refusal(const json& tampered) {
    try {
      (void)saved_roadmap_from_json(tampered, "map.json");
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  std::string refusal(const std::function<void(json&)>& tamper) const {
    json f = file;
    tamper(f);
    return refusal(f);
  }
  json file;
};

TEST_F(SavedRoadmapFile, ReadsBackWhatWasWritten) {
  const SavedRoadmap s = saved_roadmap_from_json(file, "map.json");
  EXPECT_EQ(saved_roadmap_json(s), file);
  ASSERT_EQ(s.roadmap.nodes.size(), 6u);
  EXPECT_EQ(s.options.method, Method::sequential);
}

TEST_F(SavedRoadmapFile, RefusesAHopToAGraspThatIsNotOne) {
  json f = file;
  json hop{{"from", 99999999}, {"to", 1}, {"mapping", {0, 1, 2, 3}}, {"order", {0, 1, 2, 3}}};
  json edge{{"a", 0}, {"b", 1}, {"regrasps", {hop}}, {"regrasp_at", nullptr}};
  f["roadmap"]["edge_list"].push_back(edge);
  EXPECT_EQ(refusal(f), "map.json: roadmap.edge_list.regrasps.from: 99999999 is not in 0–7");
  f["roadmap"]["edge_list"].back()["regrasps"][0]["from"] = 0;
  f["roadmap"]["edge_list"].back()["regrasps"][0]["to"] = -5;
  EXPECT_EQ(refusal(f), "map.json: roadmap.edge_list.regrasps.to: -5 is not in 0–7");
  f["roadmap"]["edge_list"].back()["regrasps"][0]["to"] = 1;
  f["roadmap"]["edge_list"].back()["regrasps"][0]["order"] = {9, 9, 9, 9};
  EXPECT_EQ(refusal(f), "map.json: roadmap.edge_list.regrasps.order: 9 is not in 0–3");
  f["roadmap"]["edge_list"].back()["regrasps"][0]["order"] = {0, 0, 1, 2};
  EXPECT_NE(refusal(f).find("roadmap.edge_list.regrasps.order"), std::string::npos) << refusal(f);
  f["roadmap"]["edge_list"].back()["regrasps"][0]["order"] = nullptr;
  EXPECT_EQ(refusal(f), "map.json: roadmap.edge_list.regrasps.order: expected four finger indices");
  f["roadmap"]["edge_list"].back()["regrasps"][0]["order"] = {3, 2, 1, 0};
  f["roadmap"]["edge_list"].back()["a"] = 1.5;
  EXPECT_EQ(refusal(f), "map.json: roadmap.edge_list.a: expected an integer");
  f["roadmap"]["edge_list"].back()["a"] = 1;
  EXPECT_EQ(refusal(f), "map.json: roadmap.edge_list: an edge joins node 1 to itself");
  f["roadmap"]["edge_list"].back()["a"] = 0;
  EXPECT_EQ(refusal(f), "");
}

TEST_F(SavedRoadmapFile, RefusesUnknownKeysAndMisspelledValues) {
  EXPECT_EQ(refusal([](json& f) { f["colour"] = 1; }).rfind("map.json: the file: unknown key \"colour\"", 0), 0u);
  EXPECT_EQ(refusal([](json& f) { f["options"]["speed"] = 1; }).rfind("map.json: options: unknown key \"speed\"", 0),
            0u);
  EXPECT_EQ(refusal([](json& f) { f["options"]["rotation"] = "Shortest"; }),
            "map.json: options.rotation: \"Shortest\" is not an interpolation; use \"shortest\" or \"direct\"");
  EXPECT_EQ(refusal([](json& f) { f["options"]["nodes"] = -1; }), "map.json: options.nodes: -1 is not in 1–100000");
  EXPECT_EQ(refusal([](json& f) { f["options"]["nodes"] = 7; }),
            "map.json: roadmap.node_list: expected options.nodes = 7 nodes");
  EXPECT_EQ(refusal([](json& f) { f["options"]["sd"] = 0; }), "map.json: options.sd: not a positive finite number");
  EXPECT_EQ(refusal([](json& f) { f["overlap"] = 1; }), "map.json: overlap: not in [0, 1)");
  EXPECT_EQ(refusal([](json& f) { f["backend"] = 5; }), "map.json: backend: expected a string");
  EXPECT_EQ(refusal([](json& f) { f["roadmap"]["node_list"][0]["grasp"] = 8; }),
            "map.json: roadmap.node_list.grasp: 8 is not in 0–7");
  EXPECT_EQ(refusal([](json& f) { f["roadmap"]["stats"]["attempts"] = -1; }),
            "map.json: roadmap.stats.attempts: -1 is not in 0–2147483647");
  EXPECT_EQ(refusal([](json& f) { f["grasp_graph"]["pairs"][0][0] = "banana"; }),
            "map.json: grasp_graph.pairs: \"banana\" is not a verdict");
  EXPECT_EQ(refusal([](json& f) { f["grasp_graph"]["pairs"].erase(0); }),
            "map.json: grasp_graph.pairs: expected 28 pairs for 8 grasps");
  EXPECT_EQ(refusal([](json& f) { f.erase("roadmap"); }), "map.json: missing field \"roadmap\"");
  EXPECT_EQ(refusal([](json& f) { f["options"].erase("sd"); }), "map.json: options: missing field \"sd\"");
}

}  // namespace
}  // namespace regrasp
