// A sequential regrasp at one placement among obstacles, in many orders at once (docs/model.md
// §10), with each part's sweep decided once. The body stands, so the polygon is where it is
// throughout; finger f, moving in stage j (t ∈ [j/4, (j+1)/4]), stands at its start before and
// at its end after, and sweeps the same discs at the same instants in every order that moves
// it j-th. The body meets a target exactly when one of its parts does, so an order's answer is
// its parts' answers combined: the polygon's and its four (finger, stage) answers, each a
// certified decision of its own pairs (proofs/conservative_advancement.md), whose certificates
// together cover every pair of the order's motion.
#include <algorithm>
#include <optional>

#include "regrasp/exact/exact_motion_validator.hpp"

namespace regrasp::exact {
namespace {

// Collides before undecided before free; among two that collide the earlier instant, among two
// undecided the earlier open stretch.
bool comes_first(const MotionClearance& a, const MotionClearance& b) {
  auto rank = [](const MotionClearance& m) {
    return m.clearance == Clearance::collides ? 0 : m.clearance == Clearance::undecided ? 1 : 2;
  };
  if (rank(a) != rank(b)) return rank(a) < rank(b);
  return a.clearance == Clearance::collides ? a.t < b.t : a.continuous->open_from < b.continuous->open_from;
}

// The motion's answer from its parts' answers (the start, certainly free, counted once): the
// first of them that is not free, else free; the body is free before the least of their
// free_until.
MotionClearance combined(const std::vector<const MotionClearance*>& parts) {
  const MotionClearance* first = nullptr;
  std::int64_t samples = 1;
  double free_until = 1;
  for (const MotionClearance* p : parts) {
    samples += p->samples;
    free_until = std::min(free_until, p->continuous->free_until);
    if (p->clearance != Clearance::free && (first == nullptr || comes_first(*p, *first))) first = p;
  }
  MotionClearance out;
  if (first != nullptr) out = *first;
  if (!out.continuous) out.continuous.emplace();
  out.samples = samples;
  out.continuous->free_until = free_until;
  return out;
}

MotionParts only(int part) {
  MotionParts parts{};
  parts[static_cast<std::size_t>(part + 1)] = true;
  return parts;
}

void append(MotionCertificate& to, const MotionCertificate& from) {
  to.checks.insert(to.checks.end(), from.checks.begin(), from.checks.end());
  to.swept.insert(to.swept.end(), from.swept.begin(), from.swept.end());
  to.separations.insert(to.separations.end(), from.separations.begin(), from.separations.end());
  // Every part's decision culls the same targets (the motion's capsule).
  to.reach = from.reach, to.out_of_reach = from.out_of_reach;
}

}  // namespace

std::vector<MotionClearance> ExactMotionValidator::check_orders_motion(
    const Environment& environment, const Placement& at, const RegraspMotion& motion, const std::vector<Order>& orders,
    std::vector<MotionCertificate>* certificates) const {
  if (certificates) certificates->assign(orders.size(), {});
  if (orders.empty()) return {};
  std::vector<BodyMotion> motions;
  for (const Order& o : orders)
    motions.push_back(BodyMotion::regrasp(at, regrasp_stages(motion, Method::sequential, o)));
  // Every order starts with the fingers at `from`: the start alone (no pairs to advance) is
  // asked once, and a start that is not free is every order's answer.
  const MotionClearance start = decide_parts(environment, motions[0], nullptr, MotionParts{}, false);
  if (start.clearance != Clearance::free) return std::vector<MotionClearance>(orders.size(), start);
  struct Sweep {
    MotionClearance answer;
    MotionCertificate certificate;
  };
  auto decide = [&](const BodyMotion& m, int part) {
    Sweep s;
    s.answer = decide_parts(environment, m, certificates ? &s.certificate : nullptr, only(part), true);
    return s;
  };
  const Sweep polygon = decide(motions[0], -1);
  std::array<std::array<std::optional<Sweep>, 4>, 4> fingers;  // [finger][stage]
  std::vector<MotionClearance> out;
  for (std::size_t k = 0; k < orders.size(); ++k) {
    std::vector<const MotionClearance*> parts{&polygon.answer};
    if (certificates) append((*certificates)[k], polygon.certificate);
    for (std::size_t j = 0; j < 4; ++j) {
      std::optional<Sweep>& sweep = fingers[static_cast<std::size_t>(orders[k][j])][j];
      if (!sweep) sweep = decide(motions[k], orders[k][j]);
      parts.push_back(&sweep->answer);
      if (certificates) append((*certificates)[k], sweep->certificate);
    }
    out.push_back(combined(parts));
  }
  return out;
}

}  // namespace regrasp::exact
