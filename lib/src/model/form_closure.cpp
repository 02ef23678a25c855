#include "regrasp/model/form_closure.hpp"

namespace regrasp {

int form_closure_failure(const std::array<int, 4>& signs) {
  int positive = 0, negative = 0, first = 0;
  for (int k = 0; k < 4; ++k) {
    if (signs[k] == 0) return k;
    if (signs[k] == kUnsettledSign) continue;
    if (first == 0) first = signs[k];
    positive += signs[k] > 0;
    negative += signs[k] < 0;
  }
  if (positive == 0 || negative == 0) return -1;
  const int minority = positive < negative ? 1 : positive > negative ? -1 : -first;
  for (int k = 0; k < 4; ++k)
    if (signs[k] == minority) return k;
  return -1;  // unreachable: both signs occur, so the minority one does
}

}  // namespace regrasp
