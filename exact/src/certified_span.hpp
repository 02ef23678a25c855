// Positive span of any number of wrenches in ball arithmetic (proofs/positive_span.md): the pair
// test with certified signs. A finger at a notch of Γ pushes at each of its contact points, so
// a state there has more than four wrenches; with four, §3's cofactor rule (form_closure.hpp)
// stays the rule.
#pragma once

#include <array>
#include <vector>

#include "ball.hpp"
#include "regrasp/model/wrench.hpp"

namespace regrasp::exact {

/// What the enclosures certify: the wrenches positively span R³, or a pair (i, j) whose
/// y = w_i × w_j is certainly non-zero and has every other y · w_k of one sign (y or −y then
/// separates, proofs/positive_span.md §2), or neither (some sign is not certain).
struct CertifiedSpan {
  enum class Verdict { spans, separated, undecided };
  Verdict verdict = Verdict::undecided;
  std::array<int, 2> pair{-1, -1};  // when separated
};

/// The pair test on enclosures of the wrenches at `prec` bits: every true set of wrenches within
/// them has the verdict given (unless `undecided`).
CertifiedSpan certified_positive_span(const std::vector<WrenchT<Ball>>& w, slong prec);

}  // namespace regrasp::exact
