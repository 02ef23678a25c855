// The roadmap's collision question, certified (docs/model.md §10, docs/roadmaps.md).
//
// First the question is asked in double intervals (CGAL::Interval_nt, rounding upward), which
// settles nearly every placement at a fraction of the cost; what it leaves open goes to Arb.
// The body is placed in Arb ball arithmetic: the polygon's vertices relative to their mean are
// exact rationals, the finger centres come from the certified boundary at the exact parameter,
// cos θ and sin θ are Arb's rigorous enclosures of the exact double θ, and the position is the
// exact doubles (x, y). Every predicate of body_collision.hpp is then a sign of a ball: certain,
// or not settled, in which case the whole question is asked again at twice the precision, up to
// the checker's highest; a question still open there is answered `degenerate` (a body touching
// an obstacle to within the enclosures' width).
#include <CGAL/mpq_class.h>

#include <algorithm>
#include <optional>

#include "parallel_touch.hpp"
#include "problem_geometry.hpp"
#include "swept_rotation.hpp"
#include "regrasp/decide/body_collision.hpp"
#include "regrasp/exact/exact_motion_validator.hpp"

namespace regrasp::exact {
namespace {

// Double intervals as the number type (under upward rounding, which the caller sets).
struct IntervalArith {
  Interval of(const Rational& q) const { return Interval(CGAL::to_interval(q)); }
  Sign sign(const Interval& v) const { return sign_of(v); }
  std::array<double, 2> bounds(const Interval& v) const { return {v.inf(), v.sup()}; }
};

// Exact rationals as the number type: the polygon at θ = 0, where every coordinate is rational.
struct RationalArith {
  Rational of(const Rational& q) const { return q; }
  Sign sign(const Rational& q) const { return sgn(q) > 0 ? Sign::positive : sgn(q) < 0 ? Sign::negative : Sign::zero; }
  std::array<double, 2> bounds(const Rational& q) const {
    const auto i = CGAL::to_interval(q);
    return {i.first, i.second};
  }
};

Interval of_ball(const Ball& b) { return Interval(b.lower(), b.upper()); }

// The polygon at a placement with θ = 0, exactly (its discs left at the origin: not asked).
BodyGeometry<Rational> exact_polygon(const Problem& problem, const RationalPoint& mean, const Placement& placement) {
  BodyGeometry<Rational> body;
  const Rational x = exact_rational(placement.x), y = exact_rational(placement.y);
  for (const auto& v : problem.polygon.exact_vertices()) body.polygon.push_back({x + v.x - mean.x, y + v.y - mean.y});
  body.centres.fill({Rational(0), Rational(0)});
  return body;
}

// Whether the polygon, at rational coordinates, meets `target` (−1: leaves the open
// rectangle), exactly: a touch counts.
bool polygon_meets(const BodyGeometry<Rational>& body, const Environment& environment, int target) {
  using namespace collision_detail;
  const RationalArith a;
  if (target < 0) {
    const std::array<Rational, 4> box = bounds_of<Rational>(environment, a);
    return std::any_of(body.polygon.begin(), body.polygon.end(),
                       [&](const auto& v) { return strictly_inside(v, Rational(0), box, a) == Truth::no; });
  }
  std::vector<Point<Rational>> poly;
  for (const auto& v : environment.obstacles()[static_cast<std::size_t>(target)].exact_vertices())
    poly.push_back({v.x, v.y});
  return polygons_meet(body.polygon, poly, a) == Truth::yes;
}

// The polygon at θ = 0 against the bounds and the obstacles, exactly: the first certain
// collision (a touch included), in body_collision's order, or nothing.
std::optional<CollisionAnswer> exact_polygon_collision(const Problem& problem, const RationalPoint& mean,
                                                       const Placement& placement, const Environment& environment) {
  const BodyGeometry<Rational> body = exact_polygon(problem, mean, placement);
  for (int target = -1; target < static_cast<int>(environment.obstacles().size()); ++target)
    if (polygon_meets(body, environment, target)) return CollisionAnswer{Clearance::collides, target, -1, 0};
  return std::nullopt;
}

// At θ = 0, a finger's disc touching a side of the workspace or an obstacle edge parallel to
// its own, decided exactly (parallel_touch.hpp): the first such (target, finger), the bounds
// first, among the obstacles within the body's reach (ρ + 2r, with a margin for the double
// bounds), or nothing.
std::optional<CollisionAnswer> exact_disc_touch(const Problem& problem, const ProblemGeometry& g,
                                                const Placement& placement, const std::array<double, 4>& fingers,
                                                const Environment& environment) {
  std::array<std::optional<FingerOnEdge>, 4> on_edge;
  for (std::size_t i = 0; i < 4; ++i)
    on_edge[i] = finger_on_edge(problem, g.boundary(64), {exact_rational(placement.x), exact_rational(placement.y)},
                                fingers[i], fingers[i]);
  for (int finger = 0; finger < 4; ++finger)
    if (const auto& f = on_edge[static_cast<std::size_t>(finger)];
        f && disc_leaves_by_parallel_side(*f, environment.bounds()))
      return CollisionAnswer{Clearance::collides, -1, finger, 0};
  const double reach = (g.placement_data().rho + 2 * problem.radius) * (1 + 0x1p-20);
  for (const int target : environment.index().meeting(
           {placement.x - reach, placement.y - reach, placement.x + reach, placement.y + reach}))
    for (int finger = 0; finger < 4; ++finger)
      if (const auto& f = on_edge[static_cast<std::size_t>(finger)];
          f && disc_meets_parallel_edge(*f, environment.obstacles()[static_cast<std::size_t>(target)]))
        return CollisionAnswer{Clearance::collides, target, finger, 0};
  return std::nullopt;
}

// The least t in [0, 1] at which the polygon p0 + tD touches a target, over the events at which
// two polygons first meet: a vertex of one reaching an edge of the other (proofs/swept_translation.md,
// claim 7); against the workspace, a vertex reaching a side.
std::optional<Rational> first_exact_contact(const std::vector<std::array<Rational, 2>>& p0,
                                            const std::array<Rational, 2>& d, const Environment& environment,
                                            int target) {
  std::optional<Rational> first;
  auto keep = [&](const Rational& t) {
    if (t >= 0 && t <= 1 && (!first || t < *first)) first = t;
  };
  auto cross = [](const Rational& ax, const Rational& ay, const Rational& bx, const Rational& by) {
    return Rational(ax * by - ay * bx);
  };
  if (target < 0) {
    const auto& b = environment.bounds();
    for (const auto& w : p0)
      for (int k = 0; k < 2; ++k)
        if (sgn(d[k]) != 0)
          for (const Rational& side : {k == 0 ? b.xmin : b.ymin, k == 0 ? b.xmax : b.ymax}) keep((side - w[k]) / d[k]);
    return first;
  }
  const auto& o = environment.obstacles()[static_cast<std::size_t>(target)].exact_vertices();
  // The point m + tD (or m − tD) on the segment [a, b], for t where it crosses that line.
  auto reach = [&](const std::array<Rational, 2>& m, int way, const std::array<Rational, 2>& a,
                   const std::array<Rational, 2>& b) {
    const Rational ex = b[0] - a[0], ey = b[1] - a[1];
    const Rational den = cross(ex, ey, d[0], d[1]) * way;
    if (sgn(den) == 0) return;  // along the edge: the contact begins at an end, another event
    const Rational t = -cross(ex, ey, m[0] - a[0], m[1] - a[1]) / den;
    const Rational px = m[0] + way * t * d[0] - a[0], py = m[1] + way * t * d[1] - a[1];
    const Rational along = px * ex + py * ey;
    if (sgn(along) >= 0 && along <= ex * ex + ey * ey) keep(t);
  };
  const std::size_t n = p0.size(), m = o.size();
  for (std::size_t j = 0; j < m; ++j) {
    const std::array<Rational, 2> a{o[j].x, o[j].y}, b{o[(j + 1) % m].x, o[(j + 1) % m].y};
    for (std::size_t i = 0; i < n; ++i) {
      reach(p0[i], 1, a, b);
      reach(a, -1, p0[i], p0[(i + 1) % n]);
    }
  }
  return first;
}

// Takes the settled answers of `found` into `out` where `out` is unsettled; whether every pair
// asked is settled then.
bool settle(SweptPairs& out, const SweptPairs& found, const std::array<bool, 5>& asked) {
  bool all = true;
  for (std::size_t j = 0; j < out.size(); ++j)
    for (int k = 0; k < 5; ++k) {
      if (!asked[k]) continue;
      if (out[j][k] == Truth::undecided) out[j][k] = found[j][k];
      all &= out[j][k] != Truth::undecided;
    }
  return all;
}

// The parts with a pair still unsettled.
std::array<bool, 5> open_parts(const SweptPairs& s) {
  std::array<bool, 5> open{};
  for (const auto& row : s)
    for (int k = 0; k < 5; ++k) open[k] |= row[k] == Truth::undecided;
  return open;
}

// The body in double intervals, or nothing when a finger's state could not be enclosed.
// `c`, `s` enclose cos θ and sin θ, `r` the radius; call under upward rounding.
std::optional<BodyGeometry<Interval>> placed_body(const Problem& problem, const ProblemGeometry& g,
                                                  const RationalPoint& mean, const Placement& placement,
                                                  const std::array<double, 4>& fingers, const Interval& c,
                                                  const Interval& s, const Interval& r) {
  const Interval x(placement.x), y(placement.y);
  const IntervalArith a;
  auto place = [&](const Interval& dx, const Interval& dy) {
    return std::array<Interval, 2>{x + c * dx - s * dy, y + s * dx + c * dy};
  };
  BodyGeometry<Interval> body;
  for (const auto& v : problem.polygon.exact_vertices())
    body.polygon.push_back(place(a.of(v.x - mean.x), a.of(v.y - mean.y)));
  const CertifiedBoundary& boundary = g.boundary(64);
  const Interval ox = a.of(boundary.origin().x - mean.x), oy = a.of(boundary.origin().y - mean.y);
  for (int i = 0; i < 4; ++i) {
    IntervalBoundary::Finger f;
    if (!g.fast().enclose_parameters(fingers[i], fingers[i], f)) return std::nullopt;
    body.centres[i] = place(f.centre.x + ox, f.centre.y + oy);
  }
  body.radius = r;
  body.squared_radius = a.of(problem.squared_radius());
  return body;
}

BodyGeometry<Ball> placed_body(const Problem& problem, const CertifiedBoundary& boundary, const RationalPoint& mean,
                               const Placement& placement, const std::array<double, 4>& fingers, slong prec) {
  // Every ball of the body works at `prec` (an enclosure made at another precision is taken at it).
  auto at = [prec](Ball b) {
    b.at_precision(prec);
    return b;
  };
  Ball s, c;
  sin_cos(s, c, Ball::of_double(placement.theta), prec);
  const Ball x = at(Ball::of_double(placement.x)), y = at(Ball::of_double(placement.y));
  auto place = [&](const Ball& dx, const Ball& dy) {
    return std::array<Ball, 2>{x + c * dx - s * dy, y + s * dx + c * dy};
  };
  BodyGeometry<Ball> body;
  for (const auto& v : problem.polygon.exact_vertices())
    body.polygon.push_back(place(Ball::of(v.x - mean.x, prec), Ball::of(v.y - mean.y, prec)));
  // The certified boundary's positions are relative to its origin v_0.
  const Ball ox = Ball::of(boundary.origin().x - mean.x, prec), oy = Ball::of(boundary.origin().y - mean.y, prec);
  for (int i = 0; i < 4; ++i) {
    const Rational exact_at = exact_rational(fingers[i]);
    const FingerEnclosure f = boundary.enclose(exact_at, exact_at);
    body.centres[i] = place(at(f.centre.x) + ox, at(f.centre.y) + oy);
  }
  body.radius = at(boundary.radius());
  body.squared_radius = Ball::of(problem.squared_radius(), prec);
  return body;
}

}  // namespace

CollisionAnswer ExactMotionValidator::check_body(const Environment& environment, const Placement& placement,
                                                 const std::array<double, 4>& fingers) const {
  const Problem& problem = this->problem();
  // A parameter outside [0, 1) gets FingerParameter's message (InputError); the rest go on.
  for (double f : fingers)
    if (!(f >= 0 && f < 1)) (void)FingerParameter::make(f, "fingers");
  const ProblemGeometry* g = &geometry();
  const RationalPoint& mean = vertex_mean(problem.polygon);
  {
    // Arb's enclosures are taken to doubles before the rounding mode changes.
    Ball sn, cs;
    sin_cos(sn, cs, Ball::of_double(placement.theta), 64);
    const Interval c = of_ball(cs), s = of_ball(sn), r = of_ball(g->boundary(64).radius());
    CGAL::Protect_FPU_rounding<true> upward;
    if (const auto body = placed_body(problem, *g, mean, placement, fingers, c, s, r)) {
      CollisionAnswer filtered = body_collision(*body, environment, IntervalArith{});
      filtered.precision = 53;
      if (filtered.clearance != Clearance::undecided) return filtered;
    }
  }
  // At θ = 0 the polygon is rational: a touch of it is decided exactly, before any ball.
  if (placement.theta == 0) {
    if (const auto touch = exact_polygon_collision(problem, mean, placement, environment)) return *touch;
    if (const auto touch = exact_disc_touch(problem, *g, placement, fingers, environment)) return *touch;
  }
  CollisionAnswer answer;
  options().escalate([&](slong prec) {
    answer = body_collision(placed_body(problem, g->boundary(prec), mean, placement, fingers, prec), environment,
                            BallArith{prec});
    answer.precision = prec;
    return answer.clearance != Clearance::undecided;
  });
  return answer;
}

SweptPairs ExactMotionValidator::swept_translation(const Environment& environment, const Placement& from,
                                                   const Placement& to, const std::array<double, 4>& fingers) const {
  if (from.theta != to.theta) throw std::logic_error("swept_translation: the ends of a translation share θ");
  const Problem& problem = this->problem();
  const ProblemGeometry* g = &geometry();
  const RationalPoint& mean = vertex_mean(problem.polygon);
  SweptPairs out(environment.obstacles().size() + 1);
  for (auto& row : out) row.fill(Truth::undecided);
  const std::array<bool, 5> every{true, true, true, true, true};
  {
    Ball sn, cs;
    sin_cos(sn, cs, Ball::of_double(from.theta), 64);
    const Interval c = of_ball(cs), s = of_ball(sn), r = of_ball(g->boundary(64).radius());
    CGAL::Protect_FPU_rounding<true> upward;
    const auto at0 = placed_body(problem, *g, mean, from, fingers, c, s, r);
    const auto at1 = placed_body(problem, *g, mean, to, fingers, c, s, r);
    if (at0 && at1 && settle(out, swept_collision(*at0, *at1, environment, IntervalArith{}), every)) return out;
  }
  // At θ = 0 the polygon's coordinates are rational: decided exactly, a touch included.
  if (from.theta == 0 && open_parts(out)[0]) {
    const std::array<bool, 5> polygon{true, false, false, false, false};
    settle(out,
           swept_collision(exact_polygon(problem, mean, from), exact_polygon(problem, mean, to), environment,
                           RationalArith{}, polygon),
           polygon);
  }
  options().escalate([&](slong prec) {
    const std::array<bool, 5> open = open_parts(out);
    if (open == std::array<bool, 5>{}) return true;
    const CertifiedBoundary& boundary = g->boundary(prec);
    return settle(
        out,
        swept_collision(placed_body(problem, boundary, mean, from, fingers, prec),
                        placed_body(problem, boundary, mean, to, fingers, prec), environment, BallArith{prec}, open),
        open);
  });
  return out;
}

std::optional<ExactMotionValidator::PolygonContact> ExactMotionValidator::first_polygon_contact(
    const Environment& environment, const Placement& from, const Placement& to, int target) const {
  if (from.theta != 0 || to.theta != 0) throw std::logic_error("first_polygon_contact: a translation at θ = 0");
  const Problem& problem = this->problem();
  const RationalPoint& mean = vertex_mean(problem.polygon);
  const BodyGeometry<Rational> start = exact_polygon(problem, mean, from);
  const std::array<Rational, 2> d{exact_rational(to.x) - exact_rational(from.x),
                                  exact_rational(to.y) - exact_rational(from.y)};
  const std::optional<Rational> t = first_exact_contact(start.polygon, d, environment, target);
  if (!t) return std::nullopt;
  PolygonContact out{*t, *t};
  // A double instant shows the contact itself; otherwise the double just after it does when the
  // polygon is then across the target (a crossing), and the exact instant is the witness (a touch).
  if (exact_rational(to_double(*t)) == *t) return out;
  double after = to_double(*t);
  if (exact_rational(after) < *t) after = std::nextafter(after, 2.0);
  const Rational at = exact_rational(after);
  if (at > 1) return out;
  BodyGeometry<Rational> moved = start;
  for (auto& v : moved.polygon) v = {v[0] + at * d[0], v[1] + at * d[1]};
  if (polygon_meets(moved, environment, target)) out.witness = at;
  return out;
}

namespace {

// A stretch of a finger's travel on one feature: parameters [from, to] (shifted by a whole turn
// where the travel wraps), and for an arc its vertex's index (−1: an edge).
struct FeatureRange {
  Rational from, to;
  long arc_vertex = -1;
};

// The parameter ranges of a finger's travel over its stage, from a to a + d, that lie certainly on
// one feature: the travel's range cut by each feature's, pulled in to rationals inside it (a
// parameter p with p·L between start↑·L/L↓ and end↓·L/L↑ lies between the feature's ends). Arcs
// only when `arcs`.
std::vector<FeatureRange> feature_ranges(const CertifiedBoundary& boundary, const Rational& a, const Rational& d,
                                         bool arcs) {
  std::vector<FeatureRange> out;
  const Rational lo = sgn(d) < 0 ? Rational(a + d) : a, hi = sgn(d) < 0 ? a : Rational(a + d);
  const Rational length_lo = exact_rational(boundary.length().lower()),
                 length_hi = exact_rational(boundary.length().upper());
  for (const CertifiedBoundary::Feature& f : boundary.features()) {
    if (!f.segment && !arcs) continue;
    const Rational start = exact_rational(f.start.upper()) / length_lo;
    const Rational end = exact_rational((f.start + f.length).lower()) / length_hi;
    for (int shift = -1; shift <= 1; ++shift) {
      const Rational from = std::max(lo, Rational(start + shift)), to = std::min(hi, Rational(end + shift));
      if (from < to) out.push_back({from, to, f.segment ? -1 : static_cast<long>(f.vertex)});
    }
  }
  return out;
}

// A parameter shifted by a whole turn into [0, 1).
Rational wrapped(const Rational& s) {
  const Rational in = s - (s >= 1 ? 1 : 0);
  return in < 0 ? Rational(in + 1) : in;
}

}  // namespace

std::vector<Truth> ExactMotionValidator::slide_apart(const Environment& environment, const BodyMotion& motion,
                                                     const std::array<Rational, 2>& range,
                                                     const std::array<Rational, 2>& t, long arc_vertex) const {
  using namespace collision_detail;
  const Problem& problem = this->problem();
  const RationalPoint& mean = vertex_mean(problem.polygon);
  const Rational x0 = exact_rational(motion.from.x), y0 = exact_rational(motion.from.y);
  const Rational dx = exact_rational(motion.to.x) - x0, dy = exact_rational(motion.to.y) - y0;
  std::vector<Truth> apart(environment.obstacles().size() + 1, Truth::undecided);
  options().escalate([&](slong prec) {
    const CertifiedBoundary& boundary = geometry().boundary(prec);
    const BallArith arith{prec};
    Ball sn, cs;
    sin_cos(sn, cs, Ball::of_double(motion.from.theta), prec);
    // A point relative to the boundary's origin, placed at the motion's t.
    auto place = [&](const BallPoint& q, const Rational& at) {
      Ball ox = q.x + Ball::of(boundary.origin().x - mean.x, prec),
           oy = q.y + Ball::of(boundary.origin().y - mean.y, prec);
      ox.at_precision(prec), oy.at_precision(prec);
      return Point<Ball>{Ball::of(x0 + at * dx, prec) + cs * ox - sn * oy,
                         Ball::of(y0 + at * dy, prec) + sn * ox + cs * oy};
    };
    std::array<Point<Ball>, 2> c;
    for (int e = 0; e < 2; ++e) c[e] = place(boundary.enclose(wrapped(range[e]), wrapped(range[e])).centre, t[e]);
    Ball r = boundary.radius();
    r.at_precision(prec);
    const Ball r2 = Ball::of(problem.squared_radius(), prec);
    // An arc stretch (the placement fixed): the centre turns about the vertex by the stretch's
    // length over r, counter-clockwise from its end of lesser parameter (proofs/swept_rotation.md).
    std::optional<TurnBalls> turn;
    Point<Ball> vertex;
    if (arc_vertex >= 0) {
      vertex = place(boundary.vertices()[static_cast<std::size_t>(arc_vertex)], t[0]);
      turn.emplace(div(mul(Ball::of(range[1] - range[0], prec), boundary.length(), prec), r, prec), prec);
    }
    auto from_vertex = [&](const Point<Ball>& q) { return BallXY{q[0] - vertex[0], q[1] - vertex[1]}; };
    bool open = false;
    for (int target = -1; target < static_cast<int>(environment.obstacles().size()); ++target) {
      Truth& out = apart[static_cast<std::size_t>(target + 1)];
      if (out != Truth::undecided) continue;
      Truth meets;
      if (target < 0) {
        const std::array<Ball, 4> box = bounds_of<Ball>(environment, arith);
        meets = !turn ? swept_outside_bounds<Ball>({&c[0], &c[1]}, r, box, arith)
                      : turned_points_leave(
                            {from_vertex(c[0])}, r, *turn,
                            {box[0] - vertex[0], box[1] - vertex[1], box[2] - vertex[0], box[3] - vertex[1]}, prec);
      } else {
        std::vector<Point<Ball>> poly;
        for (const auto& v : environment.obstacles()[static_cast<std::size_t>(target)].exact_vertices())
          poly.push_back({Ball::of(v.x, prec), Ball::of(v.y, prec)});
        if (!turn) {
          meets = swept_disc_meets(c[0], c[1], r2, poly, arith);
        } else {
          std::vector<BallXY> o;
          for (const auto& v : poly) o.push_back(from_vertex(v));
          // The start of the stretch is not certified free here: asked too.
          meets = disc_meets_polygon(c[0], r2, poly, arith);
          if (meets != Truth::yes) fold(meets, turned_disc_meets(from_vertex(c[0]), r, *turn, o, prec));
        }
      }
      out = meets == Truth::no ? Truth::yes : meets == Truth::yes ? Truth::no : Truth::undecided;
      open |= out == Truth::undecided;
    }
    return !open;
  });
  return apart;
}

std::vector<ExactMotionValidator::Slide> ExactMotionValidator::sliding_stretches(const Environment& environment,
                                                                                 const BodyMotion& motion,
                                                                                 int finger) const {
  if (motion.from.theta != motion.to.theta) throw std::logic_error("sliding_stretches: a motion that does not turn");
  const int n = static_cast<int>(motion.stages.size());
  // Arcs only where the body stands: with the body moving, a turning centre's path is no arc.
  const bool stands = motion.from.x == motion.to.x && motion.from.y == motion.to.y;
  std::vector<Slide> out;
  for (int w = 0; w < n; ++w) {
    const StageFinger& sf = motion.stages[static_cast<std::size_t>(motion.backwards ? n - 1 - w : w)].fingers[finger];
    if (!sf.moves()) continue;
    const Rational& a = sf.travel->start.parameter().exact;
    const Rational& d = sf.travel->delta;
    for (const FeatureRange& range : feature_ranges(geometry().boundary(64), a, d, stands)) {
      // The motion's t at each end: local u = (s − a)/δ, walked backwards as 1 − u.
      std::array<Rational, 2> t;
      for (int e = 0; e < 2; ++e) {
        Rational u = ((e == 0 ? range.from : range.to) - a) / d;
        if (motion.backwards) u = 1 - u;
        t[e] = (w + u) / n;
      }
      const Rational& first = std::min(t[0], t[1]);
      const Rational& last = std::max(t[0], t[1]);
      Slide slide{to_double(first), to_double(last), range.arc_vertex >= 0, {}};
      if (exact_rational(slide.t0) < first) slide.t0 = std::nextafter(slide.t0, 2.0);
      if (exact_rational(slide.t1) > last) slide.t1 = std::nextafter(slide.t1, -1.0);
      if (!(slide.t0 < slide.t1)) continue;
      slide.apart = slide_apart(environment, motion, {range.from, range.to}, t, range.arc_vertex);
      out.push_back(std::move(slide));
    }
  }
  return out;
}

SweptPairs ExactMotionValidator::swept_rotation(const Environment& environment, const Placement& at,
                                                const std::array<double, 2>& turn,
                                                const std::array<double, 4>& fingers) const {
  const Problem& problem = this->problem();
  const RationalPoint& mean = vertex_mean(problem.polygon);
  SweptPairs out(environment.obstacles().size() + 1);
  for (auto& row : out) row.fill(Truth::undecided);
  options().escalate([&](slong prec) {
    const TurnBalls turning(Ball::between(turn[0], turn[1]), prec);
    // The turn's direction unknown at this precision: nothing is decided.
    if (turning.sign == 0) return true;
    // The body at the start, relative to the centre it turns about.
    const BodyGeometry<Ball> body = placed_body(problem, geometry().boundary(prec), mean, at, fingers, prec);
    const Ball mx = Ball::of_double(at.x), my = Ball::of_double(at.y);
    auto relative = [&](const std::array<Ball, 2>& p) { return BallXY{p[0] - mx, p[1] - my}; };
    std::vector<BallXY> poly;
    for (const auto& v : body.polygon) poly.push_back(relative(v));
    std::array<BallXY, 4> centres;
    for (int f = 0; f < 4; ++f) centres[f] = relative(body.centres[f]);
    const auto& b = environment.bounds();
    const std::array<Ball, 4> box{Ball::of(b.xmin, prec) - mx, Ball::of(b.ymin, prec) - my, Ball::of(b.xmax, prec) - mx,
                                  Ball::of(b.ymax, prec) - my};
    bool open = false;
    for (int target = -1; target < static_cast<int>(environment.obstacles().size()); ++target) {
      std::vector<BallXY> o;
      if (target >= 0)
        for (const auto& v : environment.obstacles()[static_cast<std::size_t>(target)].exact_vertices())
          o.push_back({Ball::of(v.x, prec) - mx, Ball::of(v.y, prec) - my});
      for (int part = -1; part < 4; ++part) {
        Truth& t = out[static_cast<std::size_t>(target + 1)][static_cast<std::size_t>(part + 1)];
        if (t != Truth::undecided) continue;
        if (target < 0)
          t = part < 0 ? turned_points_leave(poly, Ball(0), turning, box, prec)
                       : turned_points_leave({centres[part]}, body.radius, turning, box, prec);
        else
          t = part < 0 ? turned_polygon_meets(poly, turning, o, prec)
                       : turned_disc_meets(centres[part], body.radius, turning, o, prec);
        open |= t == Truth::undecided;
      }
    }
    return !open;
  });
  return out;
}

}  // namespace regrasp::exact
