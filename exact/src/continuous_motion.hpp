// The certified continuous decision of one motion among obstacles (docs/model.md §10,
// proofs/conservative_advancement.md): the motion's pieces and speed bounds, the body placed in
// double intervals at an instant, each (part, target) pair's clearance, separation and swept
// regions (certified_motion.cpp), and the advancement of the pairs due next (motion_advancement.cpp).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <CGAL/mpq_class.h>

#include "problem_geometry.hpp"
#include "regrasp/decide/body_motion.hpp"
#include "regrasp/decide/swept_collision.hpp"
#include "regrasp/exact/exact_motion_validator.hpp"

namespace regrasp::exact {

using IPoint = std::array<Interval, 2>;

// A motion's pieces: the stretches of t on which every finger moves uniformly (the stages in
// the order they are walked; one piece for a move).
struct MotionPiece {
  double t0 = 0, t1 = 1;
  const Stage* stage = nullptr;  // nothing: the fingers stand at BodyMotion::fingers
  int stage_index = -1;
  bool backwards = false;
  double poly_speed = 0;
  std::array<double, 4> finger_speed{};
  // The same less the translation's |ΔX|: what turning (and sliding) adds to a point's speed in
  // any direction.
  double poly_turn = 0;
  std::array<double, 4> finger_turn{};
};

// A direction `n` (a double vector, not unit) separating a part from a target at an instant:
// the target lies at least `gap` beyond the part along n (min n·q over the target less max n·p
// over the part), and the part's extent along n moves at most `speed` per unit t
// (proofs/conservative_advancement.md, separating directions).
struct Separation {
  double gap = 0, speed = 0;
  std::array<double, 2> n{};
};

// A (part, target) pair's advance.
struct Pair {
  int part = -1;    // −1 the polygon, 0–3 a disc
  int target = -1;  // −1 the workspace's boundary, else an obstacle
  double next = 0;  // certainly free on [.., next)
  double last_t = -1, last_clearance = 0;
  double probed_to = -1;  // the furthest probe made
  bool settled = false;   // its first contact is known exactly: free on [0, next), never advanced
  std::int64_t evaluations = 0;
  std::vector<std::array<double, 3>> free;  // stretches shown free by their swept regions: t0, t1, on an arc (1)
};

// A certain collision found: at `t`, and the pairs are then advanced only up to it. `exact`: the
// instant itself when it is a rational that no double is (t is then the double just after it).
struct Hit {
  double t = 2;
  int part = -1, target = -1;
  std::optional<Rational> exact;
};

class ContinuousMotion {
 public:
  ContinuousMotion(const Problem& problem, const ProblemGeometry& geometry, const Environment& environment,
                   const BodyMotion& motion);

  /// The decision for the pairs of `parts` alone (index part + 1: the polygon, then the discs);
  /// with `start_free` the body at t = 0 is known to be certainly free (check_body), and is not
  /// asked again.
  MotionClearance run(const ExactMotionValidator& checker, double sd, MotionCertificate* certificate,
                      const MotionParts& parts, bool start_free);

 private:
  class Run;

  // The (part, target) pairs to advance: all but the targets out of the body's reach, a
  // standing polygon's (without a certificate), those a translation's swept regions show apart,
  // and, at θ = 0, the polygon's, whose first contact is then known exactly (settled; the
  // earliest is `hit`).
  std::vector<Pair> make_pairs(const ExactMotionValidator& checker, MotionCertificate* certificate,
                               const MotionParts& parts, Hit& hit) const;
  // Whether the workspace's boundary is certainly out of the body's reach over the whole motion:
  // the box of its reach lies inside the open rectangle.
  bool bounds_out_of_reach(const std::array<double, 4>& capsule) const;

  // The swept regions a slowly advancing pair falls back on, each decided once per motion: a
  // turn in place's (proofs/swept_rotation.md), and, in a motion with stages that does not turn,
  // a finger's stretches along an edge or (the body standing) round a vertex
  // (proofs/swept_translation.md claim 8, proofs/swept_rotation.md claim 6).
  struct Fallback {
    std::optional<SweptPairs> turned;
    std::array<bool, 4> slid{};
  };
  // Over a stretch shown free that holds t, the pair jumps to its end (listed in the certificate).
  bool jump(Pair& q, double t, MotionCertificate* certificate) const;
  // A pair advancing slowly at t: its finger's stretches decided (for every pair of the finger),
  // then a jump over one, or the turn in place's region shown apart from its target (free
  // throughout).
  bool slow(const ExactMotionValidator& checker, std::vector<Pair>& pairs, Pair& q, double t, Fallback& fallback,
            MotionCertificate* certificate) const;

  // The piece that holds t: the later one at a boundary, the last at t = 1.
  std::size_t piece_of(double t) const {
    std::size_t k = 0;
    while (k + 1 < pieces_.size() && t >= pieces_[k].t1) ++k;
    return k;
  }
  double speed(const MotionPiece& p, int part) const { return part < 0 ? p.poly_speed : p.finger_speed[part]; }

  // The body at t, in intervals: vertices and/or centres, as asked (upward rounding held by the
  // caller, except around Arb). False when a finger could not be enclosed.
  struct Placed {
    double t = -1;
    Interval c, s;
    bool have_polygon = false;
    std::array<bool, 4> have_centre{};
    std::vector<IPoint> polygon;
    std::array<IPoint, 4> centre;
    std::array<double, 4> polygon_box{};
  };
  void at(double t, Placed& out) const;
  bool polygon(Placed& p) const;
  bool centre(Placed& p, int finger) const;
  // Finger i's parameter over the instant t in piece p (not wrapped into [0, 1)).
  Interval parameter_at(const MotionPiece& piece, double t, int finger) const;
  // Finger i's centre over the instant t in piece p, its parameter wrapped into [0, 1) (one or
  // two ranges).
  bool finger_centre(const MotionPiece& piece, double t, int finger, IPoint& centre) const;

  // One evaluation of pair q at t, the body placed there: its clearance `c` (0: none certified)
  // and the horizon it certifies — the clearance over the part's speed, or a separating
  // direction's gap over its speed along it where that lasts longer — clamped to the piece, with
  // the certificate's entry.
  double advance(Placed& placed, const MotionPiece& piece, const Pair& q, double t, double& c,
                 MotionCertificate* certificate) const;
  // The clearance lower bound of `part` from `target` at the placed body (0: none certified).
  double clearance(Placed& p, int part, int target, double horizon) const;
  // A lower bound of the distance between the region `part` sweeps from `a` to `b` (a
  // translation's ends) and `target`, for a pair already shown apart (0: none certified).
  double swept_gap(Placed& a, Placed& b, int part, int target) const;
  // Whether `part` certainly meets `target` at the placed body.
  Truth meets(Placed& p, int part, int target) const;
  // The best of a few directions separating `part` from the obstacle `target` at the placed body
  // (gap 0: none shown): across the translation, along the axes and the obstacle's edge normals.
  Separation separation(Placed& p, const MotionPiece& piece, int part, int target) const;

  const Problem& problem_;
  const ProblemGeometry& g_;
  const Environment& env_;
  const BodyMotion& motion_;
  const ProblemGeometry::PlacementData& placing_;
  Interval dx_, dy_, dtheta_, radius_;
  bool turns_ = false;
  std::vector<std::vector<IPoint>> obstacles_;
  std::array<Interval, 4> bounds_;  // xmin, ymin, xmax, ymax
  std::vector<MotionPiece> pieces_;
};

}  // namespace regrasp::exact
