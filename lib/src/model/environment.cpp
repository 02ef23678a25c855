#include "regrasp/model/environment.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "regrasp/model/input_error.hpp"
#include "regrasp/model/simple_polygon.hpp"

namespace regrasp {
namespace {

std::string vertex_text(const std::vector<RationalPoint>& v, std::size_t i) {
  return "vertex " + std::to_string(i) + " (" + to_message_string(v[i].x) + ", " + to_message_string(v[i].y) + ")";
}

Rational twice_signed_area(const std::vector<RationalPoint>& v) {
  Rational a = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const auto& p = v[i];
    const auto& q = v[(i + 1) % v.size()];
    a += p.x * q.y - p.y * q.x;
  }
  return a;
}

// The largest double ≤ q and the smallest ≥ q.
double down(const Rational& q) {
  const double d = to_double(q);
  return Rational(d) > q ? std::nextafter(d, -INFINITY) : d;
}
double up(const Rational& q) {
  const double d = to_double(q);
  return Rational(d) < q ? std::nextafter(d, INFINITY) : d;
}

}  // namespace

Obstacle::Obstacle(std::vector<RationalPoint> vertices, std::string_view what) : exact_(std::move(vertices)) {
  const std::string w(what);
  const std::size_t n = exact_.size();
  if (n < 3) throw InputError(w + ": an obstacle needs at least 3 vertices, got " + std::to_string(n));
  if (const auto repeated = repeated_vertex(exact_))
    throw InputError(w + ": " + vertex_text(exact_, repeated->second) + " repeats vertex " +
                     std::to_string(repeated->first));
  for (std::size_t i = 0; i < n; ++i)
    if (orientation(exact_[(i + n - 1) % n], exact_[i], exact_[(i + 1) % n]) == 0)
      throw InputError(w + ": " + vertex_text(exact_, i) + " is collinear with its neighbours; remove it");
  // Simple: edges meet only when they are neighbours, and then only at their vertex (which the
  // collinearity check above guarantees). O(n log n): simple_polygon.hpp.
  if (const auto meeting = meeting_edges(exact_))
    throw InputError(w + ": edges " + std::to_string(meeting->first) + " and " + std::to_string(meeting->second) +
                     " cross or touch; an obstacle must be a simple polygon");
  if (sgn(twice_signed_area(exact_)) < 0) {
    std::reverse(exact_.begin(), exact_.end());
    reversed_ = true;
  }
  convex_ = true;
  for (std::size_t i = 0; i < n; ++i)
    convex_ = convex_ && orientation(exact_[(i + n - 1) % n], exact_[i], exact_[(i + 1) % n]) > 0;
  for (const auto& v : exact_) {
    approx_.push_back({to_double(v.x), to_double(v.y)});
    enclosures_.push_back({down(v.x), down(v.y), up(v.x), up(v.y)});
  }
  box_ = {down(exact_[0].x), down(exact_[0].y), up(exact_[0].x), up(exact_[0].y)};
  for (const auto& v : exact_) {
    box_[0] = std::min(box_[0], down(v.x)), box_[1] = std::min(box_[1], down(v.y));
    box_[2] = std::max(box_[2], up(v.x)), box_[3] = std::max(box_[3], up(v.y));
  }
}

Environment::Environment(BoundingRectangle bounds, std::vector<Obstacle> obstacles, std::string_view what)
    : bounds_(std::move(bounds)), obstacles_(std::move(obstacles)) {
  const std::string w(what);
  if (!(bounds_.xmin < bounds_.xmax) || !(bounds_.ymin < bounds_.ymax))
    throw InputError(w + ": bounds need xmin < xmax and ymin < ymax");
  // The workspace is drawn and its motions measured in double: its corners must be far from
  // the double range's end, and apart in double too (obstacles lie inside the bounds).
  const std::array<std::pair<const char*, const Rational*>, 4> corners{
      {{"xmin", &bounds_.xmin}, {"ymin", &bounds_.ymin}, {"xmax", &bounds_.xmax}, {"ymax", &bounds_.ymax}}};
  for (const auto& [name, value] : corners)
    if (!(std::fabs(to_double(*value)) <= 1e300))
      throw InputError(w + ": bounds " + name + " " + to_message_string(*value) +
                       " is too large for double precision (at most 1e300)");
  for (std::size_t k = 0; k < 4; ++k) bounds_enclosures_[k] = {down(*corners[k].second), up(*corners[k].second)};
  if (!(to_double(bounds_.xmin) < to_double(bounds_.xmax)) || !(to_double(bounds_.ymin) < to_double(bounds_.ymax)))
    throw InputError(w + ": bounds are too narrow for double precision (their ends round to one double)");
  for (std::size_t k = 0; k < obstacles_.size(); ++k)
    for (std::size_t i = 0; i < obstacles_[k].size(); ++i) {
      const auto& v = obstacles_[k].exact_vertices()[i];
      if (v.x < bounds_.xmin || v.x > bounds_.xmax || v.y < bounds_.ymin || v.y > bounds_.ymax)
        throw InputError(w + ": obstacle " + std::to_string(k) + " " + vertex_text(obstacles_[k].exact_vertices(), i) +
                         " lies outside the bounds");
    }
  std::vector<std::array<double, 4>> boxes;
  for (const Obstacle& o : obstacles_) boxes.push_back(o.box());
  index_ = ObstacleIndex(boxes);
}

std::array<double, 4> Environment::bounds_double() const {
  return {to_double(bounds_.xmin), to_double(bounds_.ymin), to_double(bounds_.xmax), to_double(bounds_.ymax)};
}

}  // namespace regrasp
