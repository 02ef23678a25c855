// The certified grasp quality (docs/model.md §15, proofs/epsilon_bounds.md): ε of one grasp from
// the enclosures of its contacts, and the least ε over a regrasp's motion by branch and bound over
// each stage's t — a t-range's enclosures bound ε from below on all of it, an instant's from above.
#include <cmath>
#include <limits>
#include <queue>
#include <vector>

#include <CGAL/mpq_class.h>

#include "epsilon_bounds.hpp"
#include "stage_conditions.hpp"
#include "state_contacts.hpp"
#include "regrasp/exact/exact_checker.hpp"

namespace regrasp::exact {
namespace {

// ε ≤ √2: a unit-force wrench has |n| = 1 and a scaled torque within [−1, 1].
const double kReach = std::sqrt(2.0) * (1 + 1e-15);
// The search ends when upper − lower ≤ kTolerance · upper, or after kMaxEnclosures enclosures.
constexpr double kTolerance = 1e-9;
constexpr std::int64_t kMaxEnclosures = 20000;
// t-ranges are not halved below 2^-kMaxDepth.
constexpr int kMaxDepth = 60;

// Contacts with the edge each is certainly on (−1 for none).
struct Contacts {
  std::vector<FingerEnclosure> state;
  std::vector<int> segment;
};

// The scaled wrenches of the contacts and their classes of equal force (epsilon_bounds).
struct Wrenches {
  std::vector<WrenchT<Ball>> w;
  std::vector<int> force;
};

Wrenches wrenches_of(const ProblemGeometry& geometry, const Contacts& c, const QualityFrame& frame, slong prec) {
  Wrenches out;
  out.w.reserve(c.state.size());
  for (std::size_t k = 0; k < c.state.size(); ++k) {
    out.w.push_back(scaled_wrench(c.state[k], frame, prec));
    out.force.push_back(c.segment[k] >= 0 ? geometry.normal_class(c.segment[k]) : -1);
  }
  return out;
}

EpsilonBounds bounds_of(const Wrenches& w, slong prec) { return epsilon_bounds(w.w, prec, &w.force); }

// The hull of a finger's enclosures at the two ends of a t-range within one leg of its route: on
// an edge its contact moves along a segment with one normal, at a vertex its normal turns by less
// than π, so the box of the ends' contacts holds every contact between, and the box of the ends'
// unit normals holds a positive multiple of every normal between (the chord), which the division
// by its length encloses (docs/model.md §6's routes).
FingerEnclosure leg_hull(const std::vector<FingerEnclosure>& ends, slong prec) {
  FingerEnclosure out = ends.front();
  for (std::size_t k = 1; k < ends.size(); ++k) {
    out.contact = {hull(out.contact.x, ends[k].contact.x, prec), hull(out.contact.y, ends[k].contact.y, prec)};
    out.normal = {hull(out.normal.x, ends[k].normal.x, prec), hull(out.normal.y, ends[k].normal.y, prec)};
  }
  const Ball length =
      sqrt(add(mul(out.normal.x, out.normal.x, prec), mul(out.normal.y, out.normal.y, prec), prec), prec);
  out.normal = {div(out.normal.x, length, prec), div(out.normal.y, length, prec)};
  return out;
}

// The largest distance from a point's wrenches to the boxes of a range's, paired in order: every
// state of the range has each wrench within it of the point's (rounded up).
double spread(const std::vector<WrenchT<Ball>>& range, const std::vector<WrenchT<Ball>>& point, slong prec) {
  double largest = 0;
  const auto far = [&](const Ball& box, const Ball& at) {
    const Ball d = sub(box, at, prec);
    const Ball a = Ball::of_double(std::max(-d.lower(), d.upper()));
    return mul(a, a, prec);
  };
  for (std::size_t k = 0; k < range.size(); ++k) {
    const Ball squared = add(add(far(range[k].fx, point[k].fx), far(range[k].fy, point[k].fy), prec),
                             far(range[k].torque, point[k].torque), prec);
    largest = std::max(largest, sqrt(squared, prec).upper());
  }
  return largest;
}

// One t-range of one stage, with the lower bound of ε over it.
struct Span {
  std::size_t stage;
  Rational t0, t1;
  double lower;
  int depth;
};
struct HigherLower {
  bool operator()(const Span& a, const Span& b) const { return a.lower > b.lower; }
};

// The branch and bound over a regrasp's stages: the span of least lower bound is halved, each
// half bounded from below and its middle instant from above, until the bounds meet the tolerance.
class LeastQuality {
 public:
  LeastQuality(const ProblemGeometry& geometry, const ExactOptions& options, const std::vector<Stage>& stages)
      : geometry_(geometry),
        options_(options),
        stages_(stages),
        prec_(options.start_precision),
        b_(geometry.boundary(prec_)),
        frame_(quality_frame(geometry.problem(), b_)),
        standing_(stages.size()) {}

  MotionQuality run();

 private:
  // One instant's wrenches, finger by finger; none when some finger may be at a notch it does not
  // name. Its upper bound is kept when it is the least so far.
  std::optional<Wrenches> probe(std::size_t stage, const Rational& t);
  // A finger's contacts over [t0, t1] of its stage: one set, or where it may pass a notch of Γ one
  // per side (each side's hull holds the single contacts there, the notch point included).
  std::vector<Contacts> range_contacts(std::size_t stage, int finger, const Rational& t0, const Rational& t1);
  // The least lower bound over every choice of side for every finger; `single` is set when each
  // finger has one (no notch within the range).
  double sides_lower(const std::array<std::vector<Contacts>, 4>& sides, Wrenches& single) const;
  // A position's contacts (two at a notch), placed on Γ where the polygon is not convex.
  void position_contacts(const FingerPosition& p, Contacts& out) const;
  // The span [t0, t1], bounded (at least `floor`, its parent's bound), queued.
  void push(std::size_t stage, const Rational& t0, const Rational& t1, double floor, int depth);

  const ProblemGeometry& geometry_;
  const ExactOptions& options_;
  const std::vector<Stage>& stages_;
  const slong prec_;
  const CertifiedBoundary& b_;
  const QualityFrame frame_;
  // A standing finger's contacts, the same at every t of its stage: enclosed once.
  std::vector<std::array<Contacts, 4>> standing_;
  std::priority_queue<Span, std::vector<Span>, HigherLower> open_;
  MotionQuality out_;
  double upper_ = kReach;
};

void LeastQuality::position_contacts(const FingerPosition& p, Contacts& out) const {
  std::optional<ContactPlace> place;
  if (p.is_contact() && !geometry_.source().convex()) place = place_contact(geometry_, p, "stage", options_);
  bool known = true;
  finger_contacts(geometry_, p, place, b_, out.state, known, &out.segment);
}

std::vector<Contacts> LeastQuality::range_contacts(std::size_t stage, int finger, const Rational& t0,
                                                   const Rational& t1) {
  const StageFinger& f = stages_[stage].fingers[finger];
  if (!f.moves()) {
    Contacts& kept = standing_[stage][finger];
    if (kept.state.empty()) position_contacts(f.start(), kept);
    return {kept};
  }
  if (f.travel->between_contacts()) {
    Contacts ends;
    position_contacts(f.at(t0), ends);
    position_contacts(f.at(t1), ends);
    // Within one leg: on one edge if both ends are.
    const bool one_edge = ends.segment.size() == 2 && ends.segment[0] >= 0 && ends.segment[0] == ends.segment[1];
    return {Contacts{{leg_hull(ends.state, prec_)}, {one_edge ? ends.segment[0] : -1}}};
  }
  std::vector<Contacts> sides;
  for (const auto& range : parameter_ranges(f, t0, t1))
    for (FingerEnclosure& side : b_.enclose_sides(range[0], range[1]))
      sides.push_back(Contacts{{std::move(side)}, {-1}});
  if (sides.size() > 1) return sides;
  int segment = -1;
  FingerEnclosure one = enclose_travel(b_, f, t0, t1, &segment);
  return {Contacts{{std::move(one)}, {segment}}};
}

double LeastQuality::sides_lower(const std::array<std::vector<Contacts>, 4>& sides, Wrenches& single) const {
  double lower = kReach;
  std::array<std::size_t, 4> pick{};
  while (true) {
    Contacts c;
    for (int i = 0; i < 4; ++i) {
      const Contacts& side = sides[i][pick[i]];
      c.state.insert(c.state.end(), side.state.begin(), side.state.end());
      c.segment.insert(c.segment.end(), side.segment.begin(), side.segment.end());
    }
    Wrenches w = wrenches_of(geometry_, c, frame_, prec_);
    lower = std::min(lower, bounds_of(w, prec_).lower);
    int i = 0;
    while (i < 4 && ++pick[i] == sides[i].size()) pick[i++] = 0;
    if (i == 4) {
      if (sides[0].size() * sides[1].size() * sides[2].size() * sides[3].size() == 1) single = std::move(w);
      return lower;
    }
  }
}

std::optional<Wrenches> LeastQuality::probe(std::size_t stage, const Rational& t) {
  ++out_.enclosures;
  const Grasp grasp = stages_[stage].at(t);
  const StateContacts s = state_contacts(geometry_, grasp, place_contacts(geometry_, grasp, "stage", options_), b_);
  if (!s.known) return std::nullopt;
  Wrenches w = wrenches_of(geometry_, Contacts{s.contacts, s.segment}, frame_, prec_);
  const double upper = bounds_of(w, prec_).upper;
  if (upper < upper_ || out_.enclosures == 1) {
    upper_ = upper;
    out_.stage = static_cast<int>(stage);
    out_.t_exact = t;
    out_.t = to_double(t);
  }
  return w;
}

void LeastQuality::push(std::size_t stage, const Rational& t0, const Rational& t1, double floor, int depth) {
  ++out_.enclosures;
  std::array<std::vector<Contacts>, 4> sides;
  for (int i = 0; i < 4; ++i) sides[i] = range_contacts(stage, i, t0, t1);
  Wrenches range;
  double lower = std::max(floor, sides_lower(sides, range));
  // ε is 1-Lipschitz in the wrenches (proofs/epsilon_bounds.md): every state of the range is within
  // the spread of the middle one's, which bounds ε there from below as well — and far more tightly
  // than the boxes alone, whose bound loses to their dependence.
  const auto middle = probe(stage, (t0 + t1) / 2);
  if (middle && !range.w.empty() && middle->w.size() == range.w.size())
    lower = std::max(lower, bounds_of(*middle, prec_).lower - spread(range.w, middle->w, prec_));
  open_.push(Span{stage, t0, t1, lower, depth});
}

MotionQuality LeastQuality::run() {
  for (std::size_t k = 0; k < stages_.size(); ++k) {
    probe(k, Rational(0));
    probe(k, Rational(1));
    // Between exact contacts each leg of a route is one feature: its ranges stay within one.
    const std::vector<Rational> cuts =
        stages_[k].between_contacts() ? stages_[k].leg_cuts() : std::vector<Rational>{Rational(0), Rational(1)};
    for (std::size_t c = 0; c + 1 < cuts.size(); ++c) push(k, cuts[c], cuts[c + 1], 0, 0);
  }
  while (true) {
    const Span& least = open_.top();
    if (upper_ - least.lower <= kTolerance * upper_) break;
    if (out_.enclosures >= kMaxEnclosures || least.depth >= kMaxDepth) {
      out_.converged = false;
      break;
    }
    const Span s = least;
    open_.pop();
    const Rational middle = (s.t0 + s.t1) / 2;
    push(s.stage, s.t0, middle, s.lower, s.depth + 1);
    push(s.stage, middle, s.t1, s.lower, s.depth + 1);
  }
  out_.least = {std::max(0.0, std::min(open_.top().lower, upper_)), upper_};
  return out_;
}

}  // namespace

std::optional<GraspQuality> ExactChecker::grasp_quality(const Grasp& grasp) const {
  // Without form closure ε is 0 exactly, which balls cannot show where the wrenches are exactly
  // dependent (fingers on one edge): the exact decision does.
  if (const GraspAnswer a = check_grasp(grasp); a.form_closure_decided && !a.form_closure) return GraspQuality{};
  const ProblemGeometry& g = geometry();
  const ContactPlaces places = place_contacts(g, grasp, "grasp", options_);
  GraspQuality q;
  options_.escalate([&](slong prec) {
    const CertifiedBoundary& b = g.boundary(prec);
    const StateContacts s = state_contacts(g, grasp, places, b);
    q.precision = prec;
    q.epsilon = bounds_of(wrenches_of(g, Contacts{s.contacts, s.segment}, quality_frame(g.problem(), b), prec), prec);
    // A finger that may be at a notch it does not name may have two contacts, not one: its one
    // enclosure's bound from below still holds (the notch's state has an ε at least either
    // side's), from above only the reach does.
    if (!s.known) q.epsilon.upper = kReach;
    return s.known;
  });
  return q;
}

std::optional<MotionQuality> ExactChecker::motion_quality(const std::vector<Stage>& stages, const Witness* lost) const {
  if (lost && lost->reason == FailureReason::form_closure) {
    MotionQuality q;
    q.least = {0, 0};
    q.stage = lost->stage;
    q.t_exact = lost->t_exact;
    q.t = lost->t;
    q.form_closure_lost = true;
    return q;
  }
  return LeastQuality(geometry(), options_, stages).run();
}

}  // namespace regrasp::exact
