// The re-checker's own parts (recheck.hpp says what it is): the types and functions its files
// share, written from docs/model.md alone. Nothing outside tests/recheck/ includes this header,
// and it includes no regrasp header.
#pragma once

#include <mpfi.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "recheck.hpp"

namespace recheck::detail {

using nlohmann::json;

// One finger's part in one stage.
enum class Role { moving, at_start, at_end };

// ---- MPFI intervals and the offset boundary (docs/model.md §2) ----

class Iv {
 public:
  explicit Iv(long prec) { mpfi_init2(x_, prec); }
  Iv(const Iv& o) {
    mpfi_init2(x_, mpfi_get_prec(o.x_));
    mpfi_set(x_, o.x_);
  }
  Iv& operator=(const Iv& o) {
    mpfi_set_prec(x_, mpfi_get_prec(o.x_));
    mpfi_set(x_, o.x_);
    return *this;
  }
  ~Iv() { mpfi_clear(x_); }
  mpfi_ptr p() { return x_; }
  mpfi_srcptr p() const { return x_; }
  long prec() const { return static_cast<long>(mpfi_get_prec(x_)); }
  static Iv of(const Q& q, long prec) {
    Iv r(prec);
    mpfi_set_q(r.x_, q.get_mpq_t());
    return r;
  }
  static Iv range(const Q& a, const Q& b, long prec) {
    Iv r(prec);
    mpfi_interv_q(r.x_, a.get_mpq_t(), b.get_mpq_t());
    return r;
  }
  // The sign it certifies: +1, −1, 0 for exactly [0, 0], 2 when it holds zero and more.
  int sign() const {
    if (mpfi_is_strictly_pos(x_) > 0) return 1;
    if (mpfi_is_strictly_neg(x_) > 0) return -1;
    return mpfi_is_zero(x_) > 0 ? 0 : 2;
  }

 private:
  mpfi_t x_;
};

inline Iv operator+(const Iv& a, const Iv& b) {
  Iv r(a.prec());
  mpfi_add(r.p(), a.p(), b.p());
  return r;
}

inline Iv operator-(const Iv& a, const Iv& b) {
  Iv r(a.prec());
  mpfi_sub(r.p(), a.p(), b.p());
  return r;
}

inline Iv operator*(const Iv& a, const Iv& b) {
  Iv r(a.prec());
  mpfi_mul(r.p(), a.p(), b.p());
  return r;
}

inline Iv operator/(const Iv& a, const Iv& b) {
  Iv r(a.prec());
  mpfi_div(r.p(), a.p(), b.p());
  return r;
}

inline Iv operator-(const Iv& a) {
  Iv r(a.prec());
  mpfi_neg(r.p(), a.p());
  return r;
}

inline Iv join(const Iv& a, const Iv& b) {
  Iv r(a.prec());
  mpfi_union(r.p(), a.p(), b.p());
  return r;
}

inline Iv root(const Iv& a) {
  Iv r(a.prec());
  mpfi_sqrt(r.p(), a.p());
  return r;
}

struct Point {
  Iv x, y;
};

inline Iv dot(const Point& a, const Point& b) { return a.x * b.x + a.y * b.y; }
inline Iv cross(const Point& a, const Point& b) { return a.x * b.y - a.y * b.x; }
inline Point minus(const Point& a, const Point& b) { return {a.x - b.x, a.y - b.y}; }
inline Point plus(const Point& a, const Point& b) { return {a.x + b.x, a.y + b.y}; }
inline Point scaled(const Iv& k, const Point& a) { return {k * a.x, k * a.y}; }

// ---- Travels (docs/model.md §6) ----

// One leg of a route between exact contacts: edge `index` from λ = l0 to l1, or the arc at
// vertex `index` with outward directions from d0 to d1 (unnormalised).
struct Leg {
  bool arc = false;
  std::size_t index = 0;
  Q l0, l1;
  std::array<Q, 2> d0, d1;
  // On a simple polygon's Γ (locus_route.cpp): an end at a notch names the piece before that
  // notch in Γ's order (−1: no notch there). Its λ, or its unit direction on an arc, is
  // algebraic: enclosed in `notch_lambda` or `notch_direction`, l0/l1 or d0/d1 then unused.
  std::array<long, 2> notch{-1, -1};
  std::array<std::optional<Iv>, 2> notch_lambda;
  std::array<std::optional<Point>, 2> notch_direction;
  static Leg of(bool arc, std::size_t index, const Q& l0, const Q& l1, const std::array<Q, 2>& d0,
                const std::array<Q, 2>& d1) {
    Leg l;
    l.arc = arc, l.index = index, l.l0 = l0, l.l1 = l1, l.d0 = d0, l.d1 = d1;
    return l;
  }
  // Whether both ends are rational (no notch): every state at a rational instant is then exact.
  bool exact() const { return notch[0] < 0 && notch[1] < 0; }
  // The same leg passed the other way.
  Leg reversed() const {
    Leg r = *this;
    std::swap(r.l0, r.l1), std::swap(r.d0, r.d1), std::swap(r.notch[0], r.notch[1]);
    std::swap(r.notch_lambda[0], r.notch_lambda[1]), std::swap(r.notch_direction[0], r.notch_direction[1]);
    return r;
  }
};

struct Travel {
  Finger start, end;
  Q a, delta;  // the parameter (or λ) at t = 0 and its change
  bool stands = false;
  std::vector<Leg> legs;  // between exact contacts not on one edge: the route, leg k in [k/m, (k+1)/m]
  bool exact_legs() const {
    return std::all_of(legs.begin(), legs.end(), [](const Leg& l) { return l.exact(); });
  }
};

// ---- Geometry in intervals ----

// The angle in [0, π] whose cosine is c, c first clipped to [−1, 1] (rounding may push a cosine
// of unit vectors past either end).
inline Iv arccos(Iv c) {
  Iv unit(c.prec()), out(c.prec());
  mpfi_interv_si(unit.p(), -1, 1);
  mpfi_intersect(c.p(), c.p(), unit.p());
  mpfi_acos(out.p(), c.p());
  return out;
}

// The squared distance from x to the segment from a to a + d, enclosed: to an end, or to the
// line, as x's foot falls; near an end, an enclosure holding all three.
inline Iv squared_distance_to_segment(const Point& x, const Point& a, const Point& d) {
  const Point f = minus(x, a), g = minus(f, d);
  const Iv along = dot(f, d), dd = dot(d, d), c = cross(f, d);
  if (along.sign() == -1) return dot(f, f);
  if ((along - dd).sign() == 1) return dot(g, g);
  if (along.sign() == 1 && (along - dd).sign() == -1) return c * c / dd;
  return join(join(dot(f, f), dot(g, g)), c * c / dd);
}

// One finger's state enclosed: contact, inward unit normal, centre; the edge when it is certainly
// on one segment, with that edge's direction exactly (for exact zeros, below).
struct State {
  Point contact, normal, centre;
  int segment = -1;
  std::optional<std::array<Q, 2>> exact_normal;  // a positive multiple of the normal, exactly
  // At a notch of a simple polygon's Γ (its origin's, at s = 0): `before`, a finger exactly there,
  // its contacts (point, inward normal) on the piece before the notch, which come before
  // `contact` in Γ's order; `in_range`, parameters from s = 0 on, the finger there at one end of
  // the range (its contact on the piece after, a subset of its two, suffices to prove a state).
  struct AtNotch {
    std::vector<std::pair<Point, Point>> before;
    bool in_range = false;
  } notch;
};

// Positive span of wrenches (n_x, n_y, p × n) (simple_grasps.cpp): 1 certainly, 0 certainly not,
// 2 not settled; and whether a pair of them (indices into w) separates the rest: 1 certainly, 0
// certainly not, 2 not settled.
using Wrench = std::array<Iv, 3>;
int positive_span(const std::vector<Wrench>& w);
int separates(const std::vector<Wrench>& w, const std::array<int, 2>& pair);

inline Point join(const Point& a, const Point& b) { return {join(a.x, b.x), join(a.y, b.y)}; }

// ---- The finger locus Γ of a simple polygon (finger_locus.cpp) ----

// One piece of Γ: a stretch of the offset segment of edge i (λ from `from` to `to`) or of the arc
// about convex vertex j (angles from o_{j−1}), where it starts along Γ and its length.
struct LocusPiece {
  Feature feature;
  Iv from = Iv(53), to = Iv(53);
  bool from_end = false, to_end = false;  // `from` (`to`) is the feature's own end, exactly
  Iv start = Iv(53), length = Iv(53);
  bool notch_after = false;  // Γ turns at a notch where this piece ends
};

class Locus {
 public:
  // Γ of the counter-clockwise simple polygon with these vertices, r² = r2; throws
  // std::runtime_error where the enclosures at `prec` bits cannot settle it.
  Locus(const std::vector<std::array<Q, 2>>& vertices, const Q& r2, long prec);
  // The states of the parameters in [lo, hi] ⊂ [0, 1], one enclosure per run of pieces between
  // notches that they meet: a finger there is on one of them, or at a notch between two.
  std::vector<State> sides(const Q& lo, const Q& hi) const;
  const std::vector<LocusPiece>& pieces() const { return pieces_; }
  const Iv& length() const { return length_; }
  std::size_t notches() const;
  // Whether Γ holds the centre of a contact on edge i at λ, or at vertex j with outward direction
  // d: 1 certainly (within a piece's range, its ends' enclosures included), 0 certainly not (in a
  // closed pocket, or past its piece), 2 not settled.
  int holds_edge(std::size_t i, const Q& lambda) const;
  int holds_vertex(std::size_t j, const Q& dx, const Q& dy) const;
  // The same for an exact contact of any kind (a notch: whether Γ has that notch).
  int holds(const Finger& f) const;
  // Whether Γ has a notch between features a and b (either order).
  bool has_notch(const Feature& a, const Feature& b) const;
  // The piece before Γ's one notch between features a and b (either order); throws when there is
  // not exactly one.
  std::size_t notch_between(const Feature& a, const Feature& b) const;
  // A finger at the notch after piece p: its contact on piece p first (`notch.before`), then the
  // one on the next piece.
  State at_notch(std::size_t p) const;
  // The route from exact contact a to exact contact b along Γ the shorter way round
  // (locus_route.cpp; docs/model.md §6, "On a simple polygon"): one leg per piece passed, none
  // when a and b are one place. Throws where the enclosures cannot settle it.
  std::vector<Leg> route(const Finger& a, const Finger& b) const;
  // Whether the exact contact f (edge, vertex or notch) lies on Γ certainly away from every notch
  // but its own; throws otherwise (a contact beside a notch, or on no piece).
  void place(const Finger& f) const;

  // The outward unit direction on arc j at angle φ from o_{j−1}, and the angle of direction d
  // there (d within the arc's cone).
  Point direction(std::size_t j, const Iv& phi) const;
  Iv angle(std::size_t j, const Q& dx, const Q& dy) const;
  const Iv& edge_length(std::size_t i) const;
  const Iv& radius() const;
  const std::vector<std::array<Q, 2>>& vertices() const;

 private:
  class Builder;
  State on_piece(std::size_t k, const Iv& along) const;
  std::shared_ptr<const Builder> builder_;
  std::vector<LocusPiece> pieces_;
  Iv length_;
};

// ---- Routes between exact contacts (docs/model.md §6, "passing vertices") ----

using Vec = std::array<Q, 2>;
inline Q cross(const Vec& a, const Vec& b) { return a[0] * b[1] - a[1] * b[0]; }

inline Q dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1]; }

// Whether vertex j of the polygon turns left (is convex), exactly.
inline bool convex_vertex(const std::vector<std::array<Q, 2>>& v, std::size_t j) {
  const std::size_t n = v.size();
  const auto &a = v[(j + n - 1) % n], &b = v[j], &c = v[(j + 1) % n];
  return sgn(Q((b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]))) > 0;
}

// A place on the boundary: piece 2i is edge i (at λ), piece 2i + 1 the arc at vertex i + 1 (at
// an outward direction).
struct Place {
  std::size_t piece = 0;
  Q lambda;
  Vec d;
};

// One exact contact's wrench (inward normal −u unnormalised, torque c × n), contact point and
// outward direction u.
struct ContactRow {
  Q fx, fy, torque;
  std::array<Q, 2> contact, outward;
};

// ---- One stage's conditions over [t0, t1] (docs/model.md §3, §4) ----

constexpr std::array<std::array<int, 2>, 6> kPairs{{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}};

struct Conditions {
  std::array<int, 10> sign{};  // +1, −1, 0 (exactly zero), 2 (not settled)
  std::array<std::optional<Iv>, 10> value;
  // Every moving finger certainly on one segment over the range: each cofactor is then affine
  // in t (proofs/affine_cofactors.md), so the strict sign its two ends share holds throughout.
  bool affine_cofactors = false;
  // Every choice of side for the fingers that may be at a notch of a simple polygon's Γ over the
  // range (docs/model.md §8: each such finger on the piece before the notch or after it); one
  // entry, sign[0..3], where no finger may be at one.
  struct Choice {
    std::array<int, 4> sign{};  // the four cofactors' signs, each finger touching once
    // With a finger exactly at a notch (touching twice): every contact's wrench, finger by finger
    // in Γ's order, and their positive span (positive_span's answer); sign is then unused.
    bool at_notch = false;
    std::vector<Wrench> wrenches;
    std::array<int, 4> contacts{1, 1, 1, 1};
    int span = 2;
  };
  std::vector<Choice> choices;
  bool notch_in_range = false;  // some finger is at the origin's notch at one end of the range
  // Whether the range has one choice and no finger at a notch: the cofactors are then continuous
  // over it and `sign` is theirs.
  bool single() const { return choices.size() == 1 && !choices.front().at_notch && !notch_in_range; }
};

class Boundary;

// reading.cpp
Q parse_text(const std::string& text);
Q number(const json& v);
std::optional<Order> order_of(const json& v);

// motions.cpp
bool is_contact(const Finger& f);
// The fingers' travels; on a simple polygon (its Γ given) every move between exact contacts is
// a route along Γ (locus_route.cpp).
std::array<Travel, 4> travels(const Query& q, const Locus* locus);
std::array<Role, 4> roles(const Query& q, const std::optional<Order>& order, int stage);
Q squared_radius(const Query& q);
bool roots_sum_to_zero(const std::vector<std::pair<Q, Q>>& terms);
std::vector<Leg> route(const Query& q, const Finger& a, const Finger& b);
std::pair<Vec, Vec> on_leg(const Query& q, const Leg& l, const Q& tau);
std::size_t leg_at(std::size_t m, const Q& t, Q& tau);

// simple_grasps.cpp
// A grasp of exact contacts on a simple polygon that is not convex (recheck.hpp); four single
// contacts are then checked by `four_contacts`, the convex polygon's grasp check.
std::string check_simple_grasp(const Query& q, const json& answer, long prec,
                               const std::function<std::string()>& four_contacts);

// conditions.cpp
// The exact contacts' rows at t (every leg involved exact).
std::array<ContactRow, 4> contact_rows(const Query& q, const std::array<Travel, 4>& tr,
                                       const std::optional<Order>& order, int stage, const Q& t);
Conditions conditions(const Query& q, const Boundary& b, const std::optional<Order>& order, int stage, const Q& t0,
                      const Q& t1);

class Boundary {
 public:
  Boundary(const Query& q, long prec) : prec_(prec), r_(root(Iv::of(squared_radius(q), prec))), length_(prec) {
    n_ = q.vertices.size();
    // Coordinates about the vertices' centroid: no cofactor depends on the moment centre, and a
    // near one keeps a small polygon far from the origin from magnifying the normals' errors.
    Q cx = 0, cy = 0;
    for (const auto& v : q.vertices) cx += v[0], cy += v[1];
    cx /= static_cast<long>(n_), cy /= static_cast<long>(n_);
    for (const auto& v : q.vertices) {
      exact_.push_back({v[0] - cx, v[1] - cy});
      v_.push_back({Iv::of(exact_.back()[0], prec), Iv::of(exact_.back()[1], prec)});
    }
    if (!strictly_convex(exact_)) locus_ = std::make_shared<const Locus>(exact_, squared_radius(q), prec);
    travels_ = detail::travels(q, locus_.get());
    Iv at = Iv::of(Q(0), prec);
    for (std::size_t i = 0; i < n_; ++i) {
      const Point e{v_[(i + 1) % n_].x - v_[i].x, v_[(i + 1) % n_].y - v_[i].y};
      const Iv len = root(e.x * e.x + e.y * e.y);
      edge_.push_back(e);
      len_.push_back(len);
      out_.push_back({e.y / len, -e.x / len});
    }
    Iv edges = at;
    for (std::size_t i = 0; i < n_; ++i) {
      start_.push_back(at);
      at = at + len_[i];
      edges = edges + len_[i];
      // The exterior angle at vertex i + 1 by acos of the outward normals' dot product.
      const std::size_t j = (i + 1) % n_;
      const Iv beta = arccos(out_[i].x * out_[j].x + out_[i].y * out_[j].y);
      arc_start_.push_back(at);
      arc_len_.push_back(r_ * beta);
      at = at + arc_len_.back();
    }
    Iv pi(prec);
    mpfi_const_pi(pi.p());
    length_ = edges + Iv::of(Q(2), prec) * pi * r_;
  }
  const Iv& radius() const { return r_; }
  long prec() const { return prec_; }

  // The states of the parameters in [lo, hi] ⊂ [0, 1], one per run of Γ's pieces between notches
  // that they meet (one on a convex polygon).
  std::vector<State> sides(const Q& lo, const Q& hi) const {
    if (!locus_) return {at_parameters(lo, hi)};
    return locus_->sides(lo, hi);
  }
  const Locus* locus() const { return locus_.get(); }
  // The travels of the query this boundary was built for.
  const std::array<Travel, 4>& travels() const { return travels_; }

  // The states of the parameters in [lo, hi] ⊂ [0, 1], enclosed together.
  State at_parameters(const Q& lo, const Q& hi) const {
    if (locus_) {
      std::vector<State> all = locus_->sides(lo, hi);
      State out = all.front();
      for (std::size_t k = 1; k < all.size(); ++k) {
        out.contact = join(out.contact, all[k].contact), out.normal = join(out.normal, all[k].normal);
        out.centre = join(out.centre, all[k].centre), out.segment = -1, out.exact_normal.reset();
      }
      return out;
    }
    const Iv pos = Iv::range(lo, hi, prec_) * length_;
    std::optional<State> out;
    int on_segment = -1, features = 0;
    auto take = [&](State s) {
      ++features;
      if (!out) {
        out = std::move(s);
        return;
      }
      out->contact = join(out->contact, s.contact), out->normal = join(out->normal, s.normal);
      out->centre = join(out->centre, s.centre);
    };
    for (std::size_t i = 0; i < n_; ++i) {
      Iv local = pos - start_[i];
      if (clip(local, len_[i])) {
        const Iv lambda = local / len_[i];
        take(on_edge(i, lambda));
        on_segment = static_cast<int>(i);
      }
      Iv along = pos - arc_start_[i];
      if (clip(along, arc_len_[i])) {
        const std::size_t j = (i + 1) % n_;
        const Iv phi = along / r_;
        Iv c(prec_), s(prec_);
        mpfi_cos(c.p(), phi.p());
        mpfi_sin(s.p(), phi.p());
        // The outward direction turns from o_i by φ counter-clockwise.
        const Point& o = out_[i];
        const Point u{c * o.x - s * o.y, c * o.y + s * o.x};
        take({v_[j], {-u.x, -u.y}, {v_[j].x + r_ * u.x, v_[j].y + r_ * u.y}, -1, std::nullopt, {}});
        on_segment = -2;
      }
    }
    if (!out) {
      // Enclosures too wide to place the finger: everything.
      Iv all(prec_);
      mpfr_set_inf(&all.p()->left, -1);
      mpfr_set_inf(&all.p()->right, 1);
      return {{all, all}, {all, all}, {all, all}, -1, std::nullopt, {}};
    }
    if (features != 1 || on_segment < 0) out->segment = -1, out->exact_normal.reset();
    return *out;
  }
  // A finger on edge i at λ (an interval within [0, 1]).
  State on_edge(std::size_t i, const Iv& lambda) const {
    const Point c{v_[i].x + lambda * edge_[i].x, v_[i].y + lambda * edge_[i].y};
    const Point& o = out_[i];
    const auto& a = exact_[i];
    const auto& b = exact_[(i + 1) % n_];
    return {c,
            {-o.x, -o.y},
            {c.x + r_ * o.x, c.y + r_ * o.y},
            static_cast<int>(i),
            std::array<Q, 2>{Q(a[1] - b[1]), Q(b[0] - a[0])},
            {}};
  }
  // A finger turning at vertex j, its outward direction (1 − τ)d0 + τ d1 for τ ∈ [lo, hi].
  State turning(std::size_t j, const std::array<Q, 2>& d0, const std::array<Q, 2>& d1, const Q& lo, const Q& hi) const {
    if (lo == hi) return at_vertex(j, (1 - lo) * d0[0] + lo * d1[0], (1 - lo) * d0[1] + lo * d1[1]);
    return turning(j, {Iv::of(d0[0], prec_), Iv::of(d0[1], prec_)}, {Iv::of(d1[0], prec_), Iv::of(d1[1], prec_)},
                   Iv::range(lo, hi, prec_));
  }
  // The same with enclosed ends (an end at a notch of a simple polygon's Γ).
  State turning(std::size_t j, const Point& d0, const Point& d1, const Iv& tau) const {
    const Iv x = d0.x + tau * (d1.x - d0.x), y = d0.y + tau * (d1.y - d0.y);
    const Iv len = root(x * x + y * y);
    const Point u{x / len, y / len};
    return {v_[j], {-u.x, -u.y}, {v_[j].x + r_ * u.x, v_[j].y + r_ * u.y}, -1, std::nullopt, {}};
  }
  // A finger at vertex j pushing along −d.
  State at_vertex(std::size_t j, const Q& dx, const Q& dy) const {
    const Iv x = Iv::of(dx, prec_), y = Iv::of(dy, prec_);
    const Iv len = root(x * x + y * y);
    const Point u{x / len, y / len};
    return {v_[j], {-u.x, -u.y}, {v_[j].x + r_ * u.x, v_[j].y + r_ * u.y}, -1, std::array<Q, 2>{Q(-dx), Q(-dy)}, {}};
  }

 private:
  bool clip(Iv& local, const Iv& len) const {
    Iv window(prec_);
    mpfr_set_zero(&window.p()->left, 1);
    mpfr_set(&window.p()->right, &len.p()->right, MPFR_RNDU);
    mpfi_intersect(local.p(), local.p(), window.p());
    return !mpfi_is_empty(local.p());
  }
  long prec_;
  std::size_t n_ = 0;
  std::vector<std::array<Q, 2>> exact_;
  std::vector<Point> v_, edge_, out_;
  std::vector<Iv> len_, start_, arc_start_, arc_len_;
  Iv r_, length_;
  std::shared_ptr<const Locus> locus_;  // a simple polygon's Γ
  std::array<Travel, 4> travels_;
};

}  // namespace recheck::detail
