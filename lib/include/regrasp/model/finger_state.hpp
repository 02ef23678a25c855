// Where a finger is and how it pushes (docs/model.md §2): contact, inward normal, centre.
#pragma once

#include <vector>

#include "regrasp/model/finger_locus.hpp"
#include "regrasp/model/vec2.hpp"

namespace regrasp {

/// The state of one finger on the offset boundary. `normal` is the unit inward normal.
struct FingerState {
  Vec2 contact;
  Vec2 normal;
  Vec2 centre;
  int feature = 0;  ///< index into OffsetBoundary::features()
};

struct Problem;
class FingerPosition;
/// A finger's state in double: a parameter's from the offset boundary, an exact contact's
/// contact, unit normal and centre from its exact data, each rounded.
FingerState approximate_state(const Problem& problem, const FingerPosition& position);

/// Whether a finger is exactly at the origin's notch: the parameter s = 0 where a simple
/// polygon's Γ starts at a notch (docs/model.md §2's note: it touches both features there; a
/// notch elsewhere has an irrational parameter, which no finger is given at).
bool at_origin_notch(const Problem& problem, const FingerPosition& position);

/// Every contact of a finger, in double: both of the origin's notch for a finger there (in Γ's
/// order, the piece before the notch first), else the one of approximate_state.
std::vector<LocusContact> finger_contacts(const Problem& problem, const FingerPosition& position);

}  // namespace regrasp
