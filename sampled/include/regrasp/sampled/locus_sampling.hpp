// The thesis's sampled rule (docs/model.md §7) on the finger locus of a simple polygon
// (finger_locus.hpp), for parallel and sequential regrasps between parameters: the first step of
// the sampled backend on simple polygons (issue 32), not yet behind a checker.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "regrasp/model/finger_locus.hpp"
#include "regrasp/model/grasp.hpp"
#include "regrasp/model/interpolation.hpp"

namespace regrasp::sampled {

/// A sampled regrasp: valid iff, in each stage, each of the N + 1 samples t = k/N is in form
/// closure and feasible (locus_grasp), N = max(1, ⌈D / ((1 − o)·2r)⌉) for the stage's largest
/// finger travel D along Γ; `failed_stage` and `failed_at` the first failing sample k, or −1.
struct LocusSampling {
  bool valid = false;
  std::int64_t samples = 0;  // the stages' N, summed
  int failed_stage = -1;
  std::int64_t failed_at = -1;
};

/// Finger i from `from[i]` to `to[i]` (the given mapping), each moving by the exact signed change
/// of `interpolation` (signed_travel) over the polygon's locus at radius r. Samples are taken in
/// order; the first failure ends the walk.
LocusSampling sample_locus_parallel_regrasp(const std::vector<Vec2>& vertices, double r, const FingerLocus& locus,
                                            const std::array<double, 4>& from, const std::array<double, 4>& to,
                                            Interpolation interpolation, double overlap);

/// The same fingers one at a time in `order` (finger order[k] moves in stage k; those moved stand
/// at their targets, the others at their starts: docs/model.md §6, M_s).
LocusSampling sample_locus_sequential_regrasp(const std::vector<Vec2>& vertices, double r, const FingerLocus& locus,
                                              const std::array<double, 4>& from, const std::array<double, 4>& to,
                                              Interpolation interpolation, const Order& order, double overlap);

}  // namespace regrasp::sampled
