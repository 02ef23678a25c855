#include "regrasp/model/obstacle_index.hpp"

#include <algorithm>
#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <iterator>
#include <utility>

namespace regrasp {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;

using IndexPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using IndexBox = bg::model::box<IndexPoint>;
using Entry = std::pair<IndexBox, int>;

struct ObstacleIndex::Tree {
  bgi::rtree<Entry, bgi::rstar<16>> rtree;
};

namespace {
IndexBox box_of(const std::array<double, 4>& b) { return {IndexPoint(b[0], b[1]), IndexPoint(b[2], b[3])}; }
}  // namespace

ObstacleIndex::ObstacleIndex(const std::vector<std::array<double, 4>>& boxes) {
  std::vector<Entry> entries;
  entries.reserve(boxes.size());
  for (std::size_t k = 0; k < boxes.size(); ++k) entries.emplace_back(box_of(boxes[k]), static_cast<int>(k));
  // The range constructor packs the tree (bulk loading).
  tree_ = std::make_shared<const Tree>(Tree{bgi::rtree<Entry, bgi::rstar<16>>(entries.begin(), entries.end())});
}

std::vector<int> ObstacleIndex::meeting(const std::array<double, 4>& query) const {
  std::vector<int> out;
  if (!tree_) return out;
  std::vector<Entry> found;
  tree_->rtree.query(bgi::intersects(box_of(query)), std::back_inserter(found));
  out.reserve(found.size());
  for (const Entry& e : found) out.push_back(e.second);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace regrasp
