#include "certified_span.hpp"

namespace regrasp::exact {

CertifiedSpan certified_positive_span(const std::vector<WrenchT<Ball>>& w, slong prec) {
  const std::size_t m = w.size();
  bool every_pair_both = true;  // every pair's determinants certainly take both signs
  bool some_pair_both = false;  // and some pair has them (so the rank is 3)
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = i + 1; j < m; ++j) {
      const std::array<Ball, 3> y{sub(mul(w[i].fy, w[j].torque, prec), mul(w[i].torque, w[j].fy, prec), prec),
                                  sub(mul(w[i].torque, w[j].fx, prec), mul(w[i].fx, w[j].torque, prec), prec),
                                  sub(mul(w[i].fx, w[j].fy, prec), mul(w[i].fy, w[j].fx, prec), prec)};
      const bool y_zero = y[0].exactly_zero() && y[1].exactly_zero() && y[2].exactly_zero();
      if (y_zero) continue;  // no constraint from a dependent pair (§2 of the lemma)
      const bool y_nonzero = y[0].sign() == Sign::positive || y[0].sign() == Sign::negative ||
                             y[1].sign() == Sign::positive || y[1].sign() == Sign::negative ||
                             y[2].sign() == Sign::positive || y[2].sign() == Sign::negative;
      bool positive = false, negative = false, maybe_positive = false, maybe_negative = false;
      for (std::size_t k = 0; k < m; ++k) {
        if (k == i || k == j) continue;  // det(w_i, w_j, w_i) = 0 exactly
        const Ball d =
            add(add(mul(y[0], w[k].fx, prec), mul(y[1], w[k].fy, prec), prec), mul(y[2], w[k].torque, prec), prec);
        const Sign s = d.sign();
        positive = positive || s == Sign::positive;
        negative = negative || s == Sign::negative;
        maybe_positive = maybe_positive || s == Sign::positive || s == Sign::undecided;
        maybe_negative = maybe_negative || s == Sign::negative || s == Sign::undecided;
      }
      if (positive && negative) {
        some_pair_both = true;
        continue;
      }
      every_pair_both = false;
      // Every d of one sign or zero, for every wrench set in the balls: separated.
      if (y_nonzero && (!maybe_positive || !maybe_negative))
        return {CertifiedSpan::Verdict::separated, {static_cast<int>(i), static_cast<int>(j)}};
    }
  if (every_pair_both && some_pair_both) return {CertifiedSpan::Verdict::spans, {-1, -1}};
  return {};
}

}  // namespace regrasp::exact
