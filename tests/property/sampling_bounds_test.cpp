// Sampling against the exact truth: exact valid implies sampled valid, sampling finds every
// failure longer than its step, and a sampled witness is a sample of the step rule. Each property
// runs under the CTest label `property` with a fixed seed (RC_PARAMS in tests/CMakeLists.txt);
// property_support.hpp holds what they share, docs/testing.md lists them.
#include "property_support.hpp"

#include "regrasp/model/random_polygon.hpp"

namespace regrasp {
namespace {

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
    const std::optional<RegraspCase> r =
        just_apart ? ending_just_apart() : std::optional<RegraspCase>(regrasp_case(method));
    if (!r) return;
    const Order order = *rc::gen::elementOf(all_permutations());
    const RegraspAnswer e = exact_regrasp(r->problem, r->motion, method, order);
    reached("exact valid", e.verdict == Verdict::valid);
    if (e.verdict != Verdict::valid) return;
    reached("a sample inside the band", double_state(r->problem, parameter_values(r->motion.end())).in_band);
    for (double o : {0.5, 0.8, 0.9, 0.95, 0.97, 0.99}) {
      const sampled::SampledChecker sampled(r->problem, o);
      const RegraspAnswer s =
          method == Method::parallel ? sampled.check_parallel(r->motion) : sampled.check_sequential(r->motion, order);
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
    const Rational t = e.witness->t_exact;
    Rational w;
    for (int k = 1; k <= 30; ++k) {
      const Rational half(mpq_class(1, mpz_class(1) << (k + 1)));
      const Rational lo = t - half < 0 ? Rational(0) : Rational(t - half),
                     hi = t + half > 1 ? Rational(1) : Rational(t + half);
      if (recheck::certainly_invalid(test::recheck_query(r.problem, r.motion, Method::parallel, std::nullopt),
                                     std::nullopt, 0, lo, hi, 128)) {
        w = hi - lo;
        break;
      }
    }
    RC_CLASSIFY(w > 0, "failing interval certified");
    if (!(w > 0)) return;
    for (double o : {0.5, 0.8, 0.9, 0.95, 0.97, 0.99}) {
      // N of docs/model.md §7, computed here rather than asked of the sampled backend.
      const double d = stage.travel_length(r.problem.boundary);
      const std::int64_t n =
          std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(d / ((1 - o) * 2 * r.problem.radius))));
      if (Rational(1) / n >= w) continue;
      reached("a failure longer than a step", true);
      RC_ASSERT(sampled::SampledChecker(r.problem, o).check_parallel(r.motion).verdict == Verdict::invalid);
    }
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
    const std::int64_t n =
        std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(d / ((1 - o) * 2 * r.problem.radius))));
    RC_ASSERT(s.witness->sample.has_value());
    const auto [k, big_n] = *s.witness->sample;
    RC_ASSERT(s.witness->t_exact == ratio(k, big_n));
    RC_ASSERT(big_n == n);
    RC_ASSERT(k >= 0 && k <= n);
    const DoubleState state = double_state(r.problem, state_at(stage, static_cast<double>(k) / static_cast<double>(n)));
    RC_ASSERT(!state.valid || state.in_band);
  });
}

// 2 and 3 on simple polygons (docs/model.md §2's note): random star-shaped polygons with reflex
// vertices (random_simple_polygon) at d/25 and d/75. Grasps: both backends give one verdict
// (random parameters are never at a notch). Parallel regrasps from a valid grasp, its fingers
// passing notches as they come: exact valid ⇒ sampled valid, sampled invalid ⇒ exact invalid.
// The cases where a finger passes a notch are asserted reached, and `degenerate` is counted.
TEST(BackendProperties, SimplePolygonsExactAndSampledAgreeThroughNotches) {
  check_reaching({"exact valid", "a finger passes a notch", "valid through a notch"}, [&](Reached& reached) {
    Rng rng(static_cast<std::uint64_t>(test::uniform(0, 1 << 30)));
    const Problem p(Polygon(random_simple_polygon(rng)), FingerRadius::relative(Rational(*rc::gen::element(25, 75))));
    const exact::ExactChecker exact(p);
    const sampled::SampledChecker sampled(p, 0.95);
    const Grasp g = *test::grasps();
    RC_ASSERT(exact.check_grasp(g).verdict == sampled.check_grasp(g).verdict);
    const Grasp a = test::valid_grasp(exact);
    const Grasp b = test::partner_grasp(exact, a);
    const RegraspMotion m = RegraspMotion::make(a, b, {0, 1, 2, 3}, Interpolation::shortest);
    bool passes = false;  // some finger goes from one piece into the next across a notch
    const std::vector<Piece> parts = pieces(parallel_stage(m), p.boundary);
    for (std::size_t k = 1; k < parts.size(); ++k)
      for (int i = 0; i < 4; ++i)
        passes = passes || (parts[k].feature[i] != parts[k - 1].feature[i] &&
                            p.boundary.features()[static_cast<std::size_t>(parts[k].feature[i])].notch);
    reached("a finger passes a notch", passes);
    const RegraspAnswer e = exact.check_parallel(m);
    const RegraspAnswer s = sampled.check_parallel(m);
    RC_CLASSIFY(e.verdict == Verdict::degenerate, "exact degenerate");
    reached("exact valid", e.verdict == Verdict::valid);
    reached("valid through a notch", passes && e.verdict == Verdict::valid);
    if (e.verdict == Verdict::valid) RC_ASSERT(s.verdict == Verdict::valid);
    if (s.verdict == Verdict::invalid) RC_ASSERT(e.verdict == Verdict::invalid);
  });
}

}  // namespace
}  // namespace regrasp
