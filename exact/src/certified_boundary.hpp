// The offset boundary in ball arithmetic (docs/model.md §2): every quantity encloses its true value.
#pragma once

#include <array>
#include <vector>

#include <boost/container/small_vector.hpp>

#include "ball.hpp"
#include "span_index.hpp"
#include "regrasp/model/problem.hpp"

namespace regrasp::exact {

struct BallPoint {
  Ball x, y;
};

/// Enclosures of a finger's contact, inward unit normal and centre. `at_notch`: the enclosure
/// may hold a notch of Γ (docs/model.md §2's note on simple polygons), where the true finger
/// has more contacts than the one enclosed: a form-closure failure of the enclosed state proves
/// nothing there (its validity does: the notch's state holds either side's contact).
struct FingerEnclosure {
  BallPoint contact, normal, centre;
  bool at_notch = false;
};

/// The offset boundary of a problem at `prec` bits: vertices (exact rationals enclosed), edge
/// vectors and lengths, unit outward normals, exterior angles, r, feature starts, and L. Of a
/// convex polygon, its 2n features; of a simple one, the pieces of its finger locus Γ, certified
/// (certified_locus.hpp), some starting at a notch.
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
  /// The same range's states side by side: one hull per run of features between notches, so
  /// that each holds single-contact states whose conditions are continuous (a convex polygon's,
  /// or a range that passes no notch: one). A finger at a notch inside the range has, besides,
  /// the contacts of the two sides that meet there.
  using Sides = boost::container::small_vector<FingerEnclosure, 2>;
  Sides enclose_sides(const Rational& lo, const Rational& hi) const;

 public:
  /// One feature's enclosures (for building faster, coarser enclosures from them).
  struct Feature {
    bool segment;
    std::size_t vertex;  // i for S_i, j for A_j
    Ball start, length;
    BallPoint direction;            // the feature's e_i (segment) or its first direction (arc)
    BallPoint outward;              // o_i (segment)
    double start_lower, end_upper;  // outward double bounds of [start, start + length]
    // The first contact point (segment) or the vertex (arc): the vertex v_i or v_j of a convex
    // polygon's feature, and a piece of Γ's own (relative to origin()).
    BallPoint base;
    bool notch = false;  // a notch of Γ at its start
    // A piece of Γ's range on its segment or arc (CertifiedPiece's from and to: λ, or the angle
    // from o_{j−1}); unset (zero) for a convex polygon's features.
    Ball from{}, to{};
  };
  /// Whether the features are a convex polygon's 2n (else Γ's pieces).
  bool convex() const { return convex_; }
  /// The features that start at a notch, in order.
  const std::vector<std::size_t>& notches() const { return notches_; }
  /// The finger exactly at the notch where feature m starts: its two contacts, the previous
  /// feature's end first (the same centre).
  std::array<FingerEnclosure, 2> notch_contacts(std::size_t m) const;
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
  bool convex_ = true;
  std::vector<std::size_t> notches_;

  void convex_features(const Polygon& poly);
  void locus_features(const Problem& problem);
  void index_extents();
  void enclose_into(const Rational& lo, const Rational& hi, bool split_at_notches, Sides& out, int* segment) const;
  // The state at arc length `local` from the feature's start.
  FingerEnclosure at_local(const Feature& f, const Ball& local) const;
};

}  // namespace regrasp::exact
