#include "regrasp/model/form_closure.hpp"

namespace regrasp {

int form_closure_failure(const std::array<int, 4>& signs) {
  int positive = 0;
  for (int k = 0; k < 4; ++k) {
    if (signs[k] == 0) return k;
    positive += signs[k] > 0;
  }
  if (positive == 4 || positive == 0) return -1;
  const int minority = positive < 2 ? 1 : positive > 2 ? -1 : -signs[0];
  for (int k = 0; k < 4; ++k)
    if (signs[k] == minority) return k;
  return -1;  // unreachable: a mixed sign pattern has a minority member
}

}  // namespace regrasp
