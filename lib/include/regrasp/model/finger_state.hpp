// Where a finger is and how it pushes (docs/model.md §2): contact, inward normal, centre.
#pragma once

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

}  // namespace regrasp
