// A spatial index of a workspace's obstacles by their boxes (an R-tree, bulk-loaded): which
// obstacles a query box may meet, in time logarithmic in the obstacles plus the answer's size,
// so that a motion among many obstacles looks only at those near its path (docs/model.md §10).
#pragma once

#include <array>
#include <memory>
#include <vector>

namespace regrasp {

class ObstacleIndex {
 public:
  ObstacleIndex() = default;
  /// Boxes {xmin, ymin, xmax, ymax}, indexed by their position.
  explicit ObstacleIndex(const std::vector<std::array<double, 4>>& boxes);
  /// The indices, ascending, of the boxes that meet the closed box `query` (touching counts).
  std::vector<int> meeting(const std::array<double, 4>& query) const;

 private:
  struct Tree;
  std::shared_ptr<const Tree> tree_;  // immutable, shared by copies
};

}  // namespace regrasp
