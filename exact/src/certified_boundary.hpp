// The offset boundary in ball arithmetic (docs/model.md §2): every quantity encloses its true value.
#pragma once

#include <vector>

#include "ball.hpp"
#include "span_index.hpp"
#include "regrasp/model/problem.hpp"

namespace regrasp::exact {

struct BallPoint {
  Ball x, y;
};

/// Enclosures of a finger's contact, inward unit normal and centre.
struct FingerEnclosure {
  BallPoint contact, normal, centre;
};

/// The offset boundary of a problem at `prec` bits: vertices (exact rationals enclosed), edge
/// vectors and lengths, unit outward normals, exterior angles, r, feature starts, and L.
class CertifiedBoundary {
 public:
  CertifiedBoundary(const Problem& problem, slong prec);

  slong precision() const { return prec_; }
  const Ball& radius() const { return r_; }
  const Ball& length() const { return length_; }

  /// The state of a finger whose parameter lies in [lo, hi] ⊂ [0, 1] (exact ends): the hull of
  /// the state over every feature the positions [lo·L, hi·L] can meet. The true state of every
  /// parameter in the range lies inside.
  /// `segment`, if given, is set to the edge index when every parameter of the range is
  /// certainly on that one segment feature (its ends included), else to −1.
  FingerEnclosure enclose(const Rational& lo, const Rational& hi, int* segment = nullptr) const;

 public:
  /// One feature's enclosures (for building faster, coarser enclosures from them).
  struct Feature {
    bool segment;
    std::size_t vertex;  // v_i for S_i, v_j for A_j
    Ball start, length;
    BallPoint direction;            // e_i (segment) or o_{j-1}, where the arc starts (arc)
    BallPoint outward;              // o_i (segment)
    double start_lower, end_upper;  // outward double bounds of [start, start + length]
  };
  const std::vector<Feature>& features() const { return features_; }
  /// The index of the features' [start_lower, end_upper] (for lookups by position).
  const SpanIndex& extents() const { return extents_; }
  /// The vertices relative to origin() = v_0: every position here (contacts, centres) is
  /// relative to it, so exact contacts must be shifted by it too.
  const std::vector<BallPoint>& vertices() const { return vertices_; }
  const RationalPoint& origin() const { return origin_; }

 private:
  slong prec_;
  RationalPoint origin_;
  std::vector<BallPoint> vertices_;
  std::vector<Feature> features_;
  SpanIndex extents_;  // the features' [start_lower, end_upper], for enclose
  Ball r_, length_;
};

}  // namespace regrasp::exact
