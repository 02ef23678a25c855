#include "interval_filter.hpp"

#include <algorithm>
#include <cmath>

#include "regrasp/model/feasibility.hpp"
#include "regrasp/model/form_closure.hpp"

namespace regrasp::exact {
namespace {

Interval outward(const Ball& b) { return Interval(b.lower(), b.upper()); }
Interval join(const Interval& a, const Interval& b) {
  return Interval(std::min(a.inf(), b.inf()), std::max(a.sup(), b.sup()));
}
// [v − e, v + e] with e at least one ulp of v (|v| ≤ 2 here), rounded outward. Must run with
// upward rounding.
Interval widen(double v) {
  const double e = std::fabs(v) * 0x1p-52 + 0x1p-1022;
  return Interval(-(-v + e), v + e);
}

// π lies strictly between these neighbouring doubles, π/2 between their halves.
const Interval kPi(3.141592653589793, 3.1415926535897936);
const double kHalfPiLower = 1.5707963267948966, kHalfPiUpper = 1.5707963267948968;

// cos and sin at a thin interval x with |x| ≤ 1.6, by Taylor series in interval arithmetic:
// cos to x^22, sin to x^23, each with its Lagrange remainder (|R| ≤ m^24/24! resp. m^25/25!,
// m = max|x|, below 1e-19 here). Must run with upward rounding (inside the caller's guard).
struct TaylorReciprocals {
  // 1 / ((2k−1)·2k) and 1 / (2k·(2k+1)) for k = 1…11, enclosed once (with upward rounding,
  // as Interval division needs).
  std::array<Interval, 12> cos_term, sin_term;
  TaylorReciprocals() {
    CGAL::Protect_FPU_rounding<true> upward;
    for (int k = 1; k <= 11; ++k) {
      cos_term[k] = Interval(1) / Interval(static_cast<double>((2 * k - 1) * (2 * k)));
      sin_term[k] = Interval(1) / Interval(static_cast<double>((2 * k) * (2 * k + 1)));
    }
  }
};

void taylor_sin_cos(const Interval& x, Interval& s, Interval& c) {
  static const TaylorReciprocals reciprocal;
  const Interval x2 = x * x;
  Interval cs(1), sn(1);
  for (int k = 11; k >= 1; --k) {
    cs = Interval(1) - x2 * reciprocal.cos_term[k] * cs;
    sn = Interval(1) - x2 * reciprocal.sin_term[k] * sn;
  }
  const double m = std::max(std::fabs(x.inf()), std::fabs(x.sup()));
  double rc = 1;
  for (int k = 1; k <= 24; ++k) rc = rc * m / k;  // m^24 / 24!, rounded upward
  const double rs = rc * m / 25;                  // m^25 / 25!
  c = cs + Interval(-rc, rc);
  s = x * sn + Interval(-rs, rs);
}

// sin and cos at the anchors a_j = j/16, j = 0…51 (a_51 = 3.1875 > π), enclosed from 128-bit
// balls once: every x ∈ [0, π] is within 1/32 of one, where four terms of each series leave a
// remainder below 1e-21, far under an ulp (a quarter of the full series' work, no divisions).
struct SinCosAnchors {
  static constexpr int kCount = 52;
  static constexpr double kStep = 1.0 / 16;
  // |h| ≤ this is where the short series below holds with the remainder kRemainder.
  static constexpr double kReach = 0.032;
  // Lagrange: |R_cos| ≤ m^10/10!, |R_sin| ≤ m^11/11!; 0.032^10/10! < 3.2e-22.
  static constexpr double kRemainder = 1e-21;
  std::array<Interval, kCount> sin_a, cos_a;
  // 1 / ((2k−1)·2k) and 1 / (2k·(2k+1)) for k = 1…4.
  std::array<Interval, 5> cos_term, sin_term;
  SinCosAnchors() {
    CGAL::Protect_FPU_rounding<true> upward;
    for (int j = 0; j < kCount; ++j) {
      Ball sn, cs;
      sin_cos(sn, cs, Ball::of(Rational(j, 16), 128), 128);
      sin_a[j] = outward(sn);
      cos_a[j] = outward(cs);
    }
    for (int k = 1; k <= 4; ++k) {
      cos_term[k] = Interval(1) / Interval(static_cast<double>((2 * k - 1) * (2 * k)));
      sin_term[k] = Interval(1) / Interval(static_cast<double>((2 * k) * (2 * k + 1)));
    }
  }
};

// cos and sin over an interval x ⊂ [0, π] (used for narrow ones): x = a_j + h with the nearest
// anchor, the short series at h in interval arithmetic, then the addition theorems; so it
// encloses the values at every point of x. Must run with upward rounding.
void point_sin_cos(const Interval& x, Interval& s, Interval& c) {
  static const SinCosAnchors anchor;
  const double mid = x.inf() + (x.sup() - x.inf()) / 2;
  const int j = std::clamp(static_cast<int>(std::lround(mid * 16)), 0, SinCosAnchors::kCount - 1);
  const Interval h = x - Interval(j * SinCosAnchors::kStep);  // j/16: an exact double
  const double m = std::max(std::fabs(h.inf()), std::fabs(h.sup()));
  if (m <= SinCosAnchors::kReach) {
    const Interval h2 = h * h;
    Interval ch(1), sh(1);
    for (int k = 4; k >= 1; --k) {
      ch = Interval(1) - h2 * anchor.cos_term[k] * ch;
      sh = Interval(1) - h2 * anchor.sin_term[k] * sh;
    }
    const Interval tail(-SinCosAnchors::kRemainder, SinCosAnchors::kRemainder);
    ch += tail;
    sh = h * sh + tail;
    s = anchor.sin_a[j] * ch + anchor.cos_a[j] * sh;
    c = anchor.cos_a[j] * ch - anchor.sin_a[j] * sh;
    return;
  }
  // An x too wide for the anchors' reach (the callers ask for narrow ones): the full series,
  // reflected past π/2.
  if (x.sup() <= kHalfPiUpper) {
    taylor_sin_cos(x, s, c);
    return;
  }
  // x > π/2: cos x = −cos(π − x), sin x = sin(π − x).
  const Interval y = kPi - x;
  taylor_sin_cos(y, s, c);
  c = -c;
}

// cos and sin over φ ∈ [a, b] ⊂ [0, π] by monotonicity: cos falls on [0, π]; sin rises to 1 at
// π/2 and falls after. False when φ is not certainly inside [0, π].
bool range_sin_cos(const Interval& phi, Interval& s, Interval& c) {
  if (!(phi.inf() >= 0) || !(phi.sup() <= kPi.inf())) return false;
  // A narrow range (an instant's enclosure): one series evaluation at the interval itself.
  if (phi.sup() - phi.inf() < 1e-9) {
    point_sin_cos(phi, s, c);
    return true;
  }
  Interval sa, ca, sb, cb;
  point_sin_cos(Interval(phi.inf()), sa, ca);
  point_sin_cos(Interval(phi.sup()), sb, cb);
  c = Interval(std::max(-1.0, cb.inf()), std::min(1.0, ca.sup()));
  double lo = std::min(sa.inf(), sb.inf()), hi;
  if (phi.sup() < kHalfPiLower)
    hi = sb.sup();
  else if (phi.inf() > kHalfPiUpper)
    hi = sa.sup();
  else
    hi = 1.0;
  s = Interval(std::max(-1.0, lo), std::min(1.0, hi));
  return true;
}

}  // namespace

IntervalBoundary::IntervalBoundary(const CertifiedBoundary& b)
    : extents_(b.extents()), radius_(outward(b.radius())), length_(outward(b.length())) {
  for (const auto& f : b.features()) {
    const BallPoint& v = f.base;
    Feature g{f.segment,
              {outward(v.x), outward(v.y)},
              {outward(f.direction.x), outward(f.direction.y)},
              {Interval(0), Interval(0)},
              {Interval(0), Interval(0)},
              outward(f.start),
              outward(f.length),
              f.start_lower,
              f.end_upper,
              f.notch};
    has_notches_ = has_notches_ || f.notch;
    if (f.segment) g.outward = {outward(f.outward.x), outward(f.outward.y)};
    features_.push_back(g);
  }
  CGAL::Protect_FPU_rounding<true> upward;
  inverse_radius_ = Interval(1) / radius_;
  // The features' extents are the source boundary's (extents_, copied above); the junctions'
  // parameters are enclosed here.
  std::vector<std::pair<double, double>> junctions;
  for (Feature& f : features_) {
    sigma_.push_back(f.start / length_);
    junctions.emplace_back(sigma_.back().inf(), sigma_.back().sup());
    if (f.segment) f.tangent = {f.direction.x / f.length, f.direction.y / f.length};
  }
  junctions_ = SpanIndex(junctions);
}

IntervalBoundary::On IntervalBoundary::state_on(std::size_t m, const Interval& position, Finger& here) const {
  const Feature& f = features_[m];
  if (position.sup() < f.start_lower || position.inf() > f.end_upper) return On::no;
  const Interval raw = position - f.start;
  const double lo = std::max(raw.inf(), 0.0), hi = std::min(raw.sup(), f.length.sup());
  if (!(lo <= hi)) return On::no;
  const Interval local(lo, hi);
  if (f.segment) {
    here.contact = {f.vertex.x + local * f.tangent.x, f.vertex.y + local * f.tangent.y};
    here.normal = {-f.outward.x, -f.outward.y};
    here.centre = {here.contact.x + radius_ * f.outward.x, here.contact.y + radius_ * f.outward.y};
  } else {
    Interval sn, cs;
    if (!range_sin_cos(local * inverse_radius_, sn, cs)) return On::failed;
    const Point& o = f.direction;
    const Point u{cs * o.x - sn * o.y, sn * o.x + cs * o.y};
    here.contact = f.vertex;
    here.normal = {-u.x, -u.y};
    here.centre = {f.vertex.x + radius_ * u.x, f.vertex.y + radius_ * u.y};
  }
  // As CertifiedBoundary::enclose: a position that may reach a notch may be at it.
  here.at_notch = false;
  if (has_notches_) {
    const Feature& next = features_[(m + 1) % features_.size()];
    here.at_notch =
        (f.notch && position.inf() <= f.start.sup()) || (next.notch && position.sup() >= (f.start + f.length).inf());
  }
  return On::yes;
}

namespace {

void join_into(IntervalBoundary::Finger& acc, const IntervalBoundary::Finger& here) {
  acc.contact = {join(acc.contact.x, here.contact.x), join(acc.contact.y, here.contact.y)};
  acc.normal = {join(acc.normal.x, here.normal.x), join(acc.normal.y, here.normal.y)};
  acc.centre = {join(acc.centre.x, here.centre.x), join(acc.centre.y, here.centre.y)};
  acc.at_notch = acc.at_notch || here.at_notch;
}

}  // namespace

template <class Visit>
bool IntervalBoundary::each_state(const Interval& position, Visit&& visit) const {
  // Features lie in order along [0, L]: only those the index names may hold the position.
  const auto [first, last] = extents_.candidates(position.inf(), position.sup());
  for (std::size_t m = first; m < last; ++m) {
    Finger here;
    const On on = state_on(m, position, here);
    if (on == On::failed) return false;
    if (on == On::yes) visit(m, here);
  }
  return true;
}

bool IntervalBoundary::enclose(Interval parameter, Finger& out, int* feature) const {
  int met = 0, which = -1;
  const bool ok = each_state(parameter * length_, [&](std::size_t m, const Finger& here) {
    if (met++ == 0)
      out = here;
    else
      join_into(out, here);
    which = static_cast<int>(m);
  });
  // Only one feature can hold the position: the true position, which lies on some feature,
  // lies on this one (its closed extent).
  if (feature) *feature = met == 1 ? which : -1;
  return ok && met > 0;
}

bool IntervalBoundary::enclose_sides(Interval parameter, Sides& out) const {
  const std::size_t before = out.size();
  const bool ok = each_state(parameter * length_, [&](std::size_t m, const Finger& here) {
    // A feature that starts at a notch starts another side (CertifiedBoundary::enclose_sides).
    if (out.size() == before || features_[m].notch)
      out.push_back(here);
    else
      join_into(out.back(), here);
  });
  return ok && out.size() > before;
}

int IntervalBoundary::parameter_intervals(const StageFinger& f, double t0, double t1,
                                          std::array<Interval, 2>& out) const {
  // The parameter's double is within an ulp of the exact value; so is δ's.
  const Interval a = widen(f.start().parameter().value);
  if (!f.moves()) {
    out[0] = a;
    return 1;
  }
  const Interval u = a + Interval(t0, t1) * widen(f.delta_value());
  // Split where the range leaves [0, 1] (a finger crosses the origin at most once, |δ| < 1).
  if (u.inf() >= 0 && u.sup() <= 1) {
    out[0] = u;
    return 1;
  }
  // Wholly past the origin (the end of a travel that crossed it): shifted by one turn, the
  // shift in interval arithmetic so that both bounds round outward.
  if (u.sup() < 0 || u.inf() > 1) {
    const Interval shifted = u.sup() < 0 ? u + Interval(1) : u - Interval(1);
    out[0] = Interval(std::max(0.0, shifted.inf()), std::min(1.0, shifted.sup()));
    return 1;
  }
  // Shifted ends are computed as intervals, so that each bound is rounded outward.
  if (u.inf() < 0) {
    const double lo = (Interval(u.inf()) + Interval(1)).inf();
    out[0] = Interval(std::min(lo, 1.0), 1);
    out[1] = Interval(0, std::max(0.0, u.sup()));
  } else {
    const double hi = (Interval(u.sup()) - Interval(1)).sup();
    out[0] = Interval(std::min(1.0, u.inf()), 1);
    out[1] = Interval(0, std::max(0.0, hi));
  }
  return 2;
}

bool IntervalBoundary::finger(const StageFinger& f, double t0, double t1, Finger& out, int* feature) const {
  std::array<Interval, 2> p;
  const int n = parameter_intervals(f, t0, t1, p);
  if (feature) *feature = -1;
  if (n == 1) return enclose(p[0], out, feature);
  Finger second;
  if (!enclose(p[0], out) || !enclose(p[1], second)) return false;
  join_into(out, second);
  return true;
}

bool IntervalBoundary::enclose_parameters(double lo, double hi, Finger& out) const {
  CGAL::Protect_FPU_rounding<true> upward;
  return enclose(Interval(lo, hi), out);
}

namespace {

// A finger that may be at a notch has more contacts than its enclosure holds (docs/model.md §2's
// note on simple polygons): cofactors of one strict sign still prove form closure (the notch's
// state holds each side's wrench, and more wrenches only add to their span), but mixed or zero
// ones prove nothing, so they are forgotten.
void forget_mixed_cofactors(ConditionSet wanted, FilteredSigns& out) {
  bool all_positive = true, all_negative = true;
  for (int k = 0; k < 4; ++k)
    if (wanted.contains(cofactor_condition(k))) {
      all_positive = all_positive && out.sign[k] == Sign::positive;
      all_negative = all_negative && out.sign[k] == Sign::negative;
    }
  if (all_positive || all_negative) return;
  for (int k = 0; k < 4; ++k)
    if (wanted.contains(cofactor_condition(k))) {
      out.value[k] = Interval::largest();
      out.sign[k] = Sign::undecided;
    }
}

// The ten conditions from four fingers' enclosures (docs/model.md §3–§4); upward rounding required.
void conditions(const std::array<IntervalBoundary::Finger, 4>& f, const Interval& radius, ConditionSet wanted,
                FilteredSigns& out) {
  std::array<WrenchT<Interval>, 4> w;
  for (int i = 0; i < 4; ++i) w[i] = make_wrench(f[i].contact.x, f[i].contact.y, f[i].normal.x, f[i].normal.y);
  const CofactorMinors<Interval> minors(w);
  for (int k = 0; k < 4; ++k) {
    out.sign[k] = Sign::undecided;
    if (!wanted.contains(cofactor_condition(k))) continue;
    Interval v = minors.cofactor(k);
    out.value[k] = v;
    out.sign[k] = strict_sign(v);
  }
  if (f[0].at_notch || f[1].at_notch || f[2].at_notch || f[3].at_notch) forget_mixed_cofactors(wanted, out);
  const Interval four_r2 = Interval(4) * radius * radius;
  for (int q = 0; q < 6; ++q) {
    out.sign[4 + q] = Sign::undecided;
    if (!wanted.contains(pair_condition(q))) continue;
    const auto& pr = kFingerPairs[q];
    const Interval dx = f[pr[0]].centre.x - f[pr[1]].centre.x, dy = f[pr[0]].centre.y - f[pr[1]].centre.y;
    out.value[4 + q] = dx * dx + dy * dy - four_r2;
    out.sign[4 + q] = strict_sign(out.value[4 + q]);
  }
}

// The conditions that only standing fingers enter: a cofactor whose three
// fingers all stand, a pair of standing fingers. Their values are the same at every instant of
// the stage, so an instant that reuses the standing fingers' states copies them too.
ConditionSet constant_conditions(const Stage& stage) {
  unsigned moving = 0;  // a bit per moving finger
  for (int i = 0; i < 4; ++i)
    if (stage.fingers[i].moves()) moving |= 1u << i;
  ConditionSet out;
  for (int k = 0; k < 4; ++k)
    if ((moving & ~(1u << k)) == 0) out.insert(cofactor_condition(k));
  for (int q = 0; q < 6; ++q)
    if (!(moving & (1u << kFingerPairs[q][0])) && !(moving & (1u << kFingerPairs[q][1]))) out.insert(pair_condition(q));
  return out;
}

// The conditions in `wanted`, those in `constant` copied from `standing` (its states of the
// standing fingers are the ones in `f`, so the copies equal what computing them would give).
void conditions_reusing(const std::array<IntervalBoundary::Finger, 4>& f, const Interval& radius, ConditionSet wanted,
                        const IntervalBoundary::Instant* standing, ConditionSet constant, FilteredSigns& out) {
  if (!standing) constant = {};
  conditions(f, radius, wanted - constant, out);
  for (int c = 0; c < kConditionCount; ++c)
    if ((wanted & constant).contains(condition_at(c))) {
      out.value[c] = standing->value[c];
      out.sign[c] = strict_sign(out.value[c]);
    }
}

}  // namespace

bool IntervalBoundary::signs(const Stage& stage, double t0, double t1, ConditionSet wanted, FilteredSigns& out,
                             const Instant* standing) const {
  CGAL::Protect_FPU_rounding<true> upward;
  std::array<Finger, 4> f;
  for (int i = 0; i < 4; ++i) {
    if (standing && !stage.fingers[i].moves())
      f[i] = standing->finger[i];
    else if (!finger(stage.fingers[i], t0, t1, f[i]))
      return false;
  }
  conditions_reusing(f, radius_, wanted, standing, constant_conditions(stage), out);
  return true;
}

bool IntervalBoundary::every_side_valid(const Stage& stage, double t0, double t1) const {
  CGAL::Protect_FPU_rounding<true> upward;
  std::array<Sides, 4> sides;
  for (int i = 0; i < 4; ++i) {
    std::array<Interval, 2> p;
    const int n = parameter_intervals(stage.fingers[i], t0, t1, p);
    for (int k = 0; k < n; ++k)
      if (!enclose_sides(p[k], sides[i])) return false;
  }
  std::array<std::size_t, 4> pick{};
  for (;;) {
    FilteredSigns s;
    conditions({sides[0][pick[0]], sides[1][pick[1]], sides[2][pick[2]], sides[3][pick[3]]}, radius_,
               ConditionSet::all(), s);
    const Sign common = s.sign[0];
    if (common != Sign::positive && common != Sign::negative) return false;
    for (int k = 1; k < 4; ++k)
      if (s.sign[k] != common) return false;
    for (int q = 4; q < 10; ++q)
      if (s.sign[q] != Sign::positive) return false;
    int i = 0;
    while (i < 4 && ++pick[i] == sides[i].size()) pick[i++] = 0;
    if (i == 4) return true;
  }
}

bool IntervalBoundary::instant(const Stage& stage, double t_lo, double t_hi, Instant& out,
                               const Instant* standing) const {
  CGAL::Protect_FPU_rounding<true> upward;
  for (int i = 0; i < 4; ++i) {
    if (standing && !stage.fingers[i].moves()) {
      out.finger[i] = standing->finger[i];
      out.feature[i] = standing->feature[i];
    } else if (!finger(stage.fingers[i], t_lo, t_hi, out.finger[i], &out.feature[i])) {
      return false;
    }
  }
  FilteredSigns fs;
  conditions_reusing(out.finger, radius_, ConditionSet::all(), standing, constant_conditions(stage), fs);
  out.value = fs.value;
  return true;
}

bool IntervalBoundary::stage_finger_at(const StageFinger& f, bool at_end, Finger& out, int& feature) const {
  CGAL::Protect_FPU_rounding<true> upward;
  const double t = at_end ? 1.0 : 0.0;
  return finger(f, t, t, out, &feature);
}

void IntervalBoundary::complete(Instant& out) const {
  CGAL::Protect_FPU_rounding<true> upward;
  FilteredSigns fs;
  conditions(out.finger, radius_, ConditionSet::all(), fs);
  out.value = fs.value;
}

bool IntervalBoundary::grasp(const std::array<double, 4>& parameters, Instant& out) const {
  CGAL::Protect_FPU_rounding<true> upward;
  for (int i = 0; i < 4; ++i)
    if (!enclose(widen(parameters[i]), out.finger[i], &out.feature[i])) return false;
  FilteredSigns fs;
  conditions(out.finger, radius_, ConditionSet::all(), fs);
  out.value = fs.value;
  return true;
}

IntervalBoundary::Brackets IntervalBoundary::junction_brackets(const Stage& stage) const {
  return brackets(stage, false);
}

IntervalBoundary::Brackets IntervalBoundary::notch_brackets(const Stage& stage) const {
  if (!has_notches_) return {};
  return brackets(stage, true);
}

IntervalBoundary::Brackets IntervalBoundary::brackets(const Stage& stage, bool notches_only) const {
  CGAL::Protect_FPU_rounding<true> upward;
  // Margin around each crossing's enclosure, so that an instant outside every bracket is
  // located on one feature despite the width of its own enclosure (a few ulps of L).
  constexpr double kMargin = 1e-12;
  Brackets out;
  for (const StageFinger& f : stage.fingers) {
    if (!f.moves()) continue;
    const Interval a = widen(f.start().parameter().value), d = widen(f.delta_value());
    // s(t) = a + tδ ∈ (−1/2, 3/2): the junctions at σ_m + k, k ∈ {−1, 0, 1}, with σ_m = start_m / L.
    // A crossing at t ∈ [0, 1] has σ_m + k between a and a + δ: only the junctions the index
    // names for that range (outward) can have one.
    const Interval travel = join(a, a + d);
    for (int k = -1; k <= 1; ++k) {
      const Interval wanted = travel - Interval(k);
      const auto [first, last] = junctions_.candidates(wanted.inf(), wanted.sup());
      for (std::size_t m = first; m < last; ++m) {
        if (notches_only && !features_[m].notch) continue;
        const Interval t = (sigma_[m] + Interval(k) - a) / d;
        if (t.sup() < 0 || t.inf() > 1) continue;
        out.push_back({std::max(0.0, t.inf() - kMargin), std::min(1.0, t.sup() + kMargin)});
      }
    }
  }
  std::sort(out.begin(), out.end());
  Brackets merged;
  for (const auto& b : out) {
    if (!merged.empty() && b[0] <= merged.back()[1])
      merged.back()[1] = std::max(merged.back()[1], b[1]);
    else
      merged.push_back(b);
  }
  return merged;
}

IntervalBoundary::PieceRule IntervalBoundary::piece_rule(const Stage& stage, const Instant& a, const Instant& b) const {
  int movers = 0, arc_mover = -1;
  for (int i = 0; i < 4; ++i) {
    if (!stage.fingers[i].moves()) continue;
    ++movers;
    // The motion is monotone in arc length: both ends on one (closed) feature keep every
    // instant between them there.
    if (a.feature[i] < 0 || a.feature[i] != b.feature[i]) return PieceRule::none;
    if (!features_[a.feature[i]].segment) arc_mover = i;
  }
  return arc_mover < 0 ? PieceRule::affine : movers == 1 ? PieceRule::sinusoid : PieceRule::derivative;
}

IntervalBoundary::PieceRule IntervalBoundary::piece_signs(const Stage& stage, const Instant& a, const Instant& b,
                                                          double t0, double t1, ConditionSet wanted, FilteredSigns& out,
                                                          double& candidate) const {
  candidate = std::nan("");
  const PieceRule rule = piece_rule(stage, a, b);
  if (rule == PieceRule::none) return rule;
  if (rule == PieceRule::derivative) return derivative_signs(stage, a, b, t0, t1, wanted, out) ? rule : PieceRule::none;
  CGAL::Protect_FPU_rounding<true> upward;
  // Cofactors: affine in t (proofs/affine_cofactors.md) or a sinusoid over less than π of arc
  // angle (proofs/arc_sinusoid.md); in both, equal strict signs at the ends hold throughout.
  for (int k = 0; k < 4; ++k) {
    const Sign sa = strict_sign(a.value[k]);
    out.sign[k] = wanted.contains(cofactor_condition(k)) && sa == strict_sign(b.value[k]) ? sa : Sign::undecided;
  }
  const Interval four_r2 = Interval(4) * radius_ * radius_;
  auto minus = [](const Point& p, const Point& q) { return Point{p.x - q.x, p.y - q.y}; };
  auto dot = [](const Point& p, const Point& q) { return p.x * q.x + p.y * q.y; };
  auto cross = [](const Point& p, const Point& q) { return p.x * q.y - p.y * q.x; };
  for (int q = 0; q < 6; ++q) {
    out.sign[4 + q] = Sign::undecided;
    if (!wanted.contains(pair_condition(q))) continue;
    const int i = kFingerPairs[q][0], j = kFingerPairs[q][1];
    const bool ends_apart = a.value[4 + q].inf() > 0 && b.value[4 + q].inf() > 0;
    if (!ends_apart) continue;
    const bool mi = stage.fingers[i].moves(), mj = stage.fingers[j].moves();
    if (!mi && !mj) {
      out.sign[4 + q] = Sign::positive;  // neither moves: the distance is constant
      continue;
    }
    if (rule == PieceRule::affine) {
      // Δ(t) = c_i − c_j is affine in t; |Δ|² is smallest at an end or at the foot of the
      // perpendicular from the origin to the line of Δ, which bounds it from below.
      const Point da = minus(a.finger[i].centre, a.finger[j].centre);
      const Point db = minus(b.finger[i].centre, b.finger[j].centre);
      const Point d = minus(db, da);
      const Interval along_a = dot(da, d), along_b = dot(db, d), dd = dot(d, d);
      if (along_a.inf() >= 0 || along_b.sup() <= 0) {
        out.sign[4 + q] = Sign::positive;
        continue;
      }
      if (!(dd.inf() > 0)) continue;
      const Interval c = cross(da, d);
      const Interval perpendicular = c * c / dd - four_r2;
      if (perpendicular.inf() > 0) {
        out.sign[4 + q] = Sign::positive;
      } else if (perpendicular.sup() < 0) {
        const double s = std::clamp(CGAL::to_double(-along_a / dd), 0.0, 1.0);
        candidate = t0 + s * (t1 - t0);
      }
    } else {
      // One finger m moves on the arc around v; the other stands with centre p. The centre
      // v + r u is nearest p where u points along −w, w = v − p: |w + r u| > 2r there iff
      // |w| > 3r. If −w is outside the cone the arc sweeps, the nearest point is an end.
      const int m = mi ? i : j, other = mi ? j : i;
      const Point& v = features_[a.feature[m]].vertex;
      const Point w = minus(v, a.finger[other].centre);
      const Point x{-w.x, -w.y};
      const Point ua{-a.finger[m].normal.x, -a.finger[m].normal.y};
      const Point ub{-b.finger[m].normal.x, -b.finger[m].normal.y};
      const bool ccw = stage.fingers[m].delta_value() > 0;
      const Point& from = ccw ? ua : ub;
      const Point& to = ccw ? ub : ua;
      const bool outside = cross(from, x).sup() < 0 || cross(x, to).sup() < 0;
      if (outside || (CGAL::sqrt(dot(w, w)) - Interval(3) * radius_).inf() > 0) out.sign[4 + q] = Sign::positive;
    }
  }
  return rule;
}

}  // namespace regrasp::exact

namespace regrasp::exact {

bool IntervalBoundary::derivative_signs(const Stage& stage, const Instant& a, const Instant& b, double t0, double t1,
                                        ConditionSet wanted, FilteredSigns& out) const {
  CGAL::Protect_FPU_rounding<true> upward;
  // The states over the whole piece, and their derivatives in t. A finger moves at arc-length
  // speed δL; its centre along the tangent (n_y, −n_x); on a segment its contact with it (so
  // the torque c × n grows at exactly δL, n being a unit vector); on an arc its contact stays
  // at the vertex while n turns at δL / r.
  struct Motion {
    Interval fx, fy, torque;  // the wrench's derivative
    Point centre;             // the centre's derivative
  };
  std::array<Finger, 4> f;
  std::array<Motion, 4> d;
  for (int i = 0; i < 4; ++i) {
    if (!finger(stage.fingers[i], t0, t1, f[i])) return false;
    d[i] = {Interval(0), Interval(0), Interval(0), {Interval(0), Interval(0)}};
    if (!stage.fingers[i].moves()) continue;
    const Interval speed = widen(stage.fingers[i].delta_value()) * length_;
    const Point& n = f[i].normal;
    d[i].centre = {speed * n.y, -(speed * n.x)};
    if (features_[a.feature[i]].segment) {
      d[i].torque = speed;
    } else {
      const Interval turn = speed / radius_;
      const Point& c = f[i].contact;
      d[i].fx = -(turn * n.y);
      d[i].fy = turn * n.x;
      d[i].torque = turn * (c.x * n.x + c.y * n.y);
    }
  }
  struct W {
    Interval fx, fy, torque;
  };
  std::array<W, 4> w;
  for (int i = 0; i < 4; ++i)
    w[i] = {f[i].normal.x, f[i].normal.y, f[i].contact.x * f[i].normal.y - f[i].contact.y * f[i].normal.x};
  auto det3 = [](const W& p, const W& q, const W& r) {
    return p.fx * (q.fy * r.torque - q.torque * r.fy) - q.fx * (p.fy * r.torque - p.torque * r.fy) +
           r.fx * (p.fy * q.torque - p.torque * q.fy);
  };
  const Interval width = Interval(t1) - Interval(t0);
  const Interval step(0, width.sup());
  // A condition with value v_a at t0, v_b at t1 and derivative in `slope` over the piece.
  auto bound = [&](const Interval& va, const Interval& vb, const Interval& slope) {
    if (slope.inf() >= 0 || slope.sup() <= 0) return join(va, vb);  // monotone: the ends bound it
    const Interval from_a = va + slope * step, from_b = vb - slope * step;
    return Interval(std::max(from_a.inf(), from_b.inf()), std::min(from_a.sup(), from_b.sup()));
  };
  for (int k = 0; k < 4; ++k) {
    out.sign[k] = Sign::undecided;
    if (!wanted.contains(cofactor_condition(k))) continue;
    std::array<int, 3> o{};
    for (int i = 0, m = 0; i < 4; ++i)
      if (i != k) o[m++] = i;
    // The derivative of det(w_p, w_q, w_r): one wrench differentiated at a time.
    Interval slope(0);
    for (int m = 0; m < 3; ++m) {
      if (!stage.fingers[o[m]].moves()) continue;
      std::array<W, 3> x{w[o[0]], w[o[1]], w[o[2]]};
      x[m] = {d[o[m]].fx, d[o[m]].fy, d[o[m]].torque};
      slope += det3(x[0], x[1], x[2]);
    }
    if (k == 1 || k == 3) slope = -slope;
    const Interval v = bound(a.value[k], b.value[k], slope);
    out.sign[k] = strict_sign(v);
  }
  for (int q = 0; q < 6; ++q) {
    out.sign[4 + q] = Sign::undecided;
    if (!wanted.contains(pair_condition(q))) continue;
    const int i = kFingerPairs[q][0], j = kFingerPairs[q][1];
    const Interval dx = f[i].centre.x - f[j].centre.x, dy = f[i].centre.y - f[j].centre.y;
    const Interval ddx = d[i].centre.x - d[j].centre.x, ddy = d[i].centre.y - d[j].centre.y;
    const Interval v = bound(a.value[4 + q], b.value[4 + q], Interval(2) * (dx * ddx + dy * ddy));
    out.sign[4 + q] = v.inf() > 0 ? Sign::positive : Sign::undecided;
  }
  return true;
}

}  // namespace regrasp::exact
