#include "regrasp/model/simple_polygon.hpp"

#include <algorithm>
#include <array>
#include <numeric>
#include <set>
#include <string>

#include "regrasp/model/input_error.hpp"

namespace regrasp {

namespace {

// The sweep's order of points: by x, then by y (a sweep line turned a little, so that vertical
// edges need no case of their own).
bool sweeps_before(const RationalPoint& p, const RationalPoint& q) { return p.x < q.x || (p.x == q.x && p.y < q.y); }

// Edge k of the chain with its ends in sweep order.
struct SweepEdge {
  std::size_t index, left, right;
};

// Below/above among the edges the sweep line crosses at once (none of which meet but at a shared
// vertex, until the sweep stops at a meeting): compare the later-starting edge's left end — or,
// when it lies on the other edge's line, its right end — with the other edge.
class EdgeOrder {
 public:
  explicit EdgeOrder(const std::vector<RationalPoint>& v, const std::vector<SweepEdge>& edges)
      : v_(&v), edges_(&edges) {}
  bool operator()(std::size_t a, std::size_t b) const {
    if (a == b) return false;
    const SweepEdge &ea = (*edges_)[a], &eb = (*edges_)[b];
    const bool a_later = sweeps_before((*v_)[eb.left], (*v_)[ea.left]);
    const SweepEdge& base = a_later ? eb : ea;
    const SweepEdge& other = a_later ? ea : eb;
    int side = orientation((*v_)[base.left], (*v_)[base.right], (*v_)[other.left]);
    if (side == 0) side = orientation((*v_)[base.left], (*v_)[base.right], (*v_)[other.right]);
    if (side == 0) return a < b;  // collinear and overlapping: a meeting, found by the neighbours' test
    return a_later ? side < 0 : side > 0;
  }

 private:
  const std::vector<RationalPoint>* v_;
  const std::vector<SweepEdge>* edges_;
};

// The pairs compared one by one: where the sweep's order is found inconsistent, which the
// argument for the sweep rules out; kept so that an answer never rests on it alone.
std::optional<std::pair<std::size_t, std::size_t>> meeting_edges_by_pairs(const std::vector<RationalPoint>& v) {
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j)
      if (!(i == 0 && j == n - 1) && segments_meet(v[i], v[(i + 1) % n], v[j], v[(j + 1) % n]))
        return std::make_pair(i, j);
  return std::nullopt;
}

}  // namespace

bool segments_meet(const RationalPoint& a, const RationalPoint& b, const RationalPoint& c, const RationalPoint& d) {
  const int o1 = orientation(a, b, c), o2 = orientation(a, b, d), o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;  // a proper crossing
  // Otherwise they meet only where an end of one lies on the other.
  auto on = [](const RationalPoint& p, const RationalPoint& q, const RationalPoint& r) {
    return orientation(p, q, r) == 0 && std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) &&
           std::min(p.y, q.y) <= r.y && r.y <= std::max(p.y, q.y);
  };
  return on(a, b, c) || on(a, b, d) || on(c, d, a) || on(c, d, b);
}

void validate_simple_polygon(const std::vector<RationalPoint>& v, std::string_view what) {
  const std::string w(what);
  const std::size_t n = v.size();
  auto vertex = [&](std::size_t i) {
    return "vertex " + std::to_string(i) + " (" + to_message_string(v[i].x) + ", " + to_message_string(v[i].y) + ")";
  };
  if (n < 3) throw InputError(w + ": needs at least 3 vertices, got " + std::to_string(n));
  if (const auto r = repeated_vertex(v))
    throw InputError(w + ": " + vertex(r->second) + " repeats vertex " + std::to_string(r->first));
  for (std::size_t i = 0; i < n; ++i)
    if (orientation(v[(i + n - 1) % n], v[i], v[(i + 1) % n]) == 0)
      throw InputError(w + ": " + vertex(i) + " is collinear with its neighbours, vertices " +
                       std::to_string((i + n - 1) % n) + " and " + std::to_string((i + 1) % n) + "; remove it");
  // Simple first: the signed area of a self-crossing chain says nothing about its orientation.
  if (const auto m = meeting_edges(v))
    throw InputError(w + ": edges " + std::to_string(m->first) + " and " + std::to_string(m->second) +
                     " cross or touch; a polygon must be simple");
  Rational twice_area = 0;
  for (std::size_t i = 0; i < n; ++i) twice_area += v[i].x * v[(i + 1) % n].y - v[i].y * v[(i + 1) % n].x;
  if (sgn(twice_area) < 0)
    throw InputError(w + ": the vertices are listed clockwise; list them counter-clockwise (reverse the order)");
}

std::optional<std::pair<std::size_t, std::size_t>> repeated_vertex(const std::vector<RationalPoint>& v) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return sweeps_before(v[a], v[b]) || (!sweeps_before(v[b], v[a]) && a < b);
  });
  std::optional<std::pair<std::size_t, std::size_t>> found;
  for (std::size_t k = 0; k + 1 < order.size(); ++k)
    if (v[order[k]] == v[order[k + 1]] && (!found || order[k + 1] < found->second))
      found = std::make_pair(order[k], order[k + 1]);
  return found;
}

std::optional<std::pair<std::size_t, std::size_t>> meeting_edges(const std::vector<RationalPoint>& v) {
  const std::size_t n = v.size();
  std::vector<SweepEdge> edges(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t next = (k + 1) % n;
    edges[k] = sweeps_before(v[k], v[next]) ? SweepEdge{k, k, next} : SweepEdge{k, next, k};
  }
  std::vector<std::size_t> events(n);  // vertices in sweep order
  std::iota(events.begin(), events.end(), std::size_t{0});
  std::sort(events.begin(), events.end(), [&](std::size_t a, std::size_t b) { return sweeps_before(v[a], v[b]); });
  auto neighbours = [n](std::size_t a, std::size_t b) { return (a + 1) % n == b || (b + 1) % n == a; };
  auto meet = [&](std::size_t a, std::size_t b) {
    return !neighbours(a, b) && segments_meet(v[edges[a].left], v[edges[a].right], v[edges[b].left], v[edges[b].right]);
  };
  auto pair = [](std::size_t a, std::size_t b) { return std::make_pair(std::min(a, b), std::max(a, b)); };
  std::set<std::size_t, EdgeOrder> crossing{EdgeOrder(v, edges)};  // the edges the sweep line crosses
  for (const std::size_t p : events) {
    // The two edges at vertex p: those ending here leave first (their neighbours become
    // adjacent), then those starting here enter and meet their new neighbours.
    const std::array<std::size_t, 2> at{(p + n - 1) % n, p};
    for (const std::size_t e : at) {
      if (edges[e].right != p) continue;
      const auto it = crossing.find(e);
      if (it == crossing.end()) return meeting_edges_by_pairs(v);
      if (it != crossing.begin() && std::next(it) != crossing.end() && meet(*std::prev(it), *std::next(it)))
        return pair(*std::prev(it), *std::next(it));
      crossing.erase(it);
    }
    for (const std::size_t e : at) {
      if (edges[e].left != p) continue;
      const auto it = crossing.insert(e).first;
      if (it != crossing.begin() && meet(*std::prev(it), e)) return pair(*std::prev(it), e);
      if (std::next(it) != crossing.end() && meet(e, *std::next(it))) return pair(e, *std::next(it));
    }
  }
  return std::nullopt;
}

}  // namespace regrasp
