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

// An exact contact on a random piece of Γ, a sixteenth of the way k (1 ≤ k ≤ 15) along its range:
// λ on an offset segment, the direction at that angle (from the x-axis) on an arc, each the exact
// value of its double, so the contact lies on Γ with its piece's range to spare.
FingerPosition contact_on_locus(const Problem& p) {
  const FingerLocus& locus = p.boundary.locus();
  const auto m = static_cast<std::size_t>(test::uniform<int>(0, static_cast<int>(locus.pieces.size())));
  const LocusPiece& piece = locus.pieces[m];
  const double u = test::uniform<int>(1, 16) / 16.0, x = piece.from + u * (piece.to - piece.from);
  const auto j = static_cast<long>(piece.feature);
  if (piece.kind == LocusPiece::Kind::segment)
    return FingerPosition::on_edge(p.polygon, j, exact_rational(x), "contact");
  return FingerPosition::at_vertex(p.polygon, j, exact_rational(std::cos(x)), exact_rational(std::sin(x)), "contact");
}

// A grasp of such contacts that the exact backend finds valid (up to 300 tries), if any: four
// new ones, or — given `from` — `from` with finger `moving` alone placed anew.
std::optional<Grasp> valid_contact_grasp(const Problem& p, const exact::ExactChecker& exact,
                                         const std::optional<Grasp>& from = std::nullopt, int moving = 0) {
  for (int tries = 0; tries < 300; ++tries) {
    Grasp g;
    for (int i = 0; i < 4; ++i) g[i] = from && i != moving ? (*from)[i] : contact_on_locus(p);
    if (exact.check_grasp(g).verdict == Verdict::valid) return g;
  }
  return std::nullopt;
}

// Regrasps between exact contacts on random simple polygons (docs/model.md §6, "on a simple
// polygon"): two valid grasps of contacts on Γ — unrelated, or the second the first with one
// finger placed anew (a parallel regrasp with one mover is valid far more often) — each finger
// routed the shorter way round Γ, through smooth junctions and notches as they come. Exact valid ⇒ sampled valid,
// sampled invalid ⇒ exact invalid; routes through notches are asserted reached, valid ones too, and `degenerate` is
// counted (docs/library.md records the rate).
TEST(BackendProperties, ContactRoutesOnSimplePolygonsAgreeThroughNotches) {
  check_reaching({"a route through a notch", "valid through a notch"}, [&](Reached& reached) {
    Rng rng(static_cast<std::uint64_t>(test::uniform(0, 1 << 30)));
    const Problem p(Polygon(random_simple_polygon(rng)), FingerRadius::relative(Rational(*rc::gen::element(25, 75))));
    const exact::ExactChecker exact(p);
    const sampled::SampledChecker sampled(p, 0.95);
    const std::optional<Grasp> a = valid_contact_grasp(p, exact);
    RC_PRE(a.has_value());
    const bool one_mover = *rc::gen::arbitrary<bool>();
    const std::optional<Grasp> b =
        one_mover ? valid_contact_grasp(p, exact, a, *rc::gen::inRange(0, 4)) : valid_contact_grasp(p, exact);
    RC_PRE(a && b);
    std::optional<RegraspMotion> m;
    try {
      m = RegraspMotion::make(*a, *b, {0, 1, 2, 3}, Interpolation::shortest, "from/to", p);
    } catch (const InputError&) {
      RC_DISCARD("two ways round too close to choose");
    }
    const bool through = parallel_stage(*m).passes_notch();
    const RegraspAnswer e = exact.check_parallel(*m);
    const RegraspAnswer s = sampled.check_parallel(*m);
    RC_CLASSIFY(e.verdict == Verdict::degenerate, "exact degenerate");
    RC_CLASSIFY(through && e.verdict == Verdict::degenerate, "exact degenerate through a notch");
    reached("a route through a notch", through);
    reached("valid through a notch", through && e.verdict == Verdict::valid);
    if (e.verdict == Verdict::valid) RC_ASSERT(s.verdict == Verdict::valid);
    if (s.verdict == Verdict::invalid) RC_ASSERT(e.verdict == Verdict::invalid);
  });
}

// The independent re-checker on regrasps between exact contacts on random simple polygons: two
// valid grasps of contacts on Γ as above (now and then a finger at a notch in its notch form at
// one end or both, standing there), parallel or sequential, through the oracle; every valid or invalid answer re-checks
// along the re-checker's own routes on its own Γ (tests/recheck/locus_route.cpp): notch instants
// as parts of their own, each piece's part with its sign. What its enclosures cannot settle (a
// contact too near a notch to place, say) is counted, not failed. Exact valid ⇒ sampled valid and
// sampled invalid ⇒ exact invalid hold on each.
TEST(BackendProperties, ContactRoutesOnSimplePolygonsRecheck) {
  check_reaching(
      {"valid through a notch re-checked", "invalid re-checked", "a finger standing at a notch re-checked"},
      [&](Reached& reached) {
        Rng rng(static_cast<std::uint64_t>(test::uniform(0, 1 << 30)));
        const test::ProblemCase c{random_simple_polygon(rng),
                                  FingerRadius::relative(Rational(*rc::gen::element(25, 75))), "simple"};
        const Problem p = c.problem();
        const exact::ExactChecker exact(p);
        const std::optional<Grasp> a = valid_contact_grasp(p, exact);
        RC_PRE(a.has_value());
        const std::optional<Grasp> b = *rc::gen::arbitrary<bool>()
                                           ? valid_contact_grasp(p, exact, a, *rc::gen::inRange(0, 4))
                                           : valid_contact_grasp(p, exact);
        RC_PRE(b.has_value());
        Grasp from = *a, to = *b;
        bool standing = false;
        const FingerLocus& locus = p.boundary.locus();
        if (!locus.notches.empty() && test::uniform(0, 4) == 0) {
          const std::size_t m =
              locus.notches[static_cast<std::size_t>(test::uniform<int>(0, static_cast<int>(locus.notches.size())))];
          auto feature = [](const LocusPiece& piece) {
            return TouchFeature{piece.kind == LocusPiece::Kind::segment, piece.feature};
          };
          const FingerPosition notch = FingerPosition::at_notch(
              p.polygon, feature(locus.pieces[(m + locus.pieces.size() - 1) % locus.pieces.size()]),
              feature(locus.pieces[m]), "notch");
          // At the start, at the end, or both (the finger standing there throughout).
          const int ends = test::uniform(0, 3);
          const auto finger = static_cast<std::size_t>(test::uniform(0, 4));
          if (ends != 1) from[finger] = notch;
          if (ends != 0) to[finger] = notch;
          standing = ends == 2;
        }
        const Method method = *rc::gen::element(Method::parallel, Method::sequential);
        const std::optional<Order> order =
            method == Method::sequential ? std::optional<Order>(*rc::gen::elementOf(all_permutations())) : std::nullopt;
        const nlohmann::json q = regrasp_query(c, from, to, method, order, MappingRule::given, Interpolation::shortest);
        nlohmann::json answer;
        try {
          answer = exact_oracle_answer(q);
        } catch (const InputError&) {
          RC_DISCARD("refused (a finger standing at a notch, two ways round too close to choose)");
        }
        RC_CLASSIFY(answer["verdict"] == "degenerate", "exact degenerate");
        RC_PRE(answer["verdict"] != "degenerate");
        const std::string why = recheck::check_answer(recheck::read_query(q), answer, 128);
        const bool unsettled = why.find("cannot re-check") != std::string::npos;
        RC_CLASSIFY(unsettled, "not settled by the re-checker");
        if (unsettled) return;
        if (!why.empty()) RC_FAIL(why + "\nquery " + q.dump() + "\nanswer " + answer.dump());
        bool across = false;
        if (answer.contains("certificate"))
          for (const auto& part : answer["certificate"]["stages"]) across = across || part.value("across_notch", false);
        reached("valid through a notch re-checked", across);
        reached("invalid re-checked", answer["verdict"] == "invalid");
        reached("a finger standing at a notch re-checked", standing);
        // Exact valid ⇒ sampled valid, sampled invalid ⇒ exact invalid, standing at a notch too.
        static const sampled::SampledBackend sampled(0.95);
        const nlohmann::json s = Oracle(sampled).answer(q);
        if (answer["verdict"] == "valid" && s["verdict"] != "valid") RC_FAIL("sampled not valid\nquery " + q.dump());
        if (s["verdict"] == "invalid" && answer["verdict"] != "invalid")
          RC_FAIL("exact not invalid\nquery " + q.dump());
      });
}

// The independent re-checker on grasps of exact contacts on random simple polygons: four
// contacts on Γ, one of them at a random notch in its notch form half the time, answered by the
// exact backend through the oracle; every valid or invalid answer re-checks from the contacts
// (tests/recheck/simple_grasps.cpp), or the re-checker says it cannot settle a clearance there.
TEST(BackendProperties, GraspsOfExactContactsOnSimplePolygonsRecheck) {
  check_reaching({"a notch grasp re-checked", "a valid grasp re-checked"}, [&](Reached& reached) {
    Rng rng(static_cast<std::uint64_t>(test::uniform(0, 1 << 30)));
    const std::vector<RationalPoint> v = random_simple_polygon(rng);
    const long factor = *rc::gen::element(25L, 75L);
    const Problem p(Polygon(v), FingerRadius::relative(Rational(factor)));
    Grasp g;
    for (FingerPosition& f : g) f = contact_on_locus(p);
    const FingerLocus& locus = p.boundary.locus();
    const bool at_notch = !locus.notches.empty() && *rc::gen::arbitrary<bool>();
    if (at_notch) {
      const std::size_t m =
          locus.notches[static_cast<std::size_t>(test::uniform<int>(0, static_cast<int>(locus.notches.size())))];
      const LocusPiece &before = locus.pieces[(m + locus.pieces.size() - 1) % locus.pieces.size()],
                       &after = locus.pieces[m];
      auto feature = [](const LocusPiece& piece) {
        return TouchFeature{piece.kind == LocusPiece::Kind::segment, piece.feature};
      };
      g[static_cast<std::size_t>(*rc::gen::inRange(0, 4))] =
          FingerPosition::at_notch(p.polygon, feature(before), feature(after), "g");
    }
    const nlohmann::json query{{"polygon", vertices_to_json(v)},
                               {"radius", {{"factor", factor}}},
                               {"query", "grasp"},
                               {"grasp", grasp_to_json(g)}};
    const nlohmann::json answer = exact_oracle_answer(query);
    RC_PRE(answer.contains("verdict") && answer["verdict"] != "degenerate");
    const std::string why = recheck::check_answer(recheck::read_query(query), answer, 128);
    RC_CLASSIFY(why.rfind("cannot re-check", 0) == 0, "not settled by the re-checker");
    if (why.rfind("cannot re-check", 0) == 0) return;
    if (!why.empty()) RC_FAIL(why + "\nquery " + query.dump() + "\nanswer " + answer.dump());
    reached("a notch grasp re-checked", at_notch);
    reached("a valid grasp re-checked", answer["verdict"] == "valid");
  });
}

// Rotating a simple polygon's vertex list changes only where Γ starts (docs/model.md §2): the
// same length, the same notch points, and a grasp carried over by arc length has the same exact
// verdict wherever it is robust (every double cofactor and margin at least 1e-6 from zero and
// every finger 1e-7 of Γ from a junction, so that carrying it over in double cannot change it).
TEST(BackendProperties, RotatingASimplePolygonsVertexListChangesNothingButTheOrigin) {
  check_reaching({"a robust grasp compared"}, [&](Reached& reached) {
    Rng rng(static_cast<std::uint64_t>(test::uniform(0, 1 << 30)));
    const std::vector<RationalPoint> v = random_simple_polygon(rng);
    const std::size_t k = 1 + static_cast<std::size_t>(*rc::gen::inRange<int>(0, static_cast<int>(v.size()) - 1));
    std::vector<RationalPoint> w(v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    w.insert(w.end(), v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k));
    const FingerRadius radius = FingerRadius::relative(Rational(*rc::gen::element(25, 75)));
    const Problem p(Polygon(v), radius), q(Polygon(w), radius);
    const FingerLocus &a = p.boundary.locus(), &b = q.boundary.locus();
    RC_ASSERT(std::fabs(a.length - b.length) <= 1e-9 * a.length);
    RC_ASSERT(a.notches.size() == b.notches.size());
    for (const std::size_t m : a.notches) {
      bool found = false;
      for (const std::size_t n : b.notches) found = found || norm(a.pieces[m].start - b.pieces[n].start) < 1e-9;
      RC_ASSERT(found);
    }
    // Where q's Γ starts on p's, and where p's junctions are.
    double offset = -1, at = 0;
    std::vector<double> junctions;
    for (const LocusPiece& piece : a.pieces) {
      if (offset < 0 && norm(piece.start - b.pieces.front().start) < 1e-9) offset = at;
      junctions.push_back(at / a.length);
      at += piece.length;
    }
    RC_PRE(offset >= 0);
    const Grasp g = *test::grasps();
    std::array<double, 4> s{};
    for (int i = 0; i < 4; ++i) s[i] = g[i].parameter().value;
    bool robust = true;
    std::array<FingerState, 4> f;
    for (int i = 0; i < 4; ++i) {
      f[i] = p.boundary.state(s[i]);
      for (const double j : junctions) robust = robust && std::fabs(s[i] - j) > 1e-7 && std::fabs(s[i] - j - 1) > 1e-7;
    }
    const std::array<Wrench, 4> wr{wrench(f[0]), wrench(f[1]), wrench(f[2]), wrench(f[3])};
    for (const double mu : cofactors(wr)) robust = robust && std::fabs(mu) > 1e-6;
    for (const auto& pair : kFingerPairs)
      robust = robust && std::fabs(norm(f[pair[0]].centre - f[pair[1]].centre) - 2 * p.radius) > 1e-6;
    RC_PRE(robust);
    reached("a robust grasp compared", true);
    std::array<double, 4> t{};
    for (int i = 0; i < 4; ++i) {
      t[i] = (s[i] * a.length - offset) / a.length;
      t[i] -= std::floor(t[i]);
    }
    Grasp h;
    for (int i = 0; i < 4; ++i) h[i] = FingerParameter::make(t[i], "s");
    RC_ASSERT(exact::ExactChecker(p).check_grasp(g).verdict == exact::ExactChecker(q).check_grasp(h).verdict);
  });
}

}  // namespace
}  // namespace regrasp
