// The swept-region predicates (proofs/swept_translation.md), written once for any number type
// that models CollisionArithmetic; included by decide/swept_collision.hpp, not to be included
// alone.
#pragma once

#include <algorithm>

namespace regrasp {

namespace collision_detail {

// Folds a predicate's answer into a running one: `yes` wins, then `undecided`.
inline void fold(Truth& into, Truth t) {
  if (into == Truth::yes || t == Truth::yes) {
    into = Truth::yes;
  } else if (t == Truth::undecided) {
    into = Truth::undecided;
  }
}

// The region the simple polygon sweeps from p0 to p1 = p0 + D against the closed polygon `o`:
// the first contact puts a vertex of one on an edge of the other (proofs/swept_translation.md,
// claim 2), so they meet iff a vertex's path meets an edge of `o`, a vertex q of `o` lies in the
// region (q − tD in p0 for some t: the segment from q − D to q meets p0), or p0 meets `o`; the
// edges of p1 meeting `o` are a certain meeting too.
template <class Num, class Arith>
Truth swept_polygon_meets(const std::vector<Point<Num>>& p0, const std::vector<Point<Num>>& p1,
                          const std::vector<Point<Num>>& o, const Arith& a) {
  Truth out = Truth::no;
  const std::size_t n = p0.size(), m = o.size();
  for (std::size_t i = 0; i < n && out != Truth::yes; ++i)
    for (std::size_t j = 0; j < m && out != Truth::yes; ++j) {
      const Point<Num>& r = o[j];
      const Point<Num>& s = o[(j + 1) % m];
      fold(out, segments_meet(p0[i], p0[(i + 1) % n], r, s, a));
      fold(out, segments_meet(p1[i], p1[(i + 1) % n], r, s, a));
      fold(out, segments_meet(p0[i], p1[i], r, s, a));
    }
  const Point<Num> d{p1[0][0] - p0[0][0], p1[0][1] - p0[0][1]};
  for (std::size_t j = 0; j < m && out != Truth::yes; ++j) {
    const Point<Num> back{o[j][0] - d[0], o[j][1] - d[1]};
    fold(out, inside(o[j], p0, a));
    for (std::size_t i = 0; i < n && out != Truth::yes; ++i)
      fold(out, segments_meet(back, o[j], p0[i], p0[(i + 1) % n], a));
  }
  if (out != Truth::yes) fold(out, inside(p0[0], o, a));
  return out;
}

// The capsule a disc of squared radius r2 sweeps from centre c0 to c1 against the closed polygon
// `o`: they meet iff the segment c0c1 comes within r of `o`, i.e. meets it, or comes within r of
// an edge — an end of the segment within r of the edge, or an end of the edge within r of the
// segment.
template <class Num, class Arith>
Truth swept_disc_meets(const Point<Num>& c0, const Point<Num>& c1, const Num& r2, const std::vector<Point<Num>>& o,
                       const Arith& a) {
  Truth out = Truth::no;
  const std::size_t m = o.size();
  for (std::size_t j = 0; j < m && out != Truth::yes; ++j) {
    const Point<Num>& p = o[j];
    const Point<Num>& q = o[(j + 1) % m];
    fold(out, segments_meet(c0, c1, p, q, a));
    fold(out, disc_meets_segment(c0, r2, p, q, a));
    fold(out, disc_meets_segment(c1, r2, p, q, a));
    fold(out, disc_meets_segment(p, r2, c0, c1, a));
  }
  if (out != Truth::yes) fold(out, inside(c0, o, a));
  return out;
}

// The swept region inside the open rectangle: it lies in the convex hull of the ends' vertices
// (or discs), so both ends inside settle it, and an end outside is a collision at that end.
template <class Num, class Arith>
Truth swept_outside_bounds(const std::vector<const Point<Num>*>& ends, const Num& margin, const std::array<Num, 4>& box,
                           const Arith& a) {
  Truth out = Truth::no;
  for (const Point<Num>* p : ends) {
    const Truth in = strictly_inside(*p, margin, box, a);
    fold(out, in == Truth::no ? Truth::yes : in == Truth::yes ? Truth::no : Truth::undecided);
  }
  return out;
}

// A rigorous double box around the points, grown by `grow`.
template <class Num, class Arith>
std::array<double, 4> box_around(const std::vector<const Point<Num>*>& points, double grow, const Arith& a) {
  std::array<double, 4> box{1e308, 1e308, -1e308, -1e308};
  for (const Point<Num>* p : points) {
    const auto x = a.bounds((*p)[0]), y = a.bounds((*p)[1]);
    box = {std::min(box[0], x[0]), std::min(box[1], y[0]), std::max(box[2], x[1]), std::max(box[3], y[1])};
  }
  // Grown by r rounded up, then outward once more.
  return {std::nextafter(box[0] - grow, -1e308), std::nextafter(box[1] - grow, -1e308),
          std::nextafter(box[2] + grow, 1e308), std::nextafter(box[3] + grow, 1e308)};
}

}  // namespace collision_detail

template <class Num, class Arith>
requires CollisionArithmetic<Arith, Num> SweptPairs swept_collision(const BodyGeometry<Num>& at0,
                                                                    const BodyGeometry<Num>& at1,
                                                                    const Environment& env, const Arith& a,
                                                                    const std::array<bool, 5>& parts) {
  using namespace collision_detail;
  SweptPairs out(env.obstacles().size() + 1);
  for (auto& row : out) row.fill(Truth::undecided);
  // Each part's points at both ends: the polygon's vertices, or a disc's two centres.
  std::array<std::vector<const Point<Num>*>, 5> ends;
  for (std::size_t i = 0; i < at0.polygon.size(); ++i)
    ends[0].insert(ends[0].end(), {&at0.polygon[i], &at1.polygon[i]});
  for (int f = 0; f < 4; ++f) ends[f + 1] = {&at0.centres[f], &at1.centres[f]};
  const std::array<Num, 4> box = bounds_of<Num>(env, a);
  const Num zero = a.of(Rational(0));
  const double r_up = a.bounds(at0.radius)[1];
  for (int k = 0; k < 5; ++k) {
    if (!parts[k]) continue;
    out[0][k] = swept_outside_bounds(ends[k], k == 0 ? zero : at0.radius, box, a);
    const std::array<double, 4> reach = box_around(ends[k], k == 0 ? 0.0 : r_up, a);
    for (std::size_t j = 0; j < env.obstacles().size(); ++j) {
      const Obstacle& o = env.obstacles()[j];
      const auto& ob = o.box();
      if (reach[2] < ob[0] || ob[2] < reach[0] || reach[3] < ob[1] || ob[3] < reach[1]) {
        out[j + 1][k] = Truth::no;
        continue;
      }
      std::vector<Point<Num>> poly;
      for (const auto& v : o.exact_vertices()) poly.push_back({a.of(v.x), a.of(v.y)});
      out[j + 1][k] = k == 0 ? swept_polygon_meets(at0.polygon, at1.polygon, poly, a)
                             : swept_disc_meets(at0.centres[k - 1], at1.centres[k - 1], at0.squared_radius, poly, a);
    }
  }
  return out;
}

}  // namespace regrasp
