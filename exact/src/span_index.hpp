// Which of many ordered enclosures may meet a query range, in logarithmic time (private to exact/).
#pragma once

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace regrasp::exact {

/// Enclosures [lo_k, hi_k] of values that increase with k — the features' extents along the
/// boundary, the junctions' parameters — where rounding may let neighbouring enclosures overlap
/// or even step back (a feature shorter than the enclosures' width). `candidates(a, b)` returns
/// an index range outside which no enclosure meets [a, b]: the running maximum of the upper
/// ends and the running minimum (from the back) of the lower ends are monotone whatever the
/// rounding did, so both ends of the range are binary searches that never skip a candidate.
/// Inside the range the caller still tests each enclosure.
class SpanIndex {
 public:
  SpanIndex() = default;
  /// `spans[k]` = {lo_k, hi_k}.
  explicit SpanIndex(const std::vector<std::pair<double, double>>& spans)
      : upper_so_far_(spans.size()), lower_from_here_(spans.size()) {
    for (std::size_t k = 0; k < spans.size(); ++k)
      upper_so_far_[k] = k == 0 ? spans[k].second : std::max(upper_so_far_[k - 1], spans[k].second);
    for (std::size_t k = spans.size(); k-- > 0;)
      lower_from_here_[k] = k + 1 == spans.size() ? spans[k].first : std::min(lower_from_here_[k + 1], spans[k].first);
  }
  /// [first, last): every k < first has hi_k < a, every k ≥ last has lo_k > b.
  std::pair<std::size_t, std::size_t> candidates(double a, double b) const {
    const auto first = std::lower_bound(upper_so_far_.begin(), upper_so_far_.end(), a) - upper_so_far_.begin();
    const auto last = std::upper_bound(lower_from_here_.begin(), lower_from_here_.end(), b) - lower_from_here_.begin();
    return {static_cast<std::size_t>(first), std::max(static_cast<std::size_t>(first), static_cast<std::size_t>(last))};
  }

 private:
  std::vector<double> upper_so_far_;     // max_{j ≤ k} hi_j
  std::vector<double> lower_from_here_;  // min_{j ≥ k} lo_j
};

}  // namespace regrasp::exact
