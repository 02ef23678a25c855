// Deterministic work over an index range on several threads (the grasp graph, the studies).
#pragma once

#include <cstdint>
#include <functional>

namespace regrasp {

/// Calls body(k) for every k in [0, total) on `threads` threads (0: all hardware threads), in
/// chunks taken in index order. The caller stores each result at its own index, so what it
/// computes does not depend on the thread count. `progress(done, total)` is called from the
/// calling thread only. The first exception thrown by any body stops every worker and is
/// rethrown here.
void parallel_for(std::int64_t total, int threads, const std::function<void(std::int64_t)>& body,
                  const std::function<void(std::int64_t, std::int64_t)>& progress = {}, std::int64_t chunk = 16);

/// The number of threads `threads` means (0: all hardware threads, at least 1).
int resolve_thread_count(int threads);

}  // namespace regrasp
