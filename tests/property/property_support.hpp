// Helpers shared by the property tests (tests/property/*_test.cpp): the degeneracy band, the
// classes a property must reach, the random regrasp cases and the independent re-check of an
// oracle answer.
//
// The *degeneracy band*: a state some condition of which is within 10^-9 of zero relative to
// its scale (cofactors: the largest contact coordinate M; distances: M²). Outside it, double
// arithmetic (error ~10^-15 of the scale) cannot get a sign wrong, so the backends must agree;
// inside it, disagreements are tagged and counted, not failures.
#pragma once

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

inline DoubleState double_state(const Problem& p, const std::array<double, 4>& s) {
  std::array<FingerState, 4> f;
  double m = 0;
  for (int i = 0; i < 4; ++i) {
    f[i] = p.boundary.state(s[i]);
    m = std::max(
        {m, std::fabs(f[i].contact.x), std::fabs(f[i].contact.y), std::fabs(f[i].centre.x), std::fabs(f[i].centre.y)});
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
inline RegraspAnswer exact_regrasp(const Problem& p, const RegraspMotion& m, Method method, const Order& order) {
  const exact::ExactChecker exact(p);
  return method == Method::parallel ? exact.check_parallel(m) : exact.check_sequential(m, order);
}

// Two exact answers that must agree. Random regrasps between valid grasps lie on no
// degeneracy (docs/model.md §8: `degenerate` is for configurations within 2^-40 of one), so a
// `degenerate` answer here is a failure too, not a pass.
inline void assert_same_verdict(const RegraspAnswer& a, const RegraspAnswer& b) {
  RC_ASSERT(a.verdict != Verdict::degenerate);
  RC_ASSERT(b.verdict != Verdict::degenerate);
  RC_ASSERT(a.verdict == b.verdict);
}

inline std::array<double, 4> state_at(const Stage& stage, double t) {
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
    for (std::size_t k = 0; k < classes_.size(); ++k)
      EXPECT_GT(counts_[k], 0) << "\"" << classes_[k] << "\" was never reached";
  }

 private:
  std::vector<std::string> classes_;
  std::vector<int> counts_;
};

// Counts a verdict as "valid" or "not valid".
inline void classify_verdict(Reached& reached, Verdict v) {
  reached("valid", v == Verdict::valid);
  reached("not valid", v != Verdict::valid);
}

template <class Body>
inline void check_reaching(std::vector<std::string> classes, Body&& body) {
  Reached reached(std::move(classes));
  EXPECT_TRUE(rc::check([&] { body(reached); }));
  reached.expect_all();
}

// A regrasp between two grasps the exact backend accepts, with the thesis's mapping.
struct RegraspCase {
  Problem problem;
  RegraspMotion motion;
};

inline RegraspCase regrasp_case(Method method) {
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
inline std::optional<RegraspCase> ending_just_apart() {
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

// The query of a regrasp as the oracle takes it (docs/cli.md), for the problem case `c`.
inline nlohmann::json regrasp_query(const test::ProblemCase& c, const Grasp& a, const Grasp& b, Method method,
                                    const std::optional<Order>& order, MappingRule rule, Interpolation interpolation) {
  nlohmann::json radius = c.radius.is_relative() ? nlohmann::json{{"factor", to_string(c.radius.value())}}
                                                 : nlohmann::json(to_string(c.radius.value()));
  nlohmann::json q{{"polygon", vertices_to_json(c.vertices)},
                   {"radius", radius},
                   {"query", "regrasp"},
                   {"method", to_string(method)},
                   {"from", grasp_to_json(a)},
                   {"to", grasp_to_json(b)},
                   {"mapping", to_string(rule)},
                   {"interpolation", to_string(interpolation)}};
  if (order) q["order"] = *order;
  return q;
}

// The exact backend's answer through the oracle, as a user of the program gets it.
inline nlohmann::json exact_oracle_answer(const nlohmann::json& query) {
  static const exact::ExactBackend backend;
  Oracle oracle(backend);
  return oracle.answer(query);
}

// The answer re-checks in the independent re-checker (tests/recheck/), which builds the
// mapping, the travels, the stages and their instants from the query itself.
// `depth`: how often the re-checker may halve a certified range (a range ending within 10⁻⁹ of
// 2r needs about 40 halvings by plain subdivision; the backend's piece rules need none).
inline void assert_rechecks(const nlohmann::json& query, const nlohmann::json& answer, int depth = 24) {
  const std::string why = recheck::check_answer(recheck::read_query(query), answer, 128, depth);
  if (!why.empty()) RC_FAIL(why + "\nquery " + query.dump() + "\nanswer " + answer.dump());
}

}  // namespace
}  // namespace regrasp
