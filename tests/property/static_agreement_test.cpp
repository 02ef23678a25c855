// Static grasps: the backends agree outside the degeneracy band, and grasps solved onto the form-
// closure boundary are not form closure. Each property runs under the CTest label `property` with
// a fixed seed (RC_PARAMS in tests/CMakeLists.txt); property_support.hpp holds what they share,
// docs/testing.md lists them.
#include "property_support.hpp"

namespace regrasp {
namespace {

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

// Degenerate-targeting: a grasp solved onto the form-closure boundary. Fingers 1–3 on random
// edges of a grid polygon (exact contacts), finger 3's λ solved so that μ_1 = det(w_2, w_3, w_4)
// is exactly zero (its torque is affine in λ): the exact backend must find the zero in
// rationals, whatever finger 0 does.
TEST(BackendProperties, GraspsSolvedOntoTheFormClosureBoundaryAreNotFormClosure) {
  check_reaching({"double says form closure"}, [&](Reached& reached) {
    const Problem p = (*test::problems("grid")).problem();
    const std::size_t n = p.polygon.size();
    auto edge = [&](std::size_t i, const Rational& l) {
      return FingerPosition::on_edge(p.polygon, static_cast<long>(i), l, "c");
    };
    Grasp g;
    for (int i = 0; i < 3; ++i)
      g[i] =
          edge(static_cast<std::size_t>(test::uniform<int>(0, static_cast<int>(n))), ratio(test::uniform(0, 17), 16));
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

}  // namespace
}  // namespace regrasp
