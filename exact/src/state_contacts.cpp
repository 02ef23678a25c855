#include "state_contacts.hpp"

#include <string>

#include "notch_state.hpp"

namespace regrasp::exact {

ContactPlaces place_contacts(const ProblemGeometry& geometry, const Grasp& grasp, std::string_view what,
                             const ExactOptions& options) {
  ContactPlaces places;
  if (geometry.source().convex()) return places;
  for (int i = 0; i < 4; ++i)
    if (grasp[i].is_contact())
      places[i] = place_contact(geometry, grasp[i], std::string(what) + "[" + std::to_string(i) + "]", options);
  return places;
}

int finger_contacts(const ProblemGeometry& geometry, const FingerPosition& position,
                    const std::optional<ContactPlace>& place, const CertifiedBoundary& b,
                    std::vector<FingerEnclosure>& out, bool& known, std::vector<int>* segments) {
  std::optional<std::size_t> notch;
  if (position.is_parameter() && at_origin_notch(geometry, position.parameter().exact)) notch = 0;
  if (place && place->notch) notch = place->notch;
  if (notch) {
    for (FingerEnclosure& e : b.notch_contacts(*notch)) out.push_back(std::move(e));
    if (segments) segments->insert(segments->end(), {-1, -1});
    return 2;
  }
  const Problem& problem = geometry.problem();
  int segment = -1;
  if (position.is_parameter()) {
    out.push_back(b.enclose(position.parameter().exact, position.parameter().exact, &segment));
  } else {
    const FingerPosition c = canonical_contact(problem.polygon, position);
    if (c.kind() == FingerPosition::Kind::edge) segment = static_cast<int>(c.index());
    out.push_back(contact_enclosure(problem, b, c));
  }
  if (segments) segments->push_back(segment);
  known = known && !out.back().at_notch;
  return 1;
}

StateContacts state_contacts(const ProblemGeometry& geometry, const Grasp& grasp, const ContactPlaces& places,
                             const CertifiedBoundary& b) {
  StateContacts s;
  for (int i = 0; i < 4; ++i) {
    s.count[i] = finger_contacts(geometry, grasp[i], places[i], b, s.contacts, s.known, &s.segment);
    // A notch's two contacts share the finger's centre.
    s.centre[i] = s.contacts.back().centre;
  }
  return s;
}

}  // namespace regrasp::exact
