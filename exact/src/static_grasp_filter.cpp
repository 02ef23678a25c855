#include "static_grasp_filter.hpp"

#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <cfenv>
#include <cmath>
#include <type_traits>
#include <utility>

#include "regrasp/model/form_closure.hpp"
#include "regrasp/model/feasibility.hpp"

namespace regrasp::exact {
namespace {

// proofs/static_grasp_filter.md, claim 1: rounding to nearest, |fl(x ∘ y) − x ∘ y| ≤ u·|x ∘ y|
// for a normal result, and a product's result below the normal range is off by at most 2^-1075
// (a sum's is exact there).
constexpr double kU = 0x1p-53;
constexpr double kTiny = 0x1p-1074;

// An a-priori bound on one quantity of the double evaluation, over every grasp: `mag` bounds
// both its computed and its exact value in absolute value, `err` their difference (claim 2). The
// operators mirror the evaluation's, each adding its own rounding; they must run with upward
// rounding, so that each bound is rounded up.
struct ErrorBound {
  double mag = 0, err = 0;
};
ErrorBound operator+(const ErrorBound& a, const ErrorBound& b) {
  const double m = a.mag + b.mag;
  return {m + kU * m, a.err + b.err + kU * m};
}
ErrorBound operator-(const ErrorBound& a, const ErrorBound& b) { return a + b; }
ErrorBound operator-(const ErrorBound& a) { return a; }
ErrorBound operator*(const ErrorBound& a, const ErrorBound& b) {
  const double m = a.mag * b.mag;
  return {m + kU * m + kTiny, a.mag * b.err + b.mag * a.err + kU * m + kTiny};
}
ErrorBound join(const ErrorBound& a, const ErrorBound& b) { return {std::max(a.mag, b.mag), std::max(a.err, b.err)}; }

// A ball's nearest double (its midpoint rounded), and that double's bound (claim 3).
double nearest(const Ball& b) { return b.mid(); }
ErrorBound bound_of(const Ball& b) {
  const double d = b.mid(), lo = b.lower(), hi = b.upper();
  return {std::max(std::fabs(lo), std::fabs(hi)), std::max(hi - d, d - lo)};
}

// sin and cos at the anchors j/16, j = 0…51, rounded to nearest from 128-bit balls (claim 5).
struct Anchors {
  static constexpr int kCount = 52;
  std::array<double, kCount> sin_a, cos_a;
  Anchors() {
    for (int j = 0; j < kCount; ++j) {
      Ball s, c;
      sin_cos(s, c, Ball::of(Rational(j, 16), 128), 128);
      sin_a[j] = s.mid();
      cos_a[j] = c.mid();
    }
  }
};
const Anchors& anchors() {
  static const Anchors a;
  return a;
}
// Their bound: within 2^-52 of the exact value, at most 1 + 2^-52 in magnitude.
constexpr ErrorBound kAnchor{1 + 0x1p-52, 0x1p-52};
// Where the short series holds, and its Lagrange remainder there: |h| ≤ 0.032 gives
// |R_cos| ≤ h^10/10! and |R_sin| ≤ h^11/11!, both below 1e-21 (claim 5).
constexpr double kReach = 0.032;
constexpr double kSeriesRemainder = 1e-21;

// A coefficient as the evaluation uses it, or as a bound of that double against the exact
// rational (nearest: within u of it, relatively).
template <class T>
T coefficient(const std::array<double, 5>& table, int k) {
  const double c = table[static_cast<std::size_t>(k)];
  if constexpr (std::is_same_v<T, double>)
    return c;
  else
    return ErrorBound{c + kU * c, kU * c};
}
void add_remainder(double&) {}
void add_remainder(ErrorBound& b) { b.err += kSeriesRemainder; }

// sin and cos of a_j + h from the anchor's (sa, ca) and the short series at h, in the
// evaluation's order (as the interval filter's point_sin_cos, in double).
template <class T>
void anchored_sin_cos(const T& h, const T& sa, const T& ca, T& s, T& c) {
  const T one{1};
  const T h2 = h * h;
  T ch = one, sh = one;
  for (int k = 4; k >= 1; --k) {
    ch = one - h2 * coefficient<T>(StaticGraspFilter::kCosCoefficient, k) * ch;
    sh = one - h2 * coefficient<T>(StaticGraspFilter::kSinCoefficient, k) * sh;
  }
  sh = h * sh;
  add_remainder(ch);
  add_remainder(sh);
  s = sa * ch + ca * sh;
  c = ca * ch - sa * sh;
}

// A finger's state: contact, unit inward normal, centre (the model's, docs/model.md §2).
template <class T>
struct StateT {
  T cx, cy, nx, ny, px, py;
};

// On a segment: the contact λ along its unit tangent from its base, the centre r out from it.
template <class T>
StateT<T> segment_state(const T& lambda, const T& vx, const T& vy, const T& tx, const T& ty, const T& ox, const T& oy,
                        const T& r) {
  const T cx = vx + lambda * tx, cy = vy + lambda * ty;
  return {cx, cy, -ox, -oy, cx + r * ox, cy + r * oy};
}

// On a vertex's arc: the direction u = R(φ)·d from its first direction d (sin, cos of φ given),
// the contact at the vertex, the centre r along u.
template <class T>
StateT<T> arc_state(const T& s, const T& c, const T& vx, const T& vy, const T& dx, const T& dy, const T& r) {
  const T ux = c * dx - s * dy, uy = s * dx + c * dy;
  return {vx, vy, -ux, -uy, vx + r * ux, vy + r * uy};
}

// The ten conditions of four states (cofactors through CofactorMinors, as every backend
// evaluates them, then |p_i − p_j|² − 4r²), in index_of(Condition) order.
template <class T>
std::array<T, kConditionCount> conditions(const std::array<StateT<T>, 4>& f, const T& four_r2) {
  std::array<WrenchT<T>, 4> w;
  for (int i = 0; i < 4; ++i) w[i] = make_wrench(f[i].cx, f[i].cy, f[i].nx, f[i].ny);
  const CofactorMinors<T> minors(w);
  std::array<T, kConditionCount> out;
  for (int k = 0; k < 4; ++k) out[static_cast<std::size_t>(k)] = minors.cofactor(k);
  for (int q = 0; q < 6; ++q) {
    const auto& pr = kFingerPairs[q];
    const T dx = f[pr[0]].px - f[pr[1]].px, dy = f[pr[0]].py - f[pr[1]].py;
    out[static_cast<std::size_t>(4 + q)] = dx * dx + dy * dy - four_r2;
  }
  return out;
}

}  // namespace

StaticGraspFilter::StaticGraspFilter(const CertifiedBoundary& b, std::vector<int> direction_class)
    : direction_class_(std::move(direction_class)) {
  if (!b.convex() || b.features().empty()) return;
  const auto& source = b.features();
  CGAL::Protect_FPU_rounding<true> upward;
  const ErrorBound length = bound_of(b.length()), r = bound_of(b.radius());
  length_ = nearest(b.length());
  radius_ = nearest(b.radius());
  const Ball inverse = div(Ball::of(Rational(1), 64), b.radius(), 64);
  inverse_radius_ = nearest(inverse);
  const Ball four_r2_ball = mul(Ball::of(Rational(4), 64), mul(b.radius(), b.radius(), 64), 64);
  four_r2_ = nearest(four_r2_ball);
  const ErrorBound four_r2 = bound_of(four_r2_ball);
  // The position s̃·L̃ of a parameter within 2^-53 of s̃ (claim 4).
  const ErrorBound position = ErrorBound{1, 0x1p-53} * length;
  ErrorBound start_err{0, 0};
  for (const auto& f : source) start_err = join(start_err, bound_of(f.start));
  // A position farther than this from a junction's double is certainly on the feature it shows.
  const double margin = position.err + start_err.err;
  StateT<ErrorBound> state{};
  bool first = true;
  for (std::size_t m = 0; m < source.size(); ++m) {
    const auto& f = source[m];
    Feature g{};
    g.segment = f.segment;
    g.edge = f.segment ? static_cast<int>(f.vertex) : -1;
    g.start = nearest(f.start);
    g.lower = m == 0 && f.start.exactly_zero() ? -1.0 : g.start + margin;
    g.upper = m + 1 < source.size() ? -(-nearest(source[m + 1].start) + margin) : 2 * length.mag;
    g.vertex_x = nearest(f.base.x);
    g.vertex_y = nearest(f.base.y);
    // λ = p − start: the exact one in [0, |feature|], the computed one off by the position's
    // and the start's errors and its own rounding.
    const double reach = bound_of(f.length).mag + 2 * margin;
    const ErrorBound lambda{reach + kU * reach, position.err + bound_of(f.start).err + kU * (2 * length.mag)};
    const ErrorBound vx = bound_of(f.base.x), vy = bound_of(f.base.y);
    StateT<ErrorBound> here;
    if (f.segment) {
      const Ball tx = div(f.direction.x, f.length, 64), ty = div(f.direction.y, f.length, 64);
      g.direction_x = nearest(tx), g.direction_y = nearest(ty);
      g.outward_x = nearest(f.outward.x), g.outward_y = nearest(f.outward.y);
      here = segment_state(lambda, vx, vy, bound_of(tx), bound_of(ty), bound_of(f.outward.x), bound_of(f.outward.y), r);
    } else {
      g.direction_x = nearest(f.direction.x), g.direction_y = nearest(f.direction.y);
      // φ = λ/r, then h = φ − j/16 with |h̃| ≤ 1/32 (j the nearest sixteenth): claim 5.
      const ErrorBound phi = lambda * bound_of(inverse);
      const ErrorBound h{kReach, phi.err + kU * (phi.mag + 4)};
      if (!(0x1p-5 + h.err <= kReach)) return;  // the exact h must be within the series' reach
      ErrorBound s, c;
      anchored_sin_cos(h, kAnchor, kAnchor, s, c);
      here = arc_state(s, c, vx, vy, bound_of(f.direction.x), bound_of(f.direction.y), r);
    }
    state =
        first ? here : StateT<ErrorBound>{join(state.cx, here.cx), join(state.cy, here.cy), join(state.nx, here.nx),
                                          join(state.ny, here.ny), join(state.px, here.px), join(state.py, here.py)};
    first = false;
    features_.push_back(g);
    starts_.push_back(g.start);
  }
  const std::array<ErrorBound, kConditionCount> bounds = conditions<ErrorBound>({state, state, state, state}, four_r2);
  for (std::size_t c = 0; c < bounds.size(); ++c) bound_[c] = bounds[c].err;
  usable_ = true;
}

bool StaticGraspFilter::signs(const std::array<double, 4>& parameters, Signs& out) const {
  // The bounds hold for rounding to nearest only (claim 1).
  if (!usable_ || std::fegetround() != FE_TONEAREST) return false;
  std::array<StateT<double>, 4> f;
  std::array<int, 4> edge{};
  for (int i = 0; i < 4; ++i) {
    const double p = parameters[static_cast<std::size_t>(i)] * length_;
    const auto at = std::upper_bound(starts_.begin(), starts_.end(), p);
    if (at == starts_.begin()) return false;
    const Feature& g = features_[static_cast<std::size_t>(at - starts_.begin()) - 1];
    if (!(p > g.lower && p < g.upper)) return false;  // near a junction: the interval filter's
    const double lambda = p - g.start;
    edge[static_cast<std::size_t>(i)] = g.edge;
    if (g.segment) {
      f[i] = segment_state(lambda, g.vertex_x, g.vertex_y, g.direction_x, g.direction_y, g.outward_x, g.outward_y,
                           radius_);
    } else {
      const double phi = lambda * inverse_radius_;
      const int j = std::clamp(static_cast<int>(std::lround(phi * 16)), 0, Anchors::kCount - 1);
      const double h = phi - j * 0.0625;
      if (!(std::fabs(h) <= 0x1p-5)) return false;
      double s = 0, c = 0;
      anchored_sin_cos(h, anchors().sin_a[j], anchors().cos_a[j], s, c);
      f[i] = arc_state(s, c, g.vertex_x, g.vertex_y, g.direction_x, g.direction_y, radius_);
    }
  }
  const std::array<double, kConditionCount> v = conditions<double>(f, four_r2_);
  for (std::size_t c = 0; c < v.size(); ++c)
    out[c] = v[c] > bound_[c] ? Sign::positive : v[c] < -bound_[c] ? Sign::negative : Sign::undecided;
  for (int k = 0; k < 4; ++k) {
    std::array<int, 3> others{};
    for (int i = 0, m = 0; i < 4; ++i)
      if (i != k) others[static_cast<std::size_t>(m++)] = edge[static_cast<std::size_t>(i)];
    if (others[0] >= 0 && others[1] >= 0 && others[2] >= 0 && parallel(others[0], others[1]) &&
        parallel(others[0], others[2]))
      out[static_cast<std::size_t>(k)] = Sign::zero;
  }
  return true;
}

}  // namespace regrasp::exact
