// Property-based cross-checks of the exact and sampled backends on random convex polygons.
// Each property is an RC_GTEST_PROP under the CTest label `property`; CI runs them
// with a fixed seed (RC_PARAMS in tests/CMakeLists.txt), RC_PARAMS raises the budget.
// One file for the whole suite (docs/testing.md lists the properties): they share the band test
// and the helpers that re-check an answer, and the long-run script names them as one binary.
//
// The *degeneracy band*: a state some condition of which is within 10^-9 of zero relative to
// its scale (cofactors: the largest contact coordinate M; distances: M²). Outside it, double
// arithmetic (error ~10^-15 of the scale) cannot get a sign wrong, so the backends must agree;
// inside it, disagreements are tagged and counted, not failures.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <tuple>

#include "boundary_cases.hpp"
#include "component_search.hpp"
#include "generators.hpp"
#include "motion_query.hpp"
#include "recheck.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/exact/exact_motion_validator.hpp"
#include "regrasp/decide/body_collision.hpp"
#include "regrasp/model/feasibility.hpp"
#include "regrasp/model/finger_travel.hpp"
#include "regrasp/model/form_closure.hpp"
#include "regrasp/plan/grasp_graph.hpp"
#include "regrasp/model/input_error.hpp"
#include "regrasp/io/json_format.hpp"
#include "regrasp/io/oracle.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace regrasp {
namespace {


// The state of four parameters in double, and whether it lies in the degeneracy band.
struct DoubleState {
  bool valid = false;
  bool in_band = false;
};

DoubleState double_state(const Problem& p, const std::array<double, 4>& s) {
  std::array<FingerState, 4> f;
  double m = 0;
  for (int i = 0; i < 4; ++i) {
    f[i] = p.boundary.state(s[i]);
    m = std::max({m, std::fabs(f[i].contact.x), std::fabs(f[i].contact.y), std::fabs(f[i].centre.x),
                  std::fabs(f[i].centre.y)});
  }
  const std::array<Wrench, 4> w{wrench(f[0]), wrench(f[1]), wrench(f[2]), wrench(f[3])};
  const std::array<double, 4> mu = cofactors(w);
  DoubleState out;
  for (double v : mu) out.in_band |= std::fabs(v) <= 1e-9 * m;
  const double four_r2 = 4 * p.radius * p.radius;
  for (const auto& pr : kFingerPairs) {
    const Vec2 d = f[pr[0]].centre - f[pr[1]].centre;
    out.in_band |= std::fabs(d.x * d.x + d.y * d.y - four_r2) <= 1e-9 * m * m;
  }
  out.valid = form_closure_failure(signs_of(mu)) < 0 &&
              overlapping_pair({f[0].centre, f[1].centre, f[2].centre, f[3].centre}, p.radius) < 0;
  return out;
}

// The exact answer for a regrasp by `method` (sequential: in `order`).
RegraspAnswer exact_regrasp(const Problem& p, const RegraspMotion& m, Method method, const Order& order) {
  const exact::ExactChecker exact(p);
  return method == Method::parallel ? exact.check_parallel(m) : exact.check_sequential(m, order);
}

// Two exact answers that must agree. Random regrasps between valid grasps lie on no
// degeneracy (docs/model.md §8: `degenerate` is for configurations within 2^-40 of one), so a
// `degenerate` answer here is a failure too, not a pass.
void assert_same_verdict(const RegraspAnswer& a, const RegraspAnswer& b) {
  RC_ASSERT(a.verdict != Verdict::degenerate);
  RC_ASSERT(b.verdict != Verdict::degenerate);
  RC_ASSERT(a.verdict == b.verdict);
}


std::array<double, 4> state_at(const Stage& stage, double t) {
  return {stage.parameter(0, t), stage.parameter(1, t), stage.parameter(2, t), stage.parameter(3, t)};
}

// The classes a property must reach. A property whose interesting cases never occur proves
// nothing, and RC_CLASSIFY only reports them: check_reaching fails the test when one of its
// classes stays empty over the run (RC_PARAMS sets the budget as for RC_GTEST_PROP).
class Reached {
 public:
  explicit Reached(std::vector<std::string> classes) : classes_(std::move(classes)), counts_(classes_.size(), 0) {}
  /// Counts and classifies class `name` when `hit`.
  void operator()(const std::string& name, bool hit) {
    RC_CLASSIFY(hit, name);
    const auto it = std::find(classes_.begin(), classes_.end(), name);
    if (hit && it != classes_.end()) ++counts_[static_cast<std::size_t>(it - classes_.begin())];
  }
  void expect_all() const {
    for (std::size_t k = 0; k < classes_.size(); ++k) EXPECT_GT(counts_[k], 0) << "\"" << classes_[k] << "\" was never reached";
  }

 private:
  std::vector<std::string> classes_;
  std::vector<int> counts_;
};

// Counts a verdict as "valid" or "not valid".
void classify_verdict(Reached& reached, Verdict v) {
  reached("valid", v == Verdict::valid);
  reached("not valid", v != Verdict::valid);
}

template <class Body>
void check_reaching(std::vector<std::string> classes, Body&& body) {
  Reached reached(std::move(classes));
  EXPECT_TRUE(rc::check([&] { body(reached); }));
  reached.expect_all();
}

// 1. Static agreement outside the degeneracy band; half the grasps are moved onto a cofactor's
// zero, so that the band is reached (asserted below).
TEST(BackendProperties, StaticVerdictsAgreeOutsideTheDegeneracyBand) {
  check_reaching({"in the band"}, [&](Reached& reached) {
    const test::ProblemCase c = *test::problems();
    const Problem p = c.problem();
    const bool onto_zero = *rc::gen::arbitrary<bool>();
    const Grasp g = onto_zero ? test::onto_a_cofactor_zero(p, *test::grasps()) : *test::grasps();
    const GraspAnswer e = exact::ExactChecker(p).check_grasp(g);
    const DoubleState d = double_state(p, parameter_values(g));
    RC_TAG(c.kind);
    reached("in the band", d.in_band);
    if (e.verdict == Verdict::degenerate) {
      RC_TAG("exact degenerate");
      RC_ASSERT(d.in_band);
      return;
    }
    const bool sampled_valid = sampled::SampledChecker(p, 0.95).check_grasp(g).verdict == Verdict::valid;
    if (d.in_band) {
      if (sampled_valid != (e.verdict == Verdict::valid)) RC_TAG("disagreement inside the band");
      return;
    }
    RC_ASSERT(sampled_valid == (e.verdict == Verdict::valid));
  });
}

// A regrasp between two grasps the exact backend accepts, with the thesis's mapping.
struct RegraspCase {
  Problem problem;
  RegraspMotion motion;
};

RegraspCase regrasp_case(Method method) {
  const test::ProblemCase c = *test::problems();
  RC_TAG(c.kind);
  Problem p = c.problem();
  const exact::ExactChecker exact(p);
  const Grasp a = test::valid_grasp(exact);
  const Grasp b = test::partner_grasp(exact, a);
  const auto interpolation = *rc::gen::element(Interpolation::shortest, Interpolation::direct);
  RegraspMotion m = RegraspMotion::make(a, b, thesis_mapping(a, b, interpolation, method), interpolation);
  return {std::move(p), std::move(m)};
}

// A regrasp from a valid grasp in which one finger slides towards its neighbour until their
// centres are 2r(1 + 10⁻⁹) apart (mapping given): at t = 1, a sample of every method, the
// separation lies in the degeneracy band (for all but the largest fingers), yet it holds.
std::optional<RegraspCase> ending_just_apart() {
  const test::ProblemCase c = *test::problems();
  RC_TAG(c.kind);
  Problem p = c.problem();
  const exact::ExactChecker exact(p);
  const Grasp a = test::valid_grasp(exact);
  const int i = test::uniform(0, 4);
  const std::optional<Grasp> b = test::ending_at_separation(p, a, i, test::next_finger(a, i), 1 + 1e-9);
  if (!b) return std::nullopt;
  RegraspMotion m = RegraspMotion::make(a, *b, {0, 1, 2, 3}, Interpolation::shortest);
  return RegraspCase{std::move(p), std::move(m)};
}

// 2. No false rejections: exact valid ⇒ sampled valid at every overlap
// (proofs/exact_valid_implies_sampled_valid.md), but for samples inside the band. Half the cases
// end with two fingers just apart, so that a sample (t = 1) lies in the band while the regrasp is
// valid: "a sample inside the band" is asserted reached. That the sampled backend then rejects
// ("sampled rejects inside the band", the tolerance) is only reported: at 10⁻⁹ of the scale its
// double arithmetic still gets the sign right, so a correct sampled backend hardly ever takes it.
TEST(BackendProperties, ExactValidImpliesSampledValidAtEveryOverlap) {
  check_reaching({"exact valid", "a sample inside the band"}, [&](Reached& reached) {
    const Method method = *rc::gen::element(Method::parallel, Method::sequential);
    const bool just_apart = *rc::gen::arbitrary<bool>();
    const std::optional<RegraspCase> r = just_apart ? ending_just_apart() : std::optional<RegraspCase>(regrasp_case(method));
    if (!r) return;
    const Order order = *rc::gen::elementOf(all_permutations());
    const RegraspAnswer e = exact_regrasp(r->problem, r->motion, method, order);
    reached("exact valid", e.verdict == Verdict::valid);
    if (e.verdict != Verdict::valid) return;
    reached("a sample inside the band", double_state(r->problem, parameter_values(r->motion.end())).in_band);
    for (double o : {0.5, 0.8, 0.9, 0.95, 0.97, 0.99}) {
      const sampled::SampledChecker sampled(r->problem, o);
      const RegraspAnswer s = method == Method::parallel ? sampled.check_parallel(r->motion)
                                                         : sampled.check_sequential(r->motion, order);
      if (s.verdict == Verdict::valid) continue;
      RC_ASSERT(s.witness.has_value());
      const Stage stage = method == Method::parallel ? parallel_stage(r->motion)
                                                     : sequential_stages(r->motion, order)[s.witness->stage];
      const DoubleState d = double_state(r->problem, state_at(stage, s.witness->t));
      RC_ASSERT(d.in_band);
      RC_TAG("sampled rejects inside the band");
    }
  });
}

// The query of a regrasp as the oracle takes it (docs/cli.md), for the problem case `c`.
nlohmann::json regrasp_query(const test::ProblemCase& c, const Grasp& a, const Grasp& b, Method method,
                             const std::optional<Order>& order, MappingRule rule, Interpolation interpolation) {
  nlohmann::json radius = c.radius.is_relative() ? nlohmann::json{{"factor", to_string(c.radius.value())}}
                                                 : nlohmann::json(to_string(c.radius.value()));
  nlohmann::json q{{"polygon", vertices_to_json(c.vertices)}, {"radius", radius}, {"query", "regrasp"},
                   {"method", to_string(method)}, {"from", grasp_to_json(a)}, {"to", grasp_to_json(b)},
                   {"mapping", to_string(rule)}, {"interpolation", to_string(interpolation)}};
  if (order) q["order"] = *order;
  return q;
}

// The exact backend's answer through the oracle, as a user of the program gets it.
nlohmann::json exact_oracle_answer(const nlohmann::json& query) {
  static const exact::ExactBackend backend;
  Oracle oracle(backend);
  return oracle.answer(query);
}

// The answer re-checks in the independent re-checker (tests/recheck/), which builds the
// mapping, the travels, the stages and their instants from the query itself.
// `depth`: how often the re-checker may halve a certified range (a range ending within 10⁻⁹ of
// 2r needs about 40 halvings by plain subdivision; the backend's piece rules need none).
void assert_rechecks(const nlohmann::json& query, const nlohmann::json& answer, int depth = 24) {
  const std::string why = recheck::check_answer(recheck::read_query(query), answer, 128, depth);
  if (!why.empty()) RC_FAIL(why + "\nquery " + query.dump() + "\nanswer " + answer.dump());
}

// 3. Every exact answer re-checks independently: witnesses at their exact instant (and in
// double: a witness's state is not valid there, but for the band), certificates on every
// range; parallel and sequential, one order or all 24, both mapping rules and interpolations.
// For all 24 orders, an order asked alone agrees with the set of valid orders.
TEST(BackendProperties, ExactAnswersRecheckIndependently) {
  check_reaching({"exact valid", "exact invalid"}, [&](Reached& reached) {
    const test::ProblemCase c = *test::problems();
    RC_TAG(c.kind);
    const Problem p = c.problem();
    const exact::ExactChecker exact(p);
    const Grasp a = test::valid_grasp(exact), b = test::partner_grasp(exact, a);
    const Method method = *rc::gen::element(Method::parallel, Method::sequential);
    const bool one_order = method == Method::sequential && *rc::gen::arbitrary<bool>();
    const std::optional<Order> order =
        one_order ? std::optional<Order>(*rc::gen::elementOf(all_permutations())) : std::nullopt;
    const MappingRule rule = *rc::gen::element(MappingRule::given, MappingRule::thesis);
    const Interpolation interpolation = *rc::gen::element(Interpolation::shortest, Interpolation::direct);
    const nlohmann::json q = regrasp_query(c, a, b, method, order, rule, interpolation);
    const nlohmann::json answer = exact_oracle_answer(q);
    RC_TAG(std::string(to_string(method)) + (method == Method::sequential ? (one_order ? ", one order" : ", all orders") : ""));
    reached("exact valid", answer["verdict"] == "valid");
    reached("exact invalid", answer["verdict"] == "invalid");
    assert_rechecks(q, answer);
    if (answer["verdict"] == "invalid" && !order) {
      // The witness's state in double: not valid, but for the band.
      const RegraspMotion m = RegraspMotion::make(a, b, answer["mapping"].get<Permutation>(), interpolation);
      const nlohmann::json& w = answer["witness"];
      const Stage stage = method == Method::parallel ? parallel_stage(m)
                                                     : sequential_stages(m, w["order"].get<Order>())[w["stage"].get<std::size_t>()];
      const DoubleState d = double_state(p, state_at(stage, w["t"].get<double>()));
      RC_ASSERT(!d.valid || d.in_band);
    }
    if (method == Method::sequential && !order) {
      const auto valid = answer["valid_orders"].get<std::vector<Order>>();
      {
        const Order o = *rc::gen::elementOf(all_permutations());
        const nlohmann::json one = regrasp_query(c, a, b, method, o, rule, interpolation);
        const nlohmann::json single = exact_oracle_answer(one);
        assert_rechecks(one, single);
        if (single["verdict"] != "degenerate" && answer["verdict"] != "degenerate")
          RC_ASSERT((single["verdict"] == "valid") == (std::find(valid.begin(), valid.end(), o) != valid.end()));
      }
    }
  });
}

// Degenerate-targeting: a regrasp that ends with two fingers 2r(1 ± 10⁻⁹) apart. Finger i of a
// valid grasp slides towards its neighbour j (which stands) to where, by bisection in double,
// their centres are that far apart: just feasible or just overlapping at t = 1, far inside the
// degeneracy band of a sampled check yet a thousand times its rounding. The exact backend must
// decide it (overlapping: `invalid`, with a witness) and its answer must re-check; both sides are
// reached (asserted).
TEST(BackendProperties, RegraspsEndingAtTwoRadiiAreDecided) {
  check_reaching({"ends overlapping", "ends apart"}, [&](Reached& reached) {
    const test::ProblemCase c = *test::problems();
    const Problem p = c.problem();
    const exact::ExactChecker exact(p);
    const Grasp a = test::valid_grasp(exact);
    const int i = test::uniform(0, 4);
    const bool overlap = *rc::gen::arbitrary<bool>();
    const std::optional<Grasp> end = test::ending_at_separation(p, a, i, test::next_finger(a, i), overlap ? 1 - 1e-9 : 1 + 1e-9);
    if (!end) RC_DISCARD("the two fingers start too close");
    const Grasp& b = *end;
    const nlohmann::json q = regrasp_query(c, a, b, Method::parallel, std::nullopt, MappingRule::given, Interpolation::shortest);
    const nlohmann::json answer = exact_oracle_answer(q);
    reached("ends overlapping", overlap);
    reached("ends apart", !overlap);
    RC_ASSERT(answer["verdict"] != "degenerate");
    if (overlap) RC_ASSERT(answer["verdict"] == "invalid");
    assert_rechecks(q, answer, 60);
  });
}

// Degenerate-targeting: parallel regrasps that graze a boundary strictly inside the motion
// (tests/support/boundary_cases.hpp). One finger's end is moved so that a separation or a
// cofactor comes within 10⁻⁹ of zero (relative to its scale) and turns back ("just clear"), or
// crosses it for an interval of about 10⁻⁵ in t ("just through"). The exact backend decides
// every one (the margin is far above its resolution: never `degenerate`), a crossing is
// `invalid`, every answer re-checks, and sampling at o = 0.95 misses such a loss (the thesis's
// Figure 3.4 failure; reaching it is asserted, so that the cases are as hard as claimed).
TEST(BackendProperties, RegraspsGrazingABoundaryMidMotionAreDecided) {
  const std::vector<std::string> sides{"separation just clear", "separation just through", "cofactor just clear",
                                       "cofactor just through"};
  std::vector<std::string> classes = sides;
  classes.push_back("sampling misses a loss");
  check_reaching(classes, [&](Reached& reached) {
    const test::ProblemCase c = *test::problems();
    RC_TAG(c.kind);
    const Problem p = c.problem();
    const exact::ExactChecker exact(p);
    // Far partners: a long motion, along which a cofactor has an interior least value.
    const Grasp a = test::valid_grasp(exact), b = test::valid_grasp(exact);
    const auto kind = *rc::gen::element(test::Condition::Kind::cofactor, test::Condition::Kind::separation);
    const bool through = *rc::gen::arbitrary<bool>();
    const std::optional<test::Graze> graze = test::grazing_mid_motion(p, a, b, kind, through ? -1e-9 : 1e-9);
    RC_CLASSIFY(!graze, "no graze found");
    if (!graze) return;
    const std::string side = graze->condition.name() + (through ? " just through" : " just clear");
    for (const std::string& name : sides) reached(name, name == side);
    const nlohmann::json q = regrasp_query(c, graze->from, graze->to, Method::parallel, std::nullopt, MappingRule::given, Interpolation::shortest);
    const nlohmann::json answer = exact_oracle_answer(q);
    RC_ASSERT(answer["verdict"] != "degenerate");
    if (through) {
      RC_ASSERT(answer["verdict"] == "invalid");
      const RegraspMotion m = RegraspMotion::make(graze->from, graze->to, {0, 1, 2, 3}, Interpolation::shortest);
      reached("sampling misses a loss", sampled::SampledChecker(p, 0.95).check_parallel(m).verdict == Verdict::valid);
    }
    assert_rechecks(q, answer, 60);
  });
}

// Degenerate-targeting: fingers sent past each other (docs/model.md §4: a swap passes through equal
// parameters, where the centres coincide). Two neighbouring fingers of a valid grasp exchange
// places (mapping given, the shorter way: they move towards each other and cross): both ends
// are the same valid configuration, yet every such regrasp is invalid, with a witness that
// re-checks.
RC_GTEST_PROP(BackendProperties, FingersSentPastEachOtherAreInvalid, ()) {
  const test::ProblemCase c = *test::problems();
  const Problem p = c.problem();
  const exact::ExactChecker exact(p);
  const Grasp from = test::valid_grasp(exact);
  const int i = test::uniform(0, 4), j = (i + 1) % 4;
  Grasp to = from;
  to[i] = from[j];
  to[j] = from[i];
  const RegraspMotion m = RegraspMotion::make(from, to, {0, 1, 2, 3}, Interpolation::shortest);
  const RegraspAnswer e = exact.check_parallel(m);
  RC_TAG(p.boundary.feature_at(from[i].parameter().value) == p.boundary.feature_at(from[j].parameter().value) ? "one feature" : "two features");
  RC_ASSERT(e.verdict == Verdict::invalid);
  const std::string why = test::recheck_answer(p, m, e, std::nullopt);
  if (!why.empty()) RC_FAIL(why);
}

// 4. Convergence: a certified failing interval of length w ⇒ sampled invalid at every overlap
// whose step 1/N in t is shorter than w (some sample falls inside it).
TEST(BackendProperties, SamplingFindsEveryFailureLongerThanItsStep) {
  check_reaching({"a failure longer than a step"}, [&](Reached& reached) {
    const RegraspCase r = regrasp_case(Method::parallel);
    const RegraspAnswer e = exact::ExactChecker(r.problem).check_parallel(r.motion);
    if (e.verdict != Verdict::invalid) return;
    const Stage stage = parallel_stage(r.motion);
    // The widest dyadic interval [t* − w/2, t* + w/2] ∩ [0, 1] the independent checker certifies
    // as failing throughout.
    const Rational t = parse_rational(e.witness->t_exact, "t");
    Rational w;
    for (int k = 1; k <= 30; ++k) {
      const Rational half(mpq_class(1, mpz_class(1) << (k + 1)));
      const Rational lo = t - half < 0 ? Rational(0) : Rational(t - half), hi = t + half > 1 ? Rational(1) : Rational(t + half);
      if (recheck::certainly_invalid(test::recheck_query(r.problem, r.motion, Method::parallel, std::nullopt), std::nullopt,
                                     0, lo, hi, 128)) {
        w = hi - lo;
        break;
      }
    }
    RC_CLASSIFY(w > 0, "failing interval certified");
    if (!(w > 0)) return;
    for (double o : {0.5, 0.8, 0.9, 0.95, 0.97, 0.99}) {
      // N of docs/model.md §7, computed here rather than asked of the sampled backend.
      const double d = stage.travel_length(r.problem.boundary);
      const std::int64_t n = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(d / ((1 - o) * 2 * r.problem.radius))));
      if (Rational(1) / n >= w) continue;
      reached("a failure longer than a step", true);
      RC_ASSERT(sampled::SampledChecker(r.problem, o).check_parallel(r.motion).verdict == Verdict::invalid);
    }
  });
}

// 6. Grasp graphs: edges and components equal an independent recount (each pair decided
// directly, components by a depth-first search), and the union's largest component is at
// least each method's.
TEST(BackendProperties, GraspGraphsEqualAnIndependentRecount) {
  check_reaching({"some edge"}, [&](Reached& reached) {
    const test::ProblemCase c = *test::problems();
    const Problem p = c.problem();
    const bool exact = *rc::gen::arbitrary<bool>();
    const sampled::SampledChecker sampled(p, 0.95);
    const exact::ExactChecker certified(p);
    const Checker& checker = exact ? static_cast<const Checker&>(certified) : sampled;
    GeneratedGrasps g;
    for (int k = 0; k < 7; ++k) g.grasps.push_back(test::valid_grasp(checker));
    GraspGraphOptions options;
    options.threads = test::uniform(1, 4);
    const GraspGraph graph = build_grasp_graph(checker, g, options);
    const int n = static_cast<int>(g.grasps.size());
    std::vector<std::pair<int, int>> edges_p, edges_s, edges_u;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        const Grasp& a = g.grasps[i];
        const Grasp& b = g.grasps[j];
        const RegraspMotion mp = RegraspMotion::make(a, b, thesis_mapping(a, b, Interpolation::shortest, Method::parallel),
                                                     Interpolation::shortest);
        const RegraspMotion ms = RegraspMotion::make(
            a, b, thesis_mapping(a, b, Interpolation::shortest, Method::sequential), Interpolation::shortest);
        const bool ep = checker.check_parallel(mp).verdict == Verdict::valid;
        const bool es = checker.check_all_orders(ms).verdict == Verdict::valid;
        for (auto [edge, edges] : {std::pair{ep, &edges_p}, std::pair{es, &edges_s}, std::pair{ep || es, &edges_u}})
          if (edge) edges->push_back({i, j});
      }
    auto largest = [&](const std::vector<std::pair<int, int>>& edges) { return test::component_sizes(n, edges).front(); };
    RC_ASSERT(graph.parallel.edges == static_cast<std::int64_t>(edges_p.size()));
    RC_ASSERT(graph.sequential.edges == static_cast<std::int64_t>(edges_s.size()));
    RC_ASSERT(graph.combined.edges == static_cast<std::int64_t>(edges_u.size()));
    RC_ASSERT(graph.parallel.largest == largest(edges_p));
    RC_ASSERT(graph.sequential.largest == largest(edges_s));
    RC_ASSERT(graph.combined.largest == largest(edges_u));
    RC_ASSERT(graph.combined.largest >= std::max(graph.parallel.largest, graph.sequential.largest));
    reached("some edge", !edges_u.empty());
  });
}

// 4. (continued) The sampled backend checks exactly docs/model.md §7's samples: a sampled witness is a
// state k/N with N computed here by the rule, and it fails by the double state check.
TEST(BackendProperties, SampledWitnessesAreTheSamplesOfTheStepRule) {
  check_reaching({"sampled invalid"}, [&](Reached& reached) {
    const RegraspCase r = regrasp_case(Method::parallel);
    const double o = *rc::gen::element(0.5, 0.8, 0.9, 0.95, 0.97, 0.99);
    const RegraspAnswer s = sampled::SampledChecker(r.problem, o).check_parallel(r.motion);
    reached("sampled invalid", s.verdict == Verdict::invalid);
    if (s.verdict != Verdict::invalid) return;
    const Stage stage = parallel_stage(r.motion);
    const double d = stage.travel_length(r.problem.boundary);
    const std::int64_t n = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(d / ((1 - o) * 2 * r.problem.radius))));
    const std::string& text = s.witness->t_exact;
    const std::size_t slash = text.find('/');
    RC_ASSERT(slash != std::string::npos);
    const std::int64_t k = std::stoll(text.substr(0, slash)), big_n = std::stoll(text.substr(slash + 1));
    RC_ASSERT(big_n == n);
    RC_ASSERT(k >= 0 && k <= n);
    const DoubleState state = double_state(r.problem, state_at(stage, static_cast<double>(k) / static_cast<double>(n)));
    RC_ASSERT(!state.valid || state.in_band);
  });
}

// 5. Invariance of the exact verdicts under exact similarities: translation by a rational
// vector, rotation by a Pythagorean rotation, uniform scaling (polygon and absolute radius).
// Parameters are unchanged by all three (the boundary and its origin move with the polygon).
TEST(BackendProperties, ExactVerdictsAreInvariantUnderExactSimilarities) {
  check_reaching({"valid", "not valid"}, [&](Reached& reached) {
    const test::ProblemCase c = *test::problems();
    const Problem p = c.problem();
    const exact::ExactChecker exact(p);
    const Grasp a = test::valid_grasp(exact), b = test::partner_grasp(exact, a);
    static const int triples[][3] = {{3, 4, 5}, {5, 12, 13}, {8, 15, 17}, {7, 24, 25}};
    const auto& tr = triples[test::uniform(0, 4)];
    const Rational cs = ratio(tr[0], tr[2]), sn = ratio(tr[1], tr[2]);
    const Rational dx = ratio(test::uniform(-1000, 1000), 7), dy = ratio(test::uniform(-1000, 1000), 3);
    const Rational k = ratio(test::uniform(1, 50), test::uniform(1, 50));
    test::ProblemCase moved = c;
    for (RationalPoint& v : moved.vertices) {
      const Rational x = v.x, y = v.y;
      v = {k * (cs * x - sn * y) + dx, k * (sn * x + cs * y) + dy};
    }
    if (!c.radius.is_relative()) moved.radius = FingerRadius::absolute(k * c.radius.value());
    // Moved far from the origin, a very short edge may not survive rounding to double (the
    // double-precision parts refuse it with an InputError): such a case says nothing here.
    std::optional<Problem> moved_problem;
    try {
      moved_problem.emplace(moved.problem());
    } catch (const InputError&) {
      RC_DISCARD("the moved polygon does not survive rounding to double");
    }
    const Problem& q = *moved_problem;
    const RegraspMotion m = RegraspMotion::make(a, b, {0, 1, 2, 3}, Interpolation::shortest);
    const exact::ExactChecker exact_moved(q);
    const GraspAnswer ga = exact.check_grasp(b), gb = exact_moved.check_grasp(b);
    if (ga.verdict != Verdict::degenerate && gb.verdict != Verdict::degenerate) RC_ASSERT(ga.verdict == gb.verdict);
    const RegraspAnswer ra = exact.check_parallel(m), rb = exact_moved.check_parallel(m);
    if (ra.verdict != Verdict::degenerate && rb.verdict != Verdict::degenerate) RC_ASSERT(ra.verdict == rb.verdict);
    classify_verdict(reached, ra.verdict);
  });
}

// 5. Reversal: a → b valid ⇔ b → a valid (the same states in reverse), in parallel with the
// inverse mapping and sequentially with the order reversed.
TEST(BackendProperties, ReversedRegraspsHaveTheSameExactVerdict) {
  check_reaching({"valid", "not valid"}, [&](Reached& reached) {
    const Method method = *rc::gen::element(Method::parallel, Method::sequential);
    const RegraspCase r = regrasp_case(method);
    const RegraspMotion& m = r.motion;
    const Grasp from = m.start(), to = m.end();
    // The reverse motion: finger i goes from to[i] back to from[i]; identity mapping on the
    // grasps as indexed by finger.
    const RegraspMotion back = RegraspMotion::make(to, from, {0, 1, 2, 3}, m.interpolation);
    const Order order = *rc::gen::elementOf(all_permutations());
    const Order reversed{order[3], order[2], order[1], order[0]};
    const RegraspAnswer f = exact_regrasp(r.problem, m, method, order);
    const RegraspAnswer g = exact_regrasp(r.problem, back, method, reversed);
    classify_verdict(reached, f.verdict);
    assert_same_verdict(f, g);
  });
}

// 5. Relabelling the fingers (the mapping permuted to match) changes no exact verdict.
TEST(BackendProperties, ExactVerdictsAreInvariantUnderRelabellingTheFingers) {
  check_reaching({"valid", "not valid"}, [&](Reached& reached) {
    const Method method = *rc::gen::element(Method::parallel, Method::sequential);
    const RegraspCase r = regrasp_case(method);
    const Permutation pi = *rc::gen::elementOf(all_permutations());  // finger i becomes finger pi[i]
    const Grasp a = r.motion.start(), b = r.motion.end();
    Grasp a2;
    for (int i = 0; i < 4; ++i) a2[pi[i]] = a[i];
    // The targets as indexed by the new labels: new finger pi[i] goes where old finger i went.
    Grasp b2;
    for (int i = 0; i < 4; ++i) b2[pi[i]] = b[i];
    const RegraspMotion m2 = RegraspMotion::make(a2, b2, {0, 1, 2, 3}, r.motion.interpolation);
    const RegraspMotion m1 = RegraspMotion::make(a, b, {0, 1, 2, 3}, r.motion.interpolation);
    const Order order = *rc::gen::elementOf(all_permutations());
    const Order order2{pi[order[0]], pi[order[1]], pi[order[2]], pi[order[3]]};
    const RegraspAnswer x = exact_regrasp(r.problem, m1, method, order);
    const RegraspAnswer y = exact_regrasp(r.problem, m2, method, order2);
    classify_verdict(reached, x.verdict);
    assert_same_verdict(x, y);
  });
}

// Degenerate-targeting: a grasp solved onto the form-closure boundary. Fingers 1–3 on random
// edges of a grid polygon (exact contacts), finger 3's λ solved so that μ_1 = det(w_2, w_3, w_4)
// is exactly zero (its torque is affine in λ): the exact backend must find the zero in
// rationals, whatever finger 0 does.
TEST(BackendProperties, GraspsSolvedOntoTheFormClosureBoundaryAreNotFormClosure) {
  check_reaching({"double says form closure"}, [&](Reached& reached) {
    const Problem p = (*test::problems("grid")).problem();
    const std::size_t n = p.polygon.size();
    auto edge = [&](std::size_t i, const Rational& l) { return FingerPosition::on_edge(p.polygon, static_cast<long>(i), l, "c"); };
    Grasp g;
    for (int i = 0; i < 3; ++i)
      g[i] = edge(static_cast<std::size_t>(test::uniform<int>(0, static_cast<int>(n))), ratio(test::uniform(0, 17), 16));
    const std::size_t e3 = static_cast<std::size_t>(test::uniform<int>(0, static_cast<int>(n)));
    // det(w_1, w_2, w_3(λ)) = A + Bλ: evaluate at λ = 0 and 1.
    auto mu0 = [&](const Rational& l) {
      Grasp h = g;
      h[3] = edge(e3, l);
      std::array<WrenchT<Rational>, 4> w;
      for (int i = 0; i < 4; ++i) {
        const RationalPoint cp = exact_contact_point(p.polygon, h[i]), nn = exact_inward_normal(p.polygon, h[i]);
        w[i] = make_wrench(cp.x, cp.y, nn.x, nn.y);
      }
      return cofactor(w, 0);
    };
    const Rational at0 = mu0(Rational(0)), at1 = mu0(Rational(1));
    RC_PRE(at0 != at1);
    const Rational lambda = at0 / (at0 - at1);
    RC_PRE(lambda >= 0 && lambda <= 1);
    g[3] = edge(e3, lambda);
    const GraspAnswer a = exact::ExactChecker(p).check_grasp(g);
    RC_ASSERT(a.form_closure_decided);
    RC_ASSERT(!a.form_closure);
    RC_ASSERT(a.verdict == Verdict::invalid);
    reached("double says form closure", sampled::SampledChecker(p, 0.95).check_grasp(g).form_closure);
  });
}

// Degenerate-targeting: regrasps between exact contacts on random rectangles (rational centres)
// re-check exactly, witnesses at their exact instant, certificates at 17 exact instants.
TEST(BackendProperties, RegraspsBetweenExactContactsRecheckExactly) {
  check_reaching({"valid", "invalid"}, [&](Reached& reached) {
    const long w = test::uniform(1, 9), h = test::uniform(1, 9);
    const Problem p(ConvexPolygon({{Rational(0), Rational(0)}, {Rational(w), Rational(0)}, {Rational(w), Rational(h)},
                                   {Rational(0), Rational(h)}}),
                    FingerRadius::absolute(ratio(1, test::uniform(5, 40))));
    Grasp from, to;
    // Mostly one finger per edge (a rectangle's form closure needs all four edges).
    const bool spread = test::uniform(0, 4) != 0;
    for (int i = 0; i < 4; ++i) {
      const long e = spread ? i : test::uniform(0, 4);
      from[i] = FingerPosition::on_edge(p.polygon, e, ratio(test::uniform(0, 33), 32), "from");
      to[i] = *rc::gen::arbitrary<bool>() ? from[i] : FingerPosition::on_edge(p.polygon, e, ratio(test::uniform(0, 33), 32), "to");
    }
    const bool parallel = *rc::gen::arbitrary<bool>();
    const std::optional<Order> order =
        parallel ? std::nullopt : std::optional<Order>(*rc::gen::elementOf(all_permutations()));
    const test::ProblemCase c{p.polygon.exact_vertices(), p.radius_spec, "rectangle"};
    const nlohmann::json q = regrasp_query(c, from, to, parallel ? Method::parallel : Method::sequential, order,
                                           MappingRule::given, Interpolation::shortest);
    const nlohmann::json a = exact_oracle_answer(q);
    RC_ASSERT(a["verdict"] != "degenerate");
    reached("valid", a["verdict"] == "valid");
    reached("invalid", a["verdict"] == "invalid");
    assert_rechecks(q, a);
    if (a["verdict"] == "invalid") return;
    // And at 17 exact instants of every stage, in rational arithmetic.
    const recheck::Query rq = recheck::read_query(q);
    for (const nlohmann::json& s : a["certificate"]["stages"])
      for (int k = 0; k <= 16; ++k) {
        const auto v = recheck::exact_contact_conditions(rq, order, s["stage"].get<int>(), recheck::Q(k, 16));
        for (int j = 0; j < 4; ++j) RC_ASSERT(sgn(v[j]) == s["cofactor_sign"].get<int>());
        for (int j = 4; j < 10; ++j) RC_ASSERT(sgn(v[j]) > 0);
      }
  });
}

// Whether a finger's route from `from` to `to` and its route back go the same way round: an
// exact half-turn tie (counter-clockwise both ways), so the regrasp backwards is another path.
bool a_route_ties(const Problem& p, const Grasp& from, const Grasp& to) {
  const RegraspMotion ahead = RegraspMotion::make(from, to, {0, 1, 2, 3}, Interpolation::shortest, "from/to", p);
  const RegraspMotion back = RegraspMotion::make(to, from, {0, 1, 2, 3}, Interpolation::shortest, "from/to", p);
  for (int i = 0; i < 4; ++i)
    if (ahead.fingers[i].route && back.fingers[i].route &&
        ahead.fingers[i].route->counter_clockwise == back.fingers[i].route->counter_clockwise)
      return true;
  return false;
}

// Sequential regrasps between exact contacts across vertices (docs/model.md §6, routes) on a
// triangle, two quadrilaterals and a pentagon at random radii: the fingers on the edges in turn
// (two on one edge of the triangle), one or two of them sent round a corner onto the next or the
// previous edge (or, now and then, to a vertex contact of that corner, its direction the sum of
// the two edges' outward normals). Never degenerate; every answer re-checks along the
// re-checker's own routes; an order asked alone agrees with the set of valid orders; and the
// regrasp run backwards (the order reversed) has the same verdict unless a route is an exact
// half-turn tie (which goes counter-clockwise both ways, so the paths differ).
TEST(BackendProperties, SequentialRegraspsAcrossVerticesAreDecidedAndRecheck) {
  const std::vector<std::vector<std::array<long, 2>>> shapes{{{0, 0}, {4, 0}, {1, 3}},
                                                             {{0, 0}, {4, 1}, {3, 3}, {0, 2}},
                                                             {{0, 0}, {5, 0}, {6, 3}, {1, 4}},
                                                             {{0, 0}, {4, 0}, {5, 3}, {2, 5}, {-1, 3}}};
  check_reaching({"valid", "invalid"}, [&](Reached& reached) {
    const auto& shape = *rc::gen::elementOf(shapes);
    std::vector<RationalPoint> vertices;
    for (const auto& v : shape) vertices.push_back({Rational(v[0]), Rational(v[1])});
    const Problem p(ConvexPolygon(vertices), FingerRadius::absolute(ratio(1, test::uniform(6, 30))));
    const int n = static_cast<int>(shape.size());
    auto outward = [&](int edge) {
      const RationalPoint& a = vertices[static_cast<std::size_t>(edge)];
      const RationalPoint& b = vertices[static_cast<std::size_t>((edge + 1) % n)];
      return RationalPoint{b.y - a.y, a.x - b.x};
    };
    Grasp from, to;
    std::array<int, 4> edge{};
    for (int i = 0; i < 4; ++i) {
      edge[i] = n == 3 ? std::min(i, 2) : i % n;
      from[i] = FingerPosition::on_edge(p.polygon, edge[i], ratio(test::uniform(1, 16), 16), "from");
    }
    // From a valid grasp (most random ones are not; a regrasp from them says little).
    static const exact::ExactBackend backend;
    RC_PRE(backend.checker(p)->check_grasp(from).verdict == Verdict::valid);
    to = from;
    const int moves = test::uniform(1, 3);
    for (int m = 0; m < moves; ++m) {
      const int k = test::uniform(0, 4);
      const bool forward = *rc::gen::arbitrary<bool>();
      const int target = forward ? (edge[k] + 1) % n : (edge[k] + n - 1) % n;
      if (test::uniform(0, 8) == 0) {
        const int v = forward ? target : edge[k];  // the corner between the two edges
        const RationalPoint d0 = outward((v + n - 1) % n), d1 = outward(v);
        to[k] = FingerPosition::at_vertex(p.polygon, v, d0.x + d1.x, d0.y + d1.y, "to");
      } else {
        // Short of the first finger it meets there, mostly (else it passes it: invalid).
        Rational limit = forward ? Rational(1) : Rational(0);
        for (int j = 0; j < 4; ++j)
          if (j != k && to[j].kind() == FingerPosition::Kind::edge && static_cast<int>(to[j].index()) == target)
            limit = forward ? std::min(limit, to[j].lambda()) : std::max(limit, to[j].lambda());
        const Rational u = ratio(test::uniform(0, 17), 16);
        to[k] = FingerPosition::on_edge(p.polygon, target, forward ? Rational(u * limit) : Rational(limit + u * (1 - limit)), "to");
      }
    }
    const test::ProblemCase c{p.polygon.exact_vertices(), p.radius_spec, "corners"};
    const nlohmann::json q = regrasp_query(c, from, to, Method::sequential, std::nullopt, MappingRule::given,
                                           Interpolation::shortest);
    const nlohmann::json a = exact_oracle_answer(q);
    RC_ASSERT(!a.contains("error"));
    RC_ASSERT(a["verdict"] != "degenerate");
    reached("valid", a["verdict"] == "valid");
    reached("invalid", a["verdict"] == "invalid");
    assert_rechecks(q, a);
    const auto valid = a["valid_orders"].get<std::vector<Order>>();
    const Order order = *rc::gen::elementOf(all_permutations());
    nlohmann::json one = q;
    one["order"] = order;
    const nlohmann::json single = exact_oracle_answer(one);
    assert_rechecks(one, single);
    RC_ASSERT((single["verdict"] == "valid") == (std::find(valid.begin(), valid.end(), order) != valid.end()));
    // Backwards: the same paths, each stage run the other way.
    if (a_route_ties(p, from, to)) return;  // the two ways round are different paths
    nlohmann::json reversed = regrasp_query(c, to, from, Method::sequential, Order{order[3], order[2], order[1], order[0]},
                                            MappingRule::given, Interpolation::shortest);
    RC_ASSERT(exact_oracle_answer(reversed)["verdict"] == single["verdict"]);
  });
}

// 4c. Parallel regrasps between exact contacts in which a finger passes a vertex while others
// move (docs/model.md §6): the cofactors on a piece are cubics, the turning finger's
// separations from the other movers algebraic (proofs/contact_routes.md, claim 5). Two or three
// fingers move, one of them round a corner; every answer re-checks along the re-checker's own
// routes, is never degenerate here, and the regrasp run backwards has the same verdict (the
// same path, unless a route is a half-turn tie).
TEST(BackendProperties, ParallelRegraspsAcrossVerticesWhileOthersMoveAreDecidedAndRecheck) {
  const std::vector<std::vector<std::array<long, 2>>> shapes{{{0, 0}, {4, 1}, {3, 3}, {0, 2}},
                                                             {{0, 0}, {4, 0}, {5, 3}, {2, 5}, {-1, 3}},
                                                             {{0, 0}, {3, 0}, {5, 2}, {4, 4}, {1, 5}, {-1, 2}}};
  check_reaching({"valid", "invalid", "by a sign change"}, [&](Reached& reached) {
    const auto& shape = *rc::gen::elementOf(shapes);
    std::vector<RationalPoint> vertices;
    for (const auto& v : shape) vertices.push_back({Rational(v[0]), Rational(v[1])});
    const Problem p(ConvexPolygon(vertices), FingerRadius::absolute(ratio(1, test::uniform(6, 30))));
    const int n = static_cast<int>(shape.size());
    // Four fingers on four of the edges, in order round the polygon.
    std::array<int, 4> edge{};
    const int skip = test::uniform(0, n);
    for (int i = 0, e = 0; i < 4; ++i, ++e) {
      if (n > 4 && e == skip) ++e;
      edge[i] = e % n;
    }
    // Between valid grasps (a regrasp from or to an invalid one fails at an end, which says
    // little): each drawn until valid, a few times at most.
    static const exact::ExactBackend backend;
    const auto checker = backend.checker(p);
    // Finger k round a corner, from near it (most longer ways lose form closure) to short of
    // the finger on the edge it reaches (else it passes it); one or two others along their own
    // edges.
    const int k = test::uniform(0, 4);
    const bool forward = *rc::gen::arbitrary<bool>();
    const int target = forward ? (edge[k] + 1) % n : (edge[k] + n - 1) % n;
    Grasp from, to;
    bool found = false;
    for (int attempt = 0; attempt < 20 && !found; ++attempt) {
      for (int i = 0; i < 4; ++i) from[i] = FingerPosition::on_edge(p.polygon, edge[i], ratio(test::uniform(1, 16), 16), "from");
      const Rational near = ratio(test::uniform(1, 5), 16);
      from[k] = FingerPosition::on_edge(p.polygon, edge[k], forward ? Rational(1 - near) : near, "from");
      found = checker->check_grasp(from).verdict == Verdict::valid;
    }
    RC_PRE(found);
    Rational limit = forward ? Rational(1) : Rational(0);
    for (int j = 0; j < 4; ++j)
      if (j != k && edge[j] == target) limit = forward ? std::min(limit, from[j].lambda()) : std::max(limit, from[j].lambda());
    found = false;
    for (int attempt = 0; attempt < 20 && !found; ++attempt) {
      to = from;
      const Rational u = ratio(test::uniform(1, 8), 16);
      to[k] = FingerPosition::on_edge(p.polygon, target, forward ? Rational(u * limit) : Rational(limit + u * (1 - limit)), "to");
      const int others = test::uniform(1, 3);
      for (int m = 0; m < others; ++m) {
        const int j = (k + 1 + test::uniform(0, 3)) % 4;
        to[j] = FingerPosition::on_edge(p.polygon, edge[j], ratio(test::uniform(1, 16), 16), "to");
      }
      // Now and then the finger on the edge reached crowds towards the corner meanwhile.
      const int crowding = forward ? (k + 1) % 4 : (k + 3) % 4;
      if (edge[crowding] == target && test::uniform(0, 3) == 0)
        to[crowding] = FingerPosition::on_edge(p.polygon, target, forward ? ratio(test::uniform(1, 4), 16)
                                                                          : ratio(test::uniform(13, 16), 16), "to");
      found = checker->check_grasp(to).verdict == Verdict::valid;
    }
    RC_PRE(found);
    const test::ProblemCase c{p.polygon.exact_vertices(), p.radius_spec, "corners"};
    const nlohmann::json q =
        regrasp_query(c, from, to, Method::parallel, std::nullopt, MappingRule::given, Interpolation::shortest);
    const nlohmann::json a = exact_oracle_answer(q);
    RC_ASSERT(!a.contains("error"));
    RC_ASSERT(a["verdict"] != "degenerate");
    reached("valid", a["verdict"] == "valid");
    reached("invalid", a["verdict"] == "invalid");
    reached("by a sign change", a.contains("witness") && a["witness"].contains("sign_change"));
    reached("fingers too close", a.contains("witness") && a["witness"]["reason"] == "finger_overlap");
    assert_rechecks(q, a);
    // Exact valid ⇒ sampled valid (proofs/exact_valid_implies_sampled_valid.md).
    if (a["verdict"] == "valid") {
      static const sampled::SampledBackend sampled(0.95);
      const nlohmann::json answer = Oracle(sampled).answer(q);
      if (answer["verdict"] != "valid") RC_FAIL("sampled not valid\nquery " + q.dump() + "\nanswer " + answer.dump());
    }
    if (a_route_ties(p, from, to)) return;  // the two ways round are different paths
    const nlohmann::json reversed =
        regrasp_query(c, to, from, Method::parallel, std::nullopt, MappingRule::given, Interpolation::shortest);
    RC_ASSERT(exact_oracle_answer(reversed)["verdict"] == a["verdict"]);
  });
}

// The problem with its vertex list started at vertex `shift` instead of 0.
Problem starting_at(const test::ProblemCase& c, std::size_t shift) {
  test::ProblemCase rotated = c;
  std::rotate(rotated.vertices.begin(), rotated.vertices.begin() + static_cast<long>(shift), rotated.vertices.end());
  return rotated.problem();
}

// 5. Starting the vertex list at another vertex moves the origin of the parameters by a
// transcendental amount, but not the contacts: exact contacts (edge i ↦ i − m) keep every
// exact verdict, static and for regrasps between them.
TEST(BackendProperties, ExactContactVerdictsAreInvariantUnderStartingTheVertexListElsewhere) {
  check_reaching({"valid", "not valid"}, [&](Reached& reached) {
    const test::ProblemCase c = *test::problems("grid");
    const Problem p = c.problem();
    const std::size_t n = p.polygon.size();
    const std::size_t shift = static_cast<std::size_t>(test::uniform<int>(1, static_cast<int>(n)));
    const Problem q = starting_at(c, shift);
    auto moved = [&](const FingerPosition& k) {
      return FingerPosition::on_edge(q.polygon, static_cast<long>((k.index() + n - shift) % n), k.lambda(), "c");
    };
    Grasp from, to, from2, to2;
    for (int i = 0; i < 4; ++i) {
      const long e = test::uniform<long>(0, static_cast<long>(n));
      from[i] = FingerPosition::on_edge(p.polygon, e, ratio(test::uniform(0, 17), 16), "from");
      to[i] = *rc::gen::arbitrary<bool>() ? from[i] : FingerPosition::on_edge(p.polygon, e, ratio(test::uniform(0, 17), 16), "to");
      from2[i] = moved(from[i]);
      to2[i] = moved(to[i]);
    }
    const exact::ExactChecker at_p(p), at_q(q);
    const GraspAnswer g1 = at_p.check_grasp(from), g2 = at_q.check_grasp(from2);
    if (g1.verdict != Verdict::degenerate && g2.verdict != Verdict::degenerate) RC_ASSERT(g1.verdict == g2.verdict);
    const RegraspMotion m1 = RegraspMotion::make(from, to, {0, 1, 2, 3}, Interpolation::shortest, "m"), m2 = RegraspMotion::make(from2, to2, {0, 1, 2, 3}, Interpolation::shortest, "m");
    const RegraspAnswer r1 = at_p.check_parallel(m1);
    const RegraspAnswer r2 = at_q.check_parallel(m2);
    classify_verdict(reached, g1.verdict);
    assert_same_verdict(r1, r2);
  });
}

// 5. Starting the vertex list elsewhere, for grasps given by parameters: the parameters shift
// by σ_m = (start of S_m)/L, which is transcendental, so the shifted grasp is the double
// nearest; exact verdicts must agree unless the state lies in the degeneracy band.
TEST(BackendProperties, ExactVerdictsAreInvariantUnderStartingTheVertexListElsewhere) {
  check_reaching({"valid", "not valid"}, [&](Reached& reached) {
    const test::ProblemCase c = *test::problems();
    const Problem p = c.problem();
    const std::size_t n = p.polygon.size();
    const std::size_t shift = static_cast<std::size_t>(test::uniform<int>(1, static_cast<int>(n)));
    const Problem q = starting_at(c, shift);
    const double sigma = p.boundary.feature_start_parameter(2 * shift);
    const Grasp g = *test::grasps();
    Grasp h;
    for (int i = 0; i < 4; ++i) {
      double s = g[i].parameter().value - sigma;
      if (s < 0) s += 1;
      h[i] = FingerParameter::make(s >= 1.0 ? 0.0 : s, "s");
    }
    const GraspAnswer a = exact::ExactChecker(p).check_grasp(g), b = exact::ExactChecker(q).check_grasp(h);
    classify_verdict(reached, a.verdict);
    if (a.verdict == b.verdict || a.verdict == Verdict::degenerate || b.verdict == Verdict::degenerate) return;
    RC_ASSERT(double_state(p, parameter_values(g)).in_band);
    RC_TAG("differs inside the band");
  });
}

// Degenerate-targeting: fingers exactly at junctions. The end of edge i (λ = 1) is the start of
// the arc at v_{i+1} (direction o_i), and the end of that arc (direction o_{i+1}) the start of
// edge i+1 (λ = 0): both descriptions must give the same exact verdict.
TEST(BackendProperties, BothDescriptionsOfAJunctionGiveOneVerdict) {
  check_reaching({"valid", "not valid"}, [&](Reached& reached) {
    const Problem p = (*test::problems("grid")).problem();
    const ConvexPolygon& poly = p.polygon;
    const std::size_t n = poly.size();
    auto outward = [&](std::size_t e) {
      const RationalPoint& a = poly.exact_vertex(e);
      const RationalPoint& b = poly.exact_vertex((e + 1) % n);
      return RationalPoint{b.y - a.y, a.x - b.x};
    };
    Grasp g, twin;
    for (int k = 0; k < 4; ++k) {
      const std::size_t e = static_cast<std::size_t>(test::uniform<int>(0, static_cast<int>(n)));
      const int form = test::uniform(0, 3);  // 0: edge end, 1: edge start, 2: inside the edge
      if (form == 0) {
        g[k] = FingerPosition::on_edge(poly, static_cast<long>(e), Rational(1), "c");
        const RationalPoint o = outward(e);
        twin[k] = FingerPosition::at_vertex(poly, static_cast<long>((e + 1) % n), o.x, o.y, "c");
      } else if (form == 1) {
        g[k] = FingerPosition::on_edge(poly, static_cast<long>(e), Rational(0), "c");
        const RationalPoint o = outward(e);
        twin[k] = FingerPosition::at_vertex(poly, static_cast<long>(e), o.x, o.y, "c");
      } else {
        g[k] = twin[k] = FingerPosition::on_edge(poly, static_cast<long>(e), ratio(test::uniform(1, 16), 16), "c");
      }
    }
    const exact::ExactChecker exact(p);
    const GraspAnswer a = exact.check_grasp(g), b = exact.check_grasp(twin);
    classify_verdict(reached, a.verdict);
    RC_ASSERT(a.verdict == b.verdict);
    RC_ASSERT(a.form_closure_decided == b.form_closure_decided && a.form_closure == b.form_closure);
  });
}

// 8. Travel follows docs/model.md §6: under `shortest` the signed change δ ≡ b − a (mod 1) lies in
// (−1/2, 1/2] (the shorter way round, ties counter-clockwise); under `direct` δ = b − a.
TEST(BackendProperties, TravelGoesTheWayTheModelSays) {
  // Parameters on a grid of sixteenths half the time, so that half-turn ties (b − a = ±1/2)
  // occur; the expected change is the representative of b − a modulo 1 in (−1/2, 1/2], found
  // here by floor(1/2 − d) rather than by comparisons with ±1/2 as the library does.
  check_reaching({"half-turn tie", "through the origin"}, [&](Reached& reached) {
    const bool grid = *rc::gen::arbitrary<bool>();
    auto parameter = [&] {
      return grid ? FingerParameter::make(ratio(test::uniform(0, 16), 16), "s") : (*test::grasps())[test::uniform(0, 4)].parameter();
    };
    const FingerParameter a = parameter(), b = parameter();
    const Rational d = b.exact - a.exact, half(1, 2);
    mpz_class turns;
    mpz_fdiv_q(turns.get_mpz_t(), Rational(half - d).get_num_mpz_t(), Rational(half - d).get_den_mpz_t());
    const Rational expected = d + Rational(turns);
    RC_ASSERT(signed_travel(a.exact, b.exact, Interpolation::shortest) == expected);
    RC_ASSERT(signed_travel(a.exact, b.exact, Interpolation::direct) == d);
    RC_ASSERT(FingerTravel::between(a, b, Interpolation::shortest).delta == expected);
    reached("half-turn tie", expected == half);
    reached("through the origin", expected != d);
  });
}

// 7. JSON round trip: polygons, grasps and exact rationals are read back unchanged.
RC_GTEST_PROP(BackendProperties, JsonRoundTripsExactly, ()) {
  const test::ProblemCase c = *test::problems();
  RC_ASSERT(vertices_from_json(vertices_to_json(c.vertices), "v") == c.vertices);
  const Grasp g = *test::grasps();
  const Grasp back = grasp_from_json(grasp_to_json(g), "g");
  for (int i = 0; i < 4; ++i) RC_ASSERT(back[i].parameter().exact == g[i].parameter().exact);
  const Rational q = ratio(test::uniform(-1000000, 1000000), test::uniform(1, 1000000));
  RC_ASSERT(rational_from_json(rational_to_json(q), "q") == q);
}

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
    if (double_body_collision(p, env, {at.x + 1e-9 * size * dx, at.y + 1e-9 * size * dy, at.theta}, fingers).clearance != d)
      return true;
  return false;
}

// 19. The roadmap's collision question (docs/model.md §10, proofs/body_collision.md): the certified
// answer agrees with the double one except where the body touches an obstacle or the boundary
// to within rounding (then a shift of the placement by 10⁻⁹ of the polygon's size changes the
// double answer), and it is never degenerate on random data.
TEST(BackendProperties, CollisionVerdictsAgreeAwayFromTouching) {
  check_reaching({"free", "meets an obstacle"}, [&](Reached& reached) {
    const test::ProblemCase c = *test::problems();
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

// 23. The swept regions of a turn in place (proofs/swept_rotation.md) against the advancement and
// fine samples: every pair apart ⇒ the motion is not found colliding and no sample collides;
// some pair meeting ⇒ the motion is not found free.
TEST(BackendProperties, TurnsInPlaceSweptAgreeWithTheAdvancement) {
  check_reaching({"every pair apart", "some pair meets"}, [&](Reached& reached) {
    const test::ProblemCase c = *test::problems();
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
    const Turn turn = turn_between(a, b, Rotation::direct);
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

// 20. Motions among obstacles (docs/model.md §10, proofs/conservative_advancement.md): the
// continuous decision bounds every sampled one. Wherever the exact backend says collision-free,
// samples at any sd say so too; wherever samples find a collision, the exact backend says the
// motion collides (but for a sample touching to within rounding); the motion backwards gets the
// same verdict; and an exact collision's witness collides in double too (but within rounding).
// Moves (rotations, translations and both), regrasps at a placement (parallel, or sequential in
// a random order) and combined motions are drawn; a collision the samples step over is reached.
TEST(BackendProperties, ContinuousMotionVerdictsBoundTheSampledOnes) {
  check_reaching({"free", "collides", "samples step over a collision", "pure rotation", "pure translation",
                  "regrasp at a placement", "combined"},
                 [&](Reached& reached) {
    const test::ProblemCase c = *test::problems();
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
    if (kind == 1 || kind == 2 || kind == 4) b.x = a.x + size * between(-1.5, 1.5), b.y = a.y + size * between(-1.5, 1.5);
    reached("pure rotation", kind == 0);
    reached("pure translation", kind == 1);
    reached("regrasp at a placement", kind == 3);
    reached("combined", kind == 4);
    const RegraspMotion regrasp = RegraspMotion::make(g1, g2, {0, 1, 2, 3}, Interpolation::shortest);
    const bool sequential = test::uniform(0, 2) == 1;
    const std::optional<Order> order = sequential ? std::optional<Order>(all_permutations()[static_cast<std::size_t>(test::uniform(0, 24))]) : std::nullopt;
    const std::vector<Stage> stages = regrasp_stages(regrasp, sequential ? Method::sequential : Method::parallel, order);
    const bool backwards = test::uniform(0, 2) == 1;
    auto motion = [&](bool reversed) {
      const Placement& from = reversed ? b : a;
      const Placement& to = reversed ? a : b;
      if (kind < 3) return BodyMotion::move(from, to, f);
      if (kind == 3) return BodyMotion::regrasp(a, stages, backwards != reversed);
      return BodyMotion::combined(from, to, stages, Rotation::direct, backwards != reversed);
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
      const nlohmann::json query{{"query", "move"}, {"polygon", vertices_to_json(c.vertices)}, {"radius", radius},
                                 {"grasp", grasp_to_json(g1)}, {"environment", environment},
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
      RC_ASSERT(e.free_until <= e.t);
    }
    for (const int steps : {2, 10, 50}) {
      const MotionClearance s = samples.motion_validator(reach / steps)->check_motion(*env, m);
      if (e.clearance == Clearance::free) {
        RC_ASSERT(s.clearance == Clearance::free || near_touch(m.placement(s.t), m.fingers_at(s.t)));
      } else if (s.clearance == Clearance::collides) {
        RC_ASSERT(e.clearance == Clearance::collides);
      }
      if (steps == 2) reached("samples step over a collision", e.clearance == Clearance::collides && s.clearance == Clearance::free);
    }
  });
}

}  // namespace
}  // namespace regrasp
