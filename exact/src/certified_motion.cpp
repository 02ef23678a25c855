// The roadmap's motions decided for every t of the continuum (docs/model.md §10,
// proofs/conservative_advancement.md): certified conservative advancement. This file holds the
// motion's geometry (its pieces, the body placed at an instant, each pair's clearance,
// separation and swept gap, whether a part meets a target); the advancement of the pairs is in
// motion_advancement.cpp, the class in continuous_motion.hpp.
//
// Every point of the body moves at most V per unit of t, where V bounds the speed of the part it
// belongs to (the polygon: |ΔX| + |Δθ|ρ; a finger's disc: |ΔX| + |Δθ|(ρ + r) + n|δ_i|L, with ρ
// the polygon's largest vertex distance from the vertex mean, n the motion's stages and δ_i the
// finger's parameter change in its stage). A part that is at least c away from a target (an
// obstacle, or the complement of the open workspace) at t therefore cannot meet it before
// t + c/V. Each (part, target) pair keeps its own horizon; the body is placed, in double
// intervals, only at the horizons that fall due, and far pairs are settled by their bounding
// boxes. The distances need no intersection test: the body is disjoint from every target at
// t = 0 (the static question, certified) and each advance keeps it so, so the distance between
// a part and an obstacle is attained between a vertex and an edge (or the disc's centre and an
// edge).
//
// A pair whose clearance shrinks is probed a little ahead, where the secant of its last two
// clearances predicts the contact: a probe where the part certainly meets the target is the
// witness (the body collides there; the first contact lies between the pairs' least horizon and
// the probe). A pair that stops advancing (a horizon less than 2^-44 ahead, or too many
// evaluations) leaves the motion undecided from there on: a tangency, or a pass closer than the
// enclosures can tell.
//
// Where a part moves rigidly along a simple path, the region it sweeps decides it at once,
// however close it passes: a translation's pairs up front (proofs/swept_translation.md), and, for
// a pair advancing slowly, a finger's stretches along an edge or round a vertex and a turn in
// place's arcs (proofs/swept_rotation.md).
#include <CGAL/mpq_class.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <queue>

#include "continuous_motion.hpp"
#include "parallel_touch.hpp"
#include "problem_geometry.hpp"
#include "regrasp/decide/body_collision.hpp"
#include "regrasp/exact/exact_motion_validator.hpp"
#include "regrasp/model/input_error.hpp"

namespace regrasp::exact {
namespace {

// Interval operations under upward rounding (the caller holds it).
Interval of(const Rational& q) { return Interval(CGAL::to_interval(q)); }
Interval of_ball(const Ball& b) { return Interval(b.lower(), b.upper()); }
double lower_sqrt(const Interval& squared) { return squared.inf() > 0 ? CGAL::sqrt(squared).inf() : 0.0; }
double upper_sqrt(const Interval& squared) { return CGAL::sqrt(Interval(0, std::max(0.0, squared.sup()))).sup(); }

// A lower bound of the squared distance from x to the closed segment pq.
Interval squared_distance_lower(const IPoint& x, const IPoint& p, const IPoint& q) {
  const Interval dx = q[0] - p[0], dy = q[1] - p[1], wx = x[0] - p[0], wy = x[1] - p[1];
  const Interval u = wx * dx + wy * dy, dd = dx * dx + dy * dy;
  if (u.sup() <= 0) return wx * wx + wy * wy;
  if (u.inf() >= dd.sup()) {
    const Interval ex = x[0] - q[0], ey = x[1] - q[1];
    return ex * ex + ey * ey;
  }
  // The distance to the line is at most the distance to the segment, wherever x projects.
  const Interval cr = wx * dy - wy * dx;
  return cr * cr / dd;
}

// The Euclidean distance between two boxes {xmin, ymin, xmax, ymax}, a lower bound (0 when they
// overlap).
double box_distance(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  const Interval gx = std::max({Interval(0), Interval(a[0]) - Interval(b[2]), Interval(b[0]) - Interval(a[2])},
                               [](const Interval& u, const Interval& v) { return u.inf() < v.inf(); });
  const Interval gy = std::max({Interval(0), Interval(a[1]) - Interval(b[3]), Interval(b[1]) - Interval(a[3])},
                               [](const Interval& u, const Interval& v) { return u.inf() < v.inf(); });
  return lower_sqrt(Interval(std::max(0.0, gx.inf())) * Interval(std::max(0.0, gx.inf())) +
                    Interval(std::max(0.0, gy.inf())) * Interval(std::max(0.0, gy.inf())));
}

struct IntervalArith {
  Interval of(const Rational& q) const { return regrasp::exact::of(q); }
  Sign sign(const Interval& v) const { return sign_of(v); }
  std::array<double, 2> bounds(const Interval& v) const { return {v.inf(), v.sup()}; }
};

}  // namespace

ContinuousMotion::ContinuousMotion(const Problem& problem, const ProblemGeometry& geometry,
                                   const Environment& environment, const BodyMotion& motion)
    : problem_(problem), g_(geometry), env_(environment), motion_(motion), placing_(geometry.placement_data()) {
  for (const Stage& s : motion.stages)
    for (const StageFinger& f : s.fingers)
      if (f.travel->between_contacts())
        throw InputError("motion: a regrasp among obstacles takes its fingers as parameters, not exact contacts");
  // The turn: θ(t) = θ_a + tΔθ, Δθ enclosed with its whole turns decided exactly (placement.hpp).
  const Turn turn = turn_between(motion.from, motion.to, motion.rotation);
  CGAL::Protect_FPU_rounding<true> upward;
  dtheta_ = Interval(turn.enclosure[0], turn.enclosure[1]);
  dx_ = Interval(motion.to.x) - Interval(motion.from.x);
  dy_ = Interval(motion.to.y) - Interval(motion.from.y);
  turns_ = !(dtheta_.inf() == 0 && dtheta_.sup() == 0);
  const ProblemGeometry::PlacementData& placing = placing_;
  for (const Obstacle& o : environment.obstacles()) {
    std::vector<IPoint> poly;
    for (const auto& v : o.vertex_enclosures()) poly.push_back({Interval(v[0], v[2]), Interval(v[1], v[3])});
    obstacles_.push_back(std::move(poly));
  }
  for (std::size_t k = 0; k < 4; ++k)
    bounds_[k] = Interval(environment.bounds_enclosures()[k][0], environment.bounds_enclosures()[k][1]);
  const double rho = placing.rho, length = placing.length;
  radius_ = placing.radius;
  const Interval translation = CGAL::sqrt(dx_ * dx_ + dy_ * dy_ + Interval(0));
  const Interval w = CGAL::abs(dtheta_);
  const double poly_speed = (translation + w * Interval(rho)).sup();
  const double disc_speed = (translation + w * (Interval(rho) + radius_)).sup();
  const Interval poly_turn = w * Interval(rho), disc_turn = w * (Interval(rho) + radius_);
  // The pieces, in the order walked.
  const int n = static_cast<int>(motion.stages.size());
  if (n == 0) {
    MotionPiece p;
    p.poly_speed = poly_speed, p.poly_turn = poly_turn.sup();
    p.finger_speed.fill(disc_speed);
    p.finger_turn.fill(disc_turn.sup());
    pieces_.push_back(p);
  }
  for (int w_k = 0; w_k < n; ++w_k) {
    MotionPiece p;
    p.t0 = static_cast<double>(w_k) / n, p.t1 = static_cast<double>(w_k + 1) / n;
    p.stage_index = motion.backwards ? n - 1 - w_k : w_k;
    p.stage = &motion.stages[static_cast<std::size_t>(p.stage_index)];
    p.backwards = motion.backwards;
    p.poly_speed = poly_speed, p.poly_turn = poly_turn.sup();
    for (int i = 0; i < 4; ++i) {
      const Interval sliding = Interval(n) * Interval(std::fabs(p.stage->fingers[i].delta_value())) * Interval(length) *
                               Interval(1 + 0x1p-40);
      p.finger_speed[i] = (Interval(disc_speed) + sliding).sup();
      p.finger_turn[i] = (disc_turn + sliding).sup();
    }
    pieces_.push_back(p);
  }
}

void ContinuousMotion::at(double t, Placed& out) const {
  out.t = t;
  out.have_polygon = false;
  out.have_centre.fill(false);
  Interval theta;
  {
    CGAL::Protect_FPU_rounding<true> upward;
    theta = Interval(motion_.from.theta) + Interval(t) * dtheta_;
  }
  // Arb's enclosures are taken to doubles before the rounding mode changes.
  Ball s, c;
  sin_cos(s, c, turns_ ? Ball::between(theta.inf(), theta.sup()) : Ball::of_double(motion_.from.theta), 64);
  out.s = of_ball(s), out.c = of_ball(c);
}

bool ContinuousMotion::polygon(Placed& p) const {
  if (p.have_polygon) return true;
  CGAL::Protect_FPU_rounding<true> upward;
  const Interval x = Interval(motion_.from.x) + Interval(p.t) * dx_, y = Interval(motion_.from.y) + Interval(p.t) * dy_;
  p.polygon.clear();
  std::array<double, 4> box{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                            -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const auto& o : placing_.offsets) {
    const IPoint v{x + p.c * o[0] - p.s * o[1], y + p.s * o[0] + p.c * o[1]};
    box = {std::min(box[0], v[0].inf()), std::min(box[1], v[1].inf()), std::max(box[2], v[0].sup()),
           std::max(box[3], v[1].sup())};
    p.polygon.push_back(v);
  }
  p.polygon_box = box;
  p.have_polygon = true;
  return true;
}

Interval ContinuousMotion::parameter_at(const MotionPiece& piece, double t, int finger) const {
  CGAL::Protect_FPU_rounding<true> upward;
  if (!piece.stage) return Interval(motion_.fingers[finger]);
  const StageFinger& sf = piece.stage->fingers[finger];
  if (!sf.moves()) return Interval(sf.start().parameter().value);
  // Local time u = n(t − t0) (exact: n is 1 or 4), walked backwards as 1 − u.
  const double n = static_cast<double>(pieces_.size());
  Interval u = Interval(n) * (Interval(t) - Interval(piece.t0));
  u = CGAL::min(CGAL::max(u, Interval(0)), Interval(1));
  if (piece.backwards) u = Interval(1) - u;
  return Interval(sf.travel->start.parameter().value) + u * of(sf.travel->delta);
}

bool ContinuousMotion::finger_centre(const MotionPiece& piece, double t, int finger, IPoint& centre) const {
  IntervalBoundary::Finger f;
  const Interval s = parameter_at(piece, t, finger);
  // Wrapped into [0, 1): a range across the origin is enclosed from both sides.
  const double shift = std::floor(s.inf());
  Interval w;
  {
    CGAL::Protect_FPU_rounding<true> upward;
    w = s - Interval(shift);
  }
  const double lo = std::clamp(w.inf(), 0.0, 1.0), hi = w.sup();
  if (hi < 1) {
    if (!g_.fast().enclose_parameters(lo, hi, f)) return false;
  } else {
    // hi − 1 is exact for hi in [1, 2).
    IntervalBoundary::Finger a, b;
    if (!g_.fast().enclose_parameters(lo, 1.0, a) || !g_.fast().enclose_parameters(0.0, std::min(1.0, hi - 1), b))
      return false;
    auto hull = [](const Interval& u, const Interval& v) {
      return Interval(std::min(u.inf(), v.inf()), std::max(u.sup(), v.sup()));
    };
    f.centre = {hull(a.centre.x, b.centre.x), hull(a.centre.y, b.centre.y)};
  }
  centre = {f.centre.x, f.centre.y};
  return true;
}

bool ContinuousMotion::centre(Placed& p, int finger) const {
  if (p.have_centre[finger]) return true;
  IPoint local;
  if (!finger_centre(pieces_[piece_of(p.t)], p.t, finger, local)) return false;
  CGAL::Protect_FPU_rounding<true> upward;
  const Interval x = Interval(motion_.from.x) + Interval(p.t) * dx_, y = Interval(motion_.from.y) + Interval(p.t) * dy_;
  const Interval ox = local[0] + placing_.origin[0], oy = local[1] + placing_.origin[1];
  p.centre[finger] = {x + p.c * ox - p.s * oy, y + p.s * ox + p.c * oy};
  p.have_centre[finger] = true;
  return true;
}

double ContinuousMotion::clearance(Placed& p, int part, int target, double horizon) const {
  if (part < 0 ? !polygon(p) : !centre(p, part)) return 0;
  CGAL::Protect_FPU_rounding<true> upward;
  const auto& b = bounds_;
  if (target < 0) {
    // The slack inside the open rectangle: least over the vertices (the slack is concave, the
    // polygon inside their convex hull) or of the centre less r.
    auto slack = [&](const IPoint& v) {
      return CGAL::min(CGAL::min(v[0] - b[0], b[2] - v[0]), CGAL::min(v[1] - b[1], b[3] - v[1]));
    };
    if (part >= 0) return (slack(p.centre[part]) - radius_).inf();
    double least = std::numeric_limits<double>::infinity();
    for (const auto& v : p.polygon) least = std::min(least, slack(v).inf());
    return least;
  }
  const Obstacle& o = env_.obstacles()[static_cast<std::size_t>(target)];
  const std::array<double, 4> box = part < 0 ? p.polygon_box
                                             : std::array<double, 4>{p.centre[part][0].inf(), p.centre[part][1].inf(),
                                                                     p.centre[part][0].sup(), p.centre[part][1].sup()};
  double bound = box_distance(box, o.box());
  if (part >= 0) bound = (Interval(bound) - radius_).inf();
  // A box far enough for the rest of the motion, or for a long stride, is enough.
  if (bound > 0 && bound >= horizon) return bound;
  const std::vector<IPoint>& poly = obstacles_[static_cast<std::size_t>(target)];
  const std::size_t m = poly.size();
  Interval least(std::numeric_limits<double>::infinity());
  auto keep = [&](const Interval& d2) {
    if (d2.inf() < least.inf()) least = d2;
  };
  if (part >= 0) {
    for (std::size_t j = 0; j < m; ++j) keep(squared_distance_lower(p.centre[part], poly[j], poly[(j + 1) % m]));
    return std::max(bound, (Interval(lower_sqrt(least)) - radius_).inf());
  }
  // The vertex–edge distances, skipping an obstacle edge (with its first vertex) whose box is
  // already at least the least distance found from the polygon's box: it cannot lower it.
  const std::size_t n = p.polygon.size();
  for (std::size_t j = 0; j < m; ++j) {
    const IPoint& a = poly[j];
    const IPoint& c = poly[(j + 1) % m];
    const std::array<double, 4> edge_box{std::min(a[0].inf(), c[0].inf()), std::min(a[1].inf(), c[1].inf()),
                                         std::max(a[0].sup(), c[0].sup()), std::max(a[1].sup(), c[1].sup())};
    const double apart = box_distance(p.polygon_box, edge_box);
    if ((Interval(apart) * Interval(apart)).inf() >= least.inf()) continue;
    for (std::size_t i = 0; i < n; ++i) {
      keep(squared_distance_lower(p.polygon[i], a, c));
      keep(squared_distance_lower(a, p.polygon[i], p.polygon[(i + 1) % n]));
    }
  }
  return std::max(bound, lower_sqrt(least));
}

double ContinuousMotion::swept_gap(Placed& a, Placed& b, int part, int target) const {
  if (part < 0 ? !polygon(a) || !polygon(b) : !centre(a, part) || !centre(b, part)) return 0;
  CGAL::Protect_FPU_rounding<true> upward;
  // The swept region's boundary lies on these segments: the polygon's edges at both ends and
  // the paths of its vertices, or the disc centre's path.
  std::vector<std::array<IPoint, 2>> segments;
  if (part >= 0) {
    segments.push_back({a.centre[part], b.centre[part]});
  } else {
    const std::size_t n = a.polygon.size();
    for (std::size_t i = 0; i < n; ++i) {
      segments.push_back({a.polygon[i], a.polygon[(i + 1) % n]});
      segments.push_back({b.polygon[i], b.polygon[(i + 1) % n]});
      segments.push_back({a.polygon[i], b.polygon[i]});
    }
  }
  const Interval margin = part >= 0 ? radius_ : Interval(0);
  Interval least(std::numeric_limits<double>::infinity());
  if (target < 0) {
    // The region lies in the convex hull of the ends' points: its least slack inside the
    // rectangle (a concave function) is at one of them.
    const auto& bd = bounds_;
    for (const auto& seg : segments)
      for (const IPoint& v : seg)
        least =
            CGAL::min(least, CGAL::min(CGAL::min(v[0] - bd[0], bd[2] - v[0]), CGAL::min(v[1] - bd[1], bd[3] - v[1])));
    return (least - margin).inf();
  }
  // Two disjoint sets of segments are as far apart as an end of one from a segment of the other.
  const std::vector<IPoint>& poly = obstacles_[static_cast<std::size_t>(target)];
  const std::size_t m = poly.size();
  for (const auto& seg : segments)
    for (std::size_t j = 0; j < m; ++j) {
      const IPoint& p = poly[j];
      const IPoint& q = poly[(j + 1) % m];
      for (const Interval& d2 : {squared_distance_lower(seg[0], p, q), squared_distance_lower(seg[1], p, q),
                                 squared_distance_lower(p, seg[0], seg[1]), squared_distance_lower(q, seg[0], seg[1])})
        if (d2.inf() < least.inf()) least = d2;
    }
  return std::max(0.0, (Interval(lower_sqrt(least)) - margin).inf());
}

Truth ContinuousMotion::meets(Placed& p, int part, int target) const {
  if (part < 0 ? !polygon(p) : !centre(p, part)) return Truth::undecided;
  Truth in_intervals = Truth::undecided;
  {
    CGAL::Protect_FPU_rounding<true> upward;
    const IntervalArith a;
    if (target < 0) {
      const auto& b = bounds_;
      auto outside = [&](const IPoint& v, const Interval& margin) {
        const Interval s[4] = {v[0] - margin - b[0], b[2] - v[0] - margin, v[1] - margin - b[1], b[3] - v[1] - margin};
        for (const Interval& x : s)
          if (x.sup() <= 0) return true;
        return false;
      };
      if (part < 0) {
        for (const auto& v : p.polygon)
          if (outside(v, Interval(0))) return Truth::yes;
        return Truth::undecided;
      }
      if (outside(p.centre[part], radius_)) return Truth::yes;
    } else {
      const std::vector<IPoint>& poly = obstacles_[static_cast<std::size_t>(target)];
      if (part < 0) return collision_detail::polygons_meet(p.polygon, poly, a);
      in_intervals = collision_detail::disc_meets_polygon(p.centre[part], radius_ * radius_, poly, a);
    }
  }
  // At θ = 0 throughout: a disc touching an edge or side parallel to its own is decided exactly
  // (in rationals and Arb, outside the upward rounding), wherever the finger is along its edge.
  if (in_intervals != Truth::undecided || turns_ || motion_.from.theta != 0) return in_intervals;
  const Interval s = parameter_at(pieces_[piece_of(p.t)], p.t, part);
  if (!(s.inf() >= 0 && s.sup() < 1)) return Truth::undecided;
  auto along = [&](double a0, double a1) {
    return Rational(exact_rational(a0) + exact_rational(p.t) * (exact_rational(a1) - exact_rational(a0)));
  };
  const auto f =
      finger_on_edge(problem_, g_.boundary(64),
                     {along(motion_.from.x, motion_.to.x), along(motion_.from.y, motion_.to.y)}, s.inf(), s.sup());
  const bool touches =
      f && (target < 0 ? disc_leaves_by_parallel_side(*f, env_.bounds())
                       : disc_meets_parallel_edge(*f, env_.obstacles()[static_cast<std::size_t>(target)]));
  return touches ? Truth::yes : Truth::undecided;
}

Separation ContinuousMotion::separation(Placed& p, const MotionPiece& piece, int part, int target) const {
  Separation best;
  if (target < 0 || (part < 0 ? !polygon(p) : !centre(p, part))) return best;
  CGAL::Protect_FPU_rounding<true> upward;
  const std::vector<IPoint>& poly = obstacles_[static_cast<std::size_t>(target)];
  const double turn = part < 0 ? piece.poly_turn : piece.finger_turn[static_cast<std::size_t>(part)];
  double best_time = 0;
  auto consider = [&](const std::array<double, 2>& n) {
    if (n[0] == 0 && n[1] == 0) return;
    const Interval nx(n[0]), ny(n[1]);
    auto along = [&](const IPoint& v) { return nx * v[0] + ny * v[1]; };
    const Interval length = CGAL::sqrt(nx * nx + ny * ny);
    Interval lo_part, hi_part;
    if (part >= 0) {
      const Interval c = along(p.centre[static_cast<std::size_t>(part)]), reach = radius_ * length;
      lo_part = c - reach, hi_part = c + reach;
    } else {
      lo_part = hi_part = along(p.polygon.front());
      for (const IPoint& v : p.polygon) lo_part = CGAL::min(lo_part, along(v)), hi_part = CGAL::max(hi_part, along(v));
    }
    Interval lo_target = along(poly.front()), hi_target = lo_target;
    for (const IPoint& v : poly) lo_target = CGAL::min(lo_target, along(v)), hi_target = CGAL::max(hi_target, along(v));
    const double ahead = (lo_target - hi_part).inf(), behind = (lo_part - hi_target).inf();
    const double gap = std::max(ahead, behind);
    if (!(gap > 0)) return;
    const double speed = (CGAL::abs(nx * dx_ + ny * dy_) + length * Interval(turn)).sup();
    const double time = speed == 0 ? std::numeric_limits<double>::infinity() : (Interval(gap) / Interval(speed)).inf();
    if (time <= best_time) return;
    best_time = time;
    best.gap = gap, best.speed = speed;
    best.n = ahead >= behind ? n : std::array<double, 2>{-n[0], -n[1]};
  };
  // Across the translation (where a pass alongside an edge keeps its gap), the axes, and the
  // normals of a small obstacle's edges.
  consider({-dy_.inf() / 2 - dy_.sup() / 2, dx_.inf() / 2 + dx_.sup() / 2});
  consider({1, 0});
  consider({0, 1});
  constexpr std::size_t kEdgeNormals = 8;
  if (poly.size() <= kEdgeNormals)
    for (std::size_t j = 0; j < poly.size(); ++j) {
      const IPoint& a = poly[j];
      const IPoint& b = poly[(j + 1) % poly.size()];
      consider({a[1].inf() - b[1].inf(), b[0].inf() - a[0].inf()});
    }
  return best;
}

ProblemGeometry::PlacementData ProblemGeometry::placement_data(const Problem& problem,
                                                               const CertifiedBoundary& boundary) {
  PlacementData out;
  const RationalPoint& mean = vertex_mean(problem.polygon);
  const Interval radius = of_ball(boundary.radius());
  const double length = of_ball(boundary.length()).sup();
  CGAL::Protect_FPU_rounding<true> upward;
  Interval rho2(0);
  for (const auto& v : problem.polygon.exact_vertices()) {
    out.offsets.push_back({of(v.x - mean.x), of(v.y - mean.y)});
    rho2 =
        CGAL::max(rho2, out.offsets.back()[0] * out.offsets.back()[0] + out.offsets.back()[1] * out.offsets.back()[1]);
  }
  out.rho = upper_sqrt(rho2);
  out.origin = {of(boundary.origin().x - mean.x), of(boundary.origin().y - mean.y)};
  out.radius = radius;
  out.length = length;
  return out;
}

ExactMotionValidator::ExactMotionValidator(const ExactChecker& checker, double sd)
    : MotionValidator(checker.problem(), sd), checker_(checker) {}

std::unique_ptr<MotionValidator> ExactChecker::motion_validator(double sd) const {
  return std::make_unique<ExactMotionValidator>(*this, sd);
}

MotionClearance ExactMotionValidator::check_motion(const Environment& environment, const BodyMotion& motion,
                                                   MotionCertificate* certificate) const {
  for (double f : motion.fingers)
    if (!(f >= 0 && f < 1)) (void)FingerParameter::make(f, "fingers");
  return decide_parts(environment, motion, certificate, kAllParts, false);
}

MotionClearance ExactMotionValidator::decide_parts(const Environment& environment, const BodyMotion& motion,
                                                   MotionCertificate* certificate, const MotionParts& parts,
                                                   bool start_free) const {
  ContinuousMotion decision(problem(), geometry(), environment, motion);
  return decision.run(*this, sd(), certificate, parts, start_free);
}

}  // namespace regrasp::exact
