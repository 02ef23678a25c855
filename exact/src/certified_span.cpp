#include "certified_span.hpp"

#include <map>
#include <utility>

namespace regrasp::exact {
namespace {

using Point3 = std::array<Ball, 3>;

Point3 point_of(const WrenchT<Ball>& w) { return {w.fx, w.fy, w.torque}; }

// det(b − a, c − a, d − a) in balls.
Ball affine_det(const Point3& a, const Point3& b, const Point3& c, const Point3& d, slong prec) {
  std::array<Point3, 3> m;
  for (int k = 0; k < 3; ++k) {
    m[0][k] = sub(b[k], a[k], prec);
    m[1][k] = sub(c[k], a[k], prec);
    m[2][k] = sub(d[k], a[k], prec);
  }
  const Ball x = sub(mul(m[1][1], m[2][2], prec), mul(m[1][2], m[2][1], prec), prec);
  const Ball y = sub(mul(m[1][2], m[2][0], prec), mul(m[1][0], m[2][2], prec), prec);
  const Ball z = sub(mul(m[1][0], m[2][1], prec), mul(m[1][1], m[2][0], prec), prec);
  return add(add(mul(m[0][0], x, prec), mul(m[0][1], y, prec), prec), mul(m[0][2], z, prec), prec);
}

// The hull test (proofs/positive_span.md §6): triangles (i, j, k) with every other wrench
// certainly strictly on one side and the origin strictly on that side too, whose edges each
// belong to exactly two of them, bound conv(W), so the origin is inside it and the wrenches
// positively span. The candidates are the triangles every other wrench's ball midpoint lies on
// one side of. Robust where the pair test is not: two wrenches (nearly) opposite, as a finger
// pushing straight against a notch's contact, make a pair's cross product a ball about 0.
bool hull_contains_origin(const std::vector<WrenchT<Ball>>& w, slong prec) {
  const std::size_t m = w.size();
  std::vector<Point3> p;
  for (const WrenchT<Ball>& v : w) p.push_back(point_of(v));
  const Point3 origin{Ball(0), Ball(0), Ball(0)};
  std::map<std::pair<std::size_t, std::size_t>, int> edges;
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = i + 1; j < m; ++j)
      for (std::size_t k = j + 1; k < m; ++k) {
        int above = 0, below = 0;
        for (std::size_t q = 0; q < m; ++q) {
          if (q == i || q == j || q == k) continue;
          const double d = affine_det(p[i], p[j], p[k], p[q], prec).mid();
          above += d > 0;
          below += d < 0;
        }
        if (above > 0 && below > 0) continue;  // not a facet by the midpoints
        const Sign side = above > 0 ? Sign::positive : Sign::negative;
        for (std::size_t q = 0; q < m; ++q)
          if (q != i && q != j && q != k && affine_det(p[i], p[j], p[k], p[q], prec).sign() != side) return false;
        if (affine_det(p[i], p[j], p[k], origin, prec).sign() != side) return false;
        for (const auto& e : {std::pair{i, j}, std::pair{j, k}, std::pair{i, k}}) ++edges[e];
      }
  if (edges.empty()) return false;
  for (const auto& [edge, count] : edges)
    if (count != 2) return false;
  return true;
}

}  // namespace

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
  if (m >= 4 && hull_contains_origin(w, prec)) return {CertifiedSpan::Verdict::spans, {-1, -1}};
  return {};
}

}  // namespace regrasp::exact
