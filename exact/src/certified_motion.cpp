// The roadmap's motions decided for every t of the continuum (docs/model.md §10,
// proofs/conservative_advancement.md): certified conservative advancement.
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

#include "parallel_touch.hpp"
#include "problem_geometry.hpp"
#include "regrasp/decide/body_collision.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/model/input_error.hpp"

namespace regrasp::exact {
namespace {

using IPoint = std::array<Interval, 2>;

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
                   const BodyMotion& motion)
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
        const Interval sliding =
            Interval(n) * Interval(std::fabs(p.stage->fingers[i].delta_value())) * Interval(length) * Interval(1 + 0x1p-40);
        p.finger_speed[i] = (Interval(disc_speed) + sliding).sup();
        p.finger_turn[i] = (disc_turn + sliding).sup();
      }
      pieces_.push_back(p);
    }
  }

  /// The decision for the pairs of `parts` alone (index part + 1: the polygon, then the discs);
  /// with `start_free` the body at t = 0 is known to be certainly free (check_body), and is not
  /// asked again.
  MotionClearance run(const ExactChecker& checker, double sd, MotionCertificate* certificate, const MotionParts& parts,
                      bool start_free);

 private:
  class Run;

  // The (part, target) pairs to advance: all but the targets out of the body's reach, a
  // standing polygon's (without a certificate), those a translation's swept regions show apart,
  // and, at θ = 0, the polygon's, whose first contact is then known exactly (settled; the
  // earliest is `hit`).
  std::vector<Pair> make_pairs(const ExactChecker& checker, MotionCertificate* certificate, const MotionParts& parts,
                               Hit& hit) const;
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
  bool slow(const ExactChecker& checker, std::vector<Pair>& pairs, Pair& q, double t, Fallback& fallback,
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
    // The slack inside the open rectangle: least over the vertices (the polygon is convex, the
    // slack concave) or of the centre less r.
    auto slack = [&](const IPoint& v) {
      return CGAL::min(CGAL::min(v[0] - b[0], b[2] - v[0]), CGAL::min(v[1] - b[1], b[3] - v[1]));
    };
    if (part >= 0) return (slack(p.centre[part]) - radius_).inf();
    double least = std::numeric_limits<double>::infinity();
    for (const auto& v : p.polygon) least = std::min(least, slack(v).inf());
    return least;
  }
  const Obstacle& o = env_.obstacles()[static_cast<std::size_t>(target)];
  const std::array<double, 4> box =
      part < 0 ? p.polygon_box
               : std::array<double, 4>{p.centre[part][0].inf(), p.centre[part][1].inf(), p.centre[part][0].sup(),
                                       p.centre[part][1].sup()};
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
    // The region is convex: its least slack inside the rectangle is at an end's point.
    const auto& bd = bounds_;
    for (const auto& seg : segments)
      for (const IPoint& v : seg)
        least = CGAL::min(least, CGAL::min(CGAL::min(v[0] - bd[0], bd[2] - v[0]), CGAL::min(v[1] - bd[1], bd[3] - v[1])));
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
  const auto f = finger_on_edge(problem_, g_.boundary(64), {along(motion_.from.x, motion_.to.x), along(motion_.from.y, motion_.to.y)},
                                s.inf(), s.sup());
  const bool touches = f && (target < 0 ? disc_leaves_by_parallel_side(*f, env_.bounds())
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

bool ContinuousMotion::bounds_out_of_reach(const std::array<double, 4>& capsule) const {
  return capsule[0] > bounds_[0].sup() && capsule[1] > bounds_[1].sup() && capsule[2] < bounds_[2].inf() &&
         capsule[3] < bounds_[3].inf();
}

std::vector<Pair> ContinuousMotion::make_pairs(const ExactChecker& checker, MotionCertificate* certificate,
                                               const MotionParts& parts, Hit& hit) const {
  // Whole targets are settled at once: every point of the body lies within ρ + 2r of the vertex
  // mean (a disc's centre within ρ + r), and the mean moves on the segment from (x_a, y_a) to
  // (x_b, y_b); a target whose box is apart from that capsule's box is never met
  // (proofs/conservative_advancement.md, claim 6). The index gives the obstacles whose boxes
  // meet it; a certificate records the reach, against which each target left out is re-checked.
  // Without a certificate to write, a polygon that stands still is free throughout (it is free
  // at t = 0).
  const bool cull = certificate == nullptr;
  std::array<double, 4> capsule{};
  double reach_bound = 0;
  {
    CGAL::Protect_FPU_rounding<true> upward;
    const Interval reach = Interval(placing_.rho) + Interval(2) * radius_;
    const Interval xa(motion_.from.x), xb(motion_.to.x), ya(motion_.from.y), yb(motion_.to.y);
    capsule = {(CGAL::min(xa, xb) - reach).inf(), (CGAL::min(ya, yb) - reach).inf(), (CGAL::max(xa, xb) + reach).sup(),
               (CGAL::max(ya, yb) + reach).sup()};
    reach_bound = reach.sup();
  }
  std::vector<int> targets;
  if (!bounds_out_of_reach(capsule)) targets.push_back(-1);
  for (const int k : env_.index().meeting(capsule)) targets.push_back(k);
  if (certificate) {
    certificate->reach = reach_bound;
    certificate->out_of_reach = static_cast<int>(env_.obstacles().size() + 1 - targets.size());
  }
  bool polygon_stands = true;
  for (const MotionPiece& piece : pieces_) polygon_stands &= piece.poly_speed == 0;
  // A translation with standing fingers: each pair's swept region is decided at once
  // (proofs/swept_translation.md); a pair certainly apart there is free throughout and is not
  // advanced, however close it passes. At θ = 0 the polygon's other pairs have their first
  // contact computed exactly (claim 7).
  const bool translation = motion_.kind == BodyMotion::Kind::move && motion_.from.theta == motion_.to.theta;
  const Placement end{motion_.to.x, motion_.to.y, motion_.from.theta};
  SweptPairs swept;
  if (translation) swept = checker.swept_translation(env_, motion_.from, end, motion_.fingers);
  Placed start_body, end_body;
  if (translation && certificate) at(0, start_body), at(1, end_body);
  auto swept_apart = [&](int part, int target) {
    if (swept.empty() || swept[static_cast<std::size_t>(target + 1)][static_cast<std::size_t>(part + 1)] != Truth::no)
      return false;
    if (certificate) certificate->swept.push_back({0, 1, target, part, swept_gap(start_body, end_body, part, target)});
    return true;
  };
  std::vector<Pair> pairs;
  for (const int target : targets) {
    for (int part = -1; part < 4; ++part) {
      if (!parts[static_cast<std::size_t>(part + 1)]) continue;
      if ((cull && part < 0 && polygon_stands) || swept_apart(part, target)) continue;
      Pair q;
      q.part = part, q.target = target;
      if (translation && part < 0 && motion_.from.theta == 0)
        if (const auto contact = checker.first_polygon_contact(env_, motion_.from, end, target)) {
          q.settled = true;
          q.next = to_double(contact->first);
          if (exact_rational(q.next) > contact->first) q.next = std::nextafter(q.next, -1.0);
          double at_witness = to_double(contact->witness);
          if (exact_rational(at_witness) < contact->witness) at_witness = std::nextafter(at_witness, 2.0);
          if (at_witness < hit.t) {
            hit = {at_witness, part, target, std::nullopt};
            if (exact_rational(at_witness) != contact->witness) hit.exact = contact->witness;
          }
        }
      pairs.push_back(q);
    }
  }
  return pairs;
}

bool ContinuousMotion::jump(Pair& q, double t, MotionCertificate* certificate) const {
  const auto stretch = std::find_if(q.free.begin(), q.free.end(), [&](const auto& f) { return f[0] <= t && t < f[1]; });
  if (stretch == q.free.end()) return false;
  if (certificate) {
    Placed a, b;
    at((*stretch)[0], a);
    at((*stretch)[1], b);
    // An arc's chord is no bound of its distance: shown apart, without a gap.
    const double gap = (*stretch)[2] != 0 ? 0 : swept_gap(a, b, q.part, q.target);
    certificate->swept.push_back({(*stretch)[0], (*stretch)[1], q.target, q.part, gap});
  }
  q.next = (*stretch)[1] == 1 ? std::nextafter(1.0, 2.0) : (*stretch)[1];
  return true;
}

bool ContinuousMotion::slow(const ExactChecker& checker, std::vector<Pair>& pairs, Pair& q, double t, Fallback& fallback,
                            MotionCertificate* certificate) const {
  const bool stages_without_turn = !turns_ && motion_.kind != BodyMotion::Kind::move;
  if (stages_without_turn && q.part >= 0 && !fallback.slid[static_cast<std::size_t>(q.part)]) {
    fallback.slid[static_cast<std::size_t>(q.part)] = true;
    for (const ExactChecker::Slide& slide : checker.sliding_stretches(env_, motion_, q.part))
      for (Pair& p : pairs)
        if (p.part == q.part && slide.apart[static_cast<std::size_t>(p.target + 1)] == Truth::yes)
          p.free.push_back({slide.t0, slide.t1, slide.arc ? 1.0 : 0.0});
    if (jump(q, t, certificate)) return true;
  }
  const bool in_place = motion_.kind == BodyMotion::Kind::move && turns_ && motion_.from.x == motion_.to.x &&
                        motion_.from.y == motion_.to.y;
  if (!in_place) return false;
  if (!fallback.turned) fallback.turned = checker.swept_rotation(env_, motion_.from, {dtheta_.inf(), dtheta_.sup()}, motion_.fingers);
  if ((*fallback.turned)[static_cast<std::size_t>(q.target + 1)][static_cast<std::size_t>(q.part + 1)] != Truth::no) return false;
  if (certificate) certificate->swept.push_back({0, 1, q.target, q.part, 0});
  q.next = std::nextafter(1.0, 2.0);
  return true;
}

double ContinuousMotion::advance(Placed& placed, const MotionPiece& piece, const Pair& q, double t, double& c,
                                 MotionCertificate* certificate) const {
  const double v = speed(piece, q.part);
  // The rest of this piece at full speed; beyond it the next piece's speed holds.
  const double rest = (Interval(piece.t1) - Interval(t)).sup() * v;
  c = clearance(placed, q.part, q.target, rest);
  // How far a gap lasts at a speed: gap / speed rounded down, less a margin so that the part
  // stays strictly apart; then t + step rounded down (−(−a − b) under upward rounding).
  auto horizon = [&](double gap, double speed) {
    if (speed == 0) return piece.t1;
    CGAL::Protect_FPU_rounding<true> upward;
    const double step = -((-gap) / speed) * (1 - 0x1p-30);
    return -((-t) - step);
  };
  double next = c > 0 ? horizon(c, v) : t;
  // A part passing alongside a target keeps a gap across the translation much longer than its
  // distance lasts at full speed. (Such a range is at most the distance over what turning adds
  // to the speed, V − |ΔX|: it is tried only where that is well below the translation's part.)
  Separation along;
  const double turn = q.part < 0 ? piece.poly_turn : piece.finger_turn[static_cast<std::size_t>(q.part)];
  if (c > 0 && next < piece.t1 && q.target >= 0 && 4 * turn < v - turn) {
    const Separation sep = separation(placed, piece, q.part, q.target);
    if (sep.gap > 0 && horizon(sep.gap, sep.speed) > next) along = sep, next = horizon(sep.gap, sep.speed);
  }
  if (next >= piece.t1) next = piece.t1 == 1 ? std::nextafter(1.0, 2.0) : piece.t1;
  if (certificate && c > 0) {
    if (along.gap > 0)
      certificate->separations.push_back({t, std::min(next, 1.0), q.target, q.part, along.gap, along.speed, along.n});
    else
      certificate->checks.push_back({t, std::min(next, 1.0), q.target, q.part, c, v});
  }
  return next;
}

// One call of ContinuousMotion::run: the pairs and the queue of those due next, the hit found,
// the budgets' counters and the answer being made.
class ContinuousMotion::Run {
 public:
  Run(const ContinuousMotion& motion, const ExactChecker& checker, double sd, MotionCertificate* certificate);
  MotionClearance decide(const MotionParts& parts, bool start_free);

 private:
  // Budgets: a pair that needs more evaluations than this is a pass too close to tell (a
  // tangency, or a Zeno approach), and so is a motion beyond the total; the total grows with the
  // pairs, so that many targets near the path each get their share.
  static constexpr std::int64_t kPairEvaluations = 20000;
  // Enclosing a first contact more finely than this many extra evaluations would cost is not
  // pursued: the enclosure then starts earlier, which only moves M's step-back earlier.
  static constexpr std::int64_t kMaxRefinement = 2000;
  static constexpr double kStall = 0x1p-44;
  // A pair this slow falls back on its swept regions, where the motion has them.
  static constexpr std::int64_t kSweepAfter = 1000;
  using Due = std::pair<double, std::size_t>;

  // The first point k/N of the move's sd grid at or after t.
  std::int64_t first_grid_point_from(double t) const;
  // The answer as it stands, with the grid point and stage of a motion not found free.
  MotionClearance finish();
  // The least `next` of the pairs due (2 when none is).
  double next_due();
  // The least horizon: the body is certainly free before it.
  double least_horizon() { return std::min({hit_.t, settled_least_, during_, next_due()}); }
  MotionClearance collided();
  void note_hit(double t, const Pair& q) {
    if (t < hit_.t) hit_ = {t, q.part, q.target, std::nullopt};
  }
  // Whether the first contact is enclosed well enough: no grid point between the least horizon
  // and the hit (for motions without a grid, the hit alone suffices).
  bool enclosed();
  // A pair that stops advancing at t: a look for a collision just ahead (a touch the pair
  // approaches without end, or one it has reached).
  void look_ahead(const Pair& q, double t);
  // Undecided from t on, and why.
  MotionClearance open_from(double t, std::string why);
  // The pair `index`, due at t (the body placed there, in `piece`), advanced: its answer when
  // the motion is decided by it.
  std::optional<MotionClearance> step(std::size_t index, double t, Placed& placed, const MotionPiece& piece);
  // Closing in: a probe past the contact that the secant of the pair's last two clearances
  // predicts, and, once a hit is known, at the last grid point before it.
  void probe_closing_in(Pair& q, double t, double c, double previous_t, double previous_c, double next);
  void probe(Pair& q, double tp);

  const ContinuousMotion& m_;
  const ExactChecker& checker_;
  MotionCertificate* certificate_;
  MotionClearance out_;
  // A move's sd grid: `blocked` names its first point not certainly free, and a collision's
  // first contact is enclosed until no grid point lies between the enclosure's ends. A grid
  // finer than the sd rule allows (InputError there) is not refined to: `blocked` is then 0.
  std::int64_t grid_ = 0;
  Hit hit_;
  std::vector<Pair> pairs_;
  std::int64_t max_evaluations_ = 0, evaluations_ = 0, refinement_ = 0;
  // The pairs due next, least `next` first (an entry is stale once its pair has moved on); the
  // settled pairs are never due.
  std::priority_queue<Due, std::vector<Due>, std::greater<>> due_;
  double settled_least_ = 2;
  // An instant whose pairs are being advanced (some still have it as their horizon).
  double during_ = 2;
  Fallback fallback_;
};

ContinuousMotion::Run::Run(const ContinuousMotion& motion, const ExactChecker& checker, double sd,
                           MotionCertificate* certificate)
    : m_(motion), checker_(checker), certificate_(certificate) {
  out_.continuous = true;
  if (m_.motion_.kind == BodyMotion::Kind::move) {
    try {
      grid_ = move_intervals(placement_distance(m_.motion_.from, m_.motion_.to, m_.motion_.rotation), sd);
    } catch (const InputError&) {
      grid_ = 0;
    }
  }
}

std::int64_t ContinuousMotion::Run::first_grid_point_from(double t) const {
  const double n = static_cast<double>(grid_);
  auto k = std::clamp<std::int64_t>(static_cast<std::int64_t>(std::ceil(t * n)), 0, grid_);
  while (k > 0 && static_cast<double>(k - 1) / n >= t) --k;
  while (k < grid_ && static_cast<double>(k) / n < t) ++k;
  return k;
}

MotionClearance ContinuousMotion::Run::finish() {
  if (out_.clearance != Clearance::free) {
    if (m_.motion_.kind == BodyMotion::Kind::move) out_.blocked = grid_ > 0 ? first_grid_point_from(out_.free_until) : 0;
    if (!m_.motion_.stages.empty()) std::tie(out_.stage, out_.stage_t) = m_.motion_.stage_at(out_.t);
  }
  return out_;
}

double ContinuousMotion::Run::next_due() {
  while (!due_.empty() && due_.top().first != pairs_[due_.top().second].next) due_.pop();
  return due_.empty() ? 2.0 : due_.top().first;
}

MotionClearance ContinuousMotion::Run::collided() {
  out_.clearance = Clearance::collides, out_.t = hit_.t, out_.free_until = std::min(least_horizon(), hit_.t);
  out_.answer = CollisionAnswer{Clearance::collides, hit_.target, hit_.part, hit_.exact ? 0 : 53};
  out_.t_exact = hit_.exact;
  return finish();
}

bool ContinuousMotion::Run::enclosed() {
  if (grid_ == 0 || refinement_ > kMaxRefinement) return true;
  const std::int64_t k = first_grid_point_from(least_horizon());
  return static_cast<double>(k) / static_cast<double>(grid_) >= hit_.t;
}

void ContinuousMotion::Run::probe(Pair& q, double tp) {
  q.probed_to = tp;
  Placed at;
  m_.at(tp, at);
  if (m_.meets(at, q.part, q.target) == Truth::yes) note_hit(tp, q);
}

void ContinuousMotion::Run::look_ahead(const Pair& q, double t) {
  if (hit_.t <= 1) return;
  for (double ahead = 0x1p-40; ahead <= 0x1p-8; ahead *= 4) {
    const double tp = std::min(1.0, t + ahead);
    Placed at;
    m_.at(tp, at);
    if (m_.meets(at, q.part, q.target) == Truth::yes) return note_hit(tp, q);
  }
}

MotionClearance ContinuousMotion::Run::open_from(double t, std::string why) {
  out_.clearance = Clearance::undecided, out_.t = t, out_.free_until = least_horizon(), out_.open_from = t;
  out_.open_to = 1, out_.open = std::move(why);
  return finish();
}

void ContinuousMotion::Run::probe_closing_in(Pair& q, double t, double c, double previous_t, double previous_c,
                                             double next) {
  if (previous_t >= 0 && c < previous_c && t > previous_t) {
    const double rate = (previous_c - c) / (t - previous_t);
    const double tp = std::min({1.0, t + 1.5 * c / rate, hit_.t});
    if (tp > next && tp > q.probed_to && tp < hit_.t) probe(q, tp);
  }
  if (hit_.t <= 1 && grid_ > 0 && hit_.part == q.part && hit_.target == q.target) {
    const std::int64_t k = first_grid_point_from(hit_.t) - 1;
    const double g = static_cast<double>(k) / static_cast<double>(grid_);
    if (k >= 0 && g > next && g > q.probed_to) probe(q, g);
  }
}

std::optional<MotionClearance> ContinuousMotion::Run::step(std::size_t index, double t, Placed& placed,
                                                           const MotionPiece& piece) {
  Pair& q = pairs_[index];
  // Its horizon moves on (and it is due again) whichever way the step ends.
  struct Requeue {
    decltype(due_)& queue;
    const Pair& pair;
    std::size_t index;
    ~Requeue() {
      if (pair.next <= 1) queue.push({pair.next, index});
    }
  } requeue{due_, q, index};
  if (m_.jump(q, t, certificate_) ||
      (q.evaluations == kSweepAfter && m_.slow(checker_, pairs_, q, t, fallback_, certificate_)))
    return std::nullopt;
  if (++evaluations_ > max_evaluations_ || ++q.evaluations > kPairEvaluations) {
    look_ahead(q, t);
    if (hit_.t <= 1) return collided();
    return open_from(t, evaluations_ > max_evaluations_
                            ? "more than " + std::to_string(max_evaluations_) + " clearance evaluations"
                            : "more than " + std::to_string(kPairEvaluations) +
                                  " clearance evaluations of one part against one target");
  }
  if (hit_.t <= 1) ++refinement_;
  ++out_.samples;
  double c = 0;
  const double next = m_.advance(placed, piece, q, t, c, certificate_);
  const double previous_t = q.last_t, previous_c = q.last_clearance;
  q.last_t = t, q.last_clearance = c;
  if (next - t < kStall && next < piece.t1) {
    if (m_.slow(checker_, pairs_, q, t, fallback_, certificate_)) return std::nullopt;
    // No progress: a look for a collision just ahead, else the motion stays open from here.
    look_ahead(q, t);
    if (hit_.t <= 1) return collided();
    return open_from(t, "a part comes closer to a target than the enclosures can tell (a tangency?)");
  }
  q.next = next;
  probe_closing_in(q, t, c, previous_t, previous_c, next);
  return std::nullopt;
}

MotionClearance ContinuousMotion::Run::decide(const MotionParts& parts, bool start_free) {
  // t = 0: the static question, certified (Arb where the intervals do not settle it). Free
  // there means disjoint from every target, which every advance then keeps.
  const CollisionAnswer start =
      start_free ? CollisionAnswer{} : checker_.check_body(m_.env_, m_.motion_.from, m_.motion_.fingers_at(0));
  if (!start_free) ++out_.samples;
  if (start.clearance != Clearance::free) {
    out_.clearance = start.clearance, out_.answer = start, out_.t = 0, out_.free_until = 0;
    if (start.clearance == Clearance::undecided)
      out_.open_to = 0, out_.open = "the body touches a target at t = 0 to within the enclosures";
    return finish();
  }
  pairs_ = m_.make_pairs(checker_, certificate_, parts, hit_);
  max_evaluations_ = 200000 + 100 * static_cast<std::int64_t>(pairs_.size());
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    if (pairs_[k].settled) settled_least_ = std::min(settled_least_, pairs_[k].next);
    else if (pairs_[k].next <= 1) due_.push({pairs_[k].next, k});
  }
  Placed placed;
  std::vector<std::size_t> now;
  for (;;) {
    during_ = 2;
    const double t = next_due();
    if (t > 1 || t >= hit_.t) {
      if (hit_.t <= 1) return collided();
      out_.free_until = 1;
      return out_;
    }
    if (hit_.t <= 1 && enclosed()) return collided();
    if (placed.t != t) m_.at(t, placed);
    const MotionPiece& piece = m_.pieces_[m_.piece_of(t)];
    // Every pair due at t, in their order.
    now.clear();
    while (next_due() == t) {
      now.push_back(due_.top().second);
      due_.pop();
    }
    std::sort(now.begin(), now.end());
    during_ = t;
    for (const std::size_t index : now)
      if (auto decided = step(index, t, placed, piece)) return *decided;
  }
}

MotionClearance ContinuousMotion::run(const ExactChecker& checker, double sd, MotionCertificate* certificate,
                                      const MotionParts& parts, bool start_free) {
  return Run(*this, checker, sd, certificate).decide(parts, start_free);
}

}  // namespace

ProblemGeometry::PlacementData ProblemGeometry::placement_data(const Problem& problem, const CertifiedBoundary& boundary) {
  PlacementData out;
  const RationalPoint& mean = vertex_mean(problem.polygon);
  const Interval radius = of_ball(boundary.radius());
  const double length = of_ball(boundary.length()).sup();
  CGAL::Protect_FPU_rounding<true> upward;
  Interval rho2(0);
  for (const auto& v : problem.polygon.exact_vertices()) {
    out.offsets.push_back({of(v.x - mean.x), of(v.y - mean.y)});
    rho2 = CGAL::max(rho2, out.offsets.back()[0] * out.offsets.back()[0] + out.offsets.back()[1] * out.offsets.back()[1]);
  }
  out.rho = upper_sqrt(rho2);
  out.origin = {of(boundary.origin().x - mean.x), of(boundary.origin().y - mean.y)};
  out.radius = radius;
  out.length = length;
  return out;
}

MotionClearance ExactChecker::check_motion(const Environment& environment, const BodyMotion& motion, double sd,
                                           MotionCertificate* certificate) const {
  if (!(sd > 0)) throw InputError("sd: the sample distance must be positive");
  for (double f : motion.fingers)
    if (!(f >= 0 && f < 1)) (void)FingerParameter::make(f, "fingers");
  return decide_parts(environment, motion, sd, certificate, kAllParts, false);
}

MotionClearance ExactChecker::decide_parts(const Environment& environment, const BodyMotion& motion, double sd,
                                           MotionCertificate* certificate, const MotionParts& parts,
                                           bool start_free) const {
  ContinuousMotion decision(problem(), geometry(), environment, motion);
  return decision.run(*this, sd, certificate, parts, start_free);
}

}  // namespace regrasp::exact
