// The advancement of a motion's (part, target) pairs (proofs/conservative_advancement.md): the
// pairs to advance and the targets out of reach, each evaluation's horizon, the swept stretches a
// slow pair falls back on, and the run over the pairs due next until the motion is decided.
#include <algorithm>
#include <cmath>
#include <queue>

#include "continuous_motion.hpp"
#include "regrasp/model/input_error.hpp"
#include "regrasp/model/interruption.hpp"

namespace regrasp::exact {

bool ContinuousMotion::bounds_out_of_reach(const std::array<double, 4>& capsule) const {
  return capsule[0] > bounds_[0].sup() && capsule[1] > bounds_[1].sup() && capsule[2] < bounds_[2].inf() &&
         capsule[3] < bounds_[3].inf();
}

std::vector<Pair> ContinuousMotion::make_pairs(const ExactMotionValidator& checker, MotionCertificate* certificate,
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

bool ContinuousMotion::slow(const ExactMotionValidator& checker, std::vector<Pair>& pairs, Pair& q, double t,
                            Fallback& fallback, MotionCertificate* certificate) const {
  const bool stages_without_turn = !turns_ && motion_.kind != BodyMotion::Kind::move;
  if (stages_without_turn && q.part >= 0 && !fallback.slid[static_cast<std::size_t>(q.part)]) {
    fallback.slid[static_cast<std::size_t>(q.part)] = true;
    for (const ExactMotionValidator::Slide& slide : checker.sliding_stretches(env_, motion_, q.part))
      for (Pair& p : pairs)
        if (p.part == q.part && slide.apart[static_cast<std::size_t>(p.target + 1)] == Truth::yes)
          p.free.push_back({slide.t0, slide.t1, slide.arc ? 1.0 : 0.0});
    if (jump(q, t, certificate)) return true;
  }
  const bool in_place = motion_.kind == BodyMotion::Kind::move && turns_ && motion_.from.x == motion_.to.x &&
                        motion_.from.y == motion_.to.y;
  if (!in_place) return false;
  if (!fallback.turned)
    fallback.turned = checker.swept_rotation(env_, motion_.from, {dtheta_.inf(), dtheta_.sup()}, motion_.fingers);
  if ((*fallback.turned)[static_cast<std::size_t>(q.target + 1)][static_cast<std::size_t>(q.part + 1)] != Truth::no)
    return false;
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
  Run(const ContinuousMotion& motion, const ExactMotionValidator& checker, double sd, MotionCertificate* certificate);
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
  MotionClearance open_from(double t, Unsettled why, std::int64_t limit = 0);
  // The pair `index`, due at t (the body placed there, in `piece`), advanced: its answer when
  // the motion is decided by it.
  std::optional<MotionClearance> step(std::size_t index, double t, Placed& placed, const MotionPiece& piece);
  // Closing in: a probe past the contact that the secant of the pair's last two clearances
  // predicts, and, once a hit is known, at the last grid point before it.
  void probe_closing_in(Pair& q, double t, double c, double previous_t, double previous_c, double next);
  void probe(Pair& q, double tp);

  const ContinuousMotion& m_;
  const ExactMotionValidator& checker_;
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

ContinuousMotion::Run::Run(const ContinuousMotion& motion, const ExactMotionValidator& checker, double sd,
                           MotionCertificate* certificate)
    : m_(motion), checker_(checker), certificate_(certificate) {
  out_.continuous.emplace();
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
    if (m_.motion_.kind == BodyMotion::Kind::move)
      out_.blocked = grid_ > 0 ? first_grid_point_from(out_.continuous->free_until) : 0;
    if (!m_.motion_.stages.empty()) std::tie(out_.stage, out_.stage_t) = m_.motion_.stage_at(out_.t);
  }
  return out_;
}

double ContinuousMotion::Run::next_due() {
  while (!due_.empty() && due_.top().first != pairs_[due_.top().second].next) due_.pop();
  return due_.empty() ? 2.0 : due_.top().first;
}

MotionClearance ContinuousMotion::Run::collided() {
  out_.clearance = Clearance::collides, out_.t = hit_.t;
  out_.continuous->free_until = std::min(least_horizon(), hit_.t);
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

MotionClearance ContinuousMotion::Run::open_from(double t, Unsettled why, std::int64_t limit) {
  out_.clearance = Clearance::undecided, out_.t = t;
  *out_.continuous = ContinuousExtent{least_horizon(), t, 1, why, limit};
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
    return evaluations_ > max_evaluations_ ? open_from(t, Unsettled::evaluations, max_evaluations_)
                                           : open_from(t, Unsettled::pair_evaluations, kPairEvaluations);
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
    return open_from(t, Unsettled::tangency);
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
    out_.clearance = start.clearance, out_.answer = start, out_.t = 0, out_.continuous->free_until = 0;
    if (start.clearance == Clearance::undecided) out_.continuous->why = Unsettled::touch_at_start;
    return finish();
  }
  pairs_ = m_.make_pairs(checker_, certificate_, parts, hit_);
  max_evaluations_ = 200000 + 100 * static_cast<std::int64_t>(pairs_.size());
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    if (pairs_[k].settled)
      settled_least_ = std::min(settled_least_, pairs_[k].next);
    else if (pairs_[k].next <= 1)
      due_.push({pairs_[k].next, k});
  }
  Placed placed;
  std::vector<std::size_t> now;
  long polled = 0;
  for (;;) {
    poll_interrupt_every(polled);
    during_ = 2;
    const double t = next_due();
    if (t > 1 || t >= hit_.t) {
      if (hit_.t <= 1) return collided();
      out_.continuous->free_until = 1;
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

MotionClearance ContinuousMotion::run(const ExactMotionValidator& checker, double sd, MotionCertificate* certificate,
                                      const MotionParts& parts, bool start_free) {
  return Run(*this, checker, sd, certificate).decide(parts, start_free);
}

}  // namespace regrasp::exact
