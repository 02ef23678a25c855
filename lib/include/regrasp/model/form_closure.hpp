// The cofactor form-closure test for four wrenches (docs/model.md §3; proofs/cofactor_test.md).
#pragma once

#include <array>

#include "regrasp/model/wrench.hpp"

namespace regrasp {

/// det(a, b, c) of three wrenches taken as columns.
template <class T>
T det3(const WrenchT<T>& a, const WrenchT<T>& b, const WrenchT<T>& c) {
  return a.fx * (b.fy * c.torque - b.torque * c.fy) - b.fx * (a.fy * c.torque - a.torque * c.fy) +
         c.fx * (a.fy * b.torque - a.torque * b.fy);
}

/// Cofactor k (0–3) of the four wrenches, the one without w_{k+1}:
/// μ_1 = det(w2,w3,w4), μ_2 = −det(w1,w3,w4), μ_3 = det(w1,w2,w4), μ_4 = −det(w1,w2,w3),
/// so that Σ μ_k w_k = 0 (proofs/cofactor_test.md). Every caller evaluates a cofactor through
/// this one expression, so equal inputs give bit-identical values.
template <class T>
T cofactor(const std::array<WrenchT<T>, 4>& w, int k) {
  switch (k) {
    case 0:
      return det3(w[1], w[2], w[3]);
    case 1:
      return -det3(w[0], w[2], w[3]);
    case 2:
      return det3(w[0], w[1], w[3]);
    default:
      return -det3(w[0], w[1], w[2]);
  }
}

/// The cofactors of four wrenches with the six 2×2 minors of their (f_y, torque) rows computed
/// once and shared (Laplace expansion along the f_x row): each cofactor takes exactly the
/// operations of cofactor(w, k), in the same order, so the values are bit-identical.
template <class T>
class CofactorMinors {
 public:
  explicit CofactorMinors(const std::array<WrenchT<T>, 4>& w) : w_(w) {
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) m_[a][b] = w[a].fy * w[b].torque - w[a].torque * w[b].fy;
  }
  /// Cofactor k (0–3), as cofactor(w, k).
  T cofactor(int k) const {
    switch (k) {
      case 0:
        return det3(1, 2, 3);
      case 1:
        return -det3(0, 2, 3);
      case 2:
        return det3(0, 1, 3);
      default:
        return -det3(0, 1, 2);
    }
  }

 private:
  // det(w_a, w_b, w_c) for a < b < c, as det3 expands it.
  T det3(int a, int b, int c) const { return w_[a].fx * m_[b][c] - w_[b].fx * m_[a][c] + w_[c].fx * m_[a][b]; }
  const std::array<WrenchT<T>, 4>& w_;
  T m_[4][4];
};

/// The four cofactors μ_1…μ_4 (indices 0–3).
template <class T>
std::array<T, 4> cofactors(const std::array<WrenchT<T>, 4>& w) {
  const CofactorMinors<T> m(w);
  return {m.cofactor(0), m.cofactor(1), m.cofactor(2), m.cofactor(3)};
}

/// A sign as a decision knows it: certainly negative, zero or positive, or `undecided` (an
/// enclosure that holds zero and more). The one sign type of every backend; arithmetic in
/// double (and exact rationals) only ever gives the first three.
enum class Sign : signed char { negative = -1, zero = 0, positive = 1, undecided = 2 };

/// The sign of a double or of an exact rational.
inline Sign sign_of(double v) { return static_cast<Sign>((v > 0) - (v < 0)); }

/// The one rule, for every backend, of which cofactor shows that form closure fails
/// (docs/model.md §3). Given the signs of the four cofactors: the first zero one; else, where
/// both signs occur among the settled ones, the first of the minority sign, and on a tie the
/// first whose sign differs from the first settled cofactor's; else −1 (form closure, or nothing
/// shown yet).
/// Inline: the sampled backend asks it for every sample.
inline int form_closure_failure(const std::array<Sign, 4>& signs) {
  int positive = 0, negative = 0;
  for (int k = 0; k < 4; ++k) {
    if (signs[k] == Sign::zero) return k;
    positive += signs[k] == Sign::positive;
    negative += signs[k] == Sign::negative;
  }
  if (positive == 0 || negative == 0) return -1;
  Sign minority = positive < negative ? Sign::positive : Sign::negative;
  if (positive == negative) {
    int first = 0;
    while (signs[first] == Sign::undecided) ++first;
    minority = signs[first] == Sign::positive ? Sign::negative : Sign::positive;
  }
  for (int k = 0; k < 4; ++k)
    if (signs[k] == minority) return k;
  return -1;  // unreachable: both signs occur, so the minority one does
}

/// Form closure from the signs of the cofactors.
inline bool in_form_closure(const std::array<Sign, 4>& signs) { return form_closure_failure(signs) < 0; }

/// The signs of four doubles.
inline std::array<Sign, 4> signs_of(const std::array<double, 4>& v) {
  return {sign_of(v[0]), sign_of(v[1]), sign_of(v[2]), sign_of(v[3])};
}

}  // namespace regrasp
