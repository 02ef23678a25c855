// The static filter in front of the interval filter, for a static grasp of a convex polygon by
// four parameters: the ten conditions computed in plain double (rounding to nearest, as the
// sampled backend computes them) and each sign taken where the value is farther from zero than
// an error bound proved once per problem (proofs/static_grasp_filter.md; CGAL's static filters
// are the model). The bound comes from the same code run over an a-priori bound type, so that
// every operation of the evaluation has its rounding accounted for.
#pragma once

#include <array>
#include <vector>

#include "certified_boundary.hpp"
#include "regrasp/model/condition.hpp"
#include "regrasp/model/form_closure.hpp"

namespace regrasp::exact {

class StaticGraspFilter {
 public:
  /// The filter of a convex polygon's boundary (64-bit balls); `usable()` is false for any other
  /// (Γ's pieces and notches are left to the interval filter). `direction_class`: equal for two
  /// edges exactly when they are parallel (ProblemGeometry's).
  StaticGraspFilter(const CertifiedBoundary& boundary, std::vector<int> direction_class);
  bool usable() const { return usable_; }

  /// The signs of a grasp's ten conditions (indexed by index_of(Condition)): strict where the
  /// double value is beyond its bound, zero for a cofactor whose three fingers are on pairwise
  /// parallel edges (exactly zero, proofs/parallel_contacts.md), `undecided` elsewhere. False, with nothing certified,
  /// when a finger's position may be at a junction of two features (within its error bound of one) or the filter is not
  /// usable. Each parameter is within 2^-53 of its double (a double in [0, 1) is its own value; an exact one's nearest
  /// double is within half an ulp).
  using Signs = std::array<Sign, kConditionCount>;  // as stage_conditions.hpp's
  bool signs(const std::array<double, 4>& parameters, Signs& out) const;

  /// The sine and cosine series' coefficients, the nearest doubles of 1/((2k−1)2k) (cos) and
  /// 1/(2k(2k+1)) (sin), k = 1…4 (index 0 unused), written out: a table computed at first use
  /// could be rounded upward, under the constructor's rounding mode.
  /// Each condition's error bound: |computed − exact| at most this, for every grasp signs() takes.
  const std::array<double, kConditionCount>& bounds() const { return bound_; }

  static constexpr std::array<double, 5> kCosCoefficient{0, 0x1.0000000000000p-1, 0x1.5555555555555p-4,
                                                         0x1.1111111111111p-5, 0x1.2492492492492p-6};
  static constexpr std::array<double, 5> kSinCoefficient{0, 0x1.5555555555555p-3, 0x1.999999999999ap-5,
                                                         0x1.8618618618618p-6, 0x1.c71c71c71c71cp-7};

 private:
  struct Feature {
    bool segment;
    int edge;                         // i of a segment S_i, −1 for an arc
    double start;                     // of the feature along Γ
    double lower, upper;              // a position strictly between these is certainly on it
    double vertex_x, vertex_y;        // the contact's base (segment) or the vertex (arc)
    double direction_x, direction_y;  // the unit tangent (segment) or the arc's first direction
    double outward_x, outward_y;      // the edge's outward normal (segment)
  };
  bool parallel(int i, int j) const {
    return direction_class_[static_cast<std::size_t>(i)] == direction_class_[static_cast<std::size_t>(j)];
  }
  bool usable_ = false;
  std::vector<Feature> features_;
  std::vector<double> starts_;  // features_[m].start, for the lookup
  std::vector<int> direction_class_;
  double length_ = 0, radius_ = 0, inverse_radius_ = 0, four_r2_ = 0;
  std::array<double, kConditionCount> bound_{};  // |computed − exact| of each condition, at most
};

}  // namespace regrasp::exact
