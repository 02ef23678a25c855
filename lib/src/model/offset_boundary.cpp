#include "regrasp/model/offset_boundary.hpp"

#include <algorithm>
#include <cmath>

#include "regrasp/model/finger_locus.hpp"
#include "regrasp/model/input_error.hpp"

namespace regrasp {

OffsetBoundary::OffsetBoundary(const Polygon& polygon, double radius) : vertices_(polygon.vertices()), radius_(radius) {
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
  if (polygon.is_convex())
    convex_features();
  else
    locus_features(locus_ = finger_locus(vertices_, radius));
  for (const BoundaryFeature& f : features_) {
    if (f.kind == BoundaryFeature::Kind::segment) {
      const Vec2 v = vertices_[f.index], w = vertices_[(f.index + 1) % n];
      geometry_.push_back({v, w - v, outward_[f.index], 1.0 / edge_length_[f.index]});
    } else {
      geometry_.push_back({vertices_[f.index], outward_[(f.index + n - 1) % n], {}, 1.0 / radius});
    }
  }
}

void OffsetBoundary::convex_features() {
  const std::size_t n = vertices_.size();
  double at = 0;
  for (std::size_t i = 0; i < n; ++i) {
    features_.push_back({BoundaryFeature::Kind::segment, i, at, edge_length_[i]});
    at += edge_length_[i];
    const std::size_t j = (i + 1) % n;
    features_.push_back({BoundaryFeature::Kind::arc, j, at, radius_ * exterior_[j]});
    at += radius_ * exterior_[j];
  }
  length_ = at;
}

void OffsetBoundary::locus_features(const FingerLocus& locus) {
  if (locus.pieces.empty()) throw InputError("polygon: its finger locus is empty in double precision");
  convex_ = false;
  const std::size_t n = vertices_.size();
  std::vector<bool> notch(locus.pieces.size(), false);
  for (std::size_t k : locus.notches) notch[k] = true;
  double at = 0;
  for (std::size_t k = 0; k < locus.pieces.size(); ++k) {
    const LocusPiece& p = locus.pieces[k];
    BoundaryFeature f{p.kind == LocusPiece::Kind::segment ? BoundaryFeature::Kind::segment : BoundaryFeature::Kind::arc,
                      p.feature, at, p.length};
    if (f.kind == BoundaryFeature::Kind::segment) {
      f.offset = p.from * edge_length_[p.feature];
    } else {
      // The piece's angle from o_{j−1}, where the vertex's whole arc starts: in [0, π) up to
      // rounding (a convex vertex's arc turns by less than π), so taken into (−π, π] — a piece
      // that starts at the arc's start a rounding error before it is at 0, not at 2π.
      const Vec2 o = outward_[(p.feature + n - 1) % n];
      f.offset = radius_ * std::remainder(p.from - std::atan2(o.y, o.x), 2 * M_PI);
    }
    f.notch = notch[k];
    features_.push_back(f);
    at += p.length;
  }
  length_ = at;
}

std::size_t OffsetBoundary::feature_of(BoundaryFeature::Kind kind, std::size_t index, double along) const {
  const std::size_t n = vertices_.size();
  const bool segment = kind == BoundaryFeature::Kind::segment;
  if (convex_) return segment ? 2 * index : (index == 0 ? 2 * n - 1 : 2 * index - 1);
  const double slack = 1e-9 * length_;
  for (std::size_t m = 0; m < features_.size(); ++m) {
    const BoundaryFeature& f = features_[m];
    if (f.kind == kind && f.index == index && along >= f.offset - slack && along <= f.offset + f.length + slack)
      return m;
  }
  throw InputError(std::string(segment ? "edge " : "vertex ") + std::to_string(index) +
                   ": a finger there is not on the finger locus (it would overlap the polygon, or lie in a pocket "
                   "closed at this radius)");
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
  local = std::clamp(local, 0.0, f.length) + f.offset;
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
