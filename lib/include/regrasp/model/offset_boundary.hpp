// The boundary of P ⊕ disc(r) and its arc-length parametrisation (docs/model.md §2, thesis §2.1).
#pragma once

#include <cstddef>
#include <vector>

#include "regrasp/model/polygon.hpp"
#include "regrasp/model/finger_locus.hpp"
#include "regrasp/model/finger_state.hpp"

namespace regrasp {

/// One feature of the offset boundary: a segment S_i parallel to edge i, or an arc A_j around
/// vertex j — of a convex polygon the whole of it; of another (docs/model.md §11) a piece of the
/// finger locus Γ, part of one.
struct BoundaryFeature {
  enum class Kind { segment, arc };
  Kind kind;
  std::size_t index;   ///< edge i for S_i, vertex j for A_j
  double start;        ///< arc length from the origin to the feature's start
  double length;       ///< |e_i| for S_i, r·β_j for A_j (a piece: its own length)
  double offset = 0;   ///< where the piece starts, as arc length from the start of S_i or A_j
  bool notch = false;  ///< it starts at a notch, a corner of Γ where the disc touches P twice
};

/// The offset boundary in double precision. Of a convex polygon: features F_0 = S_0, F_1 = A_1,
/// F_2 = S_1, …, F_{2n-1} = A_0, the origin at the start of S_0. Of a simple polygon, the finger
/// locus Γ (finger_locus.hpp, docs/model.md §11): its pieces from its origin, some starting at a
/// notch. Parameter s ∈ [0,1) at arc length s·L.
class OffsetBoundary {
 public:
  OffsetBoundary(const Polygon& polygon, double radius);

  double radius() const { return radius_; }
  /// L = Σ|e_i| + 2πr for a convex polygon, Γ's length for another (accumulated feature by
  /// feature, so that the last feature ends at L).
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

  /// The feature of kind `kind` about edge or vertex `index` that holds the point at arc length
  /// `along` from the start of S_i or A_j: of a convex polygon S_i = F_{2i} and A_j = F_{2j−1}
  /// (A_0 the last); of another the piece of Γ there, in double precision (a point within 10^-9
  /// of Γ's length of a piece's end is taken as on it). InputError when no piece holds it: a
  /// finger there would overlap the polygon or lie in a closed pocket.
  std::size_t feature_of(BoundaryFeature::Kind kind, std::size_t index, double along) const;
  /// |e_i|.
  double edge_length(std::size_t edge) const { return edge_length_[edge]; }
  /// The unit outward normal o_i of edge i.
  Vec2 outward_normal(std::size_t edge) const { return outward_[edge]; }
  /// The exterior angle β_j at vertex j.
  double exterior_angle(std::size_t vertex) const { return exterior_[vertex]; }
  /// The polygon's vertices (double), as the boundary was built from them.
  const std::vector<Vec2>& vertices() const { return vertices_; }
  /// Γ in double precision, whose pieces the features are (empty for a convex polygon): the
  /// proposal the exact backend certifies (exact/src/certified_locus.hpp).
  const FingerLocus& locus() const { return locus_; }

 private:
  void convex_features();
  void locus_features(const FingerLocus& locus);
  std::vector<Vec2> vertices_;
  double radius_;
  double length_ = 0;
  bool convex_ = true;  // the features are the 2n of a convex polygon
  FingerLocus locus_;
  std::vector<Vec2> outward_;
  std::vector<double> edge_length_;
  std::vector<double> exterior_;
  std::vector<BoundaryFeature> features_;
  // Per feature, what state_on_feature needs without an index modulo n: the vertex, and the
  // edge vector (segment) or the outward normal where the vertex's arc starts (arc); 1/|e_i| or 1/r.
  struct Geometry {
    Vec2 vertex, direction, outward;
    double inverse_scale;
  };
  std::vector<Geometry> geometry_;
};

}  // namespace regrasp
