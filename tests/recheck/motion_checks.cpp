// The checks of a motion among obstacles (docs/model.md §10): placed bodies and their certain
// contacts, turns in place by their arcs, and a certificate's clearances, separations and swept
// stretches. Part of the independent re-checker (recheck.hpp).
#include "recheck_parts.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>
#include <utility>

namespace recheck {
namespace detail {

namespace {

// ---- Motions among obstacles (docs/model.md §10): placed bodies and their certain contacts ----

// A placed body: the polygon's vertices and the four disc centres, enclosed, and the radius.
// Exact rational geometry, for a polygon that does not turn (θ = 0), where a touch must be
// decided exactly: orientation signs, closed segments meeting, a point in a closed polygon.
using QPoint = std::array<Q, 2>;
int orient_exactly(const QPoint& p, const QPoint& q, const QPoint& r) {
  return sgn(Q((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])));
}
bool on_segment_exactly(const QPoint& p, const QPoint& q, const QPoint& r) {
  return orient_exactly(p, q, r) == 0 && std::min(p[0], q[0]) <= r[0] && r[0] <= std::max(p[0], q[0]) &&
         std::min(p[1], q[1]) <= r[1] && r[1] <= std::max(p[1], q[1]);
}
bool segments_meet_exactly(const QPoint& p, const QPoint& q, const QPoint& r, const QPoint& s) {
  const int o1 = orient_exactly(p, q, r), o2 = orient_exactly(p, q, s), o3 = orient_exactly(r, s, p),
            o4 = orient_exactly(r, s, q);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return on_segment_exactly(p, q, r) || on_segment_exactly(p, q, s) || on_segment_exactly(r, s, p) ||
         on_segment_exactly(r, s, q);
}
// Inside or on the closed simple polygon (either orientation): on an edge, or an odd crossing
// number of the ray to +x.
bool inside_exactly(const QPoint& x, const std::vector<QPoint>& poly) {
  bool in = false;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const QPoint& a = poly[i];
    const QPoint& b = poly[(i + 1) % poly.size()];
    if (on_segment_exactly(a, b, x)) return true;
    if ((a[1] > x[1]) != (b[1] > x[1]) && x[0] < a[0] + (x[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1])) in = !in;
  }
  return in;
}
// The squared distance from x to the closed segment [a, b], exactly.
Q squared_distance_exactly(const QPoint& x, const QPoint& a, const QPoint& b) {
  const Q dx = b[0] - a[0], dy = b[1] - a[1], wx = x[0] - a[0], wy = x[1] - a[1];
  const Q u = wx * dx + wy * dy, dd = dx * dx + dy * dy;
  if (u <= 0) return wx * wx + wy * wy;
  if (u >= dd) return Q((x[0] - b[0]) * (x[0] - b[0]) + (x[1] - b[1]) * (x[1] - b[1]));
  const Q cr = wx * dy - wy * dx;
  return cr * cr / dd;
}

bool polygons_meet_exactly(const std::vector<QPoint>& a, const std::vector<QPoint>& b) {
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j)
      if (segments_meet_exactly(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()])) return true;
  return inside_exactly(a[0], b) || inside_exactly(b[0], a);
}

struct Placed {
  std::vector<Point> polygon;
  std::array<std::optional<Point>, 4> centre;
  Iv r;
};

// An enclosed sign as −1, 0, +1, or 2 when not certain (Iv::sign).
int orient(const Point& p, const Point& q, const Point& x) {
  return ((q.x - p.x) * (x.y - p.y) - (q.y - p.y) * (x.x - p.x)).sign();
}
bool certainly_le(const Iv& a, const Iv& b) {
  const int s = (a - b).sign();
  return s == -1 || s == 0;
}
bool certainly_ge(const Iv& a, const Iv& b) {
  const int s = (a - b).sign();
  return s == 1 || s == 0;
}

// Whether x is certainly inside (or on) the simple polygon `poly` (either orientation), or
// certainly outside: the crossing number along +x, every comparison certain. nullopt: unsure.
std::optional<bool> inside(const Point& x, const std::vector<Point>& poly) {
  bool in = false;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Point& a = poly[i];
    const Point& b = poly[(i + 1) % poly.size()];
    const int sa = (a.y - x.y).sign(), sb = (b.y - x.y).sign();
    if (sa == 2 || sb == 2) return std::nullopt;
    const bool up_a = sa > 0, up_b = sb > 0;
    if (up_a == up_b) continue;
    // The edge crosses the horizontal line through x: to the right of x?
    const int o = orient(a, b, x);
    if (o == 2 || o == 0) return o == 0 ? std::optional<bool>(true) : std::nullopt;
    if ((o > 0) == up_b) in = !in;
  }
  return in;
}

// The squared distance from x to the segment ab, bounded below.
Iv squared_distance_below(const Point& x, const Point& a, const Point& b) {
  const Iv dx = b.x - a.x, dy = b.y - a.y, wx = x.x - a.x, wy = x.y - a.y;
  const Iv u = wx * dx + wy * dy, dd = dx * dx + dy * dy;
  if (certainly_le(u, Iv::of(Q(0), u.prec()))) return wx * wx + wy * wy;
  if (certainly_ge(u, dd)) {
    const Iv ex = x.x - b.x, ey = x.y - b.y;
    return ex * ex + ey * ey;
  }
  const Iv cr = wx * dy - wy * dx;
  return cr * cr / dd;  // the line's distance: never more than the segment's
}

// Whether the closed disc (c, r) certainly meets the segment ab.
bool disc_meets_segment(const Point& c, const Iv& r, const Point& a, const Point& b) {
  const Iv r2 = r * r;
  for (const Point* e : {&a, &b}) {
    const Iv ex = c.x - e->x, ey = c.y - e->y;
    if (certainly_le(ex * ex + ey * ey, r2)) return true;
  }
  const Iv dx = b.x - a.x, dy = b.y - a.y, wx = c.x - a.x, wy = c.y - a.y;
  const Iv u = wx * dx + wy * dy, dd = dx * dx + dy * dy;
  const Iv cr = wx * dy - wy * dx;
  return u.sign() == 1 && (dd - u).sign() == 1 && certainly_le(cr * cr, r2 * dd);
}

// ---- Turns in place: arcs about a centre (proofs/swept_rotation.md), by angles ----

// Whether the point w (relative to the centre, on the circle the arc lies on) is certainly off
// the arc from angle a0 over the turn d (either sign): its angle less a0, shifted by every whole
// turn that could matter, certainly outside [0, d] (or [d, 0]).
bool off_arc(const Point& w, const Iv& a0, const Iv& d) {
  Iv angle(a0.prec()), two_pi(a0.prec());
  mpfi_atan2(angle.p(), w.y.p(), w.x.p());
  mpfi_const_pi(two_pi.p());
  two_pi = two_pi + two_pi;
  if (d.sign() == 2) return false;
  const Iv lo = d.sign() < 0 ? d : Iv::of(Q(0), d.prec()), hi = d.sign() < 0 ? Iv::of(Q(0), d.prec()) : d;
  // A whole turn or more holds every point; within one, the shifts by −2π to 2π are all that matter.
  if ((hi - lo - two_pi).sign() != -1) return false;
  const Iv off = angle - a0;
  for (int k = -2; k <= 2; ++k) {
    const Iv shifted = off + Iv::of(Q(k), d.prec()) * two_pi;
    if (!((shifted - lo).sign() == -1 || (shifted - hi).sign() == 1)) return false;
  }
  return true;
}

// Whether the arc of w0 (radius |w0|) over the turn certainly misses the closed segment [a, b]:
// the circle misses its line's stretch, or each meeting point is certainly off the arc.
bool arc_misses_segment(const Point& w0, const Iv& a0, const Iv& d, const Point& a, const Point& b) {
  const Iv ex = b.x - a.x, ey = b.y - a.y;
  const Iv A = ex * ex + ey * ey, B = a.x * ex + a.y * ey, C = a.x * a.x + a.y * a.y - (w0.x * w0.x + w0.y * w0.y);
  const Iv disc = B * B - A * C;
  if (disc.sign() == -1) return true;
  if (disc.sign() != 1 && disc.sign() != 0) return false;
  const Iv r = root(disc);
  for (const Iv& s : {(-B - r) / A, (-B + r) / A}) {
    if (s.sign() == -1 || (s - Iv::of(Q(1), s.prec())).sign() == 1) continue;
    if (!off_arc({a.x + s * ex, a.y + s * ey}, a0, d)) return false;
  }
  return true;
}

// Whether the arc certainly misses the circle of radius r about c.
bool arc_misses_circle(const Point& w0, const Iv& a0, const Iv& d, const Point& c, const Iv& r) {
  const Iv cc = c.x * c.x + c.y * c.y, R2 = w0.x * w0.x + w0.y * w0.y;
  if (cc.sign() != 1) return false;
  const Iv len = root(cc);
  const Iv k = (R2 - r * r + cc) / (Iv::of(Q(2), cc.prec()) * len), h2 = R2 - k * k;
  if (h2.sign() == -1) return true;
  if (h2.sign() != 1 && h2.sign() != 0) return false;
  const Iv h = root(h2), ux = c.x / len, uy = c.y / len;
  return off_arc({k * ux - h * uy, k * uy + h * ux}, a0, d) && off_arc({k * ux + h * uy, k * uy - h * ux}, a0, d);
}

class MotionCheck {
 public:
  MotionCheck(const json& j, long prec) : prec_(prec) {
    problem_.vertices.clear();
    for (const json& v : j.at("polygon")) problem_.vertices.push_back({number(v.at(0)), number(v.at(1))});
    const json& r = j.at("radius");
    problem_.relative = r.is_object();
    problem_.radius = problem_.relative ? number(r.at("factor")) : number(r);
    for (int i = 0; i < 4; ++i) grasp_[i] = number(j.at("grasp").at(i));
    const json& env = j.at("environment");
    if (!env.is_object()) throw std::runtime_error("give the environment as an object");
    bounds_ = {number(env.at("bounds").at(0).at(0)), number(env.at("bounds").at(0).at(1)),
               number(env.at("bounds").at(1).at(0)), number(env.at("bounds").at(1).at(1))};
    for (const json& o : env.at("obstacles")) {
      std::vector<Point> poly;
      for (const json& v : o) poly.push_back({Iv::of(number(v.at(0)), prec), Iv::of(number(v.at(1)), prec)});
      obstacles_.push_back(std::move(poly));
      std::vector<QPoint> exact;
      for (const json& v : o) exact.push_back({number(v.at(0)), number(v.at(1))});
      obstacles_exact_.push_back(std::move(exact));
    }
    for (int k = 0; k < 3; ++k) from_[k] = number(j.at("from").at(k)), to_[k] = number(j.at("to").at(k));
    shortest_ = j.value("rotation", "direct") == "shortest";
    boundary_.emplace(problem_, prec);
    Q cx = 0, cy = 0;
    for (const auto& v : problem_.vertices) cx += v[0], cy += v[1];
    cx /= static_cast<long>(problem_.vertices.size()), cy /= static_cast<long>(problem_.vertices.size());
    for (const auto& v : problem_.vertices) offsets_.push_back({Q(v[0] - cx), Q(v[1] - cy)});
    // The turn: θ_b − θ_a, less the whole turns that bring it into [−π, π] the shorter way.
    Iv pi(prec);
    mpfi_const_pi(pi.p());
    Iv d = Iv::of(Q(to_[2] - from_[2]), prec);
    if (shortest_) {
      // k = ⌊d/(2π) + 1/2⌋, the same whole number at both ends of the enclosure (never a tie:
      // d is rational); where the enclosure cannot tell, the re-check refuses.
      const Iv turns = d / (Iv::of(Q(2), prec) * pi) + Iv::of(Q(1, 2), prec);
      mpz_class lo, hi;
      mpfr_get_z(lo.get_mpz_t(), &turns.p()->left, MPFR_RNDD);
      mpfr_get_z(hi.get_mpz_t(), &turns.p()->right, MPFR_RNDD);
      if (lo != hi) throw std::runtime_error("rotation: the whole turns are not settled at this precision");
      d = d - Iv::of(Q(lo), prec) * Iv::of(Q(2), prec) * pi;
    }
    dtheta_ = d;
  }

  // The body at t (exact), placed: turned by θ(t) about the vertex mean, the mean moved to (x(t), y(t)).
  Placed at(const Q& t, bool polygon, int finger) const {
    const Iv x = Iv::of(Q(from_[0] + t * (to_[0] - from_[0])), prec_),
             y = Iv::of(Q(from_[1] + t * (to_[1] - from_[1])), prec_);
    const Iv theta = Iv::of(from_[2], prec_) + Iv::of(t, prec_) * dtheta_;
    Iv c(prec_), s(prec_);
    mpfi_cos(c.p(), theta.p());
    mpfi_sin(s.p(), theta.p());
    auto place = [&](const Iv& dx, const Iv& dy) { return Point{x + c * dx - s * dy, y + s * dx + c * dy}; };
    Placed out{{}, {}, boundary_->radius()};
    if (polygon)
      for (const auto& o : offsets_) out.polygon.push_back(place(Iv::of(o[0], prec_), Iv::of(o[1], prec_)));
    for (int i = 0; i < 4; ++i)
      if (finger == i || finger == 4) {
        const State st = boundary_->at_parameters(grasp_[i], grasp_[i]);
        out.centre[i] = place(st.centre.x, st.centre.y);
      }
    return out;
  }

  // Whether part (−1 the polygon, 0–3 a disc) certainly meets target (−1 the bounds) at t.
  bool meets(const Q& t, int part, int target) const {
    if (part < 0 && from_[2] == 0 && to_[2] == 0) return polygon_meets_exactly(t, target);
    const Placed b = at(t, part < 0, part);
    if (target < 0) {
      auto out_of_bounds = [&](const Point& v, const Iv& margin) {
        return certainly_le(v.x - margin, Iv::of(bounds_[0], prec_)) ||
               certainly_le(v.y - margin, Iv::of(bounds_[1], prec_)) ||
               certainly_ge(v.x + margin, Iv::of(bounds_[2], prec_)) ||
               certainly_ge(v.y + margin, Iv::of(bounds_[3], prec_));
      };
      if (part >= 0)
        return out_of_bounds(*b.centre[part], b.r) ||
               (from_[2] == 0 && to_[2] == 0 && disc_leaves_by_parallel_side(t, part));
      for (const Point& v : b.polygon)
        if (out_of_bounds(v, Iv::of(Q(0), prec_))) return true;
      return false;
    }
    const std::vector<Point>& o = obstacles_.at(static_cast<std::size_t>(target));
    if (part >= 0) {
      const Point& c = *b.centre[part];
      if (inside(c, o) == std::optional<bool>(true)) return true;
      for (std::size_t j = 0; j < o.size(); ++j)
        if (disc_meets_segment(c, b.r, o[j], o[(j + 1) % o.size()])) return true;
      return from_[2] == 0 && to_[2] == 0 && disc_touches_parallel_edge(t, part, target, c);
    }
    for (const Point& v : b.polygon)
      if (inside(v, o) == std::optional<bool>(true)) return true;
    for (const Point& v : o)
      if (inside(v, b.polygon) == std::optional<bool>(true)) return true;
    return edges_cross(b.polygon, o, true);
  }

  // The body not turning (θ = 0 throughout), a disc on polygon edge e against a line through q
  // along u parallel to e: its centre is the contact plus r times e's unit outward normal n, so
  // its coordinate across the line (normal m = (−u_y, u_x)) is m·(v_e − mean + X(t) − q) ± r|m|,
  // the sign that of m·n, and how far it is from the line is a question in rationals. `across`
  // gives that k and sign (0: e is not parallel, or the finger not on one edge).
  struct Across {
    Q k;
    int sign = 0;
  };
  Across across(const Q& t, int part, const QPoint& q, const Q& ux, const Q& uy) const {
    const int e = boundary_->at_parameters(grasp_[part], grasp_[part]).segment;
    if (e < 0) return {};
    const std::size_t i = static_cast<std::size_t>(e), n = offsets_.size();
    const Q dx = offsets_[(i + 1) % n][0] - offsets_[i][0], dy = offsets_[(i + 1) % n][1] - offsets_[i][1];
    if (sgn(Q(ux * dy - uy * dx)) != 0) return {};
    const Q ax = offsets_[i][0] + from_[0] + t * (to_[0] - from_[0]),
            ay = offsets_[i][1] + from_[1] + t * (to_[1] - from_[1]);
    return {Q(-uy * (ax - q[0]) + ux * (ay - q[1])), sgn(Q(-uy * dy - ux * dx))};
  }

  // A disc touching an obstacle edge parallel to its own: it reaches the edge's line
  // (|k ± r|m|| ≤ r|m|) and its centre's enclosure `c` projects onto the edge itself.
  bool disc_touches_parallel_edge(const Q& t, int part, int target, const Point& c) const {
    const Q four_r2 = 4 * squared_radius(problem_);
    const std::vector<QPoint>& o = obstacles_exact_.at(static_cast<std::size_t>(target));
    for (std::size_t j = 0; j < o.size(); ++j) {
      const QPoint& q = o[j];
      const Q ux = o[(j + 1) % o.size()][0] - q[0], uy = o[(j + 1) % o.size()][1] - q[1];
      const Across a = across(t, part, q, ux, uy);
      const bool reaches = a.sign != 0 && sgn(a.k) != a.sign && a.k * a.k <= four_r2 * (ux * ux + uy * uy);
      const Iv foot = Iv::of(ux, prec_) * (c.x - Iv::of(q[0], prec_)) + Iv::of(uy, prec_) * (c.y - Iv::of(q[1], prec_));
      if (reaches && certainly_ge(foot, Iv::of(Q(0), prec_)) && certainly_le(foot, Iv::of(Q(ux * ux + uy * uy), prec_)))
        return true;
    }
    return false;
  }

  // A disc reaching a side of the workspace parallel to its edge, or beyond: each side a line
  // along a unit u counter-clockwise round the rectangle (m points inward), k ± r ≤ r.
  bool disc_leaves_by_parallel_side(const Q& t, int part) const {
    const Q four_r2 = 4 * squared_radius(problem_);
    const std::array<std::pair<QPoint, std::array<Q, 2>>, 4> sides{{{{bounds_[0], bounds_[1]}, {Q(1), Q(0)}},
                                                                    {{bounds_[2], bounds_[1]}, {Q(0), Q(1)}},
                                                                    {{bounds_[2], bounds_[3]}, {Q(-1), Q(0)}},
                                                                    {{bounds_[0], bounds_[3]}, {Q(0), Q(-1)}}}};
    for (const auto& [q, u] : sides) {
      const Across a = across(t, part, q, u[0], u[1]);
      if (a.sign != 0 && (sgn(a.k) <= 0 || (a.sign < 0 && a.k * a.k <= four_r2))) return true;
    }
    return false;
  }

  // The polygon not turning (θ = 0 throughout): its vertices at t are rational, and whether it
  // meets the target (a touch included) is decided exactly.
  std::vector<QPoint> polygon_exactly(const Q& t) const {
    std::vector<QPoint> poly;
    for (const auto& o : offsets_)
      poly.push_back({Q(from_[0] + t * (to_[0] - from_[0]) + o[0]), Q(from_[1] + t * (to_[1] - from_[1]) + o[1])});
    return poly;
  }

  bool polygon_meets_exactly(const Q& t, int target) const {
    const std::vector<QPoint> poly = polygon_exactly(t);
    if (target < 0) {
      for (const QPoint& v : poly)
        if (v[0] <= bounds_[0] || v[1] <= bounds_[1] || v[0] >= bounds_[2] || v[1] >= bounds_[3]) return true;
      return false;
    }
    return polygons_meet_exactly(poly, obstacles_exact_.at(static_cast<std::size_t>(target)));
  }

  // Whether the polygon, not turned at t (θ(t) = 0: rational), is at least c away from an
  // obstacle, exactly: apart, and every vertex–edge distance at least c (the distance between
  // disjoint polygons is one).
  bool polygon_clear_exactly(const Q& t, int target, const Q& c) const {
    if (polygon_meets_exactly(t, target)) return false;
    const std::vector<QPoint> poly = polygon_exactly(t);
    const std::vector<QPoint>& o = obstacles_exact_.at(static_cast<std::size_t>(target));
    const Q need = c * c;
    for (std::size_t i = 0; i < poly.size(); ++i)
      for (std::size_t j = 0; j < o.size(); ++j)
        if (squared_distance_exactly(poly[i], o[j], o[(j + 1) % o.size()]) < need ||
            squared_distance_exactly(o[j], poly[i], poly[(i + 1) % poly.size()]) < need)
          return false;
    return true;
  }

  // Whether part is certainly at least c away from target at t.
  bool clear(const Q& t, int part, int target, const Q& c) const {
    if (part < 0 && target >= 0 && from_[2] == 0 && (t == 0 || to_[2] == 0)) return polygon_clear_exactly(t, target, c);
    const Placed b = at(t, part < 0, part);
    const Iv gap = Iv::of(c, prec_);
    if (target < 0) {
      auto inside_by = [&](const Point& v, const Iv& margin) {
        return certainly_ge(v.x - margin - Iv::of(bounds_[0], prec_), gap) &&
               certainly_ge(v.y - margin - Iv::of(bounds_[1], prec_), gap) &&
               certainly_ge(Iv::of(bounds_[2], prec_) - v.x - margin, gap) &&
               certainly_ge(Iv::of(bounds_[3], prec_) - v.y - margin, gap);
      };
      if (part >= 0) return inside_by(*b.centre[part], b.r);
      for (const Point& v : b.polygon)
        if (!inside_by(v, Iv::of(Q(0), prec_))) return false;
      return true;
    }
    const std::vector<Point>& o = obstacles_.at(static_cast<std::size_t>(target));
    if (part >= 0) {
      const Point& ctr = *b.centre[part];
      if (inside(ctr, o) != std::optional<bool>(false)) return false;
      const Iv need = (gap + b.r) * (gap + b.r);
      for (std::size_t j = 0; j < o.size(); ++j)
        if (!certainly_ge(squared_distance_below(ctr, o[j], o[(j + 1) % o.size()]), need)) return false;
      return true;
    }
    // Disjoint (no vertex of one inside the other, no edges crossing) and every vertex–edge
    // distance at least c: the distance between two disjoint polygons is a vertex–edge one.
    if (inside(b.polygon[0], o) != std::optional<bool>(false) ||
        inside(o[0], b.polygon) != std::optional<bool>(false) || may_cross_properly(b.polygon, o))
      return false;
    const Iv need = gap * gap;
    for (std::size_t i = 0; i < b.polygon.size(); ++i)
      for (std::size_t j = 0; j < o.size(); ++j) {
        if (!certainly_ge(squared_distance_below(b.polygon[i], o[j], o[(j + 1) % o.size()]), need)) return false;
        if (!certainly_ge(squared_distance_below(o[j], b.polygon[i], b.polygon[(i + 1) % b.polygon.size()]), need))
          return false;
      }
    return true;
  }

  // Whether `target` (−1 the bounds) is out of reach over the whole move: every body point lies
  // within ρ + 2r ≤ reach of the vertex mean, which moves on the segment between the placements,
  // so a target whose box is apart from that segment's box widened by reach is never met (the
  // bounds: the widened box inside the open rectangle).
  bool out_of_reach(int target, const Q& reach) const {
    if (!certainly_le(reach_radius(-1) + Iv::of(Q(2), prec_) * boundary_->radius(), Iv::of(reach, prec_))) return false;
    const Q x0 = std::min(from_[0], to_[0]) - reach, y0 = std::min(from_[1], to_[1]) - reach;
    const Q x1 = std::max(from_[0], to_[0]) + reach, y1 = std::max(from_[1], to_[1]) + reach;
    if (target < 0) return x0 > bounds_[0] && y0 > bounds_[1] && x1 < bounds_[2] && y1 < bounds_[3];
    const std::vector<QPoint>& o = obstacles_exact_.at(static_cast<std::size_t>(target));
    auto all = [&](auto&& pred) { return std::all_of(o.begin(), o.end(), pred); };
    return all([&](const QPoint& v) { return v[0] < x0; }) || all([&](const QPoint& v) { return v[0] > x1; }) ||
           all([&](const QPoint& v) { return v[1] < y0; }) || all([&](const QPoint& v) { return v[1] > y1; });
  }

  // Whether at t the obstacle `target` lies certainly at least `gap` beyond the part along n (n
  // not unit): min n·q over its vertices less max n·p over the part's points (a disc: its
  // centre's, plus r|n|).
  bool separated(const Q& t, int part, int target, const std::array<Q, 2>& n, const Q& gap) const {
    const Placed b = at(t, part < 0, part);
    const Iv nx = Iv::of(n[0], prec_), ny = Iv::of(n[1], prec_);
    auto along = [&](const Point& v) { return nx * v.x + ny * v.y; };
    const Iv need = Iv::of(gap, prec_);
    std::vector<Iv> reach;
    if (part >= 0) reach.push_back(along(*b.centre[part]) + b.r * root(nx * nx + ny * ny));
    for (const Point& v : b.polygon) reach.push_back(along(v));
    for (const QPoint& q : obstacles_exact_.at(static_cast<std::size_t>(target)))
      for (const Iv& r : reach)
        if (!certainly_ge(Iv::of(Q(n[0] * q[0] + n[1] * q[1]), prec_) - r, need)) return false;
    return true;
  }

  // How fast the part's extent along n can change per unit t: at most |n·ΔX| + |n|·|Δθ|·ρ (ρ as
  // for speed()).
  Iv speed_along(int part, const std::array<Q, 2>& n) const {
    Iv w = dtheta_;
    mpfi_abs(w.p(), dtheta_.p());
    Iv across = Iv::of(Q(n[0] * (to_[0] - from_[0]) + n[1] * (to_[1] - from_[1])), prec_);
    mpfi_abs(across.p(), across.p());
    return across + root(Iv::of(Q(n[0] * n[0] + n[1] * n[1]), prec_)) * w * reach_radius(part);
  }

  // Whether the region `part` sweeps over [t0, t1] of the move is certainly at least c away from
  // `target` (c > 0), or certainly apart from it (c = 0). Only a translation (θ the same at both ends)
  // sweeps by one vector D: the region is then the hull of the part at both ends, bounded by
  // segments of the part's edges at both ends and its vertices' paths (a disc: its centre's
  // path, widened by r). Apart: no such segment crosses an edge of the target, each end of one
  // is far enough from the other, and neither lies inside the other.
  bool swept_clear(const Q& t0, const Q& t1, int part, int target, const Q& c) const {
    if (from_[2] != to_[2]) return t0 == 0 && t1 == 1 && turned_clear(part, target);
    if (part < 0 && target >= 0 && from_[2] == 0) return polygon_swept_clear_exactly(t0, t1, target, c);
    const Placed a = at(t0, part < 0, part), b = at(t1, part < 0, part);
    std::vector<std::array<const Point*, 2>> paths;
    if (part >= 0) {
      paths.push_back({&*a.centre[part], &*b.centre[part]});
    } else {
      const std::size_t n = a.polygon.size();
      for (std::size_t i = 0; i < n; ++i) {
        paths.push_back({&a.polygon[i], &a.polygon[(i + 1) % n]});
        paths.push_back({&b.polygon[i], &b.polygon[(i + 1) % n]});
        paths.push_back({&a.polygon[i], &b.polygon[i]});
      }
    }
    const Iv zero = Iv::of(Q(0), prec_), gap = Iv::of(c, prec_), margin = part >= 0 ? a.r : zero;
    auto beyond = [&](const Iv& d, const Iv& need) {
      return sgn(c) > 0 ? certainly_ge(d, need) : (d - need).sign() == 1;
    };
    if (target < 0) {
      for (const auto& path : paths)
        for (const Point* v : path)
          for (const Iv& slack : {v->x - Iv::of(bounds_[0], prec_), v->y - Iv::of(bounds_[1], prec_),
                                  Iv::of(bounds_[2], prec_) - v->x, Iv::of(bounds_[3], prec_) - v->y})
            if (!beyond(slack - margin, gap)) return false;
      return true;
    }
    const std::vector<Point>& o = obstacles_.at(static_cast<std::size_t>(target));
    const Iv need = (gap + margin) * (gap + margin);
    for (const auto& path : paths)
      for (std::size_t j = 0; j < o.size(); ++j) {
        const Point &p = *path[0], &q = *path[1], &r = o[j], &s = o[(j + 1) % o.size()];
        const int o1 = orient(p, q, r), o2 = orient(p, q, s), o3 = orient(r, s, p), o4 = orient(r, s, q);
        if (o1 == 2 || o2 == 2 || o3 == 2 || o4 == 2 || (o1 * o2 < 0 && o3 * o4 < 0)) return false;
        for (const Iv& d2 : {squared_distance_below(p, r, s), squared_distance_below(q, r, s),
                             squared_distance_below(r, p, q), squared_distance_below(s, p, q)})
          if (!beyond(d2, need)) return false;
      }
    if (part >= 0) return inside(*a.centre[part], o) == std::optional<bool>(false);
    if (inside(a.polygon[0], o) != std::optional<bool>(false)) return false;
    // No vertex of the target in the region: q − tD is outside the part at its start for every t.
    const Iv dx = b.polygon[0].x - a.polygon[0].x, dy = b.polygon[0].y - a.polygon[0].y;
    const std::size_t n = a.polygon.size();
    for (const Point& q : o) {
      const Point back{q.x - dx, q.y - dy};
      if (inside(q, a.polygon) != std::optional<bool>(false) || inside(back, a.polygon) != std::optional<bool>(false))
        return false;
      for (std::size_t i = 0; i < n; ++i) {
        const Point &p = a.polygon[i], &e = a.polygon[(i + 1) % n];
        const int o1 = orient(back, q, p), o2 = orient(back, q, e), o3 = orient(p, e, back), o4 = orient(p, e, q);
        const bool apart = (o1 != 2 && o2 != 2 && o1 * o2 > 0) || (o3 != 2 && o4 != 2 && o3 * o4 > 0);
        if (!apart) return false;
      }
    }
    return true;
  }

  // The polygon's swept region at θ = 0 (rational throughout) against an obstacle, exactly: no
  // edge at either end nor any vertex's path meets an obstacle edge or comes closer than c to
  // it (end to segment), the start is not inside it, and no obstacle vertex's path back over the
  // translation meets the polygon at the start. Collinear paths through a vertex (a diagonal
  // move past lattice points) are decided here, where intervals could not tell them apart.
  bool polygon_swept_clear_exactly(const Q& t0, const Q& t1, int target, const Q& c) const {
    const std::vector<QPoint> a = polygon_exactly(t0), b = polygon_exactly(t1);
    const std::vector<QPoint>& o = obstacles_exact_.at(static_cast<std::size_t>(target));
    const std::size_t n = a.size(), m = o.size();
    const Q need = c * c;
    auto clear_of_edges = [&](const QPoint& p, const QPoint& q) {
      for (std::size_t j = 0; j < m; ++j) {
        const QPoint &r = o[j], &s = o[(j + 1) % m];
        if (segments_meet_exactly(p, q, r, s) || squared_distance_exactly(p, r, s) < need ||
            squared_distance_exactly(q, r, s) < need || squared_distance_exactly(r, p, q) < need ||
            squared_distance_exactly(s, p, q) < need)
          return false;
      }
      return true;
    };
    for (std::size_t i = 0; i < n; ++i)
      if (!clear_of_edges(a[i], a[(i + 1) % n]) || !clear_of_edges(b[i], b[(i + 1) % n]) || !clear_of_edges(a[i], b[i]))
        return false;
    if (inside_exactly(a[0], o)) return false;
    const Q dx = b[0][0] - a[0][0], dy = b[0][1] - a[0][1];
    for (const QPoint& q : o) {
      const QPoint back{Q(q[0] - dx), Q(q[1] - dy)};
      if (inside_exactly(q, a) || inside_exactly(back, a)) return false;
      for (std::size_t i = 0; i < n; ++i)
        if (segments_meet_exactly(back, q, a[i], a[(i + 1) % n])) return false;
    }
    return true;
  }

  // Whether the region `part` sweeps in a turn in place (x, y fixed) is certainly apart from
  // `target`: every point of the part moves on an arc about the placement's point. The polygon
  // (any simple one) first meets the target where a vertex of it reaches an edge of the target
  // or a vertex of the target enters it, so its vertices' arcs, the target's vertices turned
  // back and both ends decide it; a disc's region is its centre's arc widened by r.
  bool turned_clear(int part, int target) const {
    if (from_[0] != to_[0] || from_[1] != to_[1]) return false;
    const Q x = from_[0], y = from_[1];
    const Placed a = at(Q(0), part < 0, part), b = at(Q(1), part < 0, part);
    auto rel = [&](const Point& p) { return Point{p.x - Iv::of(x, prec_), p.y - Iv::of(y, prec_)}; };
    auto angle = [&](const Point& w) {
      Iv out(prec_);
      mpfi_atan2(out.p(), w.y.p(), w.x.p());
      return out;
    };
    std::vector<Point> start, end;
    if (part < 0) {
      for (const Point& v : a.polygon) start.push_back(rel(v));
      for (const Point& v : b.polygon) end.push_back(rel(v));
    } else {
      start.push_back(rel(*a.centre[part]));
      end.push_back(rel(*b.centre[part]));
    }
    const Iv zero = Iv::of(Q(0), prec_), margin = part >= 0 ? a.r : zero;
    if (target < 0) {
      // Along each axis the arc reaches its radius where it holds that direction, else an end.
      const std::array<Iv, 4> side{Iv::of(x - bounds_[0], prec_), Iv::of(y - bounds_[1], prec_),
                                   Iv::of(bounds_[2] - x, prec_), Iv::of(bounds_[3] - y, prec_)};
      const std::array<std::array<int, 2>, 4> axis{{{-1, 0}, {0, -1}, {1, 0}, {0, 1}}};
      for (std::size_t i = 0; i < start.size(); ++i) {
        const Iv radius = root(start[i].x * start[i].x + start[i].y * start[i].y);
        for (int k = 0; k < 4; ++k) {
          const Iv ax = Iv::of(Q(axis[k][0]), prec_), ay = Iv::of(Q(axis[k][1]), prec_);
          for (const Point* w : {&start[i], &end[i]})
            if ((side[k] - (ax * w->x + ay * w->y) - margin).sign() != 1) return false;
          if (!off_arc({ax * radius, ay * radius}, angle(start[i]), dtheta_) && (side[k] - radius - margin).sign() != 1)
            return false;
        }
      }
      return true;
    }
    std::vector<Point> o;
    for (const Point& v : obstacles_.at(static_cast<std::size_t>(target))) o.push_back(rel(v));
    const std::size_t m = o.size();
    if (part >= 0) {
      const Point& c0 = start[0];
      if (inside(*a.centre[part], obstacles_.at(static_cast<std::size_t>(target))) != std::optional<bool>(false))
        return false;
      for (std::size_t j = 0; j < m; ++j) {
        const Point &p = o[j], &q = o[(j + 1) % m];
        for (const Point* e : {&c0, static_cast<const Point*>(&end[0])})
          if ((squared_distance_below(*e, p, q) - a.r * a.r).sign() != 1) return false;
        const Iv a0 = angle(c0);
        if (!arc_misses_segment(c0, a0, dtheta_, p, q) || !arc_misses_circle(c0, a0, dtheta_, p, a.r)) return false;
        const Iv ex = q.x - p.x, ey = q.y - p.y, len = root(ex * ex + ey * ey);
        const Iv nx = -ey / len * a.r, ny = ex / len * a.r;
        if (!arc_misses_segment(c0, a0, dtheta_, {p.x + nx, p.y + ny}, {q.x + nx, q.y + ny}) ||
            !arc_misses_segment(c0, a0, dtheta_, {p.x - nx, p.y - ny}, {q.x - nx, q.y - ny}))
          return false;
      }
      return true;
    }
    const std::size_t n = start.size();
    auto edges_apart = [&](const std::vector<Point>& poly) {
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < m; ++j) {
          const int o1 = orient(poly[i], poly[(i + 1) % n], o[j]),
                    o2 = orient(poly[i], poly[(i + 1) % n], o[(j + 1) % m]);
          const int o3 = orient(o[j], o[(j + 1) % m], poly[i]), o4 = orient(o[j], o[(j + 1) % m], poly[(i + 1) % n]);
          const bool apart = (o1 != 2 && o2 != 2 && o1 * o2 > 0) || (o3 != 2 && o4 != 2 && o3 * o4 > 0);
          if (!apart) return false;
        }
      return true;
    };
    // The start exactly where it does not turn (θ = 0: rational), where a collinear pair of
    // edges cannot be told apart by intervals.
    if (from_[2] == 0 ? polygon_meets_exactly(Q(0), target) : !edges_apart(start)) return false;
    if (!edges_apart(end)) return false;
    const Iv back = -dtheta_;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < m; ++j) {
        if (!arc_misses_segment(start[i], angle(start[i]), dtheta_, o[j], o[(j + 1) % m])) return false;
        if (!arc_misses_segment(o[j], angle(o[j]), back, start[i], start[(i + 1) % n])) return false;
      }
    for (const Point& q : o)
      if ((from_[2] != 0 && inside(q, start) != std::optional<bool>(false)) ||
          inside(q, end) != std::optional<bool>(false))
        return false;
    return from_[2] == 0 || inside(start[0], o) == std::optional<bool>(false);
  }

  // How fast the part's distance to anything can change per unit t: at most |ΔX| + |Δθ|·ρ, with ρ
  // the largest distance from the vertex mean of a polygon point (a vertex: the polygon lies in
  // their convex hull) or, for a disc, of its centre (the disc's distance is its centre's less r; a centre
  // lies r from the polygon, so within ρ + r of the mean).
  Iv speed(int part) const {
    const Q dx = to_[0] - from_[0], dy = to_[1] - from_[1];
    Iv w = dtheta_;
    mpfi_abs(w.p(), dtheta_.p());
    return root(Iv::of(Q(dx * dx + dy * dy), prec_)) + w * reach_radius(part);
  }
  // The largest distance from the vertex mean of a point of the part (ρ), or of a disc's centre (ρ + r).
  Iv reach_radius(int part) const {
    Q rho2 = 0;
    for (const auto& o : offsets_) rho2 = std::max(rho2, Q(o[0] * o[0] + o[1] * o[1]));
    Iv rho = root(Iv::of(rho2, prec_));
    if (part >= 0) rho = rho + boundary_->radius();
    return rho;
  }

 private:
  // Whether some edge of a may cross some edge of b at an inner point of both (their ends on
  // either side of each other's line). Touching and overlapping along a line are not crossings:
  // they put an end at distance 0 from the other edge, which the distance checks catch.
  static bool may_cross_properly(const std::vector<Point>& a, const std::vector<Point>& b) {
    for (std::size_t i = 0; i < a.size(); ++i)
      for (std::size_t j = 0; j < b.size(); ++j) {
        const Point &p = a[i], &q = a[(i + 1) % a.size()], &r = b[j], &s = b[(j + 1) % b.size()];
        const int o1 = orient(p, q, r), o2 = orient(p, q, s), o3 = orient(r, s, p), o4 = orient(r, s, q);
        const bool certain = o1 != 2 && o2 != 2 && o3 != 2 && o4 != 2;
        if (!certain || (o1 * o2 < 0 && o3 * o4 < 0)) return true;
      }
    return false;
  }

  // Whether some edge of a certainly properly crosses some edge of b (want = true), or whether
  // some pair of edges may meet (want = false: true unless every pair certainly does not).
  static bool edges_cross(const std::vector<Point>& a, const std::vector<Point>& b, bool want) {
    for (std::size_t i = 0; i < a.size(); ++i)
      for (std::size_t j = 0; j < b.size(); ++j) {
        const Point &p = a[i], &q = a[(i + 1) % a.size()], &r = b[j], &s = b[(j + 1) % b.size()];
        const int o1 = orient(p, q, r), o2 = orient(p, q, s), o3 = orient(r, s, p), o4 = orient(r, s, q);
        const bool certain = o1 != 2 && o2 != 2 && o3 != 2 && o4 != 2;
        if (want && certain && o1 * o2 < 0 && o3 * o4 < 0) return true;
        const bool apart = (o1 != 2 && o2 != 2 && o1 * o2 > 0) || (o3 != 2 && o4 != 2 && o3 * o4 > 0);
        if (!want && !apart) return true;
      }
    return false;
  }

  long prec_;
  Query problem_;
  std::optional<Boundary> boundary_;
  std::array<Q, 4> grasp_, bounds_;
  std::vector<std::vector<Point>> obstacles_;
  std::vector<std::vector<QPoint>> obstacles_exact_;
  std::array<Q, 3> from_, to_;
  bool shortest_ = false;
  std::vector<std::array<Q, 2>> offsets_;
  Iv dtheta_{64};
};

std::string check_move(const json& query, const json& answer, long prec) {
  const MotionCheck m(query, prec);
  const std::string verdict = answer.at("verdict");
  auto part_of = [](const json& w) { return w.at("part") == "polygon" ? -1 : w.at("finger").get<int>(); };
  auto target_of = [](const json& w) { return w.at("obstacle") == "bounds" ? -1 : w.at("obstacle").get<int>(); };
  if (verdict == "invalid") {
    const json& w = answer.at("witness");
    const Q t = number(w.contains("t_exact") ? w.at("t_exact") : w.at("t"));
    if (!m.meets(t, part_of(w), target_of(w)))
      return "the witness's part does not certainly meet its target at t = " + w.at("t").dump();
    return "";
  }
  if (verdict != "valid") return "";
  std::map<std::pair<int, int>, std::vector<std::pair<Q, Q>>> ranges;
  for (const json& c : answer.at("certificate").at("clearances")) {
    const Q t = number(c.at(0)), until = number(c.at(1)), clearance = number(c.at(4)), speed = number(c.at(5));
    const int target = c.at(2), part = c.at(3);
    if (sgn(clearance) <= 0 || until < t) return "a certificate check with no clearance or an empty range: " + c.dump();
    if (!certainly_ge(Iv::of(speed, prec), m.speed(part)))
      return "a certificate check's speed is below the motion's: " + c.dump();
    if ((until - t) * speed > clearance)
      return "a certificate check's range is longer than its clearance allows: " + c.dump();
    if (!m.clear(t, part, target, clearance)) return "a certificate check's clearance does not hold: " + c.dump();
    ranges[{target, part}].push_back({t, until});
  }
  for (const json& c : answer.at("certificate").value("separations", json::array())) {
    const Q t = number(c.at(0)), until = number(c.at(1)), gap = number(c.at(4)), speed = number(c.at(5));
    const int target = c.at(2), part = c.at(3);
    const std::array<Q, 2> n{number(c.at(6)), number(c.at(7))};
    if (target < 0 || sgn(gap) <= 0 || until < t)
      return "a separation with no gap, no obstacle or an empty range: " + c.dump();
    if (!certainly_ge(Iv::of(speed, prec), m.speed_along(part, n)))
      return "a separation's speed is below the motion's: " + c.dump();
    if ((until - t) * speed > gap) return "a separation's range is longer than its gap allows: " + c.dump();
    if (!m.separated(t, part, target, n, gap)) return "a separation does not hold: " + c.dump();
    ranges[{target, part}].push_back({t, until});
  }
  for (const json& c : answer.at("certificate").value("swept", json::array())) {
    const Q t = number(c.at(0)), until = number(c.at(1));
    const int target = c.at(2), part = c.at(3);
    if (until < t || !m.swept_clear(t, until, part, target, number(c.at(4))))
      return "a certificate's swept stretch is not apart: " + c.dump();
    ranges[{target, part}].push_back({t, until});
  }
  // A target without ranges must be out of the certificate's reach: its box apart from the box
  // of the capsule of radius `reach` about the vertex mean's path, `reach` at least ρ + 2r.
  const json& cert = answer.at("certificate");
  const int targets = static_cast<int>(query.at("environment").at("obstacles").size());
  int out_of_reach = 0;
  for (int target = -1; target < targets; ++target) {
    bool listed = false;
    for (int part = -1; part < 4; ++part) listed |= ranges.count({target, part}) > 0;
    if (listed) continue;
    if (!cert.contains("reach") || !m.out_of_reach(target, number(cert.at("reach"))))
      return "the certificate does not check every part against target " + std::to_string(target);
    ++out_of_reach;
  }
  if (out_of_reach != cert.value("out_of_reach", 0))
    return "the certificate's out_of_reach does not count the targets left out";
  if (ranges.size() != 5 * static_cast<std::size_t>(targets + 1 - out_of_reach))
    return "the certificate does not check every part against every target";
  for (auto& [key, r] : ranges) {
    std::sort(r.begin(), r.end());
    Q covered = 0;
    for (const auto& [t0, t1] : r) {
      if (t0 > covered) return "the certificate leaves a gap for target " + std::to_string(key.first);
      covered = std::max(covered, t1);
    }
    if (covered < 1) return "the certificate stops short of t = 1 for target " + std::to_string(key.first);
  }
  return "";
}

}  // namespace

}  // namespace detail

using namespace detail;

std::string check_move_answer(const json& query, const json& answer, long precision) {
  try {
    return check_move(query, answer, precision);
  } catch (const std::exception& e) {
    return std::string("cannot re-check: ") + e.what();
  }
}

}  // namespace recheck
