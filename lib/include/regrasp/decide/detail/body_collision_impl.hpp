// The body-collision predicates (proofs/body_collision.md), written once for any number type that
// models CollisionArithmetic; included by decide/body_collision.hpp, not to be included alone.
#pragma once

namespace regrasp {

namespace collision_detail {

template <class Num>
using Point = std::array<Num, 2>;
// A sign as an int for the comparisons and products below (−1, 0, +1), or kUndecided.
constexpr int kUndecided = static_cast<int>(Sign::undecided);
template <class Num, class Arith>
int sign(const Num& x, const Arith& a) {
  return static_cast<int>(a.sign(x));
}

template <class Num, class Arith>
int orient(const Point<Num>& p, const Point<Num>& q, const Point<Num>& r, const Arith& a) {
  return sign((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]), a);
}

// r lies in the closed axis box of p and q (for a point known to be on the line pq).
template <class Num, class Arith>
Truth within_box(const Point<Num>& p, const Point<Num>& q, const Point<Num>& r, const Arith& a) {
  for (int k = 0; k < 2; ++k) {
    const int s1 = sign(r[k] - p[k], a), s2 = sign(r[k] - q[k], a);
    if (s1 == kUndecided || s2 == kUndecided) return Truth::undecided;
    if (s1 * s2 > 0) return Truth::no;
  }
  return Truth::yes;
}

// Whether the closed segments pq and rs meet.
template <class Num, class Arith>
Truth segments_meet(const Point<Num>& p, const Point<Num>& q, const Point<Num>& r, const Point<Num>& s,
                    const Arith& a) {
  const int o1 = orient(p, q, r, a), o2 = orient(p, q, s, a), o3 = orient(r, s, p, a), o4 = orient(r, s, q, a);
  if (o1 == kUndecided || o2 == kUndecided || o3 == kUndecided || o4 == kUndecided) return Truth::undecided;
  if (o1 * o2 < 0 && o3 * o4 < 0) return Truth::yes;
  // Otherwise they can meet only where an end of one lies on the other.
  bool undecided = false;
  const std::array<std::pair<int, const Point<Num>*>, 4> ends{{{o1, &r}, {o2, &s}, {o3, &p}, {o4, &q}}};
  for (int k = 0; k < 4; ++k) {
    if (ends[k].first != 0) continue;
    const Truth t = k < 2 ? within_box(p, q, *ends[k].second, a) : within_box(r, s, *ends[k].second, a);
    if (t == Truth::yes) return Truth::yes;
    undecided |= t == Truth::undecided;
  }
  return undecided ? Truth::undecided : Truth::no;
}

// Whether point x lies in the closed polygon `poly` (any simple polygon; counter-clockwise),
// by the crossing number with a half-open rule; a point on an edge counts as inside.
template <class Num, class Arith>
Truth inside(const Point<Num>& x, const std::vector<Point<Num>>& poly, const Arith& a) {
  bool in = false;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point<Num>& p = poly[i];
    const Point<Num>& q = poly[(i + 1) % n];
    const int sp = sign(p[1] - x[1], a), sq = sign(q[1] - x[1], a);
    if (sp == kUndecided || sq == kUndecided) return Truth::undecided;
    const int o = orient(p, q, x, a);
    if (o == kUndecided) return Truth::undecided;
    if (o == 0) {
      const Truth on_edge = within_box(p, q, x, a);
      if (on_edge != Truth::no) return on_edge;
    }
    if ((sp > 0) != (sq > 0) && ((sq > 0) ? o > 0 : o < 0)) in = !in;
  }
  return in ? Truth::yes : Truth::no;
}

// Whether the closed disc (c, r) meets the closed segment pq: dist(c, pq)² ≤ r².
template <class Num, class Arith>
Truth disc_meets_segment(const Point<Num>& c, const Num& r2, const Point<Num>& p, const Point<Num>& q, const Arith& a) {
  const Num dx = q[0] - p[0], dy = q[1] - p[1], wx = c[0] - p[0], wy = c[1] - p[1];
  const Num u = wx * dx + wy * dy, dd = dx * dx + dy * dy;
  const int su = sign(u, a);
  if (su == kUndecided) return Truth::undecided;
  int s;
  if (su <= 0) {
    s = sign(wx * wx + wy * wy - r2, a);
  } else {
    const int sv = sign(u - dd, a);
    if (sv == kUndecided) return Truth::undecided;
    if (sv >= 0) {
      const Num ex = c[0] - q[0], ey = c[1] - q[1];
      s = sign(ex * ex + ey * ey - r2, a);
    } else {
      const Num cr = wx * dy - wy * dx;
      s = sign(cr * cr - r2 * dd, a);
    }
  }
  if (s == kUndecided) return Truth::undecided;
  return s <= 0 ? Truth::yes : Truth::no;
}

// Outcome of one part against one obstacle; a part stops at its first certain answer.
template <class Num, class Arith>
Truth disc_meets_polygon(const Point<Num>& c, const Num& r2, const std::vector<Point<Num>>& poly, const Arith& a) {
  bool undecided = false;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Truth t = disc_meets_segment(c, r2, poly[i], poly[(i + 1) % poly.size()], a);
    if (t == Truth::yes) return Truth::yes;
    undecided |= t == Truth::undecided;
  }
  const Truth in = inside(c, poly, a);
  if (in == Truth::yes) return Truth::yes;
  return undecided || in == Truth::undecided ? Truth::undecided : Truth::no;
}

// Whether p lies at least `margin` inside the open rectangle {xmin, ymin, xmax, ymax}, strictly.
template <class Num, class Arith>
Truth strictly_inside(const Point<Num>& p, const Num& margin, const std::array<Num, 4>& box, const Arith& a) {
  const int s[4] = {sign(p[0] - margin - box[0], a), sign(box[2] - p[0] - margin, a), sign(p[1] - margin - box[1], a),
                    sign(box[3] - p[1] - margin, a)};
  bool u = false;
  for (int v : s) {
    if (v == kUndecided)
      u = true;
    else if (v <= 0)
      return Truth::no;
  }
  return u ? Truth::undecided : Truth::yes;
}

template <class Num, class Arith>
std::array<Num, 4> bounds_of(const Environment& env, const Arith& a) {
  const auto& b = env.bounds();
  return {a.of(b.xmin), a.of(b.ymin), a.of(b.xmax), a.of(b.ymax)};
}

template <class Num, class Arith>
Truth polygons_meet(const std::vector<Point<Num>>& p, const std::vector<Point<Num>>& q, const Arith& a) {
  bool undecided = false;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = 0; j < q.size(); ++j) {
      const Truth t = segments_meet(p[i], p[(i + 1) % p.size()], q[j], q[(j + 1) % q.size()], a);
      if (t == Truth::yes) return Truth::yes;
      undecided |= t == Truth::undecided;
    }
  // No edges meet: they meet only if one lies inside the other.
  for (const Truth t : {inside(p[0], q, a), inside(q[0], p, a)}) {
    if (t == Truth::yes) return Truth::yes;
    undecided |= t == Truth::undecided;
  }
  return undecided ? Truth::undecided : Truth::no;
}

}  // namespace collision_detail

template <class Num, class Arith>
requires CollisionArithmetic<Arith, Num> CollisionAnswer body_collision(const BodyGeometry<Num>& body,
                                                                        const Environment& env, const Arith& a) {
  using namespace collision_detail;
  bool undecided = false;
  CollisionAnswer hit;
  hit.clearance = Clearance::collides;
  auto found = [&](int obstacle, int part) {
    hit.obstacle = obstacle, hit.part = part;
    return hit;
  };
  // The boundary: every vertex strictly inside the rectangle, every disc too.
  const std::array<Num, 4> box = bounds_of<Num>(env, a);
  const Num zero = a.of(Rational(0));
  for (const auto& v : body.polygon) {
    const Truth t = strictly_inside(v, zero, box, a);
    if (t == Truth::no) return found(-1, -1);
    undecided |= t == Truth::undecided;
  }
  for (int f = 0; f < 4; ++f) {
    const Truth t = strictly_inside(body.centres[f], body.radius, box, a);
    if (t == Truth::no) return found(-1, f);
    undecided |= t == Truth::undecided;
  }
  // Rigorous double boxes: a part whose box is strictly apart from an obstacle's cannot meet it.
  auto box_of = [&](const Point<Num>& p, double grow) {
    const auto x = a.bounds(p[0]), y = a.bounds(p[1]);
    return std::array<double, 4>{x[0] - grow, y[0] - grow, x[1] + grow, y[1] + grow};
  };
  auto apart = [](const std::array<double, 4>& u, const std::array<double, 4>& v) {
    return u[2] < v[0] || v[2] < u[0] || u[3] < v[1] || v[3] < u[1];
  };
  std::array<double, 4> polygon_box = box_of(body.polygon[0], 0);
  for (const auto& v : body.polygon) {
    const auto bx = box_of(v, 0);
    polygon_box = {std::min(polygon_box[0], bx[0]), std::min(polygon_box[1], bx[1]), std::max(polygon_box[2], bx[2]),
                   std::max(polygon_box[3], bx[3])};
  }
  const double r_up = a.bounds(body.radius)[1];
  std::array<std::array<double, 4>, 4> disc_box;
  for (int f = 0; f < 4; ++f) {
    // Growing by r rounded up, then outward once more: a box that holds the disc.
    auto bx = box_of(body.centres[f], r_up);
    bx = {std::nextafter(bx[0], -1e308), std::nextafter(bx[1], -1e308), std::nextafter(bx[2], 1e308),
          std::nextafter(bx[3], 1e308)};
    disc_box[f] = bx;
  }
  for (std::size_t k = 0; k < env.obstacles().size(); ++k) {
    const Obstacle& o = env.obstacles()[k];
    const bool near_polygon = !apart(polygon_box, o.box());
    bool near_disc = false;
    for (const auto& bx : disc_box) near_disc |= !apart(bx, o.box());
    if (!near_polygon && !near_disc) continue;
    std::vector<Point<Num>> poly;
    for (const auto& v : o.exact_vertices()) poly.push_back({a.of(v.x), a.of(v.y)});
    if (near_polygon) {
      const Truth t = polygons_meet(body.polygon, poly, a);
      if (t == Truth::yes) return found(static_cast<int>(k), -1);
      undecided |= t == Truth::undecided;
    }
    for (int f = 0; f < 4; ++f) {
      if (apart(disc_box[f], o.box())) continue;
      const Truth t = disc_meets_polygon(body.centres[f], body.squared_radius, poly, a);
      if (t == Truth::yes) return found(static_cast<int>(k), f);
      undecided |= t == Truth::undecided;
    }
  }
  CollisionAnswer out;
  out.clearance = undecided ? Clearance::undecided : Clearance::free;
  return out;
}

}  // namespace regrasp
