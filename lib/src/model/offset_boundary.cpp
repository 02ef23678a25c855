#include "regrasp/model/offset_boundary.hpp"

#include <algorithm>
#include <cmath>

namespace regrasp {

OffsetBoundary::OffsetBoundary(const ConvexPolygon& polygon, double radius)
    : vertices_(polygon.vertices()), radius_(radius) {
  const std::size_t n = polygon.size();
  outward_.resize(n);
  edge_length_.resize(n);
  exterior_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    Vec2 e = polygon.vertex((i + 1) % n) - polygon.vertex(i);
    edge_length_[i] = norm(e);
    outward_[i] = {e.y / edge_length_[i], -e.x / edge_length_[i]};
  }
  for (std::size_t j = 0; j < n; ++j) {
    Vec2 before = outward_[(j + n - 1) % n], after = outward_[j];
    exterior_[j] = std::atan2(cross(before, after), dot(before, after));
  }
  double at = 0;
  for (std::size_t i = 0; i < n; ++i) {
    features_.push_back({BoundaryFeature::Kind::segment, i, at, edge_length_[i]});
    at += edge_length_[i];
    const std::size_t j = (i + 1) % n;
    features_.push_back({BoundaryFeature::Kind::arc, j, at, radius * exterior_[j]});
    at += radius * exterior_[j];
  }
  length_ = at;
  for (const BoundaryFeature& f : features_) {
    if (f.kind == BoundaryFeature::Kind::segment) {
      const Vec2 v = vertices_[f.index], w = vertices_[(f.index + 1) % n];
      geometry_.push_back({v, w - v, outward_[f.index], 1.0 / f.length});
    } else {
      geometry_.push_back({vertices_[f.index], outward_[(f.index + n - 1) % n], {}, 1.0 / radius});
    }
  }
}

std::size_t OffsetBoundary::feature_at(double s) const {
  const double at = s * length_;
  auto it = std::upper_bound(features_.begin(), features_.end(), at,
                             [](double value, const BoundaryFeature& f) { return value < f.start; });
  return it == features_.begin() ? 0 : static_cast<std::size_t>(it - features_.begin()) - 1;
}

FingerState OffsetBoundary::state(double s) const {
  const std::size_t m = feature_at(s);
  return state_on_feature(m, s * length_ - features_[m].start);
}

FingerState OffsetBoundary::state_on_feature(std::size_t m, double local) const {
  const BoundaryFeature& f = features_[m];
  const Geometry& g = geometry_[m];
  local = std::clamp(local, 0.0, f.length);
  FingerState st;
  st.feature = static_cast<int>(m);
  if (f.kind == BoundaryFeature::Kind::segment) {
    st.contact = g.vertex + (local * g.inverse_scale) * g.direction;  // v_i + λ e_i
    st.normal = {-g.outward.x, -g.outward.y};
    st.centre = st.contact + radius_ * g.outward;
  } else {
    const Vec2 o = g.direction;  // u turns counter-clockwise from o_{j-1} by φ = local / r
    const double phi = local * g.inverse_scale;
    const double c = std::cos(phi), sn = std::sin(phi);
    const Vec2 u{c * o.x - sn * o.y, sn * o.x + c * o.y};
    st.contact = g.vertex;
    st.normal = {-u.x, -u.y};
    st.centre = st.contact + radius_ * u;
  }
  return st;
}

}  // namespace regrasp
