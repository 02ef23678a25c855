// The exact verdicts do not depend on how a problem is written: exact similarities, reversal,
// relabelling the fingers, starting the vertex list elsewhere, describing a junction either way.
// Each property runs under the CTest label `property` with a fixed seed (RC_PARAMS in
// tests/CMakeLists.txt); property_support.hpp holds what they share, docs/testing.md lists them.
#include "property_support.hpp"

namespace regrasp {
namespace {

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
      to[i] = *rc::gen::arbitrary<bool>()
                  ? from[i]
                  : FingerPosition::on_edge(p.polygon, e, ratio(test::uniform(0, 17), 16), "to");
      from2[i] = moved(from[i]);
      to2[i] = moved(to[i]);
    }
    const exact::ExactChecker at_p(p), at_q(q);
    const GraspAnswer g1 = at_p.check_grasp(from), g2 = at_q.check_grasp(from2);
    if (g1.verdict != Verdict::degenerate && g2.verdict != Verdict::degenerate) RC_ASSERT(g1.verdict == g2.verdict);
    const RegraspMotion m1 = RegraspMotion::make(from, to, {0, 1, 2, 3}, Interpolation::shortest, "m"),
                        m2 = RegraspMotion::make(from2, to2, {0, 1, 2, 3}, Interpolation::shortest, "m");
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
    const Polygon& poly = p.polygon;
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

}  // namespace
}  // namespace regrasp
