// The boundary of P ⊕ disc(r) and its arc-length parametrisation (docs/model.md §2, thesis §2.1).
#pragma once

#include <cstddef>
#include <vector>

#include "regrasp/model/convex_polygon.hpp"
#include "regrasp/model/finger_state.hpp"

namespace regrasp {

/// One feature of the offset boundary: a segment S_i parallel to edge i, or an arc A_j around
/// vertex j.
struct BoundaryFeature {
  enum class Kind { segment, arc };
  Kind kind;
  std::size_t index;  ///< edge i for S_i, vertex j for A_j
  double start;       ///< arc length from the origin to the feature's start
  double length;      ///< |e_i| for S_i, r·β_j for A_j
};

/// The offset boundary in double precision: features F_0 = S_0, F_1 = A_1, F_2 = S_1, …,
/// F_{2n-1} = A_0, the origin at the start of S_0, parameter s ∈ [0,1) at arc length s·L.
class OffsetBoundary {
 public:
  OffsetBoundary(const ConvexPolygon& polygon, double radius);

  double radius() const { return radius_; }
  /// L = Σ|e_i| + 2πr (accumulated feature by feature, so that the last feature ends at L).
  double length() const { return length_; }
  const std::vector<BoundaryFeature>& features() const { return features_; }
  /// The parameter s at which feature m starts (0 for m = 0).
  double feature_start_parameter(std::size_t m) const { return features_[m].start / length_; }
  /// The feature holding parameter s: features are half-open [start, end), so a finger exactly
  /// at a junction belongs to the feature that starts there (the state is the same either way).
  std::size_t feature_at(double s) const;

  /// The finger state at parameter s ∈ [0,1].
  FingerState state(double s) const;
  /// The finger state at arc length `local` from the start of feature m.
  FingerState state_on_feature(std::size_t m, double local) const;

  /// The unit outward normal o_i of edge i.
  Vec2 outward_normal(std::size_t edge) const { return outward_[edge]; }
  /// The exterior angle β_j at vertex j.
  double exterior_angle(std::size_t vertex) const { return exterior_[vertex]; }
  /// The polygon's vertices (double), as the boundary was built from them.
  const std::vector<Vec2>& vertices() const { return vertices_; }

 private:
  std::vector<Vec2> vertices_;
  double radius_;
  double length_ = 0;
  std::vector<Vec2> outward_;
  std::vector<double> edge_length_;
  std::vector<double> exterior_;
  std::vector<BoundaryFeature> features_;
  // Per feature, what state_on_feature needs without an index modulo n: the vertex, and the
  // edge vector (segment) or the outward normal where the arc starts (arc); 1/length or 1/r.
  struct Geometry {
    Vec2 vertex, direction, outward;
    double inverse_scale;
  };
  std::vector<Geometry> geometry_;
};

}  // namespace regrasp
