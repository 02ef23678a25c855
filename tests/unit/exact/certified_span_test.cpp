// The certified pair test (certified_span.hpp, proofs/positive_span.md) on wrenches whose
// answers are known by hand: the five of a grasp at a notch that needs both contacts, each
// four-wrench subset that lacks one of them, three coplanar wrenches, the cofactor rule's four,
// enclosures too wide to say, and opposite wrenches (a pair's cross product a ball about 0),
// which the hull test settles when the origin is inside and never when it is on the boundary.
#include "certified_span.hpp"

#include <gtest/gtest.h>

#include <string>

#include "regrasp/model/form_closure.hpp"

namespace regrasp::exact {
namespace {

constexpr slong kPrec = 64;

WrenchT<Ball> w(const char* fx, const char* fy, const char* torque) {
  return {Ball::of(Rational(fx), kPrec), Ball::of(Rational(fy), kPrec), Ball::of(Rational(torque), kPrec)};
}

// NotchGrasp.AFingerAtTheOriginNotchUsesBothContacts's wrenches: bottom (3, 0) up, left (0, 2)
// right, the arc about (0, 0) at 45° (unnormalised, proofs/positive_span.md §5), and the notch's
// two contacts (1.2, 1) down and (1, 1.2) left. (6/5 is not dyadic: the balls are not exact, and
// every sign here is far from zero.)
const WrenchT<Ball> kBottom = w("0", "1", "3"), kLeft = w("1", "0", "-2"), kCorner = w("1", "1", "0"),
                    kDown = w("0", "-1", "-6/5"), kLeftward = w("-1", "0", "6/5");

TEST(CertifiedSpan, BothNotchContactsSpanAndEitherAloneDoesNot) {
  EXPECT_EQ(certified_positive_span({kBottom, kLeft, kCorner, kDown, kLeftward}, kPrec).verdict,
            CertifiedSpan::Verdict::spans);
  for (const auto& four :
       {std::vector{kBottom, kLeft, kCorner, kDown}, std::vector{kBottom, kLeft, kCorner, kLeftward}}) {
    const CertifiedSpan c = certified_positive_span(four, kPrec);
    ASSERT_EQ(c.verdict, CertifiedSpan::Verdict::separated);
    // The pair named separates: every determinant with it has one sign (or vanishes).
    const auto& a = four[static_cast<std::size_t>(c.pair[0])];
    const auto& b = four[static_cast<std::size_t>(c.pair[1])];
    int positive = 0, negative = 0;
    for (const auto& k : four) {
      const Ball d = (a.fy * b.torque - a.torque * b.fy) * k.fx + (a.torque * b.fx - a.fx * b.torque) * k.fy +
                     (a.fx * b.fy - a.fy * b.fx) * k.torque;
      positive += d.positive();
      negative += d.negative();
    }
    EXPECT_TRUE(positive == 0 || negative == 0);
  }
}

TEST(CertifiedSpan, FourWrenchesAgreeWithTheCofactorRule) {
  // A 4×2 rectangle held at bottom x = 1, right y = 3/2, top x = 3, left y = 1/2: the null
  // combination with shares 1, 2, 1, 2 is positive (forces cancel, torques 1 + 3 − 3 − 1), at
  // rank 3: form closure. With the top finger at x = 1/2 instead, every zero-force combination
  // a·(bottom + top) + b·(right + left) has torque a(1 − 1/2) + b(3/2 − 1/2) > 0: no null
  // combination, not form closure.
  for (const char* top : {"-3", "-1/2"}) {
    const std::array<WrenchT<Ball>, 4> four{w("0", "1", "1"), w("-1", "0", "3/2"), w("0", "-1", top),
                                            w("1", "0", "-1/2")};
    std::array<Sign, 4> signs;
    for (int k = 0; k < 4; ++k) signs[k] = cofactor(four, k).sign();
    const bool rule = signs[0] == signs[1] && signs[1] == signs[2] && signs[2] == signs[3] &&
                      (signs[0] == Sign::positive || signs[0] == Sign::negative);
    EXPECT_EQ(rule, std::string(top) == "-3");
    EXPECT_EQ(certified_positive_span({four.begin(), four.end()}, kPrec).verdict,
              rule ? CertifiedSpan::Verdict::spans : CertifiedSpan::Verdict::separated)
        << top;
  }
}

TEST(CertifiedSpan, ThreeCoplanarWrenchesAreSeparatedExactly) {
  // (1, 1, 0) + (0, −1, −1/2) + (−1, 0, 1/2) = 0: rank 2. Dyadic entries, so the balls are exact
  // and every determinant is exactly zero.
  const CertifiedSpan c = certified_positive_span({w("1", "1", "0"), w("0", "-1", "-1/2"), w("-1", "0", "1/2")}, kPrec);
  EXPECT_EQ(c.verdict, CertifiedSpan::Verdict::separated);
}

TEST(CertifiedSpan, EnclosuresTooWideDecideNothing) {
  // The bottom's torque anywhere in [−10, 10]: the true set spans at 3 and may not at other
  // values, which the balls cannot tell apart: undecided, never a guess.
  WrenchT<Ball> vague = kBottom;
  vague.torque = Ball::between(-10, 10);
  EXPECT_EQ(certified_positive_span({vague, kLeft, kCorner, kDown, kLeftward}, kPrec).verdict,
            CertifiedSpan::Verdict::undecided);
}

// An octahedron ±(1/3)e_k: every opposite pair's cross product is a ball about 0 (1/3 is not
// dyadic), so the pair test cannot finish; the hull's eight faces each have the other three
// vertices and the origin strictly inside, and each of its twelve edges lies on two faces.
TEST(CertifiedSpan, OppositeWrenchesSpanByTheHull) {
  const std::vector<WrenchT<Ball>> octahedron{w("1/3", "0", "0"),  w("-1/3", "0", "0"), w("0", "1/3", "0"),
                                              w("0", "-1/3", "0"), w("0", "0", "1/3"),  w("0", "0", "-1/3")};
  EXPECT_EQ(certified_positive_span(octahedron, kPrec).verdict, CertifiedSpan::Verdict::spans);
}

// A finger pushing up at (6/5, 0) straight against the notch's downward contact at (6/5, 1)
// (the two wrenches opposite), with the leftward contact, the left finger, and a finger at the
// origin pushing along (2, 1): the null combination 3 down + 1 up + 7 leftward + 3 left + 2 at
// the origin is positive (forces −7 + 3 + 4, −3 + 1 + 2; torque −18/5 + 6/5 + 42/5 − 6), so they
// span, and only the hull test can tell. With the origin's finger along (1, 1) instead, down +
// leftward + (1, 1) = 0 as well: the origin lies on the hull's boundary, not form closure.
TEST(CertifiedSpan, AFingerStraightAgainstANotchContact) {
  const WrenchT<Ball> up = w("0", "1", "6/5");
  EXPECT_EQ(certified_positive_span({kDown, up, kLeftward, kLeft, w("2", "1", "0")}, kPrec).verdict,
            CertifiedSpan::Verdict::spans);
  EXPECT_NE(certified_positive_span({kDown, up, kLeftward, kLeft, kCorner}, kPrec).verdict,
            CertifiedSpan::Verdict::spans);
}

}  // namespace
}  // namespace regrasp::exact
