// Connected components counted by a plain search, written apart from the library's union–find,
// so that the grasp graph's component figures are checked by independent code.
#pragma once

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace regrasp::test {

/// The component sizes of the graph on vertices 0..n−1 with `edges`, largest first (isolated
/// vertices count as components of one).
inline std::vector<std::int64_t> component_sizes(int n, const std::vector<std::pair<int, int>>& edges) {
  std::vector<std::vector<int>> adjacent(static_cast<std::size_t>(n));
  for (const auto& [i, j] : edges) adjacent[i].push_back(j), adjacent[j].push_back(i);
  std::vector<bool> seen(static_cast<std::size_t>(n), false);
  std::vector<std::int64_t> sizes;
  for (int s = 0; s < n; ++s) {
    if (seen[s]) continue;
    std::int64_t size = 0;
    std::vector<int> stack{s};
    seen[s] = true;
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      ++size;
      for (int w : adjacent[v])
        if (!seen[w]) seen[w] = true, stack.push_back(w);
    }
    sizes.push_back(size);
  }
  std::sort(sizes.rbegin(), sizes.rend());
  return sizes;
}

}  // namespace regrasp::test
