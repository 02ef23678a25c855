// Disjoint sets over 0…n−1 (union–find with path halving): the components of grasp graphs and
// roadmaps, and the roadmap's skip-connected neighbourhood.
#pragma once

#include <algorithm>
#include <numeric>
#include <vector>

namespace regrasp {

class UnionFind {
 public:
  explicit UnionFind(int n) : parent_(static_cast<std::size_t>(n)) { std::iota(parent_.begin(), parent_.end(), 0); }
  /// The representative of v's set: its smallest member (unite keeps the smaller root).
  int find(int v) {
    while (at(v) != v) v = at(v) = at(at(v));
    return v;
  }
  void unite(int a, int b) {
    a = find(a), b = find(b);
    if (a != b) at(std::max(a, b)) = std::min(a, b);
  }
  bool connected(int a, int b) { return find(a) == find(b); }

 private:
  int& at(int v) { return parent_[static_cast<std::size_t>(v)]; }
  std::vector<int> parent_;
};

}  // namespace regrasp
