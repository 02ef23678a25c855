// Every contact of one state, enclosed (docs/model.md §2's note on simple polygons): a finger at a
// notch of Γ — a parameter at the origin's notch, or an exact contact placed at one — touches at
// two points, every other finger at one. The notch decision (notch_state.cpp) and the grasp
// quality (grasp_quality.cpp) read a state's contacts from here.
#pragma once

#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "certified_boundary.hpp"
#include "contact_placement.hpp"
#include "problem_geometry.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/model/grasp.hpp"

namespace regrasp::exact {

/// Where each exact contact of a grasp lies on Γ (place_contact; none for parameters and on a
/// convex polygon, where no contact is at a notch). Throws InputError naming `what`[i].
using ContactPlaces = std::array<std::optional<ContactPlace>, 4>;
ContactPlaces place_contacts(const ProblemGeometry& geometry, const Grasp& grasp, std::string_view what,
                             const ExactOptions& options);

/// One finger's contacts at b's precision, appended to `out`: two at a notch (the feature before
/// it first), else one. Returns how many; `known` is cleared when the one enclosure may hold a
/// notch it does not name (which side the finger is on, or whether it is at it, is not known).
/// `segments`, if given, gets for each contact the edge it is certainly on, or −1.
int finger_contacts(const ProblemGeometry& geometry, const FingerPosition& position,
                    const std::optional<ContactPlace>& place, const CertifiedBoundary& b,
                    std::vector<FingerEnclosure>& out, bool& known, std::vector<int>* segments = nullptr);

/// A state's contacts, finger by finger, with each finger's count and centre, and the edge each
/// contact is certainly on (−1 for none).
struct StateContacts {
  std::vector<FingerEnclosure> contacts;
  std::vector<int> segment;
  std::array<int, 4> count{1, 1, 1, 1};
  std::array<BallPoint, 4> centre;
  bool known = true;
};
StateContacts state_contacts(const ProblemGeometry& geometry, const Grasp& grasp, const ContactPlaces& places,
                             const CertifiedBoundary& b);

}  // namespace regrasp::exact
