// The independent re-checker (tests/recheck/): its own reading of the specification, by hand-
// computed cases, and its verdicts on answers of the exact backend, true and tampered with.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include "recheck.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/io/oracle.hpp"
#include "regrasp/model/input_error.hpp"

namespace regrasp {
namespace {

using nlohmann::json;

// The rectangle [0,4] × [0,2] with r = 1/10 (docs/model.md §2): L = 12 + π/5.
const json kRectangle = json::parse(R"([[0, 0], [4, 0], [4, 2], [0, 2]])");

json regrasp_query(const json& from, const json& to, const char* method, const char* mapping = "given") {
  return {{"polygon", kRectangle}, {"radius", "1/10"}, {"query", "regrasp"}, {"method", method},
          {"from", from},          {"to", to},         {"mapping", mapping}};
}

json exact_answer(const json& query) {
  const exact::ExactBackend backend;
  Oracle oracle(backend);
  return oracle.answer(query);
}

TEST(Recheck, ReadsNumbersExactly) {
  const recheck::Query q =
      recheck::read_query(regrasp_query({0.1, "1/3", "0.25", "-1.5e-2"}, {0, 0, 0, 0}, "parallel"));
  recheck::Q tenth;
  mpq_set_d(tenth.get_mpq_t(), 0.1);
  EXPECT_EQ(q.from[0].s, tenth);  // a JSON double is its binary value, not 1/10
  EXPECT_NE(q.from[0].s, recheck::Q(1, 10));
  EXPECT_EQ(q.from[1].s, recheck::Q(1, 3));
  EXPECT_EQ(q.from[2].s, recheck::Q(1, 4));
  EXPECT_EQ(q.from[3].s, recheck::Q(-3, 200));
  EXPECT_EQ(q.radius, recheck::Q(1, 10));
  EXPECT_FALSE(q.relative);
}

TEST(Recheck, ChoosesTheThesisMappingByItsOwnRules) {
  // Every finger one step round: finger i of the first grasp lands on finger i − 1 of the second
  // with no travel at all, π = (3, 0, 1, 2).
  const json from{"1/10", "3/10", "5/10", "7/10"}, to{"3/10", "5/10", "7/10", "1/10"};
  EXPECT_EQ(recheck::mapping_of(recheck::read_query(regrasp_query(from, to, "parallel", "thesis"))),
            (recheck::Order{3, 0, 1, 2}));
  EXPECT_EQ(recheck::mapping_of(recheck::read_query(regrasp_query(from, to, "parallel"))),
            (recheck::Order{0, 1, 2, 3}));
  // All four move +1/10: every assignment that keeps them in place ties on both keys with the
  // identity, and the lexicographically smallest keeping the cyclic order wins: the identity.
  const json shifted{"2/10", "4/10", "6/10", "8/10"};
  EXPECT_EQ(recheck::mapping_of(recheck::read_query(regrasp_query(from, shifted, "sequential", "thesis"))),
            (recheck::Order{0, 1, 2, 3}));
}

// One finger per edge of the rectangle, by arc length (a quarter arc is π/20 long).
json one_per_edge(double xb, double yr, double xt, double yl) {
  const double q = 3.14159265358979323846 / 20, L = 12 + 4 * q;
  return {xb / L, (4 + q + yr) / L, (6 + 2 * q + 4 - xt) / L, (10 + 3 * q + 2 - yl) / L};
}

TEST(Recheck, AcceptsTheExactBackendsAnswersAndRefusesTamperedOnes) {
  // Valid: small shifts (a certificate); invalid: form closure lost on t ∈ [1/4, 1/2] (a witness).
  const json valid_q = regrasp_query(one_per_edge(1, 1.5, 3, 0.5), one_per_edge(1.2, 1.3, 2.8, 0.7), "parallel");
  const json invalid_q =
      regrasp_query(one_per_edge(1.5, 1.75, 2.5, 0.25), one_per_edge(3.5, 0.25, 0.5, 1.75), "parallel");
  const json valid = exact_answer(valid_q), invalid = exact_answer(invalid_q);
  ASSERT_EQ(valid["verdict"], "valid");
  ASSERT_EQ(invalid["verdict"], "invalid");
  EXPECT_EQ(recheck::check_answer(recheck::read_query(valid_q), valid), "");
  EXPECT_EQ(recheck::check_answer(recheck::read_query(invalid_q), invalid), "");

  json flipped = valid;
  flipped["certificate"]["stages"][0]["cofactor_sign"] = -valid["certificate"]["stages"][0]["cofactor_sign"].get<int>();
  auto says = [](const std::string& why, const char* what) { return why.find(what) != std::string::npos; };
  EXPECT_PRED2(says, recheck::check_answer(recheck::read_query(valid_q), flipped), "does not re-check");
  json gap = valid;
  gap["certificate"]["stages"][0]["ranges"][0][1] = "1/1024";
  EXPECT_PRED2(says, recheck::check_answer(recheck::read_query(valid_q), gap), "stop before t = 1");
  json moved = invalid;
  moved["witness"]["t_exact"] = "0";  // the start is valid
  EXPECT_PRED2(says, recheck::check_answer(recheck::read_query(invalid_q), moved), "witness at stage 0, t = 0");
  json mapped = invalid;
  mapped["mapping"] = {1, 0, 2, 3};
  EXPECT_PRED2(says, recheck::check_answer(recheck::read_query(invalid_q), mapped), "the mapping");
  // A certificate for a motion that fails: the claims cannot re-check.
  json claimed = invalid;
  claimed["verdict"] = "valid";
  claimed["certificate"] = valid["certificate"];
  EXPECT_PRED2(says, recheck::check_answer(recheck::read_query(invalid_q), claimed), "does not re-check");
}

TEST(Recheck, ChecksSequentialAndExactContactAnswers) {
  const json seq_q = regrasp_query(one_per_edge(1, 1.5, 3, 0.5), one_per_edge(1.2, 1.3, 2.8, 0.7), "sequential");
  const json all = exact_answer(seq_q);
  ASSERT_EQ(all["valid_orders"].size(), 24u);
  EXPECT_EQ(recheck::check_answer(recheck::read_query(seq_q), all), "");
  json one = seq_q;
  one["order"] = {2, 0, 3, 1};
  EXPECT_EQ(recheck::check_answer(recheck::read_query(one), exact_answer(one)), "");
  // Exact contacts: fingers 0 and 1 on the bottom edge slide towards each other, x from 1 and
  // 1.6 to 1.2 and 1.4, so their centres end exactly 2r = 0.2 apart (touching: infeasible).
  const json from = json::parse(
      R"([{"edge": 0, "lambda": "1/4"}, {"edge": 0, "lambda": "2/5"}, {"edge": 2, "lambda": "1/4"}, {"edge": 3, "lambda": "1/2"}])");
  const json to = json::parse(
      R"([{"edge": 0, "lambda": "3/10"}, {"edge": 0, "lambda": "7/20"}, {"edge": 2, "lambda": "1/4"}, {"edge": 3, "lambda": "1/2"}])");
  const json contact_q = regrasp_query(from, to, "parallel");
  const json answer = exact_answer(contact_q);
  ASSERT_EQ(answer["verdict"], "invalid");
  EXPECT_EQ(recheck::check_answer(recheck::read_query(contact_q), answer), "");
  const recheck::Query q = recheck::read_query(contact_q);
  // |c_0 − c_1|² − 4r²: 0.6² − 0.04 at t = 0, exactly 0 at t = 1.
  EXPECT_EQ(recheck::exact_contact_conditions(q, std::nullopt, 0, recheck::Q(0))[4], recheck::Q(8, 25));
  EXPECT_EQ(recheck::exact_contact_conditions(q, std::nullopt, 0, recheck::Q(1))[4], 0);
}

// Re-checks the exact answer to every query of a conformance file; how many there were.
int recheck_every_case(const char* file) {
  std::ifstream in(std::string(REGRASP_TEST_DATA) + "/conformance/" + file);
  int checked = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    const json query = json::parse(line);
    EXPECT_EQ(recheck::check_answer(recheck::read_query(query), exact_answer(query)), "") << query.dump();
    ++checked;
  }
  return checked;
}

// Every exact answer to the conformance cases (grasps and regrasps, exact contacts among them)
// re-checks independently.
TEST(Recheck, EveryConformanceAnswerRechecks) { EXPECT_EQ(recheck_every_case("cases.jsonl"), 122); }

// The independent implementation's cases on simple polygons (L, U, flask, star, comb): every
// exact answer re-checks on the checker's own finger locus, from its exact contacts, or along its
// own routes between them.
TEST(Recheck, EveryNonconvexConformanceAnswerRechecks) { EXPECT_EQ(recheck_every_case("nonconvex_cases.jsonl"), 51); }

// Moves among obstacles: every public motion case's exact answer re-checks (witnesses meet their
// targets; certificates' clearances hold and cover [0, 1]).
TEST(Recheck, EveryMotionConformanceAnswerRechecks) {
  std::ifstream in(std::string(REGRASP_TEST_DATA) + "/conformance/motions_cases.jsonl");
  int checked = 0, invalid = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    const json query = json::parse(line);
    const json answer = exact_answer(query);
    EXPECT_EQ(recheck::check_move_answer(query, answer), "") << query.dump();
    invalid += answer["verdict"] == "invalid";
    ++checked;
  }
  EXPECT_EQ(checked, 42);
  EXPECT_EQ(invalid, 24);
}

// A move's answer tampered with is refused: the square [0,2]² (r = 1/4, fingers at the edge
// middles) moving right by 10 into a wall at x = −1/2 (finger 1 touches it at t = 3/10), and the
// same move stopping short.
TEST(Recheck, RefusesTamperedMoveAnswers) {
  const double arc = 3.141592653589793 / 8, L = 8 + 4 * arc;
  const json square = json::parse(R"([[0, 0], [2, 0], [2, 2], [0, 2]])");
  const json wall = json::parse(
      R"({"bounds": [[-20, -20], [20, 20]], "obstacles": [[[-0.5, -10], [10, -10], [10, 10], [-0.5, 10]]]})");
  json q{{"query", "move"},     {"polygon", square},
         {"radius", "1/4"},     {"grasp", {1 / L, (3 + arc) / L, (5 + 2 * arc) / L, (7 + 3 * arc) / L}},
         {"environment", wall}, {"from", {-5, 1, 0}},
         {"to", {5, 1, 0}}};
  json hit = exact_answer(q);
  ASSERT_EQ(hit["verdict"], "invalid");
  EXPECT_EQ(recheck::check_move_answer(q, hit), "");
  json early = hit;
  early["witness"]["t"] = 0.29;  // before the contact
  EXPECT_NE(recheck::check_move_answer(q, early), "");
  json other = hit;
  other["witness"]["finger"] = 3;  // the left finger is far from the wall
  EXPECT_NE(recheck::check_move_answer(q, other), "");

  // A certificate with one field of every entry of `list` scaled, or with its last entry dropped.
  auto scaled = [](json a, const char* list, int field, double factor) {
    for (json& c : a["certificate"][list]) c[field] = c[field].get<double>() * factor;
    return a;
  };
  auto dropped = [](json a, const char* list) {
    a["certificate"][list].erase(a["certificate"][list].size() - 1);
    return a;
  };
  // The exact answer to q: valid, with a `list` in its certificate, and re-checked as it is.
  auto rechecked = [&](const char* list) {
    const json a = exact_answer(q);
    EXPECT_EQ(a["verdict"], "valid");
    EXPECT_TRUE(a["certificate"].contains(list)) << list;
    EXPECT_EQ(recheck::check_move_answer(q, a), "");
    return a;
  };
  auto refused = [&](const json& a) { return !recheck::check_move_answer(q, a).empty(); };
  // Stopping short: a translation, every pair settled by its swept region with a gap.
  q["to"] = {-2.2, 1, 0};
  const json swept = rechecked("swept");
  EXPECT_EQ(swept["certificate"]["swept"].size(), 5u);  // the wall's; the bounds are out of reach
  EXPECT_EQ(swept["certificate"]["out_of_reach"], 1);
  json near = swept;
  near["certificate"]["reach"] = 1.5;  // below ρ + 2r = √2 + 1/2
  EXPECT_TRUE(refused(near));
  json uncounted = swept;
  uncounted["certificate"]["out_of_reach"] = 0;
  EXPECT_TRUE(refused(uncounted));
  EXPECT_TRUE(refused(scaled(swept, "swept", 4, 10)));  // gaps overstated
  EXPECT_TRUE(refused(dropped(swept, "swept")));        // a pair dropped
  json turned = q;
  turned["to"] = {-2.2, 1, 0.01};  // the same certificate for a motion that turns
  EXPECT_NE(recheck::check_move_answer(turned, swept), "");
  // Turning a little on the way: clearance checks.
  q["to"] = {-2.2, 1, 0.01};
  const json free = rechecked("clearances");
  EXPECT_FALSE(free["certificate"].contains("swept"));
  EXPECT_TRUE(refused(scaled(free, "clearances", 4, 10)));   // clearances overstated
  EXPECT_TRUE(refused(dropped(free, "clearances")));         // a check dropped
  EXPECT_TRUE(refused(scaled(free, "clearances", 5, 0.5)));  // speeds understated
  // Up alongside the wall, 0.2 clear of it, turning a little: separations across the run.
  q["from"] = {-2.2, -5, 0};
  q["to"] = {-2.2, 5, 0.01};
  const json alongside = rechecked("separations");
  EXPECT_TRUE(refused(scaled(alongside, "separations", 4, 10)));                                // gaps overstated
  EXPECT_TRUE(refused(scaled(alongside, "separations", 5, 0.5)));                               // speeds understated
  EXPECT_TRUE(refused(scaled(scaled(alongside, "separations", 6, -1), "separations", 7, -1)));  // n reversed
  EXPECT_TRUE(refused(dropped(alongside, "separations")));                                      // a pair dropped
}

// A move query in exact texts: the rectangle [0, w] × [0, h] with radius r and the fingers
// `grasp`, in the workspace [−b, b]², with one box {x0, y0, x1, y1}; no placements yet.
json rectangle_move_query(const Rational& w, const Rational& h, const Rational& r, const json& grasp, const Rational& b,
                          const std::array<Rational, 4>& box) {
  auto n = [](const Rational& q) { return json(to_string(q)); };
  auto point = [&](const Rational& x, const Rational& y) { return json::array({n(x), n(y)}); };
  json q;
  q["query"] = "move";
  q["polygon"] = json::array({point(0, 0), point(w, 0), point(w, h), point(0, h)});
  q["radius"] = n(r);
  q["grasp"] = grasp;
  q["environment"]["bounds"] = json::array({point(-b, -b), point(b, b)});
  q["environment"]["obstacles"] = json::array(
      {json::array({point(box[0], box[1]), point(box[2], box[1]), point(box[2], box[3]), point(box[0], box[3])})});
  return q;
}

// Translations are decided by their swept regions (docs/model.md §10, proofs/swept_translation.md)
// at any scale and any positive gap: the square [0, 2s]² (r = s/20, fingers on its bottom and
// left edges) slides along x under a slab whose underside is a gap g·s above its top edge, over
// a stretch of 10s. Passing is valid and re-checks; g = 0 touches along the whole stretch.
TEST(Recheck, TranslationsPastAGapAreDecidedAtEveryScale) {
  for (const char* scale : {"1e-6", "1", "1e6", "1e12", "1e15"}) {
    for (const char* gap : {"1e-5", "1e-7", "1e-10", "0"}) {
      const Rational s = parse_rational(scale, "scale"), g = parse_rational(gap, "gap");
      const json q = rectangle_move_query(2 * s, 2 * s, s / 20, {0.05, 0.15, 0.85, 0.95}, 20 * s,
                                          {-10 * s, s * (1 + g), 10 * s, 3 * s});
      json moved = q;
      moved["from"] = {to_double(-5 * s), 0, 0};
      moved["to"] = {to_double(5 * s), 0, 0};
      const json a = exact_answer(moved);
      EXPECT_EQ(a["verdict"], sgn(g) > 0 ? "valid" : "invalid") << scale << " " << gap << " " << a.dump();
      EXPECT_EQ(recheck::check_move_answer(moved, a), "") << scale << " " << gap;
    }
  }
}

// A translating polygon at θ = 0 is decided exactly (proofs/swept_translation.md, claim 7): the
// square [0, 2]² placed about its mean, its corner (1, 1) moving by D. Down-right by (4, −4) it
// grazes the corner (3, −1) of a box at t = 1/2 and is apart on both sides; by (3, −3) it grazes
// (2, 0) at t = 1/3, an instant no double is (t_exact); right by (3, 0) it runs into a wall at
// x = 2 at t = 1/3, the double just after it showing the crossing. Each answer re-checks; the
// box moved away by 2^-40 is passed.
TEST(Recheck, TouchesOfATranslatingPolygonAreNamedExactly) {
  auto query = [](const std::string& box, const json& to) {
    json q = json::parse(R"({"query": "move", "polygon": [[0, 0], [2, 0], [2, 2], [0, 2]], "radius": "1/20",
                             "grasp": [0.05, 0.15, 0.85, 0.95], "from": [0, 0, 0]})");
    q["environment"] = json::parse(R"({"bounds": [[-20, -20], [20, 20]], "obstacles": [)" + box + "]}");
    q["to"] = to;
    return q;
  };
  const json corner_q = query("[[3, -1], [4, -1], [4, 0], [3, 0]]", {4, -4, 0});
  const json corner = exact_answer(corner_q);
  ASSERT_EQ(corner["verdict"], "invalid") << corner.dump();
  EXPECT_EQ(corner["witness"]["t"], 0.5);
  EXPECT_EQ(corner["witness"]["part"], "polygon");
  EXPECT_FALSE(corner["witness"].contains("t_exact"));
  EXPECT_EQ(recheck::check_move_answer(corner_q, corner), "");
  const json third_q = query("[[2, 0], [3, 0], [3, 1], [2, 1]]", {3, -3, 0});
  const json third = exact_answer(third_q);
  ASSERT_EQ(third["verdict"], "invalid") << third.dump();
  EXPECT_EQ(third["witness"]["t_exact"], "1/3");
  EXPECT_GT(third["witness"]["t"].get<double>(), 1.0 / 3);
  EXPECT_LE(third["witness"]["first_contact"][0].get<double>(), 1.0 / 3);
  EXPECT_EQ(recheck::check_move_answer(third_q, third), "");
  json early = third;
  early["witness"]["t_exact"] = "1/4";  // before the touch
  EXPECT_NE(recheck::check_move_answer(third_q, early), "");
  const json wall_q = query("[[2, -10], [5, -10], [5, 10], [2, 10]]", {3, 0, 0});
  const json wall = exact_answer(wall_q);
  ASSERT_EQ(wall["verdict"], "invalid") << wall.dump();
  EXPECT_FALSE(wall["witness"].contains("t_exact"));
  EXPECT_EQ(wall["witness"]["t"], std::nextafter(1.0 / 3, 1.0));
  EXPECT_EQ(recheck::check_move_answer(wall_q, wall), "");
  const json missed_q = query("[[3.0000000000009095, -1], [4, -1], [4, 0], [3.0000000000009095, 0]]", {4, -4, 0});
  const json missed = exact_answer(missed_q);
  EXPECT_EQ(missed["verdict"], "valid") << missed.dump();
  EXPECT_EQ(recheck::check_move_answer(missed_q, missed), "");
}

// proofs/swept_translation.md claim 9: at θ = 0 a disc on a polygon edge touching an obstacle
// edge parallel to it is decided exactly, whatever its coordinates. The quadrilateral (0, 0),
// (2, 0), (2, 2), (0, 11/5) has its vertex mean at (1, 21/20), so its bottom fingers' centres
// (r = 1/4, on edge 0) are 13/10 below the mean and their discs reach 31/20 below it: placed at
// y = 5, exactly the top 69/20 of a box under them (not a double). Standing there, moving along
// it, and sliding onto it from the side all touch (`invalid`, re-checked); the box lowered by
// 10^-9 is passed (`valid`), raised by 10^-9 is met. The square [0, 2]² onto a box at 7/2 (the
// dyadic twin) is met too.
TEST(Recheck, ADiscTouchingAParallelEdgeIsDecidedExactly) {
  auto query = [](const char* polygon, const std::string& top, double from_x) {
    json q = json::parse(R"({"query": "move", "radius": "1/4", "grasp": [0.05, 0.1, 0.55, 0.8], "to": [6, 5, 0]})");
    q["polygon"] = json::parse(polygon);
    q["environment"] = json::parse(R"({"bounds": [[-10, -10], [10, 10]], "obstacles": [[[0, 1], [10, 1], [10, )" + top +
                                   R"(], [0, )" + top + "]]]}");
    q["from"] = {from_x, 5, 0};
    return q;
  };
  const char* quadrilateral = R"([[0, 0], [2, 0], [2, 2], [0, "11/5"]])";
  for (const double from_x : {5.0, 5.5, -3.0}) {
    const json q = query(quadrilateral, "\"69/20\"", from_x);
    const json a = exact_answer(q);
    ASSERT_EQ(a["verdict"], "invalid") << from_x << " " << a.dump();
    EXPECT_EQ(a["witness"]["part"], "finger");
    EXPECT_EQ(recheck::check_move_answer(q, a), "") << from_x;
    // Standing on the box at the start: the static question's touch.
    if (from_x > 0) {
      EXPECT_EQ(a["witness"]["t"], 0.0);
    }
    // From the side, finger 1 (the right one, x = 0.978 in the polygon) reaches the box's corner first.
    if (from_x < 0) {
      EXPECT_EQ(a["witness"]["finger"], 1);
    }
  }
  const json lowered = exact_answer(query(quadrilateral, "\"3449999999/1000000000\"", -3));
  EXPECT_EQ(lowered["verdict"], "valid") << lowered.dump();
  EXPECT_EQ(recheck::check_move_answer(query(quadrilateral, "\"3449999999/1000000000\"", -3), lowered), "");
  EXPECT_EQ(exact_answer(query(quadrilateral, "\"3450000001/1000000000\"", -3))["verdict"], "invalid");
  const json q = query("[[0, 0], [2, 0], [2, 2], [0, 2]]", "3.5", -3);
  const json twin = exact_answer(q);
  ASSERT_EQ(twin["verdict"], "invalid") << twin.dump();
  EXPECT_EQ(recheck::check_move_answer(q, twin), "");
  // The witness re-checks only through the exact touch: moved back before the corner, it is refused.
  json early = twin;
  early["witness"]["t"] = 0.3;
  EXPECT_NE(recheck::check_move_answer(q, early), "");
  // Along the workspace's floor at −171/20, the quadrilateral's mean at y = −7: the bottom discs
  // touch it throughout.
  json floor = query(quadrilateral, "\"69/20\"", -3);
  floor["environment"]["bounds"][0][1] = "-171/20";
  floor["from"][1] = -7, floor["to"][1] = -7;
  const json along = exact_answer(floor);
  ASSERT_EQ(along["verdict"], "invalid") << along.dump();
  EXPECT_EQ(along["witness"]["obstacle"], "bounds");
  EXPECT_EQ(along["witness"]["t"], 0.0);
  EXPECT_EQ(recheck::check_move_answer(floor, along), "");
}

// A turn in place is decided by its parts' arcs (docs/model.md §10, proofs/swept_rotation.md): the
// rectangle [0, 6s] × [0, 8s] turns a quarter about its mean, its corners on the circle of radius
// 5s, under an obstacle's edge g·s above the circle's top (the advancement alone needed a step
// per gap's worth of arc: 1e-10 was degenerate; a pair slow to advance is settled by its arcs).
// Passing is valid and re-checks; an edge 1e-4·s into the circle is met, and the passing
// certificate does not re-check for it.
TEST(Recheck, TurnsInPlaceAreDecidedByTheirArcs) {
  for (const char* scale : {"1/1000", "1", "1000000"}) {
    const Rational k = parse_rational(scale, "scale");
    auto query = [&](const Rational& gap) {
      json q = rectangle_move_query(6 * k, 8 * k, k / 20, {0.05, 0.15, 0.3, 0.45}, 20 * k,
                                    {-3 * k, k * (5 + gap), 3 * k, 7 * k});
      q["from"] = {0, 0, 0};
      q["to"] = {0, 0, 1.5707963267948966};
      return q;
    };
    for (const char* gap : {"1/10000000000", "1/10000000"}) {
      const json q = query(parse_rational(gap, "gap"));
      const json a = exact_answer(q);
      ASSERT_EQ(a["verdict"], "valid") << scale << " " << gap << " " << a.dump();
      // The pairs that pass the edge closely are settled by their arcs.
      EXPECT_TRUE(a["certificate"].contains("swept")) << scale << " " << gap;
      EXPECT_EQ(recheck::check_move_answer(q, a), "") << scale << " " << gap;
      const json into = query(Rational(-1, 10000));
      EXPECT_NE(recheck::check_move_answer(into, a), "") << scale << " " << gap;
    }
    const json into = query(Rational(-1, 10000));
    const json hit = exact_answer(into);
    EXPECT_EQ(hit["verdict"], "invalid") << scale;
    EXPECT_EQ(recheck::check_move_answer(into, hit), "") << scale;
  }
}

// The shorter rotation at its wraps (docs/model.md §10): a needle turning a half turn, where
// the exact whole turns differ from the double reduction's. Each answer re-checks with the
// re-checker's own k (π in MPFI); each answer with the other way's k claimed in its place does not.
TEST(Recheck, ShorterRotationsAtTheWrapsRecheck) {
  const json needle = json::parse(R"([[0, "-1/2"], [6, 0], [0, "1/2"]])");
  auto query = [&](const char* box, double from, double to) {
    return json{
        {"query", "move"},
        {"polygon", needle},
        {"radius", "1/20"},
        {"grasp", {0.93, 0.95, 0.97, 0.99}},
        {"environment", json::parse(std::string(R"({"bounds": [[-10, -10], [10, 10]], "obstacles": [)") + box + "]}")},
        {"from", {0, 0, from}},
        {"to", {0, 0, to}},
        {"rotation", "shortest"}};
  };
  const char* left = "[[-3.5, -0.5], [-2.5, -0.5], [-2.5, 0.5], [-3.5, 0.5]]";
  const char* below = "[[-0.5, -3.5], [0.5, -3.5], [0.5, -2.5], [-0.5, -2.5]]";
  // θ_b − θ_a = π + 9.96e-17: clockwise through the left box.
  const json hit_q = query(left, -1.5707963267948966, 1.5707963267948968);
  const json hit = exact_answer(hit_q);
  ASSERT_EQ(hit["verdict"], "invalid");
  EXPECT_EQ(recheck::check_move_answer(hit_q, hit), "");
  // 33π − 4.89e-16: counter-clockwise, clear of the box below.
  const json free_q = query(below, 0.0, 103.67255756846318);
  const json free = exact_answer(free_q);
  ASSERT_EQ(free["verdict"], "valid");
  EXPECT_EQ(recheck::check_move_answer(free_q, free), "");
  // The same certificate for the motion turning the other way (to −33π) does not hold.
  EXPECT_NE(recheck::check_move_answer(query(below, 0.0, -103.67255756846318), free), "");
}

}  // namespace
}  // namespace regrasp

namespace regrasp {
namespace {

// Sequential regrasps between exact contacts across vertices (docs/model.md §6, routes): on the
// quadrilateral of issue 15 with r = 1/10, one finger sent onto a neighbouring edge before or
// after its neighbour, between valid contact grasps of a grid. Every answer — certificates over
// arc legs, witnesses at junctions (zero cofactors exactly there among them) — re-checks with
// the re-checker's own routes (its own walk, its own comparison of the two ways round), and the
// same regrasp asked as a parallel one (one finger moves) gets the same verdict and re-checks.
TEST(Recheck, SequentialRegraspsAcrossVerticesRecheck) {
  const json polygon = json::parse(R"([[0, 0], [4, 1], [3, 3], [0, 2]])");
  const std::vector<recheck::Q> grid{{1, 8}, {3, 8}, {1, 2}, {5, 8}, {7, 8}};
  const exact::ExactBackend backend;
  Oracle oracle(backend);
  int valid = 0, invalid = 0, asked = 0;
  std::uint64_t state = 12345;
  auto next = [&](std::uint64_t n) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<long>((state >> 33) % n);
  };
  auto contact = [](int edge, const recheck::Q& lambda) { return json{{"edge", edge}, {"lambda", lambda.get_str()}}; };
  while (asked < 200) {
    std::array<recheck::Q, 4> lambda;
    json from = json::array();
    for (int i = 0; i < 4; ++i) from.push_back(contact(i, lambda[i] = grid[static_cast<std::size_t>(next(5))]));
    const json start{{"polygon", polygon}, {"radius", "1/10"}, {"query", "grasp"}, {"grasp", from}};
    if (oracle.answer(start)["verdict"] != "valid") continue;
    // Finger k onto the next edge before the finger there, or onto the previous one after it.
    json to = from;
    const int k = static_cast<int>(next(4));
    if (next(2) == 0) {
      const int e = (k + 1) % 4;
      to[k] = contact(e, recheck::Q(lambda[e] * next(8) / 8));
    } else {
      const int e = (k + 3) % 4;
      to[k] = contact(e, recheck::Q(lambda[e] + (1 - lambda[e]) * (next(8) + 1) / 8));
    }
    if (oracle.answer(json{{"polygon", polygon}, {"radius", "1/10"}, {"query", "grasp"}, {"grasp", to}})["verdict"] !=
        "valid")
      continue;
    json q{{"polygon", polygon},     {"radius", "1/10"}, {"query", "regrasp"},
           {"method", "sequential"}, {"from", from},     {"to", to}};
    if (asked % 2 == 1) q["order"] = json::array({k, (k + 1) % 4, (k + 2) % 4, (k + 3) % 4});
    ++asked;
    const json a = oracle.answer(q);
    ASSERT_FALSE(a.contains("error")) << q.dump() << "\n" << a.dump();
    const std::string why = recheck::check_answer(recheck::read_query(q), a);
    EXPECT_EQ(why, "") << q.dump() << "\n" << a.dump();
    if (a["verdict"] == "valid" && valid == 0) {
      // Tampered with, the certificate of the stage that moves finger k must fail: the
      // re-checker really follows the route.
      json tampered = a;
      const int moving_stage = asked % 2 == 1 ? 0 : [&] {
        const auto order = a["certificate"]["order"].get<recheck::Order>();
        return static_cast<int>(std::find(order.begin(), order.end(), k) - order.begin());
      }();
      json& stage = tampered["certificate"]["stages"][static_cast<std::size_t>(moving_stage)];
      stage["cofactor_sign"] = -stage["cofactor_sign"].get<int>();
      EXPECT_NE(recheck::check_answer(recheck::read_query(q), tampered), "") << tampered.dump();
    }
    valid += a["verdict"] == "valid";
    invalid += a["verdict"] == "invalid";
    EXPECT_NE(a["verdict"], "degenerate") << q.dump();
    // One finger moves, so the parallel regrasp is the same single stage: the same verdict,
    // and it re-checks too.
    json parallel = q;
    parallel["method"] = "parallel";
    parallel.erase("order");
    const json p = oracle.answer(parallel);
    ASSERT_FALSE(p.contains("error")) << parallel.dump() << "\n" << p.dump();
    EXPECT_EQ(p["verdict"], a["verdict"]) << parallel.dump();
    EXPECT_EQ(recheck::check_answer(recheck::read_query(parallel), p), "") << parallel.dump() << "\n" << p.dump();
  }
  // The grid gives both kinds (counts of this seed, so that the test keeps meaning something).
  EXPECT_GT(valid, 10) << invalid;
  EXPECT_GT(invalid, 10) << valid;
}

}  // namespace
}  // namespace regrasp

namespace regrasp {
namespace {

// The long run's failing case (docs/testing.md): fingers 2 and 3 end exactly √53/2 = 2r apart
// (r = d_P/4, d_P = √53), decided in the square roots it lives in: invalid at t = 1, exactly.
TEST(Recheck, FingersEndingExactlyTwoRadiiApartAtAnIrrationalRadiusAreInvalid) {
  const json q = json::parse(
      R"({"query":"regrasp","polygon":[[-4,-3],[3,-1],[-3,-1],[-4,-2]],"radius":{"factor":4},"method":"parallel",
          "from":[{"edge":1,"lambda":0},{"edge":2,"lambda":0},{"edge":0,"lambda":0},{"edge":0,"lambda":"7/8"}],
          "to":[{"edge":1,"lambda":0},{"edge":2,"lambda":0},{"edge":0,"lambda":"3/8"},{"edge":0,"lambda":"7/8"}]})");
  const json a = exact_answer(q);
  ASSERT_EQ(a["verdict"], "invalid") << a.dump();
  EXPECT_EQ(a["witness"]["fingers"], json::parse("[2, 3]"));
  EXPECT_EQ(a["witness"]["t_exact"], "1");
  EXPECT_EQ(a["witness"]["enclosure"], "0");
  EXPECT_EQ(recheck::check_answer(recheck::read_query(q), a), "");
}

}  // namespace
}  // namespace regrasp

namespace regrasp {
namespace {

// A vertex contact at the end of its cone moving along that edge is a move within one edge for
// the re-checker too (docs/model.md §6): a parallel regrasp from it is answered and re-checks.
TEST(Recheck, AJunctionGivenAsAVertexContactMovesWithinItsEdge) {
  const json from = json::parse(
      R"([{"vertex":1,"direction":[0,-1]},{"edge":1,"lambda":"1/2"},{"edge":2,"lambda":"1/4"},{"edge":3,"lambda":"3/4"}])");
  json to = from;
  to[0] = json::parse(R"({"edge":0,"lambda":"1/2"})");
  const json q = regrasp_query(from, to, "parallel");
  const json a = exact_answer(q);
  ASSERT_FALSE(a.contains("error")) << a.dump();
  EXPECT_EQ(recheck::check_answer(recheck::read_query(q), a), "") << a.dump();
}

// The re-checker takes convex polygons only, by its own test: every turn strictly left and the
// edges round once. A pentagram turns left at every vertex but goes round twice.
TEST(Recheck, TellsStrictlyConvexPolygonsApart) {
  auto poly = [](std::vector<std::array<long, 2>> v) {
    std::vector<std::array<recheck::Q, 2>> out;
    for (const auto& p : v) out.push_back({recheck::Q(p[0]), recheck::Q(p[1])});
    return out;
  };
  EXPECT_TRUE(recheck::strictly_convex(poly({{0, 0}, {4, 0}, {4, 2}, {0, 2}})));
  EXPECT_FALSE(recheck::strictly_convex(poly({{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 3}, {0, 3}})));  // an L
  EXPECT_FALSE(recheck::strictly_convex(poly({{0, 0}, {2, 0}, {4, 0}, {4, 2}})));                  // collinear
  EXPECT_FALSE(recheck::strictly_convex(poly({{0, 10}, {6, -8}, {-10, 3}, {10, 3}, {-6, -8}})));   // pentagram
  const nlohmann::json l = nlohmann::json::parse(
      R"({"query":"grasp","polygon":[[0,0],[4,0],[4,1],[1,1],[1,3],[0,3]],"radius":"1/5","grasp":[0.1,0.3,0.5,0.7]})");
  // A grasp by parameters on the L: re-checked on the checker's own finger locus.
  EXPECT_EQ(recheck::check_answer(recheck::read_query(l), exact_answer(l)), "");
}

// On the L (0,0) (4,0) (4,1) (1,1) (1,3) (0,3) at r = 1/5 a grasp of exact contacts is re-checked
// from the contacts alone: the notch's centre (6/5, 6/5) solved from edge 2's and edge 3's
// offsets, its two contacts in Γ's order (edge 2's first: the locus turns clockwise there), form
// closure with all five wrenches by the checker's own pair test. Finger 3 at (0, 3/8) on edge 5
// makes the grasp valid (fingers 0, 1 at (1/4, 0) and (4, 1/2)); at (0, 21/8) it is not, the
// pair of wrenches 0 and 3 separating the rest.
TEST(Recheck, GraspsOfExactContactsOnASimplePolygonAreRecheckedFromTheirContacts) {
  auto grasp = [](const char* last) {
    return json{{"polygon", json::parse("[[0,0],[4,0],[4,1],[1,1],[1,3],[0,3]]")},
                {"radius", "1/5"},
                {"query", "grasp"},
                {"grasp", json::array({json{{"edge", 0}, {"lambda", "1/16"}}, json{{"edge", 1}, {"lambda", "1/2"}},
                                       json{{"notch", {"edge 2", "edge 3"}}}, json{{"edge", 5}, {"lambda", last}}})}};
  };
  const json valid = grasp("7/8"), invalid = grasp("1/8");
  const json a = exact_answer(valid), b = exact_answer(invalid);
  ASSERT_EQ(a["verdict"], "valid");
  ASSERT_EQ(b["verdict"], "invalid");
  EXPECT_EQ(b["separating_pair"], json::array({0, 3}));
  EXPECT_EQ(recheck::check_answer(recheck::read_query(valid), a), "");
  EXPECT_EQ(recheck::check_answer(recheck::read_query(invalid), b), "");
  // Answers changed are caught: the verdicts swapped, a pair that does not separate, the
  // contacts miscounted.
  json swapped = b;
  swapped["verdict"] = "valid", swapped["form_closure"] = true;
  EXPECT_EQ(recheck::check_answer(recheck::read_query(invalid), swapped), "form closure is not certain");
  json lost = a;
  lost["verdict"] = "invalid", lost["form_closure"] = false, lost["separating_pair"] = {0, 1};
  EXPECT_EQ(recheck::check_answer(recheck::read_query(valid), lost), "the separating pair does not separate");
  json miscounted = a;
  miscounted["contacts"] = {1, 1, 1, 1};
  EXPECT_EQ(recheck::check_answer(recheck::read_query(valid), miscounted), "the contact counts differ");
  // Four single contacts (finger 2 at (5/2, 1) on edge 2): the convex polygon's checks.
  json single = valid;
  single["grasp"][2] = {{"edge", 2}, {"lambda", "1/2"}};
  const json c = exact_answer(single);
  ASSERT_EQ(c["verdict"], "valid");
  EXPECT_EQ(recheck::check_answer(recheck::read_query(single), c), "");
  // Past the notch (λ = 19/20 on edge 2) the disc would overlap edge 3: no verdict may stand.
  json past = single;
  past["grasp"][2] = {{"edge", 2}, {"lambda", "19/20"}};
  EXPECT_NE(recheck::check_answer(recheck::read_query(past), c).find("overlaps the polygon"), std::string::npos);
  // A regrasp between them (finger 2 into the notch): re-checked along the checker's own route.
  json regrasp = valid;
  regrasp["query"] = "regrasp", regrasp["method"] = "parallel", regrasp["from"] = single["grasp"],
  regrasp["to"] = valid["grasp"];
  regrasp.erase("grasp");
  EXPECT_EQ(recheck::check_answer(recheck::read_query(regrasp), exact_answer(regrasp)), "");
}

bool says(const std::string& why, const char* what) { return why.find(what) != std::string::npos; }

json contact(int edge, const char* lambda) { return {{"edge", edge}, {"lambda", lambda}}; }

json contact_regrasp(const json& polygon, const json& radius, const json& from, const json& to) {
  return {{"polygon", polygon},   {"radius", radius}, {"query", "regrasp"},
          {"method", "parallel"}, {"from", from},     {"to", to}};
}

// Regrasps between exact contacts through a notch of the L (0,0) (4,0) (4,1) (1,1) (1,3) (0,3) at
// r = 1/5, re-checked along the checker's own routes on its own Γ (tests/recheck/locus_route.cpp):
// fingers A (1/4, 0), B (4, 1/2), D (0, 3/8) on edges 0, 1, 5; C from (5/2, 1) on edge 2 (two legs
// to edge 3's (1, 2), the notch (6/5, 6/5) at t = 1/2). On edge 2 every state is in form closure,
// and so is the notch state (it holds its limit's four wrenches and one more); past it no finger
// pushes down, and the cofactor without A is exactly 0 (a zero column): lost just after the notch.
// Into the notch: valid, the instant t = 1 a part of its own. Claims changed are refused: the notch
// state said to be separated, a loss claimed at the notch by a cofactor (a finger touching twice
// there has no cofactor rule).
TEST(Recheck, RegraspsBetweenExactContactsThroughANotchRecheckAlongTheCheckersOwnRoutes) {
  const json l = json::parse("[[0,0],[4,0],[4,1],[1,1],[1,3],[0,3]]");
  const json from{contact(0, "1/16"), contact(1, "1/2"), contact(2, "1/2"), contact(5, "7/8")};
  json through_to = from, into_to = from;
  through_to[2] = contact(3, "1/2");
  into_to[2] = {{"notch", {"edge 2", "edge 3"}}};
  const json through = contact_regrasp(l, "1/5", from, through_to), into = contact_regrasp(l, "1/5", from, into_to);
  const json lost = exact_answer(through), kept = exact_answer(into);
  ASSERT_EQ(lost["verdict"], "invalid");
  EXPECT_EQ(lost["witness"]["cofactor"], 0);
  EXPECT_EQ(recheck::check_answer(recheck::read_query(through), lost), "");
  ASSERT_EQ(kept["verdict"], "valid");
  ASSERT_EQ(kept["certificate"]["stages"].size(), 2u);
  EXPECT_EQ(kept["certificate"]["stages"][1]["ranges"], json::parse(R"([["1","1"]])"));
  EXPECT_EQ(recheck::check_answer(recheck::read_query(into), kept), "");
  // Out of the notch and back: the notch instant t = 0 its own part, the way along edge 2.
  const json out = contact_regrasp(l, "1/5", into_to, from);
  EXPECT_EQ(recheck::check_answer(recheck::read_query(out), exact_answer(out)), "");
  json separated = lost;
  separated["witness"] = {{"stage", 0},
                          {"t", 1.0},
                          {"t_exact", "1"},
                          {"reason", "form_closure"},
                          {"contacts", {1, 1, 2, 1}},
                          {"separating_pair", {0, 1}}};
  EXPECT_EQ(recheck::check_answer(recheck::read_query(into), separated),
            "witness at stage 0, t = 1: the separating pair does not separate");
  separated["witness"]["contacts"] = {1, 1, 1, 1};
  EXPECT_EQ(recheck::check_answer(recheck::read_query(into), separated),
            "witness at stage 0, t = 1: the contact counts differ");
  json by_cofactor = lost;
  by_cofactor["witness"] = {{"stage", 0}, {"t", 1.0}, {"t_exact", "1"}, {"reason", "form_closure"}, {"cofactor", 0}};
  EXPECT_TRUE(says(recheck::check_answer(recheck::read_query(into), by_cofactor), "may be at a notch"));
}

// Finger C standing at the L's notch while D moves along edge 5 (the fingers above; D from
// (0, 3/8)): to (0, 3/4) every state is in form closure by both of C's contacts, to (0, 21/8)
// it is lost where D passes y = 6/5 (t = 11/30). Both answers re-check with C's two contacts in
// every state; the lost regrasp's parts claimed valid do not, nor does the kept one's witness
// claimed at a state that positively spans.
TEST(Recheck, AFingerStandingAtANotchIsRecheckedWithBothContacts) {
  const json l = json::parse("[[0,0],[4,0],[4,1],[1,1],[1,3],[0,3]]");
  const json from{contact(0, "1/16"), contact(1, "1/2"), {{"notch", {"edge 2", "edge 3"}}}, contact(5, "7/8")};
  json kept_to = from, lost_to = from;
  kept_to[3] = contact(5, "3/4");
  lost_to[3] = contact(5, "1/8");
  const json kept = contact_regrasp(l, "1/5", from, kept_to), lost = contact_regrasp(l, "1/5", from, lost_to);
  const json valid = exact_answer(kept), invalid = exact_answer(lost);
  ASSERT_EQ(valid["verdict"], "valid");
  ASSERT_EQ(invalid["verdict"], "invalid");
  EXPECT_EQ(invalid["witness"]["contacts"], json::parse("[1, 1, 2, 1]"));
  recheck::Q at(invalid["witness"]["t_exact"].get<std::string>());
  at.canonicalize();
  EXPECT_GE(at, recheck::Q(11, 30));
  EXPECT_EQ(recheck::check_answer(recheck::read_query(kept), valid), "");
  EXPECT_EQ(recheck::check_answer(recheck::read_query(lost), invalid), "");
  json claimed = invalid;
  claimed.erase("witness");
  claimed["verdict"] = "valid", claimed["certificate"] = valid["certificate"];
  EXPECT_TRUE(says(recheck::check_answer(recheck::read_query(lost), claimed), "does not re-check"));
  json separated = valid;
  separated.erase("certificate");
  separated["verdict"] = "invalid", separated["witness"] = invalid["witness"];
  separated["witness"]["t_exact"] = "0", separated["witness"]["t"] = 0.0;
  EXPECT_TRUE(says(recheck::check_answer(recheck::read_query(kept), separated), "does not separate"));
}

// The built-in star (tips at distance 2, inner vertices (±1/2, ±1/2)) at d/25: four fingers from
// edges 0, 3, 4, 7 to edges 1, 2, 5, 6 (λ = 1/2 each) pass four notches at t = 1/2 together. The
// reflection in y = x maps the state at t to the state at 1 − t and flips every cofactor's sign:
// a valid regrasp whose common sign flips at the notch instant. Its certificate re-checks; with its
// two sides' parts made one of the first sign it does not; and a loss claimed by the flip (a sign
// change from t = 1/4 to 3/4) is refused, the fingers passing notches in between.
TEST(Recheck, AFlipOfTheCommonSignAtANotchInstantRechecksAndIsNoSignChange) {
  const json star = json::parse("[[2,0],[0.5,0.5],[0,2],[-0.5,0.5],[-2,0],[-0.5,-0.5],[0,-2],[0.5,-0.5]]");
  const json q = contact_regrasp(star, {{"factor", 25}},
                                 {contact(0, "1/2"), contact(3, "1/2"), contact(4, "1/2"), contact(7, "1/2")},
                                 {contact(1, "1/2"), contact(2, "1/2"), contact(5, "1/2"), contact(6, "1/2")});
  const recheck::Query query = recheck::read_query(q);
  const json a = exact_answer(q);
  ASSERT_EQ(a["verdict"], "valid");
  EXPECT_EQ(recheck::check_answer(query, a), "");
  const json& stages = a["certificate"]["stages"];
  ASSERT_EQ(stages.size(), 3u);
  const int sign = stages[0]["cofactor_sign"];
  ASSERT_EQ(stages[2]["cofactor_sign"], -sign);
  json merged = a;
  merged["certificate"]["stages"] = json::array({{{"stage", 0},
                                                  {"cofactor_sign", sign},
                                                  {"distances", "above 2r"},
                                                  {"precision", 64},
                                                  {"ranges", json::parse(R"([["0", "1"]])")}}});
  EXPECT_TRUE(says(recheck::check_answer(query, merged), "does not re-check"));
  // The cofactors at t = 1/4 and 3/4, certainly of opposite signs.
  const recheck::ConditionValues quarter = recheck::condition_values(query, std::nullopt, 0, recheck::Q(1, 4));
  const recheck::ConditionValues three = recheck::condition_values(query, std::nullopt, 0, recheck::Q(3, 4));
  ASSERT_EQ(sgn(quarter.mid[0]), sign);
  ASSERT_EQ(sgn(three.mid[0]), -sign);
  json flip = a;
  flip.erase("certificate");
  flip["verdict"] = "invalid";
  flip["witness"] = {
      {"stage", 0},       {"t", 0.75},
      {"t_exact", "3/4"}, {"reason", "form_closure"},
      {"cofactor", 0},    {"sign_change", {{"t_exact", "1/4"}, {"sign", sign}, {"enclosure", "0"}, {"precision", 64}}}};
  EXPECT_EQ(recheck::check_answer(query, flip), "sign change: a finger may be at a notch between its instants");
}

// A route's contact in a pocket closed at the radius is an input error, never a verdict: the U
// at d/25 (its slot, 0.7 wide, closed at 2r = 1.13), a finger moving from the slot's floor.
TEST(Recheck, ARouteFromAClosedPocketIsNoVerdict) {
  const json u = json::parse("[[0,0],[10,0],[10,10],[5.35,10],[5.35,3],[4.65,3],[4.65,10],[0,10]]");
  const json from{contact(0, "1/4"), contact(1, "1/2"), contact(4, "1/2"), contact(7, "1/2")};
  json to = from;
  to[2] = contact(2, "1/2");
  const json q = contact_regrasp(u, {{"factor", 25}}, from, to);
  EXPECT_THROW(exact_answer(q), InputError);
  const json claimed{
      {"verdict", "invalid"},
      {"mapping", {0, 1, 2, 3}},
      {"witness", {{"stage", 0}, {"t", 0.0}, {"t_exact", "0"}, {"reason", "form_closure"}, {"cofactor", 0}}}};
  EXPECT_EQ(recheck::check_answer(recheck::read_query(q), claimed),
            "finger 2's start is not on the finger locus, yet the answer is a verdict");
}

// Regrasps by parameters on the L (0,0) (4,0) (4,1) (1,1) (1,3) (0,3) at r = 1/5, re-checked on
// the checker's own Γ, whose one notch, at (6/5, 6/5), lies at s = (8.8 + π/5) / (13.6 + π/2)
// ≈ 0.5556. Finger 2 going from 0.57 to 0.55 crosses it (from the upright's wall onto the foot's
// top): the exact backend's certificate has a part across the notch, which re-checks by both
// choices of side for finger 2; without it the parts do not tile [0, 1], and as a part of one
// sign it does not re-check (both sides' cofactors are negative). Finger 0 going from 0.54 to 0.57
// while the others stand crosses it the other way: cofactor 1 is positive at t = 0 and negative at
// t = 1, a jump at the notch rather than a zero, so a loss claimed by that sign change is refused.
TEST(Recheck, RegraspsByParametersAcrossANotchRecheckOnTheCheckersOwnLocus) {
  auto query = [](const char* from, const char* to) {
    return json{{"polygon", json::parse("[[0,0],[4,0],[4,1],[1,1],[1,3],[0,3]]")},
                {"radius", "1/5"},
                {"query", "regrasp"},
                {"method", "parallel"},
                {"from", json::parse(from)},
                {"to", json::parse(to)}};
  };
  const json q = query("[0.13, 0.36, 0.57, 0.97]", "[0.1, 0.36, 0.55, 0.98]");
  const json a = exact_answer(q);
  ASSERT_EQ(a["verdict"], "valid");
  const json& parts = a["certificate"]["stages"];
  const auto across =
      std::find_if(parts.begin(), parts.end(), [](const json& p) { return p.value("across_notch", false); });
  ASSERT_NE(across, parts.end());
  const auto at = static_cast<std::size_t>(across - parts.begin());
  EXPECT_EQ(recheck::check_answer(recheck::read_query(q), a), "");
  json dropped = a;
  dropped["certificate"]["stages"].erase(at);
  EXPECT_PRED2(says, recheck::check_answer(recheck::read_query(q), dropped), "do not tile");
  json signed_part = a;
  json& part = signed_part["certificate"]["stages"][at];
  part.erase("across_notch");
  part["cofactor_sign"] = 1;
  EXPECT_PRED2(says, recheck::check_answer(recheck::read_query(q), signed_part), "does not re-check");

  const json one = query("[0.54, 0.1, 0.728, 0.89]", "[0.57, 0.1, 0.728, 0.89]");
  const recheck::Query rq = recheck::read_query(one);
  ASSERT_GT(recheck::condition_values(rq, std::nullopt, 0, recheck::Q(0)).mid[1], 0);
  ASSERT_LT(recheck::condition_values(rq, std::nullopt, 0, recheck::Q(1)).mid[1], 0);
  json jump = exact_answer(one);
  ASSERT_EQ(jump["verdict"], "invalid");
  jump["witness"] = {{"stage", 0},     {"t", 1.0},
                     {"t_exact", "1"}, {"reason", "form_closure"},
                     {"cofactor", 1},  {"sign_change", {{"t_exact", "0"}, {"sign", 1}}}};
  EXPECT_PRED2(says, recheck::check_answer(rq, jump), "at a notch between its instants");
}

// A flask, a chamber 4 wide (3 ≤ x ≤ 7, 2 ≤ y ≤ 6) behind a neck 1 wide, at r = 3/4: a disc on
// the chamber's floor at (5, 2) is clear of every edge (its centre (5, 11/4) is 2 from the walls
// and 13/4 below the ceiling), but it cannot pass the neck: its centre is on a cycle of the offset
// that bounds a closed pocket, not on Γ. The program refuses such a contact; an answer giving it
// a verdict is refused by the re-checker, which finds it off its own finger locus.
TEST(Recheck, AContactInAClosedPocketIsOffTheCheckersFingerLocus) {
  const json q{{"polygon", json::parse("[[0,0],[10,0],[10,8],[5.5,8],[5.5,6],[7,6],[7,2],[3,2],[3,6],[4.5,6],"
                                       "[4.5,8],[0,8]]")},
               {"radius", "3/4"},
               {"query", "grasp"},
               {"grasp", json::array({json{{"edge", 0}, {"lambda", "1/4"}}, json{{"edge", 1}, {"lambda", "1/2"}},
                                      json{{"edge", 6}, {"lambda", "1/2"}}, json{{"edge", 11}, {"lambda", "1/2"}}})}};
  EXPECT_THROW(exact_answer(q), InputError);
  const json claimed{{"verdict", "invalid"}, {"form_closure", false}, {"feasible", true}, {"failing_cofactor", 0}};
  EXPECT_EQ(recheck::check_answer(recheck::read_query(q), claimed),
            "finger 2 is not on the finger locus, yet the answer is a verdict");
}

}  // namespace
}  // namespace regrasp
