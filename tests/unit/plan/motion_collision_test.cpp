// docs/model.md §10: motions checked for collision: by samples (the sd rule) for the sampled
// backend, for every t of the continuum for the exact one (proofs/conservative_advancement.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <tuple>

#include "backends.hpp"
#include "model_fixtures.hpp"
#include "regrasp/io/answer_json.hpp"
#include "regrasp/io/json_format.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/plan/motion_collision.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace regrasp {
namespace {

using test::points;

// The 2 × 2 square [0,2]², r = 1/4, fingers at the middles of edges 0–3: centres (1, −1/4),
// (9/4, 1), (1, 9/4), (−1/4, 1) at the identity placement (1, 1, 0).
struct Square {
  Problem problem = test::problem_with_radius(Polygon(points({{"0", "0"}, {"2", "0"}, {"2", "2"}, {"0", "2"}})), "1/4");
  std::array<double, 4> middles{};
  Square() {
    const double arc = problem.radius * std::numbers::pi / 2;
    for (int k = 0; k < 4; ++k) middles[k] = test::at_length(problem, 2 * k + k * arc + 1);
  }
  Grasp grasp(int shift) const {
    Grasp g;
    for (int i = 0; i < 4; ++i) g[i] = FingerParameter::make(middles[(i + shift) % 4], "g");
    return g;
  }
};

Environment scene(const std::string& obstacles) {
  return environment_from_json(
      nlohmann::json::parse(R"({"bounds": [[-20, -20], [20, 20]], "obstacles": )" + obstacles + "}"), "scene");
}

class MotionCollisionTest : public ::testing::TestWithParam<int> {
 protected:
  std::unique_ptr<Checker> checker(const Problem& p) const { return test::sampled_or_exact(GetParam(), p); }
};

TEST(MoveIntervals, FollowTheSdRule) {
  EXPECT_EQ(move_intervals(1.0, 0.1), 10);
  EXPECT_EQ(move_intervals(1.0, 0.3), 4);
  EXPECT_EQ(move_intervals(0.0, 0.5), 1);
  EXPECT_THROW(move_intervals(1.0, 0.0), InputError);
}

// Moving right from x = −5 to 5 (d = 10, sd = 0.4: 25 intervals, x_k = −5 + 0.4k) towards a wall
// at x ≥ −1/2. Finger 1's disc reaches 1.5 right of the placement: it meets the wall first, at
// x_k ≥ −2, so at k = 8 (x = −1.8); the polygon itself would meet it only from x = −1.5.
// The exact backend finds the first contact itself: finger 1 touches the wall at x = −2, t = 3/10
// exactly; its witness lies just after, the enclosure's start at or before it, and the first sd
// grid point not certainly free is the first at or after the enclosure's start (k = 8).
TEST_P(MotionCollisionTest, AMoveStopsAtItsFirstCollision) {
  const Square s;
  const Environment wall = scene("[[[-0.5, -10], [10, -10], [10, 10], [-0.5, 10]]]");
  std::array<double, 4> f = s.middles;
  const MotionClearance m = move_clearance(*checker(s.problem)->motion_validator(0.4), wall, {-5, 1, 0}, {5, 1, 0}, f);
  EXPECT_EQ(m.clearance, Clearance::collides);
  EXPECT_EQ(m.answer.obstacle, 0);
  EXPECT_EQ(m.answer.part, 1);
  EXPECT_EQ(m.blocked, 8);
  if (GetParam() == 0) {
    EXPECT_EQ(m.at, 8);
    EXPECT_EQ(m.samples, 9);
    EXPECT_DOUBLE_EQ(m.t, 8.0 / 25);
  } else {
    EXPECT_TRUE(m.continuous.has_value());
    EXPECT_GT(m.t, 0.3);
    EXPECT_LT(m.t, 8.0 / 25);
    EXPECT_LE(m.continuous->free_until, 0.3);
    EXPECT_GT(m.continuous->free_until, 7.0 / 25);
  }
  // Stopping short of it: free (every sample checked, for the sampled backend).
  const MotionClearance ok =
      move_clearance(*checker(s.problem)->motion_validator(0.4), wall, {-5, 1, 0}, {-2.2, 1, 0}, f);
  EXPECT_EQ(ok.clearance, Clearance::free);
  EXPECT_EQ(ok.blocked, -1);
  if (GetParam() == 0) {
    EXPECT_EQ(ok.samples, move_intervals(2.8, 0.4) + 1);
  }
}

// docs/model.md §10: the shorter rotation turns by θ_b − θ_a − 2πk for the exact whole k. A needle
// (base 2 behind its vertex mean, tip 4 ahead) turns a half turn at the origin; an obstacle on one
// side is met only by turning that way. The differences are π + 9.96e-17 (k = 1: clockwise, through
// the left box) and 33π − 4.89e-16 (k = 16: counter-clockwise, clear of the box below; k = 17
// would sweep it), where the double reduction took k = 0 and k = 17.
TEST_P(MotionCollisionTest, TheShorterRotationTurnsTheWayItsExactWholeTurnsSay) {
  const Problem needle = test::problem_with_radius(Polygon(points({{"0", "-1/2"}, {"6", "0"}, {"0", "1/2"}})), "1/20");
  const std::array<double, 4> f{0.93, 0.95, 0.97, 0.99};
  const Environment left = scene("[[[-3.5, -0.5], [-2.5, -0.5], [-2.5, 0.5], [-3.5, 0.5]]]");
  const Environment below = scene("[[[-0.5, -3.5], [0.5, -3.5], [0.5, -2.5], [-0.5, -2.5]]]");
  const Placement down{0, 0, -1.5707963267948966}, up{0, 0, 1.5707963267948968};
  const auto c = checker(needle);
  EXPECT_EQ(move_clearance(*c->motion_validator(0.1), left, down, up, f, Interpolation::shortest).clearance,
            Clearance::collides);
  EXPECT_EQ(move_clearance(*c->motion_validator(0.1), left, down, up, f, Interpolation::direct).clearance,
            Clearance::free);
  // Back the same way (k = −1: counter-clockwise through the left), or directly (clockwise).
  EXPECT_EQ(move_clearance(*c->motion_validator(0.1), left, up, down, f, Interpolation::shortest).clearance,
            Clearance::collides);
  EXPECT_EQ(move_clearance(*c->motion_validator(0.1), left, up, down, f, Interpolation::direct).clearance,
            Clearance::free);
  const Placement right{0, 0, 0}, ahead{0, 0, 103.67255756846318}, behind{0, 0, -103.67255756846318};
  EXPECT_EQ(move_clearance(*c->motion_validator(0.1), below, right, ahead, f, Interpolation::shortest).clearance,
            Clearance::free);
  EXPECT_EQ(move_clearance(*c->motion_validator(0.1), below, right, behind, f, Interpolation::shortest).clearance,
            Clearance::collides);
  EXPECT_EQ(move_clearance(*c->motion_validator(0.1), below, right, ahead, f, Interpolation::direct).clearance,
            Clearance::collides);
}

// Every finger moves on to the next edge's middle (parallel) or one by one (sequential): finger 0
// goes round the corner (2, 0) at distance r from it. A small obstacle 0.495 from the corner,
// at 45°, is met by its disc half-way round, though both ends are free.
TEST_P(MotionCollisionTest, ARegraspAtAFixedPlacementSweepsTheMovingFingers) {
  const Square s;
  const Environment corner = scene("[[[2.35, -0.35], [2.6, -0.35], [2.6, -0.6]]]");
  const Placement home{1, 1, 0};
  EXPECT_EQ(checker(s.problem)->motion_validator(0.1)->check_body(corner, home, s.middles).clearance, Clearance::free);
  const RegraspMotion turn = RegraspMotion::make(s.grasp(0), s.grasp(1), {0, 1, 2, 3}, Interpolation::shortest);
  const MotionClearance par = regrasp_clearance_at(*checker(s.problem)->motion_validator(0.05), corner, home, turn,
                                                   Method::parallel, std::nullopt);
  EXPECT_EQ(par.clearance, Clearance::collides);
  EXPECT_EQ(par.answer.part, 0);
  EXPECT_GT(par.t, 0.3);
  EXPECT_LT(par.t, 0.7);
  // Sequentially, finger 0 moving first meets it in stage 0; moving last, in stage 3.
  const MotionClearance first = regrasp_clearance_at(*checker(s.problem)->motion_validator(0.05), corner, home, turn,
                                                     Method::sequential, Order{0, 1, 2, 3});
  const MotionClearance last = regrasp_clearance_at(*checker(s.problem)->motion_validator(0.05), corner, home, turn,
                                                    Method::sequential, Order{1, 2, 3, 0});
  EXPECT_EQ(first.clearance, Clearance::collides);
  EXPECT_EQ(last.clearance, Clearance::collides);
  EXPECT_EQ(first.answer.part, 0);
  EXPECT_EQ(first.stage, 0);
  EXPECT_EQ(last.stage, 3);
  EXPECT_LT(first.t, last.t);
  // Without the obstacle every regrasp is free.
  EXPECT_EQ(regrasp_clearance_at(*checker(s.problem)->motion_validator(0.05), scene("[]"), home, turn, Method::parallel,
                                 std::nullopt)
                .clearance,
            Clearance::free);
  // A combined motion that does not move the body is the regrasp at that placement.
  const MotionClearance c = combined_clearance(*checker(s.problem)->motion_validator(0.05), corner, home, home, turn,
                                               Method::parallel, std::nullopt);
  EXPECT_EQ(c.clearance, Clearance::collides);
  EXPECT_EQ(c.answer.part, 0);
  // Moving the body up by 1 while regrasping carries finger 0 clear of the obstacle at the
  // corner, since by half-way the body has risen by 1/2.
  const MotionClearance up = combined_clearance(*checker(s.problem)->motion_validator(0.05), corner, home, {1, 2, 0},
                                                turn, Method::parallel, std::nullopt);
  EXPECT_EQ(up.clearance, Clearance::free);
  // Sequential combined motions take quarters of t: N is a multiple of 4.
  const MotionClearance seq = combined_clearance(*checker(s.problem)->motion_validator(0.05), scene("[]"), home,
                                                 {1, 2, 0}, turn, Method::sequential, Order{0, 1, 2, 3});
  EXPECT_EQ(seq.clearance, Clearance::free);
  EXPECT_EQ((seq.samples - 1) % 4, 0);
}

// Scenes where the sd rule steps over an obstacle (the thesis's Figure 3.4, left) and the exact
// backend does not. The square [0,2]² (r = 1/4, fingers at the edge middles) placed at its centre
// (1, 1), so that body and world coordinates agree at θ = 0.
class ContinuousMotionTest : public ::testing::Test {
 protected:
  Square s;
  exact::ExactChecker exact{s.problem};
  sampled::SampledChecker samples{s.problem, 0.95};

  // The motion both ways: the same verdict (and the reversed witness within the reversed window).
  MotionClearance both_ways(const Environment& e, const Placement& a, const Placement& b, double sd = 0.1) {
    const MotionClearance there = move_clearance(*exact.motion_validator(sd), e, a, b, s.middles);
    const MotionClearance back = move_clearance(*exact.motion_validator(sd), e, b, a, s.middles);
    EXPECT_EQ(there.clearance, back.clearance);
    return there;
  }
};

std::string point(double x, double y) {
  char buf[80];
  std::snprintf(buf, sizeof buf, "[%.17g, %.17g]", x, y);
  return buf;
}

// Turning by π/8 about the centre: N = ⌈0.5 · π/8 / 0.1⌉ = 2 intervals, samples at θ = 0, π/16,
// π/8. The corner (2, 2), at √2 from the centre in direction 45° + θ, passes direction
// φ = 45° + π/32 (between the samples) at θ = π/32. A radial sliver from radius 1.39 to 1.45 in
// direction φ lies outside the square at both samples (the square reaches 1/sin φ' ≈ 1.296 in
// the directions φ' = 50.6° and 39.4° it then shows that way) and outside every finger's sweep
// (the fingers stay within 22.5° + 9° of the axes). The square reaches 1.39 in direction φ only
// for relative directions within 44.0°–46.0°, so for θ in 4.6°–6.6°: t in 0.205–0.293.
TEST_F(ContinuousMotionTest, SamplesStepOverASliverAcrossARotation) {
  const double phi = std::numbers::pi / 4 + std::numbers::pi / 32;
  auto at = [&](double radius, double angle) {
    return point(1 + radius * std::cos(angle), 1 + radius * std::sin(angle));
  };
  const Environment e =
      scene("[[" + at(1.39, phi) + ", " + at(1.45, phi - 0.001) + ", " + at(1.45, phi + 0.001) + "]]");
  const Placement a{1, 1, 0}, b{1, 1, std::numbers::pi / 8};
  EXPECT_EQ(move_clearance(*samples.motion_validator(0.1), e, a, b, s.middles).clearance, Clearance::free);
  const MotionClearance m = both_ways(e, a, b);
  EXPECT_EQ(m.clearance, Clearance::collides);
  EXPECT_EQ(m.answer.part, -1);
  EXPECT_EQ(m.answer.obstacle, 0);
  EXPECT_GT(m.t, 0.205);
  EXPECT_LT(m.t, 0.293);
  EXPECT_LE(m.continuous->free_until, m.t);
  // The sampled backend at a finer sd finds it too: 1/8 of the old step puts a sample in the window.
  EXPECT_EQ(move_clearance(*samples.motion_validator(0.0125), e, a, b, s.middles).clearance, Clearance::collides);
}

// The square turned by 45° (a diamond; its top vertex at √2 above the centre) moving right by 1,
// sd = 0.25: samples at x = 0, 1/4, 1/2, 3/4, 1. A small obstacle with its lowest vertex 0.01 under
// the top vertex's path, at x = 1/8: the diamond's 0.02-wide tip misses it at every sample; it
// first touches the obstacle at x = 1/8 − 0.01 (t = 0.115) and leaves it at t = 0.135.
TEST_F(ContinuousMotionTest, SamplesStepOverASmallObstacleOnACornersPath) {
  const double top = std::sqrt(2.0);
  const Environment e =
      scene("[[" + point(0.125, top - 0.01) + ", " + point(0.135, top + 0.05) + ", " + point(0.115, top + 0.05) + "]]");
  const Placement a{0, 0, std::numbers::pi / 4}, b{1, 0, std::numbers::pi / 4};
  EXPECT_EQ(move_clearance(*samples.motion_validator(0.25), e, a, b, s.middles).clearance, Clearance::free);
  const MotionClearance m = both_ways(e, a, b, 0.25);
  EXPECT_EQ(m.clearance, Clearance::collides);
  EXPECT_EQ(m.answer.part, -1);
  EXPECT_GT(m.t, 0.114);
  EXPECT_LT(m.t, 0.136);
  EXPECT_LE(m.continuous->free_until, 0.1151);
  // Passing 0.02 higher, the tip clears it: free for both.
  const Placement a2{0, -0.02, std::numbers::pi / 4}, b2{1, -0.02, std::numbers::pi / 4};
  EXPECT_EQ(both_ways(e, a2, b2, 0.25).clearance, Clearance::free);
}

// Touching counts as a collision (docs/model.md §10). Sliding under a vertex at the height of the
// top edge (y = 2, every coordinate exact) touches it for a stretch of t: decided, invalid. The
// square moves from x = 1 to 4.2: its corner (2, 2) reaches the vertex (5, 2) at x = 4, t = 15/16,
// and stays touching; the top finger's disc (centre (x, 9/4)) stays 0.39 from the edge x + y = 7.
TEST_F(ContinuousMotionTest, ASlidingTouchIsACollision) {
  const Environment e = scene("[[[5, 2], [6, 3], [4, 3]]]");
  const MotionClearance m = both_ways(e, {1, 1, 0}, {4.2, 1, 0});
  EXPECT_EQ(m.clearance, Clearance::collides);
  EXPECT_EQ(m.answer.part, -1);
  EXPECT_GE(m.t, 15.0 / 16);
  EXPECT_LE(m.continuous->free_until, 15.0 / 16);
  // 2^-10 lower, the square passes beneath: free (the advance takes about gap / speed per step).
  EXPECT_EQ(both_ways(e, {1, 1 - 0x1p-10, 0}, {4.2, 1 - 0x1p-10, 0}).clearance, Clearance::free);
  // 2^-20 lower the pass is too long and too close for the evaluation limit: never a collision.
  EXPECT_NE(both_ways(e, {1, 1 - 0x1p-20, 0}, {4.2, 1 - 0x1p-20, 0}).clearance, Clearance::collides);
}

// A touch at one instant: the square moving from (2, 0) to (0, 2) keeps x + y ≤ 4, with equality
// only at its corner (3 − 2t, 1 + 2t); the obstacle lies in x + y ≥ 4, meeting the line only at its
// vertex (2, 2). They touch at t = 1/2 alone: a collision, which enclosures cannot show — never free.
TEST_F(ContinuousMotionTest, ATouchAtOneInstantIsNeverFree) {
  const Environment e = scene("[[[2, 2], [4, 2.5], [2.5, 4]]]");
  const MotionClearance m = both_ways(e, {2, 0, 0}, {0, 2, 0});
  EXPECT_NE(m.clearance, Clearance::free);
  if (m.clearance == Clearance::undecided) {
    EXPECT_LE(m.continuous->open_from, 0.5);
    EXPECT_NE(m.continuous->why, Unsettled::none);
  }
  // Moved 2^-20 away from the line, they pass: free.
  EXPECT_EQ(both_ways(e, {2 - 0x1p-20, 0, 0}, {-0x1p-20, 2, 0}).clearance, Clearance::free);
}

// A free answer's certificate: for each target and part its checks and separations cover [0, 1],
// each check's clearance is at most the distance a plain double computation finds there (each
// separation's gap at most the gap between the projections), and each range is no longer than
// the clearance (gap) over the speed.
TEST_F(ContinuousMotionTest, AFreeAnswersCertificateCoversTheMotion) {
  // Two small triangles, each within the box of the body's reach (ρ + 2r = √2 + 1/2 about the
  // vertex mean's path) of the first motion and never met; the second passes the lower one.
  const Environment e = scene("[[[2.5, -1.9], [2.9, -1.9], [2.7, -1.7]], [[-1.9, 2.2], [-1.7, 2.2], [-1.8, 2.4]]]");
  // A turn and a move, and a run to the right turning little (its pairs held by separations).
  for (const BodyMotion& motion : {BodyMotion::move({0, 0, 0.3}, {1, 0.5, 2.5}, s.middles),
                                   BodyMotion::move({-1.5, 0, 0}, {2, -0.2, 0.05}, s.middles)}) {
    MotionCertificate certificate;
    const MotionClearance m = exact.motion_validator(0.1)->check_motion(e, motion, &certificate);
    ASSERT_EQ(m.clearance, Clearance::free);
    std::map<std::pair<int, int>, std::vector<std::pair<double, double>>> ranges;
    for (const ClearanceCheck& c : certificate.checks) {
      EXPECT_GT(c.clearance, 0);
      EXPECT_LE((c.until - c.t) * c.speed, c.clearance * (1 + 1e-12));
      ranges[{c.target, c.part}].push_back({c.t, c.until});
      // The distance in double at t, for the obstacle checks of the polygon: at least the clearance.
      if (c.target >= 0 && c.part < 0) {
        const PlacedBody body = place_body(s.problem, s.middles, motion.placement(c.t));
        double least = 1e300;
        const auto& o = e.obstacles()[static_cast<std::size_t>(c.target)].vertices();
        auto segment = [](Vec2 x, Vec2 p, Vec2 q) {
          const Vec2 d = q - p;
          const double u = std::clamp(((x - p).x * d.x + (x - p).y * d.y) / (d.x * d.x + d.y * d.y), 0.0, 1.0);
          const Vec2 n{p.x + u * d.x - x.x, p.y + u * d.y - x.y};
          return std::hypot(n.x, n.y);
        };
        for (std::size_t i = 0; i < body.polygon.size(); ++i)
          for (std::size_t j = 0; j < o.size(); ++j) {
            least = std::min(least, segment(body.polygon[i], o[j], o[(j + 1) % o.size()]));
            least = std::min(least, segment(o[j], body.polygon[i], body.polygon[(i + 1) % body.polygon.size()]));
          }
        EXPECT_LE(c.clearance, least + 1e-9);
      }
    }
    // A separation: along n, the obstacle's least projection less the polygon's greatest, in double,
    // is at least the gap.
    for (const SeparationCheck& c : certificate.separations) {
      EXPECT_GT(c.gap, 0);
      EXPECT_LE((c.until - c.t) * c.speed, c.gap * (1 + 1e-12));
      ranges[{c.target, c.part}].push_back({c.t, c.until});
      if (c.part >= 0) continue;
      const PlacedBody body = place_body(s.problem, s.middles, motion.placement(c.t));
      double reach = -1e300, beyond = 1e300;
      for (const Vec2& v : body.polygon) reach = std::max(reach, c.n[0] * v.x + c.n[1] * v.y);
      for (const Vec2& q : e.obstacles()[static_cast<std::size_t>(c.target)].vertices())
        beyond = std::min(beyond, c.n[0] * q.x + c.n[1] * q.y);
      EXPECT_GE(beyond - reach, c.gap - 1e-9);
    }
    EXPECT_EQ(certificate.separations.empty(), motion.to.theta == 2.5);
    // The targets whose boxes meet the box of the reach are checked, the others (the bounds, at
    // ±20, among them) counted out of reach.
    const double reach = std::sqrt(2.0) + 0.5;
    const std::array<double, 4> capsule{
        std::min(motion.from.x, motion.to.x) - reach, std::min(motion.from.y, motion.to.y) - reach,
        std::max(motion.from.x, motion.to.x) + reach, std::max(motion.from.y, motion.to.y) + reach};
    std::size_t near = 0;
    for (const Obstacle& o : e.obstacles())
      near +=
          o.box()[0] <= capsule[2] && capsule[0] <= o.box()[2] && o.box()[1] <= capsule[3] && capsule[1] <= o.box()[3];
    EXPECT_EQ(near, motion.to.theta == 2.5 ? 2u : 1u);
    EXPECT_EQ(ranges.size(), 5 * near);
    EXPECT_EQ(certificate.out_of_reach, static_cast<int>(3 - near));
    EXPECT_GE(certificate.reach, reach);
    for (auto& [key, r] : ranges) {
      std::sort(r.begin(), r.end());
      double covered = 0;
      for (const auto& [t0, t1] : r) {
        EXPECT_LE(t0, covered) << "target " << key.first << " part " << key.second;
        covered = std::max(covered, t1);
      }
      EXPECT_GE(covered, 1.0);
    }
  }
}

// The speed bound, by hand: a turn by Δθ = 2 moves the polygon's corner (at √2 from the centre)
// 2√2 per unit t and a disc, whose centre is at most √2 + r from the centre, 2(√2 + 1/4); moving
// by 1/2 meanwhile adds 1/2. (A turn in place is decided by its arcs, without speeds.)
TEST_F(ContinuousMotionTest, SpeedsBoundTheTurn) {
  MotionCertificate certificate;
  // Bounds within the box of the body's reach (ρ + 2r ≈ 1.91 about the path), never met.
  const Environment near_bounds = environment_from_json(
      nlohmann::json::parse(R"({"bounds": [[-1.8, -1.8], [2.3, 1.8]], "obstacles": []})"), "near");
  (void)exact.motion_validator(0.1)->check_motion(near_bounds, BodyMotion::move({0, 0, 0}, {0.5, 0, 2}, s.middles),
                                                  &certificate);
  ASSERT_FALSE(certificate.checks.empty());
  for (const ClearanceCheck& c : certificate.checks) {
    const double expected = 0.5 + (c.part < 0 ? 2 * std::sqrt(2.0) : 2 * (std::sqrt(2.0) + 0.25));
    EXPECT_NEAR(c.speed, expected, 1e-12);
    EXPECT_GE(c.speed, expected);
  }
}

// docs/model.md §10, proofs/swept_translation.md claim 8: a finger sliding along one edge at a
// placement sweeps a capsule, decided at once against each target. The square [0, 2s]² at its
// centre (θ = 0), r = s/4, fingers at the edge middles; finger 0 slides along the bottom edge from
// x = s/2 to 3s/2 (its disc's lowest point at y = −s/2) over a box whose top is a gap g·s below.
// Every gap, at every scale, is free (the advancement alone needed a step per gap's worth of
// travel); a box raised into the path collides.
TEST(SlidingFingers, APassAtAnyGapIsDecidedAtAnyScale) {
  using nlohmann::json;
  for (const char* scale : {"1/1000000", "1", "1000000", "1000000000000", "1000000000000000"}) {
    const Rational k = parse_rational(scale, "scale");
    auto n = [](const Rational& q) { return json(to_string(q)); };
    // A box [x0, x1] × [−3s, top] in a workspace of ±20s.
    auto scene_with_box = [&](const Rational& x0, const Rational& x1, const Rational& top) {
      json e;
      e["bounds"] = json::array({json::array({n(-20 * k), n(-20 * k)}), json::array({n(20 * k), n(20 * k)})});
      e["obstacles"] = json::array({json::array({json::array({n(x0), n(top)}), json::array({n(x0), n(-3 * k)}),
                                                 json::array({n(x1), n(-3 * k)}), json::array({n(x1), n(top)})})});
      return environment_from_json(e, "scene");
    };
    const Problem p = test::problem_with_radius(Polygon({{Rational(0), Rational(0)},
                                                         {Rational(2 * k), Rational(0)},
                                                         {Rational(2 * k), Rational(2 * k)},
                                                         {Rational(0), Rational(2 * k)}}),
                                                to_string(Rational(k / 4)).c_str());
    const exact::ExactChecker exact(p);
    const double arc = p.radius * std::numbers::pi / 2, unit = to_double(k);
    Grasp from, to;
    for (int i = 0; i < 4; ++i)
      from[i] = to[i] = FingerParameter::make(test::at_length(p, (2 * i + 1) * unit + i * arc), "g");
    from[0] = FingerParameter::make(test::at_length(p, 0.5 * unit), "g");
    to[0] = FingerParameter::make(test::at_length(p, 1.5 * unit), "g");
    const RegraspMotion slide = RegraspMotion::make(from, to, {0, 1, 2, 3}, Interpolation::shortest);
    const Placement home{unit, unit, 0};
    for (const char* gap : {"1/100000", "1/10000000", "1/1000000000", "1/1000000000000"}) {
      const Environment e = scene_with_box(-2 * k, 4 * k, -k / 2 - k * parse_rational(gap, "gap"));
      for (const auto& [method, order] : {std::pair{Method::parallel, std::optional<Order>{}},
                                          std::pair{Method::sequential, std::optional<Order>{Order{0, 1, 2, 3}}}}) {
        const MotionClearance m = regrasp_clearance_at(*exact.motion_validator(0.1), e, home, slide, method, order);
        EXPECT_EQ(m.clearance, Clearance::free)
            << scale << " " << gap << " " << (m.continuous ? unsettled_text(*m.continuous) : std::string());
      }
    }
    // Raised to y = −s/4 over x ≥ s: finger 0 reaches it half-way.
    const MotionClearance hit = regrasp_clearance_at(*exact.motion_validator(0.1), scene_with_box(k, 4 * k, -k / 4),
                                                     home, slide, Method::parallel, std::nullopt);
    EXPECT_EQ(hit.clearance, Clearance::collides) << scale;
    EXPECT_EQ(hit.answer.part, 0) << scale;
  }
}

// proofs/swept_translation.md, claim 9, at a placement: the quadrilateral (0, 0), (2, 0), (2, 2),
// (0, 11/5) (vertex mean (1, 21/20), r = 1/4) at (5, 5, 0) has its bottom finger's disc reaching
// down to 69/20 exactly; finger 0 slides from x = 4.489 to 4.880 onto a box whose top is there
// from x = 4.8 on: it touches from about t = 0.795 (its centre 1/4 past x = 4.8 less the slack of
// the corner), `collides`, though no ball separates the touch; 10^-9 lower it is passed.
TEST(SlidingFingers, ATouchOfAParallelEdgeAtAPlacementIsDecidedExactly) {
  const Problem p =
      test::problem_with_radius(Polygon(points({{"0", "0"}, {"2", "0"}, {"2", "2"}, {"0", "11/5"}})), "1/4");
  const exact::ExactChecker exact(p);
  Grasp from, to;
  const std::array<double, 4> a{0.05, 0.3, 0.55, 0.8};
  for (int i = 0; i < 4; ++i) from[i] = to[i] = FingerParameter::make(a[i], "g");
  to[0] = FingerParameter::make(0.09, "g");
  const RegraspMotion slide = RegraspMotion::make(from, to, {0, 1, 2, 3}, Interpolation::shortest);
  auto box = [](const char* top) {
    return environment_from_json(
        nlohmann::json::parse(
            std::string(R"({"bounds": [[-10, -10], [10, 10]], "obstacles": [[[4.8, 1], [10, 1], [10, ")") + top +
            R"("], [4.8, ")" + top + R"("]]]})"),
        "box");
  };
  const MotionClearance touch = regrasp_clearance_at(*exact.motion_validator(0.1), box("69/20"), {5, 5, 0}, slide,
                                                     Method::parallel, std::nullopt);
  ASSERT_EQ(touch.clearance, Clearance::collides)
      << (touch.continuous ? unsettled_text(*touch.continuous) : std::string());
  EXPECT_EQ(touch.answer.part, 0);
  EXPECT_GT(touch.continuous->free_until, 0.79);
  EXPECT_LT(touch.t, 0.8);
  EXPECT_EQ(regrasp_clearance_at(*exact.motion_validator(0.1), box("3449999999/1000000000"), {5, 5, 0}, slide,
                                 Method::parallel, std::nullopt)
                .clearance,
            Clearance::free);
  EXPECT_EQ(regrasp_clearance_at(*exact.motion_validator(0.1), box("3450000001/1000000000"), {5, 5, 0}, slide,
                                 Method::parallel, std::nullopt)
                .clearance,
            Clearance::collides);
}

// proofs/swept_rotation.md, claim 6: a finger turning at a vertex while the body stands sweeps its
// centre's arc widened by r. The square at its centre, r = 1/4, fingers at the edge middles, each
// moving on to the next edge's middle (sequential, finger 0 first): finger 0 turns round the corner
// (2, 0). A triangle pointing at the corner along (3/5, −4/5) from 1/2 + g away is passed at
// every gap g (the advancement alone needed a step per gap's worth of arc), met at g < 0.
TEST_F(ContinuousMotionTest, AFingerTurningAtAVertexPassesAtAnyGap) {
  const RegraspMotion turn = RegraspMotion::make(s.grasp(0), s.grasp(1), {0, 1, 2, 3}, Interpolation::shortest);
  auto past = [&](const Rational& gap) {
    const Rational d = Rational(1, 2) + gap, x = 2 + Rational(3, 5) * d, y = -Rational(4, 5) * d;
    nlohmann::json o = nlohmann::json::array();
    for (const auto& [u, v] : {std::pair{Rational(0), Rational(0)}, std::pair{Rational(3, 10), Rational(1, 10)},
                               std::pair{Rational(3, 10), Rational(-1, 10)}})
      o.push_back({to_string(Rational(x + Rational(3, 5) * u + Rational(4, 5) * v)),
                   to_string(Rational(y - Rational(4, 5) * u + Rational(3, 5) * v))});
    nlohmann::json e;
    e["bounds"] = {{-20, -20}, {20, 20}};
    e["obstacles"] = nlohmann::json::array({o});
    return regrasp_clearance_at(*exact.motion_validator(0.1), environment_from_json(e, "corner"), {1, 1, 0}, turn,
                                Method::sequential, Order{0, 1, 2, 3});
  };
  for (const Rational& gap : {Rational(1, 100000), Rational(1, 1000000000), parse_rational("1/1000000000000", "gap")})
    EXPECT_EQ(past(gap).clearance, Clearance::free) << gap;
  const MotionClearance hit = past(Rational(-1, 1000));
  EXPECT_EQ(hit.clearance, Clearance::collides);
  EXPECT_EQ(hit.answer.part, 0);
  EXPECT_EQ(hit.stage, 0);
}

// docs/model.md §10: at a fixed placement what a part sweeps does not depend on the order, only
// when it sweeps it, so all 24 orders are decided at once from the polygon's pairs and each
// finger's in each stage (Checker::check_orders_motion). The square's fingers move on to the next
// edge's middle, each turning at a corner: a triangle 10^-9 from finger 2's arc round (0, 2) is
// passed; one across finger 0's arc round (2, 0) is met, in the stage where finger 0 moves (with
// finger 2's moved across too: in the stage of whichever moves first). Each order's answer is the
// one it gets alone: the same verdict, witness part and stage, certificate and evaluations.
TEST_F(ContinuousMotionTest, AllOrdersAtOnceAnswerAsEachOrderAlone) {
  const RegraspMotion turn = RegraspMotion::make(s.grasp(0), s.grasp(1), {0, 1, 2, 3}, Interpolation::shortest);
  // The triangle pointing at corner (cx, cy) along ±(3/5, −4/5) (sign), 1/2 + gap from it.
  auto triangle = [](int cx, int cy, int sign, const Rational& gap) {
    const Rational d = Rational(1, 2) + gap, x = cx + sign * Rational(3, 5) * d, y = cy - sign * Rational(4, 5) * d;
    nlohmann::json o = nlohmann::json::array();
    for (const auto& [u, v] : {std::pair{Rational(0), Rational(0)}, std::pair{Rational(3, 10), Rational(1, 10)},
                               std::pair{Rational(3, 10), Rational(-1, 10)}})
      o.push_back({to_string(Rational(x + sign * (Rational(3, 5) * u + Rational(4, 5) * v))),
                   to_string(Rational(y + sign * (-Rational(4, 5) * u + Rational(3, 5) * v)))});
    return o;
  };
  const Rational near = parse_rational("1/1000000000", "gap");
  // Collision alone: every order (the fingers at edge middles are not in form closure).
  std::vector<Order> orders;
  Order o{0, 1, 2, 3};
  do orders.push_back(o);
  while (std::next_permutation(o.begin(), o.end()));
  const Placement home{1, 1, 0};
  // Finger 2's triangle passed or (both) also met: the witness is then the finger that moves first.
  for (const auto& [hit, both] : {std::pair{false, false}, std::pair{true, false}, std::pair{true, true}}) {
    nlohmann::json e;
    e["bounds"] = {{-20, -20}, {20, 20}};
    e["obstacles"] = nlohmann::json::array({triangle(0, 2, -1, both ? Rational(-1, 1000) : near)});
    if (hit) e["obstacles"].push_back(triangle(2, 0, 1, Rational(-1, 1000)));
    const Environment scene = environment_from_json(e, "scene");
    std::vector<MotionCertificate> certificates;
    const std::vector<MotionClearance> at_once =
        exact.motion_validator(0.1)->check_orders_motion(scene, home, turn, orders, &certificates);
    ASSERT_EQ(at_once.size(), orders.size());
    ASSERT_EQ(certificates.size(), orders.size());
    for (std::size_t k = 0; k < orders.size(); ++k) {
      MotionCertificate own;
      const MotionClearance alone = exact.motion_validator(0.1)->check_motion(
          scene, BodyMotion::regrasp(home, regrasp_stages(turn, Method::sequential, orders[k])), &own);
      const MotionClearance& m = at_once[k];
      ASSERT_EQ(m.clearance, hit ? Clearance::collides : Clearance::free)
          << k << " " << (m.continuous ? unsettled_text(*m.continuous) : std::string());
      EXPECT_EQ(alone.clearance, m.clearance) << k;
      if (hit) {
        auto stage_of = [&](int finger) {
          return static_cast<int>(std::find(orders[k].begin(), orders[k].end(), finger) - orders[k].begin());
        };
        const int finger = both && stage_of(2) < stage_of(0) ? 2 : 0, stage = stage_of(finger);
        EXPECT_EQ(m.answer.part, finger);
        EXPECT_EQ(alone.answer.part, finger);
        EXPECT_EQ(m.answer.obstacle, finger == 0 ? 1 : 0);
        EXPECT_EQ(m.stage, stage);
        EXPECT_EQ(alone.stage, stage);
        EXPECT_LE(m.continuous->free_until, m.t);
        EXPECT_GE(m.continuous->free_until, stage / 4.0);
        EXPECT_LE(m.t, (stage + 1) / 4.0);
        continue;
      }
      // The same clearances and swept stretches, in another order.
      auto sorted = [](std::vector<ClearanceCheck> c) {
        std::sort(c.begin(), c.end(), [](const ClearanceCheck& a, const ClearanceCheck& b) {
          return std::tie(a.t, a.target, a.part, a.until, a.clearance) <
                 std::tie(b.t, b.target, b.part, b.until, b.clearance);
        });
        return c;
      };
      const std::vector<ClearanceCheck> mine = sorted(certificates[k].checks), theirs = sorted(own.checks);
      ASSERT_EQ(mine.size(), theirs.size()) << k;
      for (std::size_t c = 0; c < mine.size(); ++c) {
        EXPECT_EQ(std::tie(mine[c].t, mine[c].until, mine[c].target, mine[c].part, mine[c].clearance, mine[c].speed),
                  std::tie(theirs[c].t, theirs[c].until, theirs[c].target, theirs[c].part, theirs[c].clearance,
                           theirs[c].speed));
      }
      EXPECT_EQ(certificates[k].swept.size(), own.swept.size()) << k;
      EXPECT_FALSE(certificates[k].swept.empty()) << k;  // finger 2's arc, decided as a whole
      EXPECT_EQ(m.samples, alone.samples) << k;
    }
  }
  // A box across the polygon where it stands: every order collides at t = 0, as alone.
  const Environment blocked = scene("[[[0.5, 0.5], [1.5, 0.5], [1.5, 1.5], [0.5, 1.5]]]");
  const std::vector<MotionClearance> at_start =
      exact.motion_validator(0.1)->check_orders_motion(blocked, home, turn, orders);
  ASSERT_EQ(at_start.size(), orders.size());
  for (std::size_t k = 0; k < orders.size(); ++k) {
    const MotionClearance alone = exact.motion_validator(0.1)->check_motion(
        blocked, BodyMotion::regrasp(home, regrasp_stages(turn, Method::sequential, orders[k])));
    EXPECT_EQ(at_start[k].clearance, Clearance::collides);
    EXPECT_EQ(alone.clearance, Clearance::collides);
    EXPECT_EQ(at_start[k].t, 0);
    EXPECT_EQ(at_start[k].answer.part, alone.answer.part);
    EXPECT_EQ(at_start[k].stage, alone.stage);
  }
}

// Many targets near the path: a body runs 1,490 along a corridor of 3,000 boxes (1/2 × 1) 1/10
// or more clear of it on either side. The square (r = 1/20, fingers on its left and bottom
// edges) turning by 1/20 keeps a gap across the corridor that lasts: each (part, box) pair needs
// a separating direction or two, not a check per tenth of a box (the certificate is linear in
// the boxes). A regular octagon (circumradius 1) turning by 400, boxes 1.09 away, within its
// reach ρ + 2r = 1.1, turns too fast for a separation to outlast its distance: about 340,000
// checks, more than a motion's old total of 200,000 (then `degenerate`): each pair gets its share.
TEST(ManyObstacles, EveryBoxAlongTheCorridorIsPassed) {
  using nlohmann::json;
  // Boxes from y = above to above + 1, and from −below − 1 to −below.
  auto corridor = [](double above, double below) {
    json e;
    e["bounds"] = {{-760, -10}, {760, 10}};
    e["obstacles"] = json::array();
    for (int i = 0; i < 1500; ++i) {
      const double x = -750 + i;
      e["obstacles"].push_back({{x, above}, {x + 0.5, above}, {x + 0.5, above + 1}, {x, above + 1}});
      e["obstacles"].push_back({{x, -below - 1}, {x + 0.5, -below - 1}, {x + 0.5, -below}, {x, -below}});
    }
    return environment_from_json(e, "corridor");
  };
  const std::size_t pairs = 5 * 3001;
  {
    const Problem p =
        test::problem_with_radius(Polygon(points({{"0", "0"}, {"2", "0"}, {"2", "2"}, {"0", "2"}})), "1/20");
    const exact::ExactChecker exact(p);
    MotionCertificate certificate;
    const MotionClearance m = exact.motion_validator(0.1)->check_motion(
        corridor(1.1, 1.2), BodyMotion::move({-745, 0, 0}, {745, 0, 0.05}, {0.05, 0.15, 0.85, 0.95}), &certificate);
    EXPECT_EQ(m.clearance, Clearance::free) << (m.continuous ? unsettled_text(*m.continuous) : std::string());
    EXPECT_GT(certificate.separations.size(), pairs / 2);
    EXPECT_LT(certificate.checks.size() + certificate.separations.size(), 2 * pairs);
  }
  std::vector<RationalPoint> octagon;
  for (int k = 0; k < 8; ++k)
    octagon.push_back(
        {exact_rational(std::cos(k * std::numbers::pi / 4)), exact_rational(std::sin(k * std::numbers::pi / 4))});
  const Problem p = test::problem_with_radius(Polygon(octagon), "1/20");
  const exact::ExactChecker exact(p);
  MotionCertificate certificate;
  const MotionClearance m = exact.motion_validator(0.1)->check_motion(
      corridor(1.09, 1.09), BodyMotion::move({-745, 0, 0}, {745, 0, 400}, {0.05, 0.3, 0.55, 0.8}), &certificate);
  EXPECT_EQ(m.clearance, Clearance::free) << (m.continuous ? unsettled_text(*m.continuous) : std::string());
  EXPECT_GT(certificate.checks.size() + certificate.separations.size(), 200000u);
  // Each box is checked against each part a bounded number of times (about 23 on average).
  EXPECT_LT(certificate.checks.size() + certificate.separations.size(), 40 * pairs);
}

INSTANTIATE_TEST_SUITE_P(SampledAndExact, MotionCollisionTest, ::testing::Values(0, 1));

}  // namespace
}  // namespace regrasp
