// Among obstacles: the collision question agrees away from touching, a turn's swept regions agree
// with the advancement, and continuous motion verdicts bound the sampled ones. Each property runs
// under the CTest label `property` with a fixed seed (RC_PARAMS in tests/CMakeLists.txt);
// property_support.hpp holds what they share, docs/testing.md lists them.
#include "property_support.hpp"
#include "regrasp/model/random_polygon.hpp"

namespace regrasp {
namespace {

// A double drawn uniformly from [lo, hi) with 30 random bits.
double between(double lo, double hi) { return lo + (hi - lo) * test::uniform(0, 1 << 30) * 0x1p-30; }

// Up to 12 random triangles about the polygon's vertex mean (within 3 of its diameters), in
// bounds 4 diameters from it; nothing when a triangle is degenerate or leaves the bounds.
std::optional<Environment> random_environment(const Problem& p) {
  const double size = p.polygon.diameter();
  const RationalPoint mean = vertex_mean(p.polygon);
  const double mx = to_double(mean.x), my = to_double(mean.y);
  std::vector<Obstacle> obstacles;
  const int count = test::uniform(0, 12);
  for (int k = 0; k < count; ++k) {
    std::vector<RationalPoint> v;
    const double cx = mx + size * between(-3.0, 3.0), cy = my + size * between(-3.0, 3.0);
    for (int i = 0; i < 3; ++i)
      v.push_back({exact_rational(cx + size * between(-1.0, 1.0)), exact_rational(cy + size * between(-1.0, 1.0))});
    try {
      obstacles.emplace_back(std::move(v), "triangle");
    } catch (const InputError&) {
      return std::nullopt;
    }
  }
  BoundingRectangle bounds{exact_rational(mx - 4 * size), exact_rational(my - 4 * size), exact_rational(mx + 4 * size),
                           exact_rational(my + 4 * size)};
  try {
    return Environment(bounds, std::move(obstacles), "random");
  } catch (const InputError&) {
    return std::nullopt;
  }
}

// A random placement of the polygon's vertex mean within `spread` diameters of where it is, at
// a random angle.
Placement random_placement(const Problem& p, double spread) {
  const double size = p.polygon.diameter();
  const RationalPoint mean = vertex_mean(p.polygon);
  return {to_double(mean.x) + size * between(-spread, spread), to_double(mean.y) + size * between(-spread, spread),
          between(0.0, 2 * std::numbers::pi)};
}

// Whether the double collision answer at `at` is a touch within rounding: a shift of the
// placement by 10⁻⁹ of the polygon's size, along an axis, changes it.
bool touches_within_rounding(const Problem& p, const Environment& env, const Placement& at,
                             const std::array<double, 4>& fingers) {
  const double size = p.polygon.diameter();
  const Clearance d = double_body_collision(p, env, at, fingers).clearance;
  for (const auto& [dx, dy] : {std::pair{1.0, 0.0}, {-1.0, 0.0}, {0.0, 1.0}, {0.0, -1.0}})
    if (double_body_collision(p, env, {at.x + 1e-9 * size * dx, at.y + 1e-9 * size * dy, at.theta}, fingers)
            .clearance != d)
      return true;
  return false;
}

// 19. The roadmap's collision question (docs/model.md §10, proofs/body_collision.md): the certified
// answer agrees with the double one except where the body touches an obstacle or the boundary
// to within rounding (then a shift of the placement by 10⁻⁹ of the polygon's size changes the
// double answer), and it is never degenerate on random data.
// A problem drawn for the properties below: a convex one (test::problems), or a simple polygon
// that is not convex (random_simple_polygon, d/25 or d/75): docs/model.md §11 among obstacles.
enum class Bodies { convex, simple };
test::ProblemCase random_case(Bodies bodies) {
  if (bodies == Bodies::convex) return *test::problems();
  Rng rng(static_cast<std::uint64_t>(test::uniform(0, 1 << 30)));
  return {random_simple_polygon(rng), FingerRadius::relative(Rational(*rc::gen::element(25, 75))), "simple"};
}

void collision_verdicts_agree(Bodies bodies) {
  check_reaching({"free", "meets an obstacle"}, [&](Reached& reached) {
    const test::ProblemCase c = random_case(bodies);
    const Problem p = c.problem();
    const std::optional<Environment> env = random_environment(p);
    if (!env) RC_DISCARD("an invalid random environment");
    const Placement at = random_placement(p, 3.6);
    const std::array<double, 4> f = parameter_values(*test::grasps());
    const CollisionAnswer e = exact::ExactChecker(p).motion_validator(0.1)->check_body(*env, at, f);
    const CollisionAnswer d = double_body_collision(p, *env, at, f);
    RC_TAG(c.kind);
    reached("free", e.clearance == Clearance::free);
    reached("meets the boundary", e.clearance == Clearance::collides && e.obstacle < 0);
    reached("meets an obstacle", e.clearance == Clearance::collides && e.obstacle >= 0);
    RC_ASSERT(e.clearance != Clearance::undecided);
    if (e.clearance == d.clearance) return;
    RC_TAG("disagreement at a touch");
    RC_ASSERT(touches_within_rounding(p, *env, at, f));
  });
}

TEST(BackendProperties, CollisionVerdictsAgreeAwayFromTouching) { collision_verdicts_agree(Bodies::convex); }
TEST(BackendProperties, CollisionVerdictsAgreeAwayFromTouchingForSimpleBodies) {
  collision_verdicts_agree(Bodies::simple);
}

// 23. The swept regions of a turn in place (proofs/swept_rotation.md) against the advancement and
// fine samples: every pair apart ⇒ the motion is not found colliding and no sample collides;
// some pair meeting ⇒ the motion is not found free.
void turns_swept_agree(Bodies bodies) {
  check_reaching({"every pair apart", "some pair meets"}, [&](Reached& reached) {
    const test::ProblemCase c = random_case(bodies);
    const Problem p = c.problem();
    const std::optional<Environment> env = random_environment(p);
    if (!env) RC_DISCARD("an invalid random environment");
    const std::array<double, 4> f = parameter_values(*test::grasps());
    const Placement a = random_placement(p, 3.0);
    const exact::ExactChecker checker(p);
    const exact::ExactMotionValidator exact(checker, 0.1);
    if (exact.check_body(*env, a, f).clearance != Clearance::free) RC_DISCARD("not free at the start");
    const Placement b{a.x, a.y, a.theta + between(-3.0, 3.0)};
    if (b.theta == a.theta) RC_DISCARD("no turn");
    const Turn turn = turn_between(a, b, Interpolation::direct);
    const SweptPairs swept = exact.swept_rotation(*env, a, turn.enclosure, f);
    bool apart = true, meets = false;
    for (const auto& row : swept)
      for (Truth t : row) apart &= t == Truth::no, meets |= t == Truth::yes;
    reached("every pair apart", apart);
    reached("some pair meets", meets);
    const MotionClearance m = exact.check_motion(*env, BodyMotion::move(a, b, f));
    if (apart) {
      RC_ASSERT(m.clearance != Clearance::collides);
      const sampled::SampledChecker samples(p, 0.95);
      // 50 steps over the turn (sd against the placement distance, 0.5|Δθ| here).
      RC_ASSERT(sampled_motion_clearance(*samples.motion_validator(placement_distance(a, b) / 50), *env,
                                         BodyMotion::move(a, b, f))
                    .clearance != Clearance::collides);
    }
    if (meets) RC_ASSERT(m.clearance != Clearance::free);
  });
}

TEST(BackendProperties, TurnsInPlaceSweptAgreeWithTheAdvancement) { turns_swept_agree(Bodies::convex); }
TEST(BackendProperties, TurnsInPlaceSweptAgreeWithTheAdvancementForSimpleBodies) { turns_swept_agree(Bodies::simple); }

// 20. Motions among obstacles (docs/model.md §10, proofs/conservative_advancement.md): the
// continuous decision bounds every sampled one. Wherever the exact backend says collision-free,
// samples at any sd say so too; wherever samples find a collision, the exact backend says the
// motion collides (but for a sample touching to within rounding); the motion backwards gets the
// same verdict; and an exact collision's witness collides in double too (but within rounding).
// Moves (rotations, translations and both), regrasps at a placement (parallel, or sequential in
// a random order) and combined motions are drawn; a collision the samples step over is reached.
void continuous_verdicts_bound_sampled(Bodies bodies) {
  check_reaching(
      {"free", "collides", "samples step over a collision", "pure rotation", "pure translation",
       "regrasp at a placement", "combined"},
      [&](Reached& reached) {
        const test::ProblemCase c = random_case(bodies);
        const Problem p = c.problem();
        const double size = p.polygon.diameter();
        const std::optional<Environment> env = random_environment(p);
        if (!env) RC_DISCARD("an invalid random environment");
        const Grasp g1 = *test::grasps(), g2 = *test::grasps();
        const std::array<double, 4> f = parameter_values(g1);
        const Placement a = random_placement(p, 3.0);
        const int kind = test::uniform(0, 5);  // moves: 0 rotation, 1 translation, 2 both; 3 regrasp; 4 combined
        Placement b = a;
        if (kind == 0 || kind == 2 || kind == 4) b.theta = a.theta + between(-3.0, 3.0);
        if (kind == 1 || kind == 2 || kind == 4)
          b.x = a.x + size * between(-1.5, 1.5), b.y = a.y + size * between(-1.5, 1.5);
        reached("pure rotation", kind == 0);
        reached("pure translation", kind == 1);
        reached("regrasp at a placement", kind == 3);
        reached("combined", kind == 4);
        const RegraspMotion regrasp = RegraspMotion::make(g1, g2, {0, 1, 2, 3}, Interpolation::shortest);
        const bool sequential = test::uniform(0, 2) == 1;
        const std::optional<Order> order =
            sequential ? std::optional<Order>(all_permutations()[static_cast<std::size_t>(test::uniform(0, 24))])
                       : std::nullopt;
        const std::vector<Stage> stages =
            regrasp_stages(regrasp, sequential ? Method::sequential : Method::parallel, order);
        const bool backwards = test::uniform(0, 2) == 1;
        auto motion = [&](bool reversed) {
          const Placement& from = reversed ? b : a;
          const Placement& to = reversed ? a : b;
          if (kind < 3) return BodyMotion::move(from, to, f);
          if (kind == 3) return BodyMotion::regrasp(a, stages, backwards != reversed);
          return BodyMotion::combined(from, to, stages, Interpolation::direct, backwards != reversed);
        };
        const exact::ExactChecker exact(p);
        const sampled::SampledChecker samples(p, 0.95);
        // sd as a share of the larger of the move's distance (which mixes lengths with 0.5|Δθ|) and
        // the fingers' largest travel: 2, 10, 50 steps.
        double reach = placement_distance(a, b);
        for (const Stage& st : stages) reach = std::max(reach, st.travel_length(p.boundary));
        if (!(reach > 0)) RC_DISCARD("no motion");
        const MotionClearance e = exact.motion_validator(reach / 10)->check_motion(*env, motion(false));
        const MotionClearance back = exact.motion_validator(reach / 10)->check_motion(*env, motion(true));
        RC_ASSERT(e.clearance != Clearance::undecided);
        RC_ASSERT(back.clearance == e.clearance);
        reached("free", e.clearance == Clearance::free);
        reached("collides", e.clearance == Clearance::collides);
        auto near_touch = [&](const Placement& at, const std::array<double, 4>& fingers) {
          return touches_within_rounding(p, *env, at, fingers);
        };
        const BodyMotion m = motion(false);
        if (kind < 3) {
          // The move through the oracle, re-checked by the independent checker: the witness's part
          // meets its target there; a free answer's every clearance and its coverage of [0, 1].
          nlohmann::json obstacles = nlohmann::json::array();
          for (const Obstacle& o : env->obstacles()) obstacles.push_back(vertices_to_json(o.exact_vertices()));
          const BoundingRectangle& bb = env->bounds();
          const nlohmann::json environment{
              {"bounds", nlohmann::json::array({nlohmann::json::array({to_string(bb.xmin), to_string(bb.ymin)}),
                                                nlohmann::json::array({to_string(bb.xmax), to_string(bb.ymax)})})},
              {"obstacles", obstacles}};
          nlohmann::json radius = c.radius.is_relative() ? nlohmann::json{{"factor", to_string(c.radius.value())}}
                                                         : nlohmann::json(to_string(c.radius.value()));
          const nlohmann::json query{{"query", "move"},
                                     {"polygon", vertices_to_json(c.vertices)},
                                     {"radius", radius},
                                     {"grasp", grasp_to_json(g1)},
                                     {"environment", environment},
                                     {"from", nlohmann::json::array({a.x, a.y, a.theta})},
                                     {"to", nlohmann::json::array({b.x, b.y, b.theta})}};
          const nlohmann::json answer = exact_oracle_answer(query);
          RC_ASSERT(answer["verdict"] == to_string(e.clearance == Clearance::free ? Verdict::valid : Verdict::invalid));
          const std::string problem = recheck::check_move_answer(query, answer);
          if (!problem.empty()) RC_FAIL(problem);
        }
        if (e.clearance == Clearance::collides) {
          const Placement w = m.placement(e.t);
          const std::array<double, 4> fw = m.fingers_at(e.t);
          RC_ASSERT(double_body_collision(p, *env, w, fw).clearance == Clearance::collides || near_touch(w, fw));
          RC_ASSERT(e.continuous && e.continuous->free_until <= e.t);
        }
        for (const int steps : {2, 10, 50}) {
          const MotionClearance s = samples.motion_validator(reach / steps)->check_motion(*env, m);
          if (e.clearance == Clearance::free) {
            RC_ASSERT(s.clearance == Clearance::free || near_touch(m.placement(s.t), m.fingers_at(s.t)));
          } else if (s.clearance == Clearance::collides) {
            RC_ASSERT(e.clearance == Clearance::collides);
          }
          if (steps == 2)
            reached("samples step over a collision",
                    e.clearance == Clearance::collides && s.clearance == Clearance::free);
        }
      });
}

TEST(BackendProperties, ContinuousMotionVerdictsBoundTheSampledOnes) {
  continuous_verdicts_bound_sampled(Bodies::convex);
}
TEST(BackendProperties, ContinuousMotionVerdictsBoundTheSampledOnesForSimpleBodies) {
  continuous_verdicts_bound_sampled(Bodies::simple);
}

}  // namespace
}  // namespace regrasp
