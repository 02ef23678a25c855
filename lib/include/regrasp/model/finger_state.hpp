// Where a finger is and how it pushes (docs/model.md §2): contact, inward normal, centre.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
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
/// contact, unit normal and centre from its exact data, each rounded (a notch's: its centre and
/// the contact of the piece after it).
FingerState approximate_state(const Problem& problem, const FingerPosition& position);

/// Whether a finger is exactly at the origin's notch: the parameter s = 0 where a simple
/// polygon's Γ starts at a notch (docs/model.md §2's note: it touches both features there; a
/// notch elsewhere has an irrational parameter, which no finger is given at).
bool at_origin_notch(const Problem& problem, const FingerPosition& position);

/// The notch of Γ a finger is at, as an index into its notches, in double: a parameter exactly at
/// the origin's notch, a position given as a notch, or an edge or vertex contact whose
/// parameter is within 10^-12 of a notch's (a rational notch, as at an axis-parallel reflex
/// corner, is met exactly by such contacts); none elsewhere and on a convex polygon.
std::optional<std::size_t> notch_at(const Problem& problem, const FingerPosition& position);

/// Every contact of a finger, in double: both of a notch for a finger there (notch_at; in Γ's
/// order, the piece before the notch first), else the one of approximate_state.
std::vector<LocusContact> finger_contacts(const Problem& problem, const FingerPosition& position);

/// On a polygon that is not convex, every exact contact of `grasp` on Γ as a double-precision
/// backend places it (approximate_parameter) and every notch one of Γ's: else InputError naming
/// `what`[i] and why (the feature its disc would overlap, the closed pocket, the notches there
/// are). A convex polygon's contacts are always on its boundary.
void require_on_locus(const Problem& problem, const std::array<FingerPosition, 4>& grasp, std::string_view what);

}  // namespace regrasp
