// One state's quantities, for a person comparing their own code with the oracle (`regrasp
// explain`, docs/cli.md): each finger's feature, contact, normal, centre and wrench, the four
// cofactors and the six distance margins (docs/model.md §2–§4), in double and, from a certified
// backend, as enclosures.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "regrasp/model/grasp.hpp"
#include "regrasp/model/problem.hpp"

namespace regrasp {

struct StateReport {
  struct Finger {
    /// The feature: an edge i (segment S_i) or the arc at vertex j (A_j).
    bool on_arc = false;
    std::size_t index = 0;
    std::optional<double> parameter;                      ///< s, for a finger given by its parameter
    std::array<double, 2> contact{}, normal{}, centre{};  ///< normal: the unit inward normal
    std::array<double, 3> wrench{};                       ///< (n_x, n_y, c × n)
    /// Certified enclosures (the backend's notation), empty where the backend has none.
    std::array<std::string, 2> contact_enclosure, normal_enclosure, centre_enclosure;
    /// One of a finger's contacts where it has more than one (exactly at a notch of a simple
    /// polygon's Γ, docs/model.md §3): the feature it touches, the contact point, the unit
    /// inward normal and the wrench; enclosures as above.
    struct Contact {
      bool on_arc = false;
      std::size_t index = 0;
      std::array<double, 2> contact{}, normal{};
      std::array<double, 3> wrench{};
      std::array<std::string, 2> contact_enclosure, normal_enclosure;
    };
    /// Every contact, in Γ's order (the piece before the notch first), when there is more than
    /// one; empty otherwise (the fields above are the one contact).
    std::vector<Contact> contacts;
  };
  std::array<Finger, 4> fingers;
  /// μ_1…μ_4 of the unit-normal wrenches (docs/model.md §3).
  std::array<double, 4> cofactor{};
  std::array<std::string, 4> cofactor_enclosure;
  /// |c_i − c_j| − 2r for the pairs (0,1), (0,2), (0,3), (1,2), (1,3), (2,3): positive apart.
  std::array<double, 6> margin{};
  std::array<std::string, 6> margin_enclosure;
  std::string radius_enclosure, length_enclosure;  ///< r and L
  long precision = 0;                              ///< bits of the enclosures (0: none)
};

/// The report in double alone, from the model (approximate_state and the cofactor rule).
StateReport approximate_report(const Problem& problem, const Grasp& grasp);

/// The contacts of a finger at notch `notch` of Γ (an index into its notches), in double, the
/// piece before the notch first.
std::vector<StateReport::Finger::Contact> notch_report_contacts(const Problem& problem, std::size_t notch);

}  // namespace regrasp
