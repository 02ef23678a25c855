#include "stage_conditions.hpp"

#include <cmath>
#include <utility>

#include <CGAL/mpq_class.h>

namespace regrasp::exact {
namespace {

// How far the proximity proof moves one finger: the same 2^-40 as the narrowest t-range.
constexpr int kNearbyBits = 40;

// The certified sign of one condition at a static configuration of exact parameters, at rising
// precision (`undecided` when not settled at the highest).
Sign certified_sign(const ProblemGeometry& geometry, const std::array<Rational, 4>& s, Condition condition,
                    const ExactOptions& options) {
  std::array<FingerTravel, 4> standing;
  Stage still;
  for (int i = 0; i < 4; ++i) {
    standing[i] = FingerTravel::standing(FingerParameter::make(s[i], "s"));
    still.fingers[i] = {&standing[i], StageFinger::Role::at_start};
  }
  StageEvaluator eval(geometry, still);
  const Rational zero(0);
  Sign sign = Sign::undecided;
  options.escalate([&](slong prec) {
    sign = eval.evaluate(zero, zero, prec, condition).of(condition).sign();
    return sign != Sign::undecided;
  });
  return sign;
}

// Whether a finger moving from parameter a up to b (across the origin when b < a) may pass a
// notch of Γ or stand at one.
bool may_pass_a_notch(const ProblemGeometry& geometry, const Rational& a, const Rational& b) {
  const CertifiedBoundary& boundary = geometry.source();
  if (boundary.notches().empty()) return false;
  if (a <= b) return boundary.enclose(a, b).at_notch;
  return boundary.enclose(a, Rational(1)).at_notch || boundary.enclose(Rational(0), b).at_notch;
}

}  // namespace

WrenchT<Ball> wrench_of(const FingerEnclosure& f, slong p) {
  std::array<Ball, 4> v{f.contact.x, f.contact.y, f.normal.x, f.normal.y};
  for (Ball& b : v) b.at_precision(p);
  return make_wrench(v[0], v[1], v[2], v[3]);
}

std::vector<std::array<Rational, 2>> parameter_ranges(const StageFinger& f, const Rational& t0, const Rational& t1) {
  if (!f.moves()) return {{f.start().parameter().exact, f.start().parameter().exact}};
  const Rational& a = f.travel->start.parameter().exact;
  const Rational& d = f.travel->delta;
  Rational u0 = a + t0 * d, u1 = a + t1 * d;
  if (u0 > u1) std::swap(u0, u1);
  std::vector<std::array<Rational, 2>> out;
  const Rational zero(0), one(1);
  if (u0 < zero) {
    out.push_back({u0 + 1, (u1 < zero ? u1 : zero) + 1});
    if (u1 >= zero) out.push_back({zero, u1});
  } else if (u1 > one) {
    if (u0 <= one) out.push_back({u0, one});
    out.push_back({(u0 > one ? u0 : one) - 1, u1 - 1});
  } else {
    out.push_back({u0, u1});
  }
  return out;
}

Enclosures conditions_of(const std::array<const Finger*, 4>& f, const ProblemGeometry& geometry, const Ball& radius,
                         slong prec, ConditionSet wanted) {
  Enclosures out;
  Ball unknown;
  arb_indeterminate(unknown.get());
  for (int k = 0; k < 4; ++k) {
    if (!wanted.contains(cofactor_condition(k))) {
      out.cofactor[k] = unknown;
      continue;
    }
    std::array<int, 3> others{};
    for (int i = 0, m = 0; i < 4; ++i)
      if (i != k) others[m++] = f[i]->segment;
    const bool on_segments = others[0] >= 0 && others[1] >= 0 && others[2] >= 0;
    if (on_segments && geometry.parallel(others[0], others[1]) && geometry.parallel(others[0], others[2]))
      out.cofactor[k] = Ball(0);
    else
      out.cofactor[k] = cofactor(std::array{f[0]->wrench, f[1]->wrench, f[2]->wrench, f[3]->wrench}, k);
  }
  // A finger that may be at a notch: mixed or zero cofactors prove nothing there (as
  // IntervalBoundary's forget_mixed_cofactors says why); one strict sign still proves closure.
  if (f[0]->state.at_notch || f[1]->state.at_notch || f[2]->state.at_notch || f[3]->state.at_notch) {
    bool all_positive = true, all_negative = true;
    for (int k = 0; k < 4; ++k)
      if (wanted.contains(cofactor_condition(k))) {
        all_positive = all_positive && out.cofactor[k].sign() == Sign::positive;
        all_negative = all_negative && out.cofactor[k].sign() == Sign::negative;
      }
    if (!all_positive && !all_negative)
      for (int k = 0; k < 4; ++k)
        if (wanted.contains(cofactor_condition(k))) out.cofactor[k] = unknown;
  }
  const Ball four_r2 = mul(Ball(4), mul(radius, radius, prec), prec);
  for (int q = 0; q < 6; ++q) {
    if (!wanted.contains(pair_condition(q))) {
      out.distance[q] = unknown;
      continue;
    }
    const auto& pr = kFingerPairs[q];
    const Ball dx = sub(f[pr[0]]->state.centre.x, f[pr[1]]->state.centre.x, prec);
    const Ball dy = sub(f[pr[0]]->state.centre.y, f[pr[1]]->state.centre.y, prec);
    out.distance[q] = sub(add(mul(dx, dx, prec), mul(dy, dy, prec), prec), four_r2, prec);
  }
  return out;
}

Degeneracy degeneracy_of(const Enclosures& e, Condition open, const Rational& t0, const Rational& t1, slong prec) {
  return Degeneracy{0, t0, t1, open, static_cast<long>(prec), e.of(open).text(), std::nullopt};
}

std::string interval_text(double lo, double hi) {
  Ball b;
  if (std::isfinite(lo) && std::isfinite(hi) && lo <= hi)
    b = Ball::between(lo, hi);
  else
    arb_indeterminate(b.get());
  return b.text();
}

Signs signs_of(const Enclosures& e) {
  Signs s;
  for (int k = 0; k < 4; ++k) s[k] = e.cofactor[k].sign();
  for (int q = 0; q < 6; ++q) s[4 + q] = e.distance[q].sign();
  return s;
}
Signs signs_of(const std::array<Interval, 10>& v) {
  Signs s;
  for (int c = 0; c < 10; ++c) s[c] = sign_of(v[c]);
  return s;
}

PointJudgement judge(const Signs& s) {
  PointJudgement j;
  int pos = -1, negc = -1;
  bool open = false;
  for (int k = 0; k < 4; ++k) {
    if (s[k] == Sign::zero) {
      // A certified zero cofactor: not form closure (docs/model.md §3).
      j.failed = true;
      j.failing = cofactor_condition(k);
      return j;
    }
    if (s[k] == Sign::positive && pos < 0) pos = k;
    if (s[k] == Sign::negative && negc < 0) negc = k;
    open |= s[k] == Sign::undecided;
  }
  for (int q = 4; q < 10; ++q) {
    if (s[q] == Sign::negative || s[q] == Sign::zero) {
      j.failed = true;
      j.failing = condition_at(q);
      return j;
    }
    open |= s[q] == Sign::undecided;
  }
  if (pos >= 0 && negc >= 0) {
    // Two certified opposite signs: not form closure; the cofactor named by the one rule.
    j.failed = true;
    j.failing = cofactor_condition(form_closure_failure(cofactor_signs(s)));
    return j;
  }
  j.settled = !open;
  j.sign = pos >= 0 ? 1 : -1;
  return j;
}

Enclosures StageEvaluator::evaluate(const Rational& t0, const Rational& t1, slong prec, ConditionSet wanted) {
  const CertifiedBoundary& b = geometry_.boundary(prec);
  std::array<const Finger*, 4> f{};
  std::array<Finger, 4> moving;
  for (int i = 0; i < 4; ++i) {
    if (stage_.fingers[i].moves()) {
      moving[i] = enclose(b, i, t0, t1, prec);
      f[i] = &moving[i];
    } else {
      // A standing finger's state is the same over the whole stage: enclosed once per precision.
      auto& slot = standing_[i][prec];
      if (!slot) slot = enclose(b, i, t0, t1, prec);
      f[i] = &*slot;
    }
  }
  return conditions_of(f, geometry_, b.radius(), prec, wanted);
}

FingerEnclosure enclose_travel(const CertifiedBoundary& b, const StageFinger& f, const Rational& t0, const Rational& t1,
                               int* segment) {
  const slong prec = b.precision();
  const auto ranges = parameter_ranges(f, t0, t1);
  FingerEnclosure out = b.enclose(ranges[0][0], ranges[0][1], segment);
  for (std::size_t k = 1; k < ranges.size(); ++k) {
    const FingerEnclosure e = b.enclose(ranges[k][0], ranges[k][1]);
    out.contact = {hull(out.contact.x, e.contact.x, prec), hull(out.contact.y, e.contact.y, prec)};
    out.normal = {hull(out.normal.x, e.normal.x, prec), hull(out.normal.y, e.normal.y, prec)};
    out.centre = {hull(out.centre.x, e.centre.x, prec), hull(out.centre.y, e.centre.y, prec)};
    out.at_notch = out.at_notch || e.at_notch;
  }
  if (ranges.size() > 1 && segment) *segment = -1;
  return out;
}

Finger StageEvaluator::enclose(const CertifiedBoundary& b, int i, const Rational& t0, const Rational& t1,
                               slong prec) const {
  Finger out;
  out.state = enclose_travel(b, stage_.fingers[i], t0, t1, &out.segment);
  out.wrench = wrench_of(out.state, prec);
  return out;
}

RegraspAnswer invalid_verdict() {
  RegraspAnswer a;
  a.verdict = Verdict::invalid;
  return a;
}

Witness make_witness(const Rational& t, const SettledPoint& p) {
  const PointJudgement& j = p.judgement;
  Witness w;
  w.t = to_double(t);
  w.t_exact = t;
  w.precision = p.precision;
  if (is_cofactor(j.failing)) {
    w.reason = FailureReason::form_closure;
    w.cofactor = cofactor_of(j.failing);
  } else {
    w.reason = FailureReason::finger_overlap;
    w.fingers = fingers_of(j.failing);
  }
  const auto k = static_cast<std::size_t>(index_of(j.failing));
  if (p.by_filter)
    w.enclosure = EnclosureText(p.filtered[k].inf(), p.filtered[k].sup(), interval_text);
  else
    w.enclosure = p.balls->of(j.failing).text();
  return w;
}

void prove_nearby_zero(const ProblemGeometry& geometry, const std::array<Rational, 4>& s, const ExactOptions& options,
                       Degeneracy& d) {
  if (!d.condition) return;
  const Condition condition = *d.condition;
  const Rational step(mpq_class(1, mpz_class(1) << kNearbyBits));
  auto wrap = [](Rational q) {
    if (q < 0) q += 1;
    if (q >= 1) q -= 1;
    return q;
  };
  for (int i = 0; i < 4; ++i) {
    std::array<Rational, 4> below = s, above = s;
    below[i] = wrap(s[i] - step);
    above[i] = wrap(s[i] + step);
    // Across a notch of Γ a sign change shows no zero (the normal jumps there).
    if (may_pass_a_notch(geometry, below[i], above[i])) continue;
    const Sign lo = certified_sign(geometry, below, condition, options);
    const Sign hi = certified_sign(geometry, above, condition, options);
    if ((lo == Sign::positive && hi == Sign::negative) || (lo == Sign::negative && hi == Sign::positive) ||
        lo == Sign::zero || hi == Sign::zero) {
      d.nearby_finger = i;
      d.nearby_bits = kNearbyBits;
      return;
    }
  }
}

std::array<Rational, 4> parameters_at(const Stage& stage, const Rational& t) {
  std::array<Rational, 4> s;
  for (int i = 0; i < 4; ++i) {
    const StageFinger& f = stage.fingers[i];
    s[i] = f.moves() ? Rational(f.travel->start.parameter().exact + t * f.travel->delta) : f.start().parameter().exact;
    if (s[i] < 0) s[i] += 1;
    if (s[i] >= 1) s[i] -= 1;
  }
  return s;
}

}  // namespace regrasp::exact
