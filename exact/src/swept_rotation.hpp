// The regions a turn in place sweeps (proofs/swept_rotation.md; private to exact/): while the
// body turns by Δ about a fixed point M and its fingers stand, each point moves on a circle
// about M, so a part meets a target at some t iff the region it sweeps does. A polygon's first
// contact puts a vertex of it on an obstacle's edge or an obstacle's vertex in it, so its
// vertices' arcs and the obstacle's vertices decide it; a disc sweeps the arc of its centre
// widened by r. Decided in balls: `undecided` at a tangency the precision cannot
// separate.
#pragma once

#include <array>
#include <vector>

#include "ball.hpp"
#include "regrasp/decide/swept_collision.hpp"

namespace regrasp::exact {

using BallXY = std::array<Ball, 2>;

/// A turn by Δ (an enclosure; certainly not zero) about the origin: its cosine and sine, and
/// whether it is certainly a whole turn or more, certainly within a half turn, or certainly
/// beyond one (neither when the enclosure cannot tell).
struct TurnBalls {
  Ball delta, cos, sin;
  int sign = 0;  // of Δ
  Truth whole = Truth::undecided, within_half = Truth::undecided;
  TurnBalls(const Ball& d, slong prec);
};

/// Whether the arc that w0 (relative to the centre) sweeps over the turn meets the closed segment
/// [a, b], or the circle of squared radius r2 about c.
Truth arc_meets_segment(const BallXY& w0, const TurnBalls& turn, const BallXY& a, const BallXY& b, slong prec);
Truth arc_meets_circle(const BallXY& w0, const TurnBalls& turn, const BallXY& c, const Ball& r2, slong prec);

/// The swept region of the simple polygon `poly` (vertices relative to the centre) and
/// of the disc about `centre` with radius r, against the closed polygon `o` and the open
/// rectangle `box` {xmin, ymin, xmax, ymax} (all relative to the centre): `yes` when they meet.
/// The part at the start must be apart from `o` (certified by the caller): its own edges and
/// containments are not asked again.
Truth turned_polygon_meets(const std::vector<BallXY>& poly, const TurnBalls& turn, const std::vector<BallXY>& o,
                           slong prec);
Truth turned_disc_meets(const BallXY& centre, const Ball& r, const TurnBalls& turn, const std::vector<BallXY>& o,
                        slong prec);
Truth turned_points_leave(const std::vector<BallXY>& points, const Ball& margin, const TurnBalls& turn,
                          const std::array<Ball, 4>& box, slong prec);

}  // namespace regrasp::exact
