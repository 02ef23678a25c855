// The exact check of a stage's fingers on Γ (locus_route_check.hpp).
#include "locus_route_check.hpp"

#include <string>

#include "certified_boundary.hpp"
#include "contact_placement.hpp"
#include "regrasp/model/contact_route.hpp"
#include "regrasp/model/input_error.hpp"

namespace regrasp::exact {
namespace {

// Whether contact c, placed on certified piece `placed`, may start (first) or end a route's
// counter-clockwise leg sequence on piece `leg`: the same piece, or — at a smooth junction, where
// the zero-length leg on its own piece is left out — the next one (c at λ = 1 of its edge, the
// leg on the arc after) or the previous one (c at λ = 0, the leg on the arc before).
bool starts_or_ends_on(const CertifiedBoundary& b, const FingerPosition& c, std::size_t placed, std::size_t leg,
                       bool first) {
  if (placed == leg) return true;
  const std::size_t count = b.features().size();
  const std::size_t beyond = first ? (placed + 1) % count : (placed + count - 1) % count;
  const std::size_t junction = first ? beyond : placed;  // the piece that starts at the junction
  if (beyond != leg || b.features()[junction].notch || c.kind() != FingerPosition::Kind::edge) return false;
  return c.lambda() == (first ? 1 : 0) && !b.features()[leg].segment;
}

// Whether the route's legs lie on consecutive certified pieces with their notch marks where the
// certified Γ has its notches, and its ends marked exactly at notch contacts.
bool legs_follow(const CertifiedBoundary& b, const ContactRoute& route, bool start_notch, bool end_notch) {
  const std::size_t count = b.features().size();
  if (route.legs.front().notch0 != start_notch || route.legs.back().notch1 != end_notch) return false;
  for (std::size_t k = 1; k < route.legs.size(); ++k) {
    const ContactLeg& before = route.legs[k - 1];
    const ContactLeg& after = route.legs[k];
    const std::size_t earlier = route.counter_clockwise ? before.piece : after.piece;
    const std::size_t later = route.counter_clockwise ? after.piece : before.piece;
    if ((earlier + 1) % count != later) return false;
    const bool notch = b.features()[later].notch;
    if (before.notch1 != notch || after.notch0 != notch) return false;
  }
  return true;
}

// Where a route's counter-clockwise first (or last) contact lies on Γ, as arc length from its
// origin along the piece `leg` of its first (last) leg: the contact's own place on it, or — a
// notch, or a smooth junction whose zero-length leg was left out — the leg piece's start (end).
Ball position(const Problem& problem, const CertifiedBoundary& b, const FingerPosition& c, const ContactPlace& place,
              std::size_t leg, bool first) {
  if (!place.notch && place.feature == leg) return locus_position(problem, b, c, leg);
  const CertifiedBoundary::Feature& f = b.features()[leg];
  return first ? f.start : add(f.start, f.length, b.precision());
}

// A route: on the certified pieces, and twice its length less L certainly negative.
void require_route(const ProblemGeometry& geometry, const StageFinger& f, const ContactPlace& a, const ContactPlace& b,
                   const std::string& what) {
  const CertifiedBoundary& source = geometry.source();
  const Problem& problem = geometry.problem();
  const ContactRoute& route = *f.travel->route;
  const bool ccw = route.counter_clockwise;
  const ContactPlace& first = ccw ? a : b;
  const ContactPlace& last = ccw ? b : a;
  const FingerPosition cf = canonical_contact(problem.polygon, ccw ? f.start() : f.end());
  const FingerPosition cl = canonical_contact(problem.polygon, ccw ? f.end() : f.start());
  const std::size_t count = source.features().size();
  // The counter-clockwise first and last legs' pieces; a notch starts the piece after it.
  const std::size_t leg_first = ccw ? route.legs.front().piece : route.legs.back().piece;
  const std::size_t leg_last = ccw ? route.legs.back().piece : route.legs.front().piece;
  const bool places_fit =
      (first.notch ? *first.notch == leg_first : starts_or_ends_on(source, cf, first.feature, leg_first, true)) &&
      (last.notch ? *last.notch == (leg_last + 1) % count
                  : starts_or_ends_on(source, cl, last.feature, leg_last, false));
  if (!places_fit || !legs_follow(source, route, a.notch.has_value(), b.notch.has_value()))
    throw InputError(what + ": its route does not follow the certified finger locus");
  const slong prec = source.precision();
  Ball length = sub(position(problem, source, cl, last, leg_last, false),
                    position(problem, source, cf, first, leg_first, true), prec);
  // Past Γ's origin: the last piece before the first, or the first again after the others.
  if (leg_last < leg_first || (leg_last == leg_first && route.legs.size() > 1))
    length = add(length, source.length(), prec);
  if (!sub(mul(Ball(2), length, prec), source.length(), prec).negative())
    throw InputError(what + ": its route could not be shown the shorter way round the finger locus");
}

}  // namespace

void require_on_locus(const ProblemGeometry& geometry, const Stage& stage, const ExactOptions& options) {
  for (int i = 0; i < 4; ++i) {
    const StageFinger& f = stage.fingers[i];
    const std::string what = "finger " + std::to_string(i);
    const ContactPlace a = place_contact(geometry, f.start(), what, options);
    const ContactPlace b = f.moves() ? place_contact(geometry, f.end(), what, options) : a;
    if (!f.moves()) continue;  // standing, at a notch too (decide_notch_route_stage)
    if (f.travel->route) {
      require_route(geometry, f, a, b, what);
      continue;
    }
    // Along one edge: both on one piece, neither at a notch.
    if (a.notch || b.notch || a.feature != b.feature)
      throw InputError(what + ": its contacts are not on one piece of the finger locus");
  }
}

}  // namespace regrasp::exact
