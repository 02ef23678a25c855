// How a cyclic coordinate goes from a to b: a finger's parameter along the boundary (docs/model.md
// §6, a regrasp's `interpolation`) and a placement's θ (§10, a move's `rotation`) are both read
// either way.
#pragma once

#include <string_view>

namespace regrasp {

/// `shortest`: the change reduced into half a turn either way (a finger: (−1/2, 1/2], a tie going
/// counter-clockwise; θ: [−π, π], decided exactly). `direct` (the thesis read literally): the
/// plain difference b − a (a finger never passes the origin; θ turns by θ_b − θ_a).
enum class Interpolation { shortest, direct };

/// "shortest" or "direct".
std::string_view to_string(Interpolation i);
/// "shortest" or "direct"; throws InputError naming `what` otherwise.
Interpolation parse_interpolation(std::string_view text, std::string_view what);

}  // namespace regrasp
