// Grasps of exact contacts on a simple polygon that is not convex (docs/model.md §2's note on
// simple polygons, §3 with every contact): each finger placed from its own data — an edge's foot,
// a convex vertex with a direction, or a notch between two features, its centre solved here from
// the two offsets — its disc checked clear of every other edge, and the answer's claims checked:
// four single contacts by the cofactor rule as on a convex polygon, more (a finger at a notch)
// by this file's own positive-span test; and each finger's centre on this checker's own finger
// locus (finger_locus.cpp), not in a pocket closed at the radius. Part of the independent
// re-checker (recheck.hpp).
#include <algorithm>
#include <functional>
#include <stdexcept>

#include "recheck_parts.hpp"

namespace recheck::detail {
namespace {

// One contact of a finger: the point, the unit inward normal (from the centre to the point, over
// r), and which feature it is on.
struct Touch {
  Point point, normal;
  Feature feature;
};

struct Placed {
  Point centre;
  std::vector<Touch> touches;  // in Γ's order at a notch: the piece before it first
};

class Geometry {
 public:
  Geometry(const Query& q, long prec) : q_(q), prec_(prec), r_(root(Iv::of(squared_radius(q), prec))) {
    for (const auto& v : q.vertices) v_.push_back({Iv::of(v[0], prec), Iv::of(v[1], prec)});
    const std::size_t n = v_.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Point e = minus(v_[(i + 1) % n], v_[i]);
      const Iv len = root(dot(e, e));
      e_.push_back(e);
      out_.push_back({e.y / len, -e.x / len});
    }
  }
  const Iv& r() const { return r_; }
  std::size_t n() const { return v_.size(); }
  long prec() const { return prec_; }
  const Point& vertex(std::size_t j) const { return v_[j]; }

  // Whether vertex j is convex (a left turn), exactly.
  bool convex(std::size_t j) const { return convex_vertex(q_.vertices, j); }

  // A finger on edge i at λ, or at vertex j with outward direction d.
  Touch on_edge(std::size_t i, const Q& lambda) const {
    const Point p = plus(v_[i], scaled(Iv::of(lambda, prec_), e_[i]));
    return {p, {-out_[i].x, -out_[i].y}, {true, i}};
  }
  Touch at_vertex(std::size_t j, const Q& dx, const Q& dy) const {
    const Point d{Iv::of(dx, prec_), Iv::of(dy, prec_)};
    const Iv len = root(dot(d, d));
    return {v_[j], {-(d.x / len), -(d.y / len)}, {false, j}};
  }
  Point centre_of(const Touch& t) const { return minus(t.point, scaled(r_, t.normal)); }

  // The squared distance from x to edge k, enclosed.
  Iv squared_distance(const Point& x, std::size_t k) const { return squared_distance_to_segment(x, v_[k], e_[k]); }

  // The edges a contact on `f` is exactly r from without another contact (proofs' own-edge
  // rule): its edge, and a neighbour across a convex vertex it ends at; an arc's two edges.
  bool own(const Feature& f, std::size_t k) const {
    const std::size_t n = this->n();
    if (!f.edge) return k == f.index || k == (f.index + n - 1) % n;
    return k == f.index || (k == (f.index + n - 1) % n && convex(f.index)) ||
           (k == (f.index + 1) % n && convex((f.index + 1) % n));
  }

  // 1: the disc about c is certainly clear of every edge but its own features' (farther than r);
  // −1: it certainly overlaps one; 2: not settled.
  int clear(const Point& c, const std::vector<Touch>& touches) const {
    const Iv r2 = r_ * r_;
    int out = 1;
    for (std::size_t k = 0; k < n(); ++k) {
      if (std::any_of(touches.begin(), touches.end(), [&](const Touch& t) { return own(t.feature, k); })) continue;
      const int s = (squared_distance(c, k) - r2).sign();
      if (s == -1) return -1;
      if (s != 1) out = 2;
    }
    return out;
  }

  // The notch between features a and b: the centres r from both (an offset line's and a circle's
  // points), of which exactly one must have its disc clear of the other edges; its two contacts
  // in Γ's order (the finger locus turns clockwise at a notch: the tangent before crossed with the
  // tangent after is negative). Throws where this cannot be settled.
  Placed notch(const Feature& a, const Feature& b) const {
    std::vector<Placed> found;
    for (const Point& c : candidates(a, b)) {
      Placed p{c, {touch_at(a, c), touch_at(b, c)}};
      if (!touches_its_feature(p.touches[0], c) || !touches_its_feature(p.touches[1], c)) continue;
      const int s = clear(c, p.touches);
      if (s == 2) throw std::runtime_error("a notch candidate's clearance is not settled");
      if (s == 1) found.push_back(std::move(p));
    }
    if (found.size() != 1) throw std::runtime_error("the notch is not one point clear of the polygon");
    Placed p = found.front();
    const int turn = cross(tangent(p.touches[0].feature, p.centre), tangent(p.touches[1].feature, p.centre)).sign();
    if (turn == 1) std::swap(p.touches[0], p.touches[1]);
    if (turn != 1 && turn != -1) throw std::runtime_error("the notch's order on the finger locus is not settled");
    return p;
  }

 private:
  // Points r from both features.
  std::vector<Point> candidates(const Feature& a, const Feature& b) const {
    if (a.edge && b.edge) {
      // o_a·x = o_a·v_a + r, o_b·x = o_b·v_b + r.
      const Point &oa = out_[a.index], &ob = out_[b.index];
      const Iv ca = dot(oa, v_[a.index]) + r_, cb = dot(ob, v_[b.index]) + r_, det = cross(oa, ob);
      if (det.sign() == 2 || det.sign() == 0) throw std::runtime_error("parallel offsets");
      return {{(ca * ob.y - cb * oa.y) / det, (oa.x * cb - ob.x * ca) / det}};
    }
    if (!a.edge && !b.edge) return circles(v_[a.index], v_[b.index]);
    const Feature& line = a.edge ? a : b;
    const Feature& arc = a.edge ? b : a;
    return line_and_circle(out_[line.index], dot(out_[line.index], v_[line.index]) + r_, v_[arc.index]);
  }
  std::vector<Point> circles(const Point& p, const Point& w) const {
    const Point d = minus(w, p);
    const Iv dd = dot(d, d), h2 = r_ * r_ - dd / Iv::of(Q(4), prec_);
    if (h2.sign() != 1) throw std::runtime_error("the two arcs' circles do not cross certainly");
    const Iv k = root(h2 / dd);
    const Point m = plus(p, scaled(Iv::of(Q(1, 2), prec_), d)), perp{-(k * d.y), k * d.x};
    return {plus(m, perp), minus(m, perp)};
  }
  std::vector<Point> line_and_circle(const Point& o, const Iv& c, const Point& w) const {
    // x = w + s o + u o⊥ with s = c − o·w; |x − w| = r gives u = ±√(r² − s²).
    const Iv s = c - dot(o, w), h2 = r_ * r_ - s * s;
    if (h2.sign() != 1) throw std::runtime_error("the offset line and the arc's circle do not cross certainly");
    const Iv u = root(h2);
    const Point foot = plus(w, scaled(s, o)), perp{-o.y, o.x};
    return {plus(foot, scaled(u, perp)), minus(foot, scaled(u, perp))};
  }
  Touch touch_at(const Feature& f, const Point& c) const {
    if (f.edge) return {minus(c, scaled(r_, out_[f.index])), {-out_[f.index].x, -out_[f.index].y}, f};
    const Point d = minus(v_[f.index], c);
    return {v_[f.index], {d.x / r_, d.y / r_}, f};
  }
  // The contact lies on its feature: an edge's foot within the edge, a vertex's direction in its
  // normal cone (certainly).
  bool touches_its_feature(const Touch& t, const Point& c) const {
    const std::size_t i = t.feature.index, n = this->n();
    if (t.feature.edge) {
      const Iv along = dot(minus(t.point, v_[i]), e_[i]);
      return along.sign() == 1 && (along - dot(e_[i], e_[i])).sign() == -1;
    }
    const Point u = minus(c, v_[i]);
    return convex(i) && cross(out_[(i + n - 1) % n], u).sign() == 1 && cross(u, out_[i]).sign() == 1;
  }
  Point tangent(const Feature& f, const Point& c) const {
    if (f.edge) return e_[f.index];
    const Point u = minus(c, v_[f.index]);
    return {-u.y, u.x};
  }

  const Query& q_;
  long prec_;
  Iv r_;
  std::vector<Point> v_, e_, out_;
};

// The wrench of a contact (unit inward normal n at point p): (n, p × n).
std::array<Iv, 3> wrench(const Touch& t) {
  return {t.normal.x, t.normal.y, t.point.x * t.normal.y - t.point.y * t.normal.x};
}
std::array<Iv, 3> cross3(const std::array<Iv, 3>& a, const std::array<Iv, 3>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Iv dot3(const std::array<Iv, 3>& a, const std::array<Iv, 3>& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// The answer's form-closure and feasibility claims against the placed fingers.
std::string check_claims(const std::vector<Placed>& f, const Geometry& g, const json& a) {
  std::vector<std::array<Iv, 3>> w;
  std::vector<int> contacts;
  for (const Placed& p : f) {
    for (const Touch& t : p.touches) w.push_back(wrench(t));
    contacts.push_back(static_cast<int>(p.touches.size()));
  }
  if (a.contains("contacts") && a["contacts"].get<std::vector<int>>() != contacts) return "the contact counts differ";
  const json fc = a.value("form_closure", json()), feasible = a.value("feasible", json());
  const int span = positive_span(w);
  if (fc == true && span == 0) return "form closure is not certain";
  if (fc == true && span == 2) return "cannot re-check: the positive span is not settled here";
  if (fc == false) {
    if (!a.contains("separating_pair")) return "no separating pair is named";
    const int s = separates(w, a["separating_pair"].get<std::array<int, 2>>());
    if (s == 0) return "the separating pair does not separate";
    if (s == 2) return "cannot re-check: the separating pair's sides are not settled here";
  }
  const Iv four_r2 = Iv::of(Q(4), g.prec()) * g.r() * g.r();
  bool apart = true, overlap = false;
  for (const auto& pair : kPairs) {
    const Point d = minus(f[pair[0]].centre, f[pair[1]].centre);
    const int s = (dot(d, d) - four_r2).sign();
    apart = apart && s == 1, overlap = overlap || s == -1 || s == 0;
  }
  if (feasible == true && !apart) return "a pair is not certainly apart";
  if (feasible == false && !overlap) return "no pair is certainly within 2r";
  const std::string verdict = a.at("verdict");
  if (verdict == "valid" && !(fc == true && feasible == true)) return "valid without both conditions";
  if (verdict == "invalid" && !(fc == false || feasible == false)) return "invalid without a failing condition";
  return "";
}

}  // namespace

namespace {

// Whether some four of W have their four cofactors (docs/model.md §3, expanded along the torque
// column) certainly of one strict sign: those four positively span (§3's rule), and so does W.
// It settles what the pair test below cannot where a pair's cross product may vanish (two
// wrenches that become opposite somewhere within the enclosures).
bool four_span(const std::vector<std::array<Iv, 3>>& w) {
  const std::size_t m = w.size();
  auto det = [&](std::size_t a, std::size_t b, std::size_t c) { return dot3(w[a], cross3(w[b], w[c])); };
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a + 1; b < m; ++b)
      for (std::size_t c = b + 1; c < m; ++c)
        for (std::size_t d = c + 1; d < m; ++d) {
          const std::array<int, 4> sign{det(b, c, d).sign(), -det(a, c, d).sign(), det(a, b, d).sign(),
                                        -det(a, b, c).sign()};
          if ((sign[0] == 1 || sign[0] == -1) &&
              std::all_of(sign.begin(), sign.end(), [&](int x) { return x == sign[0]; }))
            return true;
        }
  return false;
}

}  // namespace

// Positive span of W, certified: W spans the space (some triple's determinant certainly non-zero)
// and for every pair whose cross product h is certainly non-zero some wrench lies certainly on each
// side of the plane h⊥. Sound: were the cone of W not the whole space, it would be full-dimensional
// (W spans) with a facet, whose plane holds two independent wrenches of W and has all of W on one
// side. Else four of W by §3's rule (four_span). 1: spans; 0: some pair certainly separates (all
// others certainly on one side); 2: not settled.
int positive_span(const std::vector<std::array<Iv, 3>>& w) {
  const std::size_t m = w.size();
  bool spans = false, settled = true;
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = i + 1; j < m; ++j) {
      const std::array<Iv, 3> h = cross3(w[i], w[j]);
      const int length = dot3(h, h).sign();
      bool above = false, below = false, unsure = false;
      for (std::size_t k = 0; k < m; ++k) {
        if (k == i || k == j) continue;
        const int s = dot3(h, w[k]).sign();
        above = above || s == 1, below = below || s == -1, unsure = unsure || s == 2 || s == 0;
        spans = spans || s == 1 || s == -1;
      }
      if (length != 1) {
        settled = settled && length != 2;
        continue;
      }
      if (!unsure && (!above || !below)) return 0;
      if (!(above && below)) settled = false;
    }
  return (spans && settled) || four_span(w) ? 1 : 2;
}

// Whether a separating pair (wrench indices numbered finger by finger, a notch's contacts in Γ's
// order) has every other wrench on one side of its plane or on it: 1 certainly (each certainly
// on the side), 0 certainly not (two certainly on opposite sides), 2 not settled (some may lie
// on the plane, as wrenches at one contact point do: they span a plane with any two of them).
int separates(const std::vector<std::array<Iv, 3>>& w, const std::array<int, 2>& pair) {
  const auto i = static_cast<std::size_t>(pair[0]), j = static_cast<std::size_t>(pair[1]);
  if (i >= w.size() || j >= w.size() || i == j) return 0;
  const std::array<Iv, 3> h = cross3(w[i], w[j]);
  bool above = false, below = false, unsure = false;
  for (std::size_t k = 0; k < w.size(); ++k) {
    if (k == i || k == j) continue;
    const int s = dot3(h, w[k]).sign();
    above = above || s == 1, below = below || s == -1, unsure = unsure || s == 2;
  }
  if (above && below) return 0;
  return unsure ? 2 : 1;
}

std::string check_simple_grasp(const Query& q, const json& a, long prec,
                               const std::function<std::string()>& four_contacts) {
  if (a.at("verdict") == "degenerate") return "";
  const Geometry g(q, prec);
  const Locus locus(q.vertices, squared_radius(q), prec);
  std::vector<Placed> f;
  for (int i = 0; i < 4; ++i) {
    const Finger& x = q.grasp[i];
    if (x.kind == Finger::Kind::notch) {
      f.push_back(g.notch(x.notch[0], x.notch[1]));
    } else {
      const Touch t = x.kind == Finger::Kind::edge ? g.on_edge(x.index, x.lambda) : g.at_vertex(x.index, x.dx, x.dy);
      if (!t.feature.edge && !g.convex(t.feature.index))
        return "finger " + std::to_string(i) + " is at a reflex vertex";
      f.push_back({g.centre_of(t), {t}});
    }
    const int clear = g.clear(f.back().centre, f.back().touches);
    if (clear == -1) return "finger " + std::to_string(i) + "'s disc overlaps the polygon, yet the answer is a verdict";
    if (clear == 2) return "cannot re-check: finger " + std::to_string(i) + "'s clearance is not settled";
    // Clear, and on Γ: not in a pocket closed at the radius (docs/model.md §2's note: an input error).
    const int on = locus.holds(x);
    if (on == 0) return "finger " + std::to_string(i) + " is not on the finger locus, yet the answer is a verdict";
    if (on == 2) return "cannot re-check: whether finger " + std::to_string(i) + " is on the finger locus";
  }
  // Four single contacts: the convex polygon's checks hold as they are (the cofactor rule, the
  // exact zeros in rationals).
  if (std::all_of(f.begin(), f.end(), [](const Placed& p) { return p.touches.size() == 1; })) return four_contacts();
  return check_claims(f, g, a);
}

}  // namespace recheck::detail
