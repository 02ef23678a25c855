// Random valid grasps with the thesis's rejection statistics (docs/model.md §5, thesis §3.7.1).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "regrasp/decide/checker.hpp"
#include "regrasp/model/random.hpp"

namespace regrasp {

/// Counts of the draws made to get the valid grasps (thesis Table 3.1).
struct RejectionCounts {
  std::int64_t attempts = 0;      ///< all draws, the accepted ones included
  std::int64_t form_closure = 0;  ///< rejected: not in form closure, fingers apart
  std::int64_t distance = 0;      ///< rejected: in form closure, fingers overlap
  std::int64_t both = 0;          ///< rejected: neither
  std::int64_t undecided = 0;     ///< rejected: the checker answered degenerate
};

struct GeneratedGrasps {
  std::vector<Grasp> grasps;
  RejectionCounts counts;
};

/// A random grasp: four independent uniform parameters, sorted ascending (canonical labels).
Grasp random_grasp(Rng& rng);

/// Counts one draw answered `a`: an attempt, and its rejection class unless it is valid.
void count_draw(RejectionCounts& counts, const GraspAnswer& a);

/// Draws until `count` grasps are valid for `checker`. Throws InputError when `max_attempts`
/// draws do not give them (a polygon and radius where valid grasps are that rare). `observe`,
/// if given, sees every draw and its answer (a study classifies it by a second backend too).
GeneratedGrasps generate_valid_grasps(const Checker& checker, int count, Rng& rng, std::int64_t max_attempts,
                                      const std::function<void(const Grasp&, const GraspAnswer&)>& observe = {});

}  // namespace regrasp
