// The independent re-checker (recheck.hpp): every definition below is read off docs/model.md,
// section by section, and written without the library's code. One file of about 800 lines on
// purpose: it is one self-contained second implementation (numbers, motions, the boundary,
// conditions, checks, in that order), with no header of its own parts that anything else could
// come to share.
#include "recheck.hpp"

#include <mpfi.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>
#include <utility>

namespace recheck {
namespace {

using nlohmann::json;

// ---- Numbers (docs/model.md §1: a JSON double means its exact binary value) ----

Q exact_of_double(double d) {
  Q q;
  mpq_set_d(q.get_mpq_t(), d);
  return q;
}

// "p/q", an integer, or a decimal with an optional exponent, exactly.
Q parse_text(const std::string& text) {
  if (text.find('/') != std::string::npos) {
    Q q(text, 10);
    if (q.get_den() == 0) throw std::runtime_error("zero denominator in \"" + text + "\"");
    q.canonicalize();
    return q;
  }
  std::size_t k = 0;
  bool negative = false;
  if (k < text.size() && (text[k] == '-' || text[k] == '+')) negative = text[k++] == '-';
  std::string digits;
  long scale = 0;
  bool point = false;
  for (; k < text.size() && (std::isdigit(static_cast<unsigned char>(text[k])) || text[k] == '.'); ++k) {
    if (text[k] == '.') {
      point = true;
      continue;
    }
    digits += text[k];
    if (point) --scale;
  }
  if (digits.empty()) throw std::runtime_error("not a number: \"" + text + "\"");
  if (k < text.size() && (text[k] == 'e' || text[k] == 'E')) scale += std::stol(text.substr(k + 1));
  else if (k != text.size()) throw std::runtime_error("not a number: \"" + text + "\"");
  mpz_class n(digits, 10), p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, static_cast<unsigned long>(std::labs(scale)));
  Q q = scale >= 0 ? Q(n * p) : Q(n, p);
  q.canonicalize();
  return negative ? Q(-q) : q;
}

Q number(const json& v) {
  if (v.is_number_integer()) return Q(mpz_class(std::to_string(v.get<long long>()), 10));
  if (v.is_number()) return exact_of_double(v.get<double>());
  if (v.is_string()) return parse_text(v.get<std::string>());
  throw std::runtime_error("not a number: " + v.dump());
}

Finger finger_of(const json& v) {
  Finger f;
  if (!v.is_object()) {
    f.s = number(v);
    return f;
  }
  if (v.contains("edge")) {
    f.kind = Finger::Kind::edge;
    f.index = v["edge"].get<std::size_t>();
    f.lambda = number(v["lambda"]);
  } else {
    f.kind = Finger::Kind::vertex;
    f.index = v["vertex"].get<std::size_t>();
    f.dx = number(v["direction"][0]);
    f.dy = number(v["direction"][1]);
  }
  return f;
}

std::array<Finger, 4> fingers_of(const json& v) {
  std::array<Finger, 4> g;
  for (std::size_t i = 0; i < 4; ++i) g[i] = finger_of(v.at(i));
  return g;
}

// ---- Motions (docs/model.md §6) ----

Q travel(const Q& a, const Q& b, bool direct) {
  Q d = b - a;
  if (!direct) {
    const Q half(1, 2);
    if (d > half) d -= 1;
    if (d <= -half) d += 1;
  }
  return d;
}

bool is_contact(const Finger& f) { return f.kind != Finger::Kind::parameter; }

bool same_contact(const Finger& a, const Finger& b) {
  if (a.kind != b.kind || a.index != b.index) return false;
  if (a.kind == Finger::Kind::edge) return a.lambda == b.lambda;
  return a.dx * b.dy == a.dy * b.dx && sgn(a.dx * b.dx + a.dy * b.dy) > 0;
}

// Ranks of four parameters around the boundary, equal values by index (docs/model.md §7).
std::array<int, 4> ranks(const std::array<Q, 4>& s) {
  std::array<int, 4> r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r[i] += s[j] < s[i] || (s[j] == s[i] && j < i);
  return r;
}

// The finger indices in the order they stand around the boundary.
std::array<int, 4> around(const std::array<int, 4>& rank) {
  std::array<int, 4> out{};
  for (int i = 0; i < 4; ++i) out[rank[i]] = i;
  return out;
}

bool rotation_of(const std::array<int, 4>& a, const std::array<int, 4>& b) {
  for (int shift = 0; shift < 4; ++shift) {
    bool same = true;
    for (int k = 0; k < 4; ++k) same = same && a[k] == b[(k + shift) % 4];
    if (same) return true;
  }
  return false;
}

// One finger's part in one stage.
enum class Role { moving, at_start, at_end };

// One leg of a route between exact contacts: edge `index` from λ = l0 to l1, or the arc at
// vertex `index` with outward directions from d0 to d1 (unnormalised).
struct Leg {
  bool arc = false;
  std::size_t index = 0;
  Q l0, l1;
  std::array<Q, 2> d0, d1;
};

struct Travel {
  Finger start, end;
  Q a, delta;  // the parameter (or λ) at t = 0 and its change
  bool stands = false;
  std::vector<Leg> legs;  // between exact contacts not on one edge: the route, leg k in [k/m, (k+1)/m]
};

// The route of a finger between exact contacts that are not on one edge (defined below, where
// the intervals are).
std::vector<Leg> route(const Query& q, const Finger& a, const Finger& b);

std::array<Travel, 4> travels(const Query& q) {
  const Order pi = mapping_of(q);
  std::array<Travel, 4> out;
  for (int i = 0; i < 4; ++i) {
    Travel& t = out[i];
    t.start = q.from[i], t.end = q.to[pi[i]];
    if (!is_contact(t.start)) {
      t.a = t.start.s;
      t.delta = travel(t.start.s, t.end.s, q.direct);
    } else if (same_contact(t.start, t.end)) {
      t.stands = true;
    } else if (t.start.kind == Finger::Kind::edge && t.end.kind == Finger::Kind::edge && t.start.index == t.end.index) {
      t.a = t.start.lambda;
      t.delta = t.end.lambda - t.start.lambda;
    } else {
      t.legs = route(q, t.start, t.end);
      if (t.legs.empty()) t.stands = true;  // two descriptions of one junction
      t.delta = 1;
    }
    t.stands = t.stands || t.delta == 0;
  }
  return out;
}

std::array<Role, 4> roles(const Query& q, const std::optional<Order>& order, int stage) {
  std::array<Role, 4> r{Role::moving, Role::moving, Role::moving, Role::moving};
  if (!q.sequential) return r;
  if (!order) throw std::runtime_error("a sequential stage needs an order");
  r.fill(Role::at_start);
  for (int k = 0; k < stage; ++k) r[(*order)[k]] = Role::at_end;
  r[(*order)[stage]] = Role::moving;
  return r;
}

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

Iv operator+(const Iv& a, const Iv& b) { Iv r(a.prec()); mpfi_add(r.p(), a.p(), b.p()); return r; }
Iv operator-(const Iv& a, const Iv& b) { Iv r(a.prec()); mpfi_sub(r.p(), a.p(), b.p()); return r; }
Iv operator*(const Iv& a, const Iv& b) { Iv r(a.prec()); mpfi_mul(r.p(), a.p(), b.p()); return r; }
Iv operator/(const Iv& a, const Iv& b) { Iv r(a.prec()); mpfi_div(r.p(), a.p(), b.p()); return r; }
Iv operator-(const Iv& a) { Iv r(a.prec()); mpfi_neg(r.p(), a.p()); return r; }
Iv join(const Iv& a, const Iv& b) { Iv r(a.prec()); mpfi_union(r.p(), a.p(), b.p()); return r; }
Iv root(const Iv& a) { Iv r(a.prec()); mpfi_sqrt(r.p(), a.p()); return r; }

struct Point {
  Iv x, y;
};

// One finger's state enclosed: contact, inward unit normal, centre; the edge when it is certainly
// on one segment, with that edge's direction exactly (for exact zeros, below).
struct State {
  Point contact, normal, centre;
  int segment = -1;
  std::optional<std::array<Q, 2>> exact_normal;  // a positive multiple of the normal, exactly
};

Point join(const Point& a, const Point& b) { return {join(a.x, b.x), join(a.y, b.y)}; }

Q squared_diameter(const std::vector<std::array<Q, 2>>& v) {
  Q best = 0;
  for (const auto& a : v)
    for (const auto& b : v) {
      const Q dx = a[0] - b[0], dy = a[1] - b[1];
      best = std::max(best, Q(dx * dx + dy * dy));
    }
  return best;
}

// r² exactly: r, or d_P / K with d_P² rational.
Q squared_radius(const Query& q) {
  return q.relative ? Q(squared_diameter(q.vertices) / (q.radius * q.radius)) : Q(q.radius * q.radius);
}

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
      Iv dot = out_[i].x * out_[j].x + out_[i].y * out_[j].y;
      Iv unit(prec);
      mpfi_interv_si(unit.p(), -1, 1);
      mpfi_intersect(dot.p(), dot.p(), unit.p());
      Iv beta(prec);
      mpfi_acos(beta.p(), dot.p());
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

  // The states of the parameters in [lo, hi] ⊂ [0, 1], enclosed together.
  State at_parameters(const Q& lo, const Q& hi) const {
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
        take({v_[j], {-u.x, -u.y}, {v_[j].x + r_ * u.x, v_[j].y + r_ * u.y}, -1, std::nullopt});
        on_segment = -2;
      }
    }
    if (!out) {
      // Enclosures too wide to place the finger: everything.
      Iv all(prec_);
      mpfr_set_inf(&all.p()->left, -1);
      mpfr_set_inf(&all.p()->right, 1);
      return {{all, all}, {all, all}, {all, all}, -1, std::nullopt};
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
    return {c, {-o.x, -o.y}, {c.x + r_ * o.x, c.y + r_ * o.y}, static_cast<int>(i),
            std::array<Q, 2>{Q(a[1] - b[1]), Q(b[0] - a[0])}};
  }
  // A finger turning at vertex j, its outward direction (1 − τ)d0 + τ d1 for τ ∈ [lo, hi].
  State turning(std::size_t j, const std::array<Q, 2>& d0, const std::array<Q, 2>& d1, const Q& lo, const Q& hi) const {
    if (lo == hi) return at_vertex(j, (1 - lo) * d0[0] + lo * d1[0], (1 - lo) * d0[1] + lo * d1[1]);
    const Iv tau = Iv::range(lo, hi, prec_);
    const Iv x = Iv::of(d0[0], prec_) + tau * Iv::of(d1[0] - d0[0], prec_);
    const Iv y = Iv::of(d0[1], prec_) + tau * Iv::of(d1[1] - d0[1], prec_);
    const Iv len = root(x * x + y * y);
    const Point u{x / len, y / len};
    return {v_[j], {-u.x, -u.y}, {v_[j].x + r_ * u.x, v_[j].y + r_ * u.y}, -1, std::nullopt};
  }
  // A finger at vertex j pushing along −d.
  State at_vertex(std::size_t j, const Q& dx, const Q& dy) const {
    const Iv x = Iv::of(dx, prec_), y = Iv::of(dy, prec_);
    const Iv len = root(x * x + y * y);
    const Point u{x / len, y / len};
    return {v_[j], {-u.x, -u.y}, {v_[j].x + r_ * u.x, v_[j].y + r_ * u.y}, -1, std::array<Q, 2>{Q(-dx), Q(-dy)}};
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
};

// ---- Routes between exact contacts (docs/model.md §6, "passing vertices") ----

using Vec = std::array<Q, 2>;
Q cross(const Vec& a, const Vec& b) { return a[0] * b[1] - a[1] * b[0]; }
Q dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1]; }
Vec edge_of(const Query& q, std::size_t i) {
  const auto& a = q.vertices[i];
  const auto& b = q.vertices[(i + 1) % q.vertices.size()];
  return {b[0] - a[0], b[1] - a[1]};
}
Vec outward_of(const Query& q, std::size_t i) {
  const Vec e = edge_of(q, i);
  return {e[1], -e[0]};
}

// A place on the boundary: piece 2i is edge i (at λ), piece 2i + 1 the arc at vertex i + 1 (at
// an outward direction).
struct Place {
  std::size_t piece = 0;
  Q lambda;
  Vec d;
};

// Where a finger at contact f is, on the first piece a counter-clockwise walk from it meets.
Place place_of(const Query& q, const Finger& f) {
  const std::size_t n = q.vertices.size();
  if (f.kind == Finger::Kind::edge) {
    if (f.lambda == 1) return {2 * f.index + 1, 0, outward_of(q, f.index)};
    return {2 * f.index, f.lambda, {}};
  }
  const Vec d{f.dx, f.dy};
  const std::size_t before = (f.index + n - 1) % n;
  const Vec o = outward_of(q, f.index);
  // The end of its cone is the next edge's start.
  if (cross(o, d) == 0 && dot(o, d) > 0) return {2 * f.index, 0, {}};
  return {2 * before + 1, 0, d};
}

// Whether the walk, standing at `at`, reaches b on the same piece.
bool reaches(const Query& q, const Place& at, const Finger& b) {
  const std::size_t n = q.vertices.size();
  if (at.piece % 2 == 0)
    return b.kind == Finger::Kind::edge && 2 * b.index == at.piece && b.lambda >= at.lambda;
  const std::size_t vertex = (at.piece / 2 + 1) % n;
  Vec d;
  if (b.kind == Finger::Kind::vertex && b.index == vertex) d = {b.dx, b.dy};
  else if (b.kind == Finger::Kind::edge && b.index == vertex && b.lambda == 0) d = outward_of(q, vertex);
  else if (b.kind == Finger::Kind::edge && (b.index + 1) % n == vertex && b.lambda == 1) d = outward_of(q, b.index);
  else return false;
  return cross(at.d, d) >= 0 && !(cross(at.d, d) == 0 && dot(at.d, d) < 0);
}

// The counter-clockwise legs from a to b, zero-length ones left out.
std::vector<Leg> walk(const Query& q, const Finger& a, const Finger& b) {
  const std::size_t n = q.vertices.size();
  std::vector<Leg> legs;
  Place at = place_of(q, a);
  auto add = [&](Leg l) {
    const bool empty = l.arc ? cross(l.d0, l.d1) == 0 && dot(l.d0, l.d1) > 0 : l.l0 == l.l1;
    if (!empty) legs.push_back(std::move(l));
  };
  for (std::size_t steps = 0; steps < 2 * n + 2; ++steps) {
    const bool arc = at.piece % 2 == 1;
    const std::size_t index = arc ? (at.piece / 2 + 1) % n : at.piece / 2;
    if (reaches(q, at, b)) {
      Leg l{arc, index, at.lambda, at.lambda, at.d, at.d};
      if (arc) {
        // A vertex contact's direction, or the junction's (λ = 0 on the next edge, λ = 1 on
        // the one before: that edge's normal either way).
        l.d1 = b.kind == Finger::Kind::vertex ? Vec{b.dx, b.dy} : outward_of(q, b.index);
      } else {
        l.l1 = b.lambda;
      }
      add(l);
      return legs;
    }
    if (arc) {
      add({true, index, 0, 0, at.d, outward_of(q, index)});
      at = {2 * index, 0, {}};
    } else {
      add({false, index, at.lambda, 1, {}, {}});
      at = {(2 * index + 1) % (2 * n), 0, outward_of(q, index)};
    }
  }
  throw std::runtime_error("route: the walk does not reach the target");
}

// Whether Σ c_k √q_k = 0 for positive q_k: roots whose radicands' product is not a rational square
// are independent over the rationals, so the sum vanishes iff it does within each class.
bool roots_sum_to_zero(const std::vector<std::pair<Q, Q>>& terms) {
  std::vector<std::pair<Q, Q>> classes;  // (radicand, coefficient of its root)
  for (const auto& [c, r] : terms) {
    bool found = false;
    for (auto& [r0, sum] : classes) {
      const Q product = r * r0;
      mpz_class num = product.get_num(), den = product.get_den();
      if (!mpz_perfect_square_p(num.get_mpz_t()) || !mpz_perfect_square_p(den.get_mpz_t())) continue;
      mpz_sqrt(num.get_mpz_t(), num.get_mpz_t());
      mpz_sqrt(den.get_mpz_t(), den.get_mpz_t());
      sum += c * Q(num, den) / r0;  // √r = √(r·r0) / √r0 = (√(r·r0) / r0) √r0
      found = true;
      break;
    }
    if (!found) classes.emplace_back(r, c);
  }
  for (const auto& k : classes)
    if (k.second != 0) return false;
  return true;
}

std::vector<Leg> route(const Query& q, const Finger& a, const Finger& b) {
  std::vector<Leg> ccw = walk(q, a, b);
  if (ccw.empty() || (ccw.size() == 1 && ccw[0].arc)) return ccw;  // within one arc: always shorter
  const std::size_t n = q.vertices.size();
  // The counter-clockwise way's length against half the boundary's: 2(S + rB) − (P + 2πr).
  std::vector<std::pair<Q, Q>> terms;  // 2S − P as Σ c_k |e_k|
  std::vector<Q> share(n, Q(0));
  for (const Leg& l : ccw)
    if (!l.arc) share[l.index] += l.l1 - l.l0;
  for (std::size_t i = 0; i < n; ++i) terms.emplace_back(2 * share[i] - 1, dot(edge_of(q, i), edge_of(q, i)));
  const Vec na = ccw.front().arc ? ccw.front().d0 : outward_of(q, ccw.front().index);
  const Vec nb = ccw.back().arc ? ccw.back().d1 : outward_of(q, ccw.back().index);
  const bool half_turn = cross(na, nb) == 0 && dot(na, nb) < 0;
  if (half_turn && roots_sum_to_zero(terms)) return ccw;  // a tie: counter-clockwise
  for (long prec = 128; prec <= 8192; prec *= 2) {
    Iv d = Iv::of(Q(0), prec);
    for (const auto& [c, r] : terms) d = d + Iv::of(c, prec) * root(Iv::of(r, prec));
    Iv turned = Iv::of(Q(0), prec);
    for (const Leg& l : ccw)
      if (l.arc) {
        Iv cosine = Iv::of(dot(l.d0, l.d1), prec) / root(Iv::of(dot(l.d0, l.d0) * dot(l.d1, l.d1), prec));
        Iv unit(prec);
        mpfi_interv_si(unit.p(), -1, 1);
        mpfi_intersect(cosine.p(), cosine.p(), unit.p());
        Iv angle(prec);
        mpfi_acos(angle.p(), cosine.p());
        turned = turned + angle;
      }
    Iv pi(prec);
    mpfi_const_pi(pi.p());
    const Iv r = root(Iv::of(squared_radius(q), prec));
    d = d + Iv::of(Q(2), prec) * r * (turned - pi);
    const int sign = d.sign();
    if (sign == -1) return ccw;
    if (sign == 1) {
      std::vector<Leg> cw = walk(q, b, a);
      std::reverse(cw.begin(), cw.end());
      for (Leg& l : cw) std::swap(l.l0, l.l1), std::swap(l.d0, l.d1);
      return cw;
    }
  }
  throw std::runtime_error("route: the two ways round are not separated at 8192 bits");
}

// The contact and unnormalised outward direction on a leg at local time τ.
std::pair<Vec, Vec> on_leg(const Query& q, const Leg& l, const Q& tau) {
  if (l.arc) return {q.vertices[l.index], {(1 - tau) * l.d0[0] + tau * l.d1[0], (1 - tau) * l.d0[1] + tau * l.d1[1]}};
  const Q lambda = l.l0 + tau * (l.l1 - l.l0);
  const Vec e = edge_of(q, l.index);
  const auto& v = q.vertices[l.index];
  return {{v[0] + lambda * e[0], v[1] + lambda * e[1]}, outward_of(q, l.index)};
}

// The leg of m that holds t (the earlier at a junction) and t's local time there.
std::size_t leg_at(std::size_t m, const Q& t, Q& tau) {
  std::size_t k = 0;
  while (k + 1 < m && Q(t * static_cast<long>(m)) > static_cast<long>(k + 1)) ++k;
  tau = t * static_cast<long>(m) - static_cast<long>(k);
  return k;
}

// ---- Exact contacts in rationals (docs/model.md §3: unnormalised normals) ----

// √q when it is rational.
std::optional<Q> rational_root(const Q& q) {
  mpz_class n = q.get_num(), d = q.get_den();
  if (sgn(q) < 0 || !mpz_perfect_square_p(n.get_mpz_t()) || !mpz_perfect_square_p(d.get_mpz_t())) return std::nullopt;
  mpz_sqrt(n.get_mpz_t(), n.get_mpz_t());
  mpz_sqrt(d.get_mpz_t(), d.get_mpz_t());
  return Q(n, d);
}

// One exact contact's wrench (inward normal −u unnormalised, torque c × n), contact point and
// outward direction u.
struct ContactRow {
  Q fx, fy, torque;
  std::array<Q, 2> contact, outward;
};

std::array<ContactRow, 4> contact_rows(const Query& q, const std::optional<Order>& order, int stage, const Q& t) {
  const std::array<Travel, 4> tr = travels(q);
  const std::array<Role, 4> role = roles(q, order, stage);
  const std::size_t n = q.vertices.size();
  std::array<ContactRow, 4> w;
  for (int i = 0; i < 4; ++i) {
    const Finger& f = role[i] == Role::at_end ? tr[i].end : tr[i].start;
    if (!is_contact(f)) throw std::runtime_error("not an exact contact");
    const auto& v = q.vertices[f.index];
    std::array<Q, 2> c = v, u;
    if (role[i] == Role::moving && !tr[i].stands && !tr[i].legs.empty()) {
      Q tau;
      const Leg& leg = tr[i].legs[leg_at(tr[i].legs.size(), t, tau)];
      std::tie(c, u) = on_leg(q, leg, tau);
    } else if (f.kind == Finger::Kind::edge) {
      const Q lambda = role[i] == Role::moving && !tr[i].stands ? Q(tr[i].a + t * tr[i].delta) : f.lambda;
      const auto& v1 = q.vertices[(f.index + 1) % n];
      c = {v[0] + lambda * (v1[0] - v[0]), v[1] + lambda * (v1[1] - v[1])};
      u = {v1[1] - v[1], v[0] - v1[0]};
    } else {
      u = {f.dx, f.dy};
    }
    w[i] = {-u[0], -u[1], c[0] * -u[1] - c[1] * -u[0], c, u};
  }
  return w;
}

// The cofactors of four exact wrenches, each determinant expanded along the torque column.
std::array<Q, 4> contact_cofactors(const std::array<ContactRow, 4>& w) {
  auto det3 = [&](int a, int b, int c) -> Q {
    auto minor = [&](int i, int j) { return Q(w[i].fx * w[j].fy - w[j].fx * w[i].fy); };
    return w[a].torque * minor(b, c) - w[b].torque * minor(a, c) + w[c].torque * minor(a, b);
  };
  return {det3(1, 2, 3), -det3(0, 2, 3), det3(0, 1, 3), -det3(0, 1, 2)};
}

// ---- One stage's conditions over [t0, t1] (docs/model.md §3, §4) ----

constexpr std::array<std::array<int, 2>, 6> kPairs{{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}};

// Adds the states s encloses to those `out` encloses (the first one taken as it is).
void absorb(std::optional<State>& out, State s) {
  if (!out) {
    out = std::move(s);
    return;
  }
  out->contact = join(out->contact, s.contact), out->normal = join(out->normal, s.normal);
  out->centre = join(out->centre, s.centre), out->segment = -1, out->exact_normal.reset();
}

// The positions a finger takes over [t0, t1] (at most two parameter ranges when it passes the
// origin; the legs of a route it passes).
State finger_state(const Boundary& b, const Travel& tr, Role role, const Q& t0, const Q& t1) {
  const long prec = b.prec();
  const Finger& f = role == Role::at_end ? tr.end : tr.start;
  const bool moves = role == Role::moving && !tr.stands;
  if (!is_contact(f) && !moves) return b.at_parameters(f.s, f.s);
  if (!is_contact(f)) {
    Q lo = tr.a + t0 * tr.delta, hi = tr.a + t1 * tr.delta;
    if (hi < lo) std::swap(lo, hi);
    std::optional<State> out;
    for (int shift = -1; shift <= 1; ++shift) {
      const Q a = std::max(Q(lo + shift), Q(0)), z = std::min(Q(hi + shift), Q(1));
      if (a > z) continue;
      State s = b.at_parameters(a, z);
      absorb(out, std::move(s));
    }
    return *out;
  }
  if (moves && !tr.legs.empty()) {
    // Every leg [k/m, (k+1)/m] that meets [t0, t1], enclosed over their common part.
    const long m = static_cast<long>(tr.legs.size());
    std::optional<State> out;
    for (long k = 0; k < m; ++k) {
      const Q lo = std::max(t0, Q(Q(k) / m)), hi = std::min(t1, Q(Q(k + 1) / m));
      if (lo > hi) continue;
      const Leg& l = tr.legs[static_cast<std::size_t>(k)];
      const Q a = lo * m - k, z = hi * m - k;  // local times
      State s = l.arc ? b.turning(l.index, l.d0, l.d1, a, z)
                      : b.on_edge(l.index, Iv::range(std::min(Q(l.l0 + a * (l.l1 - l.l0)), Q(l.l0 + z * (l.l1 - l.l0))),
                                                     std::max(Q(l.l0 + a * (l.l1 - l.l0)), Q(l.l0 + z * (l.l1 - l.l0))), prec));
      absorb(out, std::move(s));
    }
    return *out;
  }
  if (f.kind == Finger::Kind::vertex) return b.at_vertex(f.index, f.dx, f.dy);
  if (!moves) return b.on_edge(f.index, Iv::of(f.lambda, prec));
  return b.on_edge(f.index, Iv::range(std::min(Q(tr.a + t0 * tr.delta), Q(tr.a + t1 * tr.delta)),
                                      std::max(Q(tr.a + t0 * tr.delta), Q(tr.a + t1 * tr.delta)), prec));
}

// Whether two exact contacts' centres c + r·u/|u| are exactly 2r apart. With a = r²/|u_i|² and
// b = r²/|u_j|² (rationals), Δ = X + √a·u_i − √b·u_j for the rational X = c_i − c_j, so
// |Δ|² − 4r² = (|X|² + a|u_i|² + b|u_j|² − 4r²) + 2X·u_i √a − 2X·u_j √b − 2u_i·u_j √(ab): a sum of
// square roots of rationals, zero exactly when roots_sum_to_zero says so.
bool touch_is_exact(const ContactRow& i, const ContactRow& j, const Q& r2) {
  const Vec x{i.contact[0] - j.contact[0], i.contact[1] - j.contact[1]};
  const Q a = r2 / dot(i.outward, i.outward), b = r2 / dot(j.outward, j.outward);
  const Q constant = dot(x, x) + a * dot(i.outward, i.outward) + b * dot(j.outward, j.outward) - 4 * r2;
  return roots_sum_to_zero({{constant, Q(1)}, {2 * dot(x, i.outward), a}, {-2 * dot(x, j.outward), b},
                            {-2 * dot(i.outward, j.outward), Q(a * b)}});
}

// The ten conditions of an exact contact state in rationals, when its centres are rational.
std::optional<std::array<Q, 10>> rational_contact_conditions(const Query& q, const std::optional<Order>& order,
                                                             int stage, const Q& t) {
  const std::array<ContactRow, 4> w = contact_rows(q, order, stage, t);
  const std::array<Q, 4> mu = contact_cofactors(w);
  std::array<Q, 10> out{mu[0], mu[1], mu[2], mu[3]};
  const Q r2 = squared_radius(q);
  const std::optional<Q> r = rational_root(r2);
  if (!r) return std::nullopt;
  std::array<std::array<Q, 2>, 4> centre;
  for (int i = 0; i < 4; ++i) {
    const std::optional<Q> length = rational_root(w[i].outward[0] * w[i].outward[0] + w[i].outward[1] * w[i].outward[1]);
    if (!length) return std::nullopt;
    const Q k = *r / *length;
    centre[i] = {w[i].contact[0] + k * w[i].outward[0], w[i].contact[1] + k * w[i].outward[1]};
  }
  for (int p = 0; p < 6; ++p) {
    const auto& a = centre[kPairs[p][0]];
    const auto& b = centre[kPairs[p][1]];
    const Q dx = a[0] - b[0], dy = a[1] - b[1];
    out[4 + p] = dx * dx + dy * dy - 4 * r2;
  }
  return out;
}

struct Conditions {
  std::array<int, 10> sign{};  // +1, −1, 0 (exactly zero), 2 (not settled)
  std::array<std::optional<Iv>, 10> value;
  // Every moving finger certainly on one segment over the range: each cofactor is then affine
  // in t (proofs/affine_cofactors.md), so the strict sign its two ends share holds throughout.
  bool affine_cofactors = false;
};

// det of the three wrenches (n_x, n_y, τ) of fingers a, b, c, expanded along the torque column.
Iv det(const std::array<State, 4>& f, const std::array<Iv, 4>& torque, int a, int b, int c) {
  auto minor = [&](int i, int j) { return f[i].normal.x * f[j].normal.y - f[j].normal.x * f[i].normal.y; };
  return torque[a] * minor(b, c) - torque[b] * minor(a, c) + torque[c] * minor(a, b);
}

// Whether the normals of three fingers are exactly parallel (their 2×2 minors exactly zero):
// then the cofactor without the fourth is exactly zero, whatever the contact points.
bool parallel_normals(const std::array<State, 4>& f, int a, int b, int c) {
  for (int i : {a, b, c})
    if (!f[i].exact_normal) return false;
  auto minor = [&](int i, int j) {
    const auto& u = *f[i].exact_normal;
    const auto& v = *f[j].exact_normal;
    return Q(u[0] * v[1] - u[1] * v[0]);
  };
  return minor(a, b) == 0 && minor(a, c) == 0 && minor(b, c) == 0;
}

Conditions conditions(const Query& q, const Boundary& b, const std::optional<Order>& order, int stage, const Q& t0,
                      const Q& t1) {
  const std::array<Travel, 4> tr = travels(q);
  const std::array<Role, 4> role = roles(q, order, stage);
  std::array<State, 4> f{finger_state(b, tr[0], role[0], t0, t1), finger_state(b, tr[1], role[1], t0, t1),
                         finger_state(b, tr[2], role[2], t0, t1), finger_state(b, tr[3], role[3], t0, t1)};
  const long prec = b.prec();
  std::array<Iv, 4> torque{Iv(prec), Iv(prec), Iv(prec), Iv(prec)};
  for (int i = 0; i < 4; ++i) torque[i] = f[i].contact.x * f[i].normal.y - f[i].contact.y * f[i].normal.x;
  Conditions out;
  out.affine_cofactors = true;
  for (int i = 0; i < 4; ++i)
    if (role[i] == Role::moving && !tr[i].stands && f[i].segment < 0) out.affine_cofactors = false;
  const std::array<std::array<int, 3>, 4> without{{{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}}};
  for (int k = 0; k < 4; ++k) {
    const auto& w = without[k];
    Iv v = det(f, torque, w[0], w[1], w[2]);
    if (k == 1 || k == 3) v = -v;
    out.sign[k] = parallel_normals(f, w[0], w[1], w[2]) ? 0 : v.sign();
    out.value[k] = v;
  }
  const Iv four_r2 = Iv::of(Q(4), prec) * b.radius() * b.radius();
  for (int p = 0; p < 6; ++p) {
    const State& u = f[kPairs[p][0]];
    const State& v = f[kPairs[p][1]];
    const Iv dx = u.centre.x - v.centre.x, dy = u.centre.y - v.centre.y;
    const Iv d = dx * dx + dy * dy - four_r2;
    out.sign[4 + p] = d.sign();
    out.value[4 + p] = d;
  }
  // With every finger an exact contact the cofactors are exact rationals (unnormalised normals,
  // docs/model.md §3): their signs are decided exactly.
  bool all_contacts = true;
  for (const Finger& x : q.from) all_contacts = all_contacts && is_contact(x);
  if (all_contacts && t0 == t1) {
    const std::array<Q, 4> exact = contact_cofactors(contact_rows(q, order, stage, t0));
    for (int k = 0; k < 4; ++k) out.sign[k] = sgn(exact[k]);
    // Where the centres are rational too (r and the |u| involved rational), so are the distances.
    if (const auto all = rational_contact_conditions(q, order, stage, t0)) {
      for (int p = 0; p < 6; ++p) out.sign[4 + p] = sgn((*all)[4 + p]);
    } else {
      // Otherwise a distance the intervals leave open may be exactly 2r: |Δ|² − 4r² is a sum of
      // square roots of rationals (touch_is_exact).
      const std::array<ContactRow, 4> w = contact_rows(q, order, stage, t0);
      for (int p = 0; p < 6; ++p)
        if (out.sign[4 + p] == 2 && touch_is_exact(w[kPairs[p][0]], w[kPairs[p][1]], squared_radius(q))) out.sign[4 + p] = 0;
    }
  }
  return out;
}

bool mixed(const std::array<int, 10>& s) {
  bool pos = false, neg = false;
  for (int k = 0; k < 4; ++k) pos = pos || s[k] == 1, neg = neg || s[k] == -1;
  return pos && neg;
}

// The failure a witness claims at its instant; "" when it holds. Which cofactor or pair the
// backend names depends on the signs it settled (docs/model.md §3, §4: a certified backend
// ignores the conditions it has not settled), so the name is checked for what it claims: the
// named pair is within 2r, or the named cofactor is zero or certainly opposite to another.
std::string check_failure(const Conditions& c, const json& w) {
  if (w.at("reason") == "finger_overlap") {
    const std::array<int, 2> pair = w.at("fingers").get<std::array<int, 2>>();
    for (int p = 0; p < 6; ++p)
      if (kPairs[p] == pair) return c.sign[4 + p] == -1 || c.sign[4 + p] == 0 ? "" : "the pair is not certainly within 2r";
    return "no such finger pair";
  }
  const int k = w.at("cofactor").get<int>();
  if (k < 0 || k > 3) return "no such cofactor";
  if (c.sign[k] == 0) return "";
  if (c.sign[k] != 1 && c.sign[k] != -1) return "the named cofactor's sign is not certain";
  for (int j = 0; j < 4; ++j)
    if (c.sign[j] == -c.sign[k]) return "";
  return "no cofactor is certainly of the opposite sign";
}

// ---- A touch at an irrational instant (docs/model.md §8, `root_of`) ----

// Polynomials in the stage's t with rational coefficients, lowest degree first.
using Poly = std::vector<Q>;

Poly trimmed(Poly p) {
  while (!p.empty() && sgn(p.back()) == 0) p.pop_back();
  return p;
}
Poly plus(const Poly& a, const Poly& b) {
  Poly s(std::max(a.size(), b.size()));
  for (std::size_t k = 0; k < s.size(); ++k) s[k] = (k < a.size() ? a[k] : Q(0)) + (k < b.size() ? b[k] : Q(0));
  return trimmed(s);
}
Poly times(const Poly& a, const Poly& b) {
  if (a.empty() || b.empty()) return {};
  Poly m(a.size() + b.size() - 1);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) m[i + j] += a[i] * b[j];
  return trimmed(m);
}
Poly times(const Q& k, const Poly& a) { return times(Poly{k}, a); }
// The remainder of a divided by b (b not zero).
Poly remainder(Poly a, const Poly& b) {
  a = trimmed(a);
  while (a.size() >= b.size()) {
    const Q k = a.back() / b.back();
    const std::size_t shift = a.size() - b.size();
    for (std::size_t j = 0; j < b.size(); ++j) a[shift + j] -= k * b[j];
    a.pop_back();
    a = trimmed(a);
  }
  return a;
}
Q value(const Poly& p, const Q& t) {
  Q v(0);
  for (auto k = p.rbegin(); k != p.rend(); ++k) v = v * t + *k;
  return v;
}
Iv value(const Poly& p, const Iv& t) {
  Iv v = Iv::of(Q(0), t.prec());
  for (auto k = p.rbegin(); k != p.rend(); ++k) v = v * t + Iv::of(*k, t.prec());
  return v;
}

// The number of distinct zeros of p in (a, b] (p(a) ≠ 0): Sturm's theorem, on the chain p, p',
// −rem, … (p's repeated zeros divide every member and change no count).
int distinct_zeros(const Poly& p, const Q& a, const Q& b) {
  std::vector<Poly> chain{trimmed(p)};
  Poly d;
  for (std::size_t k = 1; k < p.size(); ++k) d.push_back(p[k] * static_cast<long>(k));
  chain.push_back(trimmed(d));
  while (chain.back().size() > 1) {
    Poly r = remainder(chain[chain.size() - 2], chain.back());
    if (r.empty()) break;
    chain.push_back(times(Q(-1), r));
  }
  auto changes = [&](const Q& x) {
    int count = 0, last = 0;
    for (const Poly& c : chain) {
      const int v = sgn(value(c, x));
      if (v == 0) continue;
      count += last != 0 && v != last;
      last = v;
    }
    return count;
  };
  return changes(a) - changes(b);
}

// Σ_m k_m·∏_{j ∈ m} ρ_j over the subsets m of three square roots ρ_j of polynomials (bit j of
// the index): ρ_0 = |u_i(t)|, ρ_1 = |u_j(t)|, ρ_2 = r.
struct Rooted {
  std::array<Poly, 8> k;
};
Rooted mul(const Rooted& x, const Rooted& y, const std::array<Poly, 3>& squares) {
  Rooted out;
  for (int m = 0; m < 8; ++m)
    for (int n = 0; n < 8; ++n) {
      Poly term = times(x.k[m], y.k[n]);
      for (int j = 0; j < 3; ++j)
        if ((m & n) >> j & 1) term = times(term, squares[j]);
      out.k[m ^ n] = plus(out.k[m ^ n], term);
    }
  return out;
}
Rooted with_sign_flipped(Rooted x, int j) {
  for (int m = 0; m < 8; ++m)
    if (m >> j & 1) x.k[m] = times(Q(-1), x.k[m]);
  return x;
}
// The conjugate of x with the roots in `flips` negated.
Rooted conjugate_of(const Rooted& x, int flips) {
  Rooted y = x;
  for (int j = 0; j < 3; ++j)
    if (flips >> j & 1) y = with_sign_flipped(y, j);
  return y;
}

// Re-checks a `root_of` witness: the named pair is exactly 2r apart at the one zero z of the
// witness's polynomial φ in (lo, hi]. On (lo, hi) each finger keeps its leg, so its contact c
// and outward direction u are affine in t. With Δ = (c_i − c_j) + r·u_i/|u_i| − r·u_j/|u_j|,
// X = (|Δ|² − 4r²)·|u_i||u_j| = (|c_i − c_j|² − 2r²)|u_i||u_j| + 2r(c_i − c_j)·u_i |u_j|
// − 2r(c_i − c_j)·u_j |u_i| − 2r²(u_i·u_j), written over the roots |u_i|, |u_j| and r; the
// product of its eight conjugates is a polynomial N in t. φ dividing N puts z among N's zeros;
// enclosures at z with every conjugate other than X's own form certainly non-zero leave X(z) = 0.
std::string check_touch(const Query& q, const std::optional<Order>& order, int stage, const json& w) {
  if (w.at("reason") != "finger_overlap") return "root_of: not a finger overlap";
  const std::array<int, 2> pair = w.at("fingers").get<std::array<int, 2>>();
  if (pair[0] < 0 || pair[0] > 3 || pair[1] < 0 || pair[1] > 3 || pair[0] == pair[1]) return "no such finger pair";
  Poly phi;
  for (const json& c : w["root_of"].at("polynomial")) phi.push_back(parse_text(c.get<std::string>()));
  phi = trimmed(phi);
  Q lo = parse_text(w["root_of"].at("interval").at(0).get<std::string>());
  Q hi = parse_text(w["root_of"].at("interval").at(1).get<std::string>());
  if (phi.size() < 2 || !(0 <= lo && lo < hi && hi <= 1)) return "root_of: not a polynomial with a range in [0, 1]";
  // Exactly one zero in (lo, hi): opposite signs at the ends, and one zero by Sturm's count.
  if (sgn(value(phi, lo)) * sgn(value(phi, hi)) >= 0) return "root_of: no sign change over the range";
  if (distinct_zeros(phi, lo, hi) != 1) return "root_of: more than one zero lies in the range";
  // Both fingers keep their legs on [lo, hi] (no leg end strictly inside).
  const std::array<Travel, 4> tr = travels(q);
  for (int i : pair) {
    const long m = static_cast<long>(tr[i].legs.size());
    if (m == 0) continue;
    mpz_class a, b;
    const Q lm = lo * m, hm = hi * m;
    mpz_fdiv_q(a.get_mpz_t(), lm.get_num().get_mpz_t(), lm.get_den().get_mpz_t());
    mpz_cdiv_q(b.get_mpz_t(), hm.get_num().get_mpz_t(), hm.get_den().get_mpz_t());
    if (b - a > 1) return "root_of: a finger changes leg inside the range";
  }
  // Affine c and u from two instants inside the range.
  const Q ta = lo + (hi - lo) / 3, tb = lo + 2 * (hi - lo) / 3;
  const std::array<ContactRow, 4> ra = contact_rows(q, order, stage, ta), rb = contact_rows(q, order, stage, tb);
  auto affine = [&](const Q& xa, const Q& xb) {
    const Q slope = (xb - xa) / (tb - ta);
    return trimmed(Poly{xa - slope * ta, slope});
  };
  const int i = pair[0], j = pair[1];
  const Q r2 = squared_radius(q);
  const std::array<Poly, 2> ui{affine(ra[i].outward[0], rb[i].outward[0]), affine(ra[i].outward[1], rb[i].outward[1])};
  const std::array<Poly, 2> uj{affine(ra[j].outward[0], rb[j].outward[0]), affine(ra[j].outward[1], rb[j].outward[1])};
  const std::array<Poly, 2> cij{affine(ra[i].contact[0] - ra[j].contact[0], rb[i].contact[0] - rb[j].contact[0]),
                                affine(ra[i].contact[1] - ra[j].contact[1], rb[i].contact[1] - rb[j].contact[1])};
  auto dot2 = [](const std::array<Poly, 2>& a, const std::array<Poly, 2>& b) {
    return plus(times(a[0], b[0]), times(a[1], b[1]));
  };
  const std::array<Poly, 3> squares{dot2(ui, ui), dot2(uj, uj), Poly{r2}};
  Rooted x;
  x.k[0b011] = plus(dot2(cij, cij), Poly{-2 * r2});
  x.k[0b110] = times(Q(2), dot2(cij, ui));
  x.k[0b101] = times(Q(-2), dot2(cij, uj));
  x.k[0] = times(-2 * r2, dot2(ui, uj));
  Rooted n = x;
  for (int k = 0; k < 3; ++k) n = mul(n, with_sign_flipped(n, k), squares);
  for (int m = 1; m < 8; ++m)
    if (!n.k[m].empty()) return "root_of: the product of the conjugates is not a polynomial";  // cannot happen
  if (n.k[0].empty()) return "root_of: the pair's squared-out separation vanishes identically";
  if (!remainder(n.k[0], phi).empty()) return "root_of: the polynomial's zero is not one of the pair's squared-out separation";
  // At z: X certainly holds 0 and every other conjugate certainly not, at rising precision.
  for (long prec = 256; prec <= 2048; prec *= 2) {
    while (hi - lo > Q(1, mpz_class(1) << static_cast<unsigned long>(prec / 2))) {
      const Q mid = (lo + hi) / 2;
      (sgn(value(phi, mid)) == sgn(value(phi, hi)) ? hi : lo) = mid;
    }
    const Iv z = Iv::range(lo, hi, prec);
    const std::array<Iv, 3> roots{root(value(squares[0], z)), root(value(squares[1], z)), root(Iv::of(r2, prec))};
    auto at_z = [&](const Rooted& y) {
      Iv v = Iv::of(Q(0), prec);
      for (int m = 0; m < 8; ++m) {
        Iv term = value(y.k[m], z);
        for (int k = 0; k < 3; ++k)
          if (m >> k & 1) term = term * roots[k];
        v = v + term;
      }
      return v;
    };
    if (const int sx = at_z(x).sign(); sx == 1 || sx == -1) return "root_of: the pair's separation is not 2r at the zero";
    bool settled = true;
    for (int flips = 1; flips < 8 && settled; ++flips) {
      const Rooted y = conjugate_of(x, flips);
      if (y.k == x.k) continue;  // X itself (an even number of roots in every term)
      const int sy = at_z(y).sign();
      settled = sy == 1 || sy == -1;
    }
    if (settled) return "";
  }
  return "root_of: the other factors are not certainly non-zero at the zero";
}

std::optional<Order> order_of(const json& v) {
  if (v.is_null()) return std::nullopt;
  return v.get<Order>();
}

std::string check_regrasp(const Query& q, const json& a, long prec, int extra_depth) {
  const Boundary b(q, prec);
  if (a.at("mapping").get<Order>() != mapping_of(q)) return "the mapping is not the one the rule chooses";
  const std::string verdict = a.at("verdict");
  const bool all_orders = q.sequential && !q.order;
  if (all_orders) {
    const auto valid = a.at("valid_orders").get<std::vector<Order>>();
    if ((verdict == "valid") != !valid.empty()) return "the verdict and the valid orders disagree";
    if (!std::is_sorted(valid.begin(), valid.end())) return "the valid orders are not in lexicographic order";
  }
  if (verdict == "invalid") {
    if (!a.contains("witness")) return "no witness";
    const json& w = a["witness"];
    std::optional<Order> order = q.order;
    if (all_orders) {
      order = order_of(w.value("order", json()));
      if (order != Order{0, 1, 2, 3}) return "the witness is not the first order's";
    }
    const int stage = w.at("stage");
    if (stage < 0 || stage >= (q.sequential ? 4 : 1)) return "no such stage";
    const Q t = parse_text(w.at("t_exact").get<std::string>());
    if (t < 0 || t > 1) return "the instant is outside [0, 1]";
    if (w.contains("root_of")) {
      const std::string why = check_touch(q, order, stage, w);
      return why.empty() ? "" : "witness at stage " + std::to_string(stage) + ": " + why;
    }
    if (w.contains("sign_change")) {
      // A loss by continuity (docs/model.md §8): the cofactor is certainly of one sign at the
      // earlier instant and certainly of the other at t, so it is zero in between.
      const Q from = parse_text(w["sign_change"].at("t_exact").get<std::string>());
      const int sign = w["sign_change"].at("sign").get<int>();
      const int k = w.at("cofactor").get<int>();
      if (k < 0 || k > 3) return "no such cofactor";
      if (sign != 1 && sign != -1) return "the sign change's sign is not +1 or -1";
      if (from < 0 || from >= t) return "the sign change's instants are not ordered in [0, 1]";
      if (conditions(q, b, order, stage, from, from).sign[k] != sign)
        return "sign change: the cofactor's sign at " + from.get_str() + " is not certainly the one claimed";
      if (conditions(q, b, order, stage, t, t).sign[k] != -sign)
        return "sign change: the cofactor's sign at " + t.get_str() + " is not certainly the opposite";
      return "";
    }
    const std::string why = check_failure(conditions(q, b, order, stage, t, t), w);
    return why.empty() ? "" : "witness at stage " + std::to_string(stage) + ", t = " + t.get_str() + ": " + why;
  }
  if (verdict != "valid") return "";
  if (!a.contains("certificate")) return "no certificate";
  const json& cert = a["certificate"];
  std::optional<Order> order = q.order;
  if (all_orders) {
    order = order_of(cert.value("order", json()));
    const auto valid = a.at("valid_orders").get<std::vector<Order>>();
    if (!order || std::find(valid.begin(), valid.end(), *order) == valid.end()) return "the certified order is not valid";
  }
  const std::size_t stages = q.sequential ? 4 : 1;
  if (cert.at("stages").size() != stages) return "the certificate does not cover every stage";
  for (const json& s : cert["stages"]) {
    const int stage = s.at("stage");
    const int sign = s.at("cofactor_sign");
    Q expected = 0;
    for (const json& r : s.at("ranges")) {
      const Q t0 = parse_text(r.at(0).get<std::string>()), t1 = parse_text(r.at(1).get<std::string>());
      if (t0 != expected || !(t0 < t1)) return "the ranges do not tile [0, 1] at " + t0.get_str();
      expected = t1;
      std::vector<std::pair<std::pair<Q, Q>, int>> todo{{{t0, t1}, 0}};
      while (!todo.empty()) {
        const auto [range, depth] = todo.back();
        todo.pop_back();
        const Conditions c = conditions(q, b, order, stage, range.first, range.second);
        bool holds = true;
        for (int k = 0; k < 4; ++k) holds = holds && c.sign[k] == sign;
        for (int p = 0; p < 6; ++p) holds = holds && c.sign[4 + p] == 1;
        if (!holds && c.affine_cofactors) {
          // A cofactor too near zero for a range enclosure: its two ends decide.
          const Conditions lower = conditions(q, b, order, stage, range.first, range.first);
          const Conditions upper = conditions(q, b, order, stage, range.second, range.second);
          holds = true;
          for (int k = 0; k < 4; ++k)
            holds = holds && (c.sign[k] == sign || (lower.sign[k] == sign && upper.sign[k] == sign));
          for (int p = 0; p < 6; ++p) holds = holds && c.sign[4 + p] == 1;
        }
        if (holds) continue;
        if (depth >= extra_depth)
          return "stage " + std::to_string(stage) + ": [" + t0.get_str() + ", " + t1.get_str() + "] does not re-check";
        const Q mid = (range.first + range.second) / 2;
        todo.push_back({{mid, range.second}, depth + 1});
        todo.push_back({{range.first, mid}, depth + 1});
      }
    }
    if (expected != 1) return "the ranges stop before t = 1";
  }
  return "";
}

std::string check_grasp(const Query& q, const json& a, long prec) {
  const Boundary b(q, prec);
  Query still = q;
  still.regrasp = true, still.sequential = false, still.from = q.grasp, still.to = q.grasp;
  const Conditions c = conditions(still, b, std::nullopt, 0, Q(0), Q(0));
  const json fc = a.value("form_closure", json()), feasible = a.value("feasible", json());
  if (fc == true) {
    for (int k = 1; k < 4; ++k)
      if (c.sign[k] != c.sign[0] || c.sign[0] == 0 || c.sign[0] == 2) return "form closure is not certain";
  }
  if (fc == false) {
    const std::string why = check_failure(c, {{"reason", "form_closure"}, {"cofactor", a.at("failing_cofactor")}});
    if (!why.empty()) return why;
  }
  if (feasible == true) {
    for (int p = 0; p < 6; ++p)
      if (c.sign[4 + p] != 1) return "pair " + std::to_string(p) + " is not certainly apart";
  }
  if (feasible == false) {
    const std::string why = check_failure(c, {{"reason", "finger_overlap"}, {"fingers", a.at("overlapping_fingers")}});
    if (!why.empty()) return why;
  }
  const std::string verdict = a.at("verdict");
  if (verdict == "valid" && !(fc == true && feasible == true)) return "valid without both conditions";
  if (verdict == "invalid" && !(fc == false || feasible == false)) return "invalid without a failing condition";
  return "";
}

// ---- Motions among obstacles (docs/model.md §10): placed bodies and their certain contacts ----

// A placed body: the polygon's vertices and the four disc centres, enclosed, and the radius.
// Exact rational geometry, for a polygon that does not turn (θ = 0), where a touch must be
// decided exactly: orientation signs, closed segments meeting, a point in a closed polygon.
using QPoint = std::array<Q, 2>;
int orient_exactly(const QPoint& p, const QPoint& q, const QPoint& r) {
  return sgn(Q((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])));
}
bool on_segment_exactly(const QPoint& p, const QPoint& q, const QPoint& r) {
  return orient_exactly(p, q, r) == 0 && std::min(p[0], q[0]) <= r[0] && r[0] <= std::max(p[0], q[0]) &&
         std::min(p[1], q[1]) <= r[1] && r[1] <= std::max(p[1], q[1]);
}
bool segments_meet_exactly(const QPoint& p, const QPoint& q, const QPoint& r, const QPoint& s) {
  const int o1 = orient_exactly(p, q, r), o2 = orient_exactly(p, q, s), o3 = orient_exactly(r, s, p), o4 = orient_exactly(r, s, q);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return on_segment_exactly(p, q, r) || on_segment_exactly(p, q, s) || on_segment_exactly(r, s, p) || on_segment_exactly(r, s, q);
}
// Inside or on the closed simple polygon (either orientation): on an edge, or an odd crossing
// number of the ray to +x.
bool inside_exactly(const QPoint& x, const std::vector<QPoint>& poly) {
  bool in = false;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const QPoint& a = poly[i];
    const QPoint& b = poly[(i + 1) % poly.size()];
    if (on_segment_exactly(a, b, x)) return true;
    if ((a[1] > x[1]) != (b[1] > x[1]) && x[0] < a[0] + (x[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1])) in = !in;
  }
  return in;
}
// The squared distance from x to the closed segment [a, b], exactly.
Q squared_distance_exactly(const QPoint& x, const QPoint& a, const QPoint& b) {
  const Q dx = b[0] - a[0], dy = b[1] - a[1], wx = x[0] - a[0], wy = x[1] - a[1];
  const Q u = wx * dx + wy * dy, dd = dx * dx + dy * dy;
  if (u <= 0) return wx * wx + wy * wy;
  if (u >= dd) return Q((x[0] - b[0]) * (x[0] - b[0]) + (x[1] - b[1]) * (x[1] - b[1]));
  const Q cr = wx * dy - wy * dx;
  return cr * cr / dd;
}

bool polygons_meet_exactly(const std::vector<QPoint>& a, const std::vector<QPoint>& b) {
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j)
      if (segments_meet_exactly(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()])) return true;
  return inside_exactly(a[0], b) || inside_exactly(b[0], a);
}

struct Placed {
  std::vector<Point> polygon;
  std::array<std::optional<Point>, 4> centre;
  Iv r;
};

// An enclosed sign as −1, 0, +1, or 2 when not certain (Iv::sign).
int orient(const Point& p, const Point& q, const Point& x) {
  return ((q.x - p.x) * (x.y - p.y) - (q.y - p.y) * (x.x - p.x)).sign();
}
bool certainly_le(const Iv& a, const Iv& b) { const int s = (a - b).sign(); return s == -1 || s == 0; }
bool certainly_ge(const Iv& a, const Iv& b) { const int s = (a - b).sign(); return s == 1 || s == 0; }

// Whether x is certainly inside (or on) the simple polygon `poly` (either orientation), or
// certainly outside: the crossing number along +x, every comparison certain. nullopt: unsure.
std::optional<bool> inside(const Point& x, const std::vector<Point>& poly) {
  bool in = false;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Point& a = poly[i];
    const Point& b = poly[(i + 1) % poly.size()];
    const int sa = (a.y - x.y).sign(), sb = (b.y - x.y).sign();
    if (sa == 2 || sb == 2) return std::nullopt;
    const bool up_a = sa > 0, up_b = sb > 0;
    if (up_a == up_b) continue;
    // The edge crosses the horizontal line through x: to the right of x?
    const int o = orient(a, b, x);
    if (o == 2 || o == 0) return o == 0 ? std::optional<bool>(true) : std::nullopt;
    if ((o > 0) == up_b) in = !in;
  }
  return in;
}

// The squared distance from x to the segment ab, bounded below.
Iv squared_distance_below(const Point& x, const Point& a, const Point& b) {
  const Iv dx = b.x - a.x, dy = b.y - a.y, wx = x.x - a.x, wy = x.y - a.y;
  const Iv u = wx * dx + wy * dy, dd = dx * dx + dy * dy;
  if (certainly_le(u, Iv::of(Q(0), u.prec()))) return wx * wx + wy * wy;
  if (certainly_ge(u, dd)) {
    const Iv ex = x.x - b.x, ey = x.y - b.y;
    return ex * ex + ey * ey;
  }
  const Iv cr = wx * dy - wy * dx;
  return cr * cr / dd;  // the line's distance: never more than the segment's
}

// Whether the closed disc (c, r) certainly meets the segment ab.
bool disc_meets_segment(const Point& c, const Iv& r, const Point& a, const Point& b) {
  const Iv r2 = r * r;
  for (const Point* e : {&a, &b}) {
    const Iv ex = c.x - e->x, ey = c.y - e->y;
    if (certainly_le(ex * ex + ey * ey, r2)) return true;
  }
  const Iv dx = b.x - a.x, dy = b.y - a.y, wx = c.x - a.x, wy = c.y - a.y;
  const Iv u = wx * dx + wy * dy, dd = dx * dx + dy * dy;
  const Iv cr = wx * dy - wy * dx;
  return u.sign() == 1 && (dd - u).sign() == 1 && certainly_le(cr * cr, r2 * dd);
}

// ---- Turns in place: arcs about a centre (proofs/swept_rotation.md), by angles ----

// Whether the point w (relative to the centre, on the circle the arc lies on) is certainly off
// the arc from angle a0 over the turn d (either sign): its angle less a0, shifted by every whole
// turn that could matter, certainly outside [0, d] (or [d, 0]).
bool off_arc(const Point& w, const Iv& a0, const Iv& d) {
  Iv angle(a0.prec()), two_pi(a0.prec());
  mpfi_atan2(angle.p(), w.y.p(), w.x.p());
  mpfi_const_pi(two_pi.p());
  two_pi = two_pi + two_pi;
  if (d.sign() == 2) return false;
  const Iv lo = d.sign() < 0 ? d : Iv::of(Q(0), d.prec()), hi = d.sign() < 0 ? Iv::of(Q(0), d.prec()) : d;
  // A whole turn or more holds every point; within one, the shifts by −2π to 2π are all that matter.
  if ((hi - lo - two_pi).sign() != -1) return false;
  const Iv off = angle - a0;
  for (int k = -2; k <= 2; ++k) {
    const Iv shifted = off + Iv::of(Q(k), d.prec()) * two_pi;
    if (!((shifted - lo).sign() == -1 || (shifted - hi).sign() == 1)) return false;
  }
  return true;
}

// Whether the arc of w0 (radius |w0|) over the turn certainly misses the closed segment [a, b]:
// the circle misses its line's stretch, or each meeting point is certainly off the arc.
bool arc_misses_segment(const Point& w0, const Iv& a0, const Iv& d, const Point& a, const Point& b) {
  const Iv ex = b.x - a.x, ey = b.y - a.y;
  const Iv A = ex * ex + ey * ey, B = a.x * ex + a.y * ey, C = a.x * a.x + a.y * a.y - (w0.x * w0.x + w0.y * w0.y);
  const Iv disc = B * B - A * C;
  if (disc.sign() == -1) return true;
  if (disc.sign() != 1 && disc.sign() != 0) return false;
  const Iv r = root(disc);
  for (const Iv& s : {(-B - r) / A, (-B + r) / A}) {
    if (s.sign() == -1 || (s - Iv::of(Q(1), s.prec())).sign() == 1) continue;
    if (!off_arc({a.x + s * ex, a.y + s * ey}, a0, d)) return false;
  }
  return true;
}

// Whether the arc certainly misses the circle of radius r about c.
bool arc_misses_circle(const Point& w0, const Iv& a0, const Iv& d, const Point& c, const Iv& r) {
  const Iv cc = c.x * c.x + c.y * c.y, R2 = w0.x * w0.x + w0.y * w0.y;
  if (cc.sign() != 1) return false;
  const Iv len = root(cc);
  const Iv k = (R2 - r * r + cc) / (Iv::of(Q(2), cc.prec()) * len), h2 = R2 - k * k;
  if (h2.sign() == -1) return true;
  if (h2.sign() != 1 && h2.sign() != 0) return false;
  const Iv h = root(h2), ux = c.x / len, uy = c.y / len;
  return off_arc({k * ux - h * uy, k * uy + h * ux}, a0, d) && off_arc({k * ux + h * uy, k * uy - h * ux}, a0, d);
}

class MotionCheck {
 public:
  MotionCheck(const json& j, long prec) : prec_(prec) {
    problem_.vertices.clear();
    for (const json& v : j.at("polygon")) problem_.vertices.push_back({number(v.at(0)), number(v.at(1))});
    const json& r = j.at("radius");
    problem_.relative = r.is_object();
    problem_.radius = problem_.relative ? number(r.at("factor")) : number(r);
    for (int i = 0; i < 4; ++i) grasp_[i] = number(j.at("grasp").at(i));
    const json& env = j.at("environment");
    if (!env.is_object()) throw std::runtime_error("give the environment as an object");
    bounds_ = {number(env.at("bounds").at(0).at(0)), number(env.at("bounds").at(0).at(1)),
               number(env.at("bounds").at(1).at(0)), number(env.at("bounds").at(1).at(1))};
    for (const json& o : env.at("obstacles")) {
      std::vector<Point> poly;
      for (const json& v : o) poly.push_back({Iv::of(number(v.at(0)), prec), Iv::of(number(v.at(1)), prec)});
      obstacles_.push_back(std::move(poly));
      std::vector<QPoint> exact;
      for (const json& v : o) exact.push_back({number(v.at(0)), number(v.at(1))});
      obstacles_exact_.push_back(std::move(exact));
    }
    for (int k = 0; k < 3; ++k) from_[k] = number(j.at("from").at(k)), to_[k] = number(j.at("to").at(k));
    shortest_ = j.value("rotation", "direct") == "shortest";
    boundary_.emplace(problem_, prec);
    Q cx = 0, cy = 0;
    for (const auto& v : problem_.vertices) cx += v[0], cy += v[1];
    cx /= static_cast<long>(problem_.vertices.size()), cy /= static_cast<long>(problem_.vertices.size());
    for (const auto& v : problem_.vertices) offsets_.push_back({Q(v[0] - cx), Q(v[1] - cy)});
    // The turn: θ_b − θ_a, less the whole turns that bring it into [−π, π] the shorter way.
    Iv pi(prec);
    mpfi_const_pi(pi.p());
    Iv d = Iv::of(Q(to_[2] - from_[2]), prec);
    if (shortest_) {
      // k = ⌊d/(2π) + 1/2⌋, the same whole number at both ends of the enclosure (never a tie:
      // d is rational); where the enclosure cannot tell, the re-check refuses.
      const Iv turns = d / (Iv::of(Q(2), prec) * pi) + Iv::of(Q(1, 2), prec);
      mpz_class lo, hi;
      mpfr_get_z(lo.get_mpz_t(), &turns.p()->left, MPFR_RNDD);
      mpfr_get_z(hi.get_mpz_t(), &turns.p()->right, MPFR_RNDD);
      if (lo != hi) throw std::runtime_error("rotation: the whole turns are not settled at this precision");
      d = d - Iv::of(Q(lo), prec) * Iv::of(Q(2), prec) * pi;
    }
    dtheta_ = d;
  }

  // The body at t (exact), placed: turned by θ(t) about the vertex mean, the mean moved to (x(t), y(t)).
  Placed at(const Q& t, bool polygon, int finger) const {
    const Iv x = Iv::of(Q(from_[0] + t * (to_[0] - from_[0])), prec_), y = Iv::of(Q(from_[1] + t * (to_[1] - from_[1])), prec_);
    const Iv theta = Iv::of(from_[2], prec_) + Iv::of(t, prec_) * dtheta_;
    Iv c(prec_), s(prec_);
    mpfi_cos(c.p(), theta.p());
    mpfi_sin(s.p(), theta.p());
    auto place = [&](const Iv& dx, const Iv& dy) { return Point{x + c * dx - s * dy, y + s * dx + c * dy}; };
    Placed out{{}, {}, boundary_->radius()};
    if (polygon)
      for (const auto& o : offsets_) out.polygon.push_back(place(Iv::of(o[0], prec_), Iv::of(o[1], prec_)));
    for (int i = 0; i < 4; ++i)
      if (finger == i || finger == 4) {
        const State st = boundary_->at_parameters(grasp_[i], grasp_[i]);
        out.centre[i] = place(st.centre.x, st.centre.y);
      }
    return out;
  }

  // Whether part (−1 the polygon, 0–3 a disc) certainly meets target (−1 the bounds) at t.
  bool meets(const Q& t, int part, int target) const {
    if (part < 0 && from_[2] == 0 && to_[2] == 0) return polygon_meets_exactly(t, target);
    const Placed b = at(t, part < 0, part);
    if (target < 0) {
      auto out_of_bounds = [&](const Point& v, const Iv& margin) {
        return certainly_le(v.x - margin, Iv::of(bounds_[0], prec_)) || certainly_le(v.y - margin, Iv::of(bounds_[1], prec_)) ||
               certainly_ge(v.x + margin, Iv::of(bounds_[2], prec_)) || certainly_ge(v.y + margin, Iv::of(bounds_[3], prec_));
      };
      if (part >= 0)
        return out_of_bounds(*b.centre[part], b.r) || (from_[2] == 0 && to_[2] == 0 && disc_leaves_by_parallel_side(t, part));
      for (const Point& v : b.polygon)
        if (out_of_bounds(v, Iv::of(Q(0), prec_))) return true;
      return false;
    }
    const std::vector<Point>& o = obstacles_.at(static_cast<std::size_t>(target));
    if (part >= 0) {
      const Point& c = *b.centre[part];
      if (inside(c, o) == std::optional<bool>(true)) return true;
      for (std::size_t j = 0; j < o.size(); ++j)
        if (disc_meets_segment(c, b.r, o[j], o[(j + 1) % o.size()])) return true;
      return from_[2] == 0 && to_[2] == 0 && disc_touches_parallel_edge(t, part, target, c);
    }
    for (const Point& v : b.polygon)
      if (inside(v, o) == std::optional<bool>(true)) return true;
    for (const Point& v : o)
      if (inside(v, b.polygon) == std::optional<bool>(true)) return true;
    return edges_cross(b.polygon, o, true);
  }

  // The body not turning (θ = 0 throughout), a disc on polygon edge e against a line through q
  // along u parallel to e: its centre is the contact plus r times e's unit outward normal n, so
  // its coordinate across the line (normal m = (−u_y, u_x)) is m·(v_e − mean + X(t) − q) ± r|m|,
  // the sign that of m·n, and how far it is from the line is a question in rationals. `across`
  // gives that k and sign (0: e is not parallel, or the finger not on one edge).
  struct Across {
    Q k;
    int sign = 0;
  };
  Across across(const Q& t, int part, const QPoint& q, const Q& ux, const Q& uy) const {
    const int e = boundary_->at_parameters(grasp_[part], grasp_[part]).segment;
    if (e < 0) return {};
    const std::size_t i = static_cast<std::size_t>(e), n = offsets_.size();
    const Q dx = offsets_[(i + 1) % n][0] - offsets_[i][0], dy = offsets_[(i + 1) % n][1] - offsets_[i][1];
    if (sgn(Q(ux * dy - uy * dx)) != 0) return {};
    const Q ax = offsets_[i][0] + from_[0] + t * (to_[0] - from_[0]), ay = offsets_[i][1] + from_[1] + t * (to_[1] - from_[1]);
    return {Q(-uy * (ax - q[0]) + ux * (ay - q[1])), sgn(Q(-uy * dy - ux * dx))};
  }

  // A disc touching an obstacle edge parallel to its own: it reaches the edge's line
  // (|k ± r|m|| ≤ r|m|) and its centre's enclosure `c` projects onto the edge itself.
  bool disc_touches_parallel_edge(const Q& t, int part, int target, const Point& c) const {
    const Q four_r2 = 4 * squared_radius(problem_);
    const std::vector<QPoint>& o = obstacles_exact_.at(static_cast<std::size_t>(target));
    for (std::size_t j = 0; j < o.size(); ++j) {
      const QPoint& q = o[j];
      const Q ux = o[(j + 1) % o.size()][0] - q[0], uy = o[(j + 1) % o.size()][1] - q[1];
      const Across a = across(t, part, q, ux, uy);
      const bool reaches = a.sign != 0 && sgn(a.k) != a.sign && a.k * a.k <= four_r2 * (ux * ux + uy * uy);
      const Iv foot = Iv::of(ux, prec_) * (c.x - Iv::of(q[0], prec_)) + Iv::of(uy, prec_) * (c.y - Iv::of(q[1], prec_));
      if (reaches && certainly_ge(foot, Iv::of(Q(0), prec_)) && certainly_le(foot, Iv::of(Q(ux * ux + uy * uy), prec_)))
        return true;
    }
    return false;
  }

  // A disc reaching a side of the workspace parallel to its edge, or beyond: each side a line
  // along a unit u counter-clockwise round the rectangle (m points inward), k ± r ≤ r.
  bool disc_leaves_by_parallel_side(const Q& t, int part) const {
    const Q four_r2 = 4 * squared_radius(problem_);
    const std::array<std::pair<QPoint, std::array<Q, 2>>, 4> sides{{{{bounds_[0], bounds_[1]}, {Q(1), Q(0)}},
                                                                    {{bounds_[2], bounds_[1]}, {Q(0), Q(1)}},
                                                                    {{bounds_[2], bounds_[3]}, {Q(-1), Q(0)}},
                                                                    {{bounds_[0], bounds_[3]}, {Q(0), Q(-1)}}}};
    for (const auto& [q, u] : sides) {
      const Across a = across(t, part, q, u[0], u[1]);
      if (a.sign != 0 && (sgn(a.k) <= 0 || (a.sign < 0 && a.k * a.k <= four_r2))) return true;
    }
    return false;
  }

  // The polygon not turning (θ = 0 throughout): its vertices at t are rational, and whether it
  // meets the target (a touch included) is decided exactly.
  bool polygon_meets_exactly(const Q& t, int target) const {
    std::vector<QPoint> poly;
    for (const auto& o : offsets_)
      poly.push_back({Q(from_[0] + t * (to_[0] - from_[0]) + o[0]), Q(from_[1] + t * (to_[1] - from_[1]) + o[1])});
    if (target < 0) {
      for (const QPoint& v : poly)
        if (v[0] <= bounds_[0] || v[1] <= bounds_[1] || v[0] >= bounds_[2] || v[1] >= bounds_[3]) return true;
      return false;
    }
    return polygons_meet_exactly(poly, obstacles_exact_.at(static_cast<std::size_t>(target)));
  }

  // Whether the polygon, not turned at t (θ(t) = 0: rational), is at least c away from an
  // obstacle, exactly: apart, and every vertex–edge distance at least c (the distance between
  // disjoint polygons is one).
  bool polygon_clear_exactly(const Q& t, int target, const Q& c) const {
    if (polygon_meets_exactly(t, target)) return false;
    std::vector<QPoint> poly;
    for (const auto& o : offsets_)
      poly.push_back({Q(from_[0] + t * (to_[0] - from_[0]) + o[0]), Q(from_[1] + t * (to_[1] - from_[1]) + o[1])});
    const std::vector<QPoint>& o = obstacles_exact_.at(static_cast<std::size_t>(target));
    const Q need = c * c;
    for (std::size_t i = 0; i < poly.size(); ++i)
      for (std::size_t j = 0; j < o.size(); ++j)
        if (squared_distance_exactly(poly[i], o[j], o[(j + 1) % o.size()]) < need ||
            squared_distance_exactly(o[j], poly[i], poly[(i + 1) % poly.size()]) < need)
          return false;
    return true;
  }

  // Whether part is certainly at least c away from target at t.
  bool clear(const Q& t, int part, int target, const Q& c) const {
    if (part < 0 && target >= 0 && from_[2] == 0 && (t == 0 || to_[2] == 0)) return polygon_clear_exactly(t, target, c);
    const Placed b = at(t, part < 0, part);
    const Iv gap = Iv::of(c, prec_);
    if (target < 0) {
      auto inside_by = [&](const Point& v, const Iv& margin) {
        return certainly_ge(v.x - margin - Iv::of(bounds_[0], prec_), gap) && certainly_ge(v.y - margin - Iv::of(bounds_[1], prec_), gap) &&
               certainly_ge(Iv::of(bounds_[2], prec_) - v.x - margin, gap) && certainly_ge(Iv::of(bounds_[3], prec_) - v.y - margin, gap);
      };
      if (part >= 0) return inside_by(*b.centre[part], b.r);
      for (const Point& v : b.polygon)
        if (!inside_by(v, Iv::of(Q(0), prec_))) return false;
      return true;
    }
    const std::vector<Point>& o = obstacles_.at(static_cast<std::size_t>(target));
    if (part >= 0) {
      const Point& ctr = *b.centre[part];
      if (inside(ctr, o) != std::optional<bool>(false)) return false;
      const Iv need = (gap + b.r) * (gap + b.r);
      for (std::size_t j = 0; j < o.size(); ++j)
        if (!certainly_ge(squared_distance_below(ctr, o[j], o[(j + 1) % o.size()]), need)) return false;
      return true;
    }
    // Disjoint (no vertex of one inside the other, no edges crossing) and every vertex–edge
    // distance at least c: the distance between two disjoint polygons is a vertex–edge one.
    if (inside(b.polygon[0], o) != std::optional<bool>(false) || inside(o[0], b.polygon) != std::optional<bool>(false) ||
        may_cross_properly(b.polygon, o))
      return false;
    const Iv need = gap * gap;
    for (std::size_t i = 0; i < b.polygon.size(); ++i)
      for (std::size_t j = 0; j < o.size(); ++j) {
        if (!certainly_ge(squared_distance_below(b.polygon[i], o[j], o[(j + 1) % o.size()]), need)) return false;
        if (!certainly_ge(squared_distance_below(o[j], b.polygon[i], b.polygon[(i + 1) % b.polygon.size()]), need))
          return false;
      }
    return true;
  }

  // Whether `target` (−1 the bounds) is out of reach over the whole move: every body point lies
  // within ρ + 2r ≤ reach of the vertex mean, which moves on the segment between the placements,
  // so a target whose box is apart from that segment's box widened by reach is never met (the
  // bounds: the widened box inside the open rectangle).
  bool out_of_reach(int target, const Q& reach) const {
    if (!certainly_le(reach_radius(-1) + Iv::of(Q(2), prec_) * boundary_->radius(), Iv::of(reach, prec_))) return false;
    const Q x0 = std::min(from_[0], to_[0]) - reach, y0 = std::min(from_[1], to_[1]) - reach;
    const Q x1 = std::max(from_[0], to_[0]) + reach, y1 = std::max(from_[1], to_[1]) + reach;
    if (target < 0) return x0 > bounds_[0] && y0 > bounds_[1] && x1 < bounds_[2] && y1 < bounds_[3];
    const std::vector<QPoint>& o = obstacles_exact_.at(static_cast<std::size_t>(target));
    auto all = [&](auto&& pred) { return std::all_of(o.begin(), o.end(), pred); };
    return all([&](const QPoint& v) { return v[0] < x0; }) || all([&](const QPoint& v) { return v[0] > x1; }) ||
           all([&](const QPoint& v) { return v[1] < y0; }) || all([&](const QPoint& v) { return v[1] > y1; });
  }

  // Whether at t the obstacle `target` lies certainly at least `gap` beyond the part along n (n
  // not unit): min n·q over its vertices less max n·p over the part's points (a disc: its
  // centre's, plus r|n|).
  bool separated(const Q& t, int part, int target, const std::array<Q, 2>& n, const Q& gap) const {
    const Placed b = at(t, part < 0, part);
    const Iv nx = Iv::of(n[0], prec_), ny = Iv::of(n[1], prec_);
    auto along = [&](const Point& v) { return nx * v.x + ny * v.y; };
    const Iv need = Iv::of(gap, prec_);
    std::vector<Iv> reach;
    if (part >= 0) reach.push_back(along(*b.centre[part]) + b.r * root(nx * nx + ny * ny));
    for (const Point& v : b.polygon) reach.push_back(along(v));
    for (const QPoint& q : obstacles_exact_.at(static_cast<std::size_t>(target)))
      for (const Iv& r : reach)
        if (!certainly_ge(Iv::of(Q(n[0] * q[0] + n[1] * q[1]), prec_) - r, need)) return false;
    return true;
  }

  // How fast the part's extent along n can change per unit t: at most |n·ΔX| + |n|·|Δθ|·ρ (ρ as
  // for speed()).
  Iv speed_along(int part, const std::array<Q, 2>& n) const {
    Iv w = dtheta_;
    mpfi_abs(w.p(), dtheta_.p());
    Iv across = Iv::of(Q(n[0] * (to_[0] - from_[0]) + n[1] * (to_[1] - from_[1])), prec_);
    mpfi_abs(across.p(), across.p());
    return across + root(Iv::of(Q(n[0] * n[0] + n[1] * n[1]), prec_)) * w * reach_radius(part);
  }

  // Whether the region `part` sweeps over [t0, t1] of the move is certainly at least c away from
  // `target` (c > 0), or certainly apart from it (c = 0). Only a translation (θ the same at both ends)
  // sweeps by one vector D: the region is then the hull of the part at both ends, bounded by
  // segments of the part's edges at both ends and its vertices' paths (a disc: its centre's
  // path, widened by r). Apart: no such segment crosses an edge of the target, each end of one
  // is far enough from the other, and neither lies inside the other.
  bool swept_clear(const Q& t0, const Q& t1, int part, int target, const Q& c) const {
    if (from_[2] != to_[2]) return t0 == 0 && t1 == 1 && turned_clear(part, target);
    const Placed a = at(t0, part < 0, part), b = at(t1, part < 0, part);
    std::vector<std::array<const Point*, 2>> paths;
    if (part >= 0) {
      paths.push_back({&*a.centre[part], &*b.centre[part]});
    } else {
      const std::size_t n = a.polygon.size();
      for (std::size_t i = 0; i < n; ++i) {
        paths.push_back({&a.polygon[i], &a.polygon[(i + 1) % n]});
        paths.push_back({&b.polygon[i], &b.polygon[(i + 1) % n]});
        paths.push_back({&a.polygon[i], &b.polygon[i]});
      }
    }
    const Iv zero = Iv::of(Q(0), prec_), gap = Iv::of(c, prec_), margin = part >= 0 ? a.r : zero;
    auto beyond = [&](const Iv& d, const Iv& need) { return sgn(c) > 0 ? certainly_ge(d, need) : (d - need).sign() == 1; };
    if (target < 0) {
      for (const auto& path : paths)
        for (const Point* v : path)
          for (const Iv& slack : {v->x - Iv::of(bounds_[0], prec_), v->y - Iv::of(bounds_[1], prec_),
                                  Iv::of(bounds_[2], prec_) - v->x, Iv::of(bounds_[3], prec_) - v->y})
            if (!beyond(slack - margin, gap)) return false;
      return true;
    }
    const std::vector<Point>& o = obstacles_.at(static_cast<std::size_t>(target));
    const Iv need = (gap + margin) * (gap + margin);
    for (const auto& path : paths)
      for (std::size_t j = 0; j < o.size(); ++j) {
        const Point &p = *path[0], &q = *path[1], &r = o[j], &s = o[(j + 1) % o.size()];
        const int o1 = orient(p, q, r), o2 = orient(p, q, s), o3 = orient(r, s, p), o4 = orient(r, s, q);
        if (o1 == 2 || o2 == 2 || o3 == 2 || o4 == 2 || (o1 * o2 < 0 && o3 * o4 < 0)) return false;
        for (const Iv& d2 : {squared_distance_below(p, r, s), squared_distance_below(q, r, s), squared_distance_below(r, p, q),
                             squared_distance_below(s, p, q)})
          if (!beyond(d2, need)) return false;
      }
    if (part >= 0) return inside(*a.centre[part], o) == std::optional<bool>(false);
    if (inside(a.polygon[0], o) != std::optional<bool>(false)) return false;
    // No vertex of the target in the region: q − tD is outside the part at its start for every t.
    const Iv dx = b.polygon[0].x - a.polygon[0].x, dy = b.polygon[0].y - a.polygon[0].y;
    const std::size_t n = a.polygon.size();
    for (const Point& q : o) {
      const Point back{q.x - dx, q.y - dy};
      if (inside(q, a.polygon) != std::optional<bool>(false) || inside(back, a.polygon) != std::optional<bool>(false))
        return false;
      for (std::size_t i = 0; i < n; ++i) {
        const Point &p = a.polygon[i], &e = a.polygon[(i + 1) % n];
        const int o1 = orient(back, q, p), o2 = orient(back, q, e), o3 = orient(p, e, back), o4 = orient(p, e, q);
        const bool apart = (o1 != 2 && o2 != 2 && o1 * o2 > 0) || (o3 != 2 && o4 != 2 && o3 * o4 > 0);
        if (!apart) return false;
      }
    }
    return true;
  }

  // Whether the region `part` sweeps in a turn in place (x, y fixed) is certainly apart from
  // `target`: every point of the part moves on an arc about the placement's point; the polygon's
  // region is bounded by its vertices' arcs and its edges at both ends, a disc's is its
  // centre's arc widened by r.
  bool turned_clear(int part, int target) const {
    if (from_[0] != to_[0] || from_[1] != to_[1]) return false;
    const Q x = from_[0], y = from_[1];
    const Placed a = at(Q(0), part < 0, part), b = at(Q(1), part < 0, part);
    auto rel = [&](const Point& p) { return Point{p.x - Iv::of(x, prec_), p.y - Iv::of(y, prec_)}; };
    auto angle = [&](const Point& w) {
      Iv out(prec_);
      mpfi_atan2(out.p(), w.y.p(), w.x.p());
      return out;
    };
    std::vector<Point> start, end;
    if (part < 0) {
      for (const Point& v : a.polygon) start.push_back(rel(v));
      for (const Point& v : b.polygon) end.push_back(rel(v));
    } else {
      start.push_back(rel(*a.centre[part]));
      end.push_back(rel(*b.centre[part]));
    }
    const Iv zero = Iv::of(Q(0), prec_), margin = part >= 0 ? a.r : zero;
    if (target < 0) {
      // Along each axis the arc reaches its radius where it holds that direction, else an end.
      const std::array<Iv, 4> side{Iv::of(x - bounds_[0], prec_), Iv::of(y - bounds_[1], prec_), Iv::of(bounds_[2] - x, prec_),
                                   Iv::of(bounds_[3] - y, prec_)};
      const std::array<std::array<int, 2>, 4> axis{{{-1, 0}, {0, -1}, {1, 0}, {0, 1}}};
      for (std::size_t i = 0; i < start.size(); ++i) {
        const Iv radius = root(start[i].x * start[i].x + start[i].y * start[i].y);
        for (int k = 0; k < 4; ++k) {
          const Iv ax = Iv::of(Q(axis[k][0]), prec_), ay = Iv::of(Q(axis[k][1]), prec_);
          for (const Point* w : {&start[i], &end[i]})
            if ((side[k] - (ax * w->x + ay * w->y) - margin).sign() != 1) return false;
          if (!off_arc({ax * radius, ay * radius}, angle(start[i]), dtheta_) && (side[k] - radius - margin).sign() != 1)
            return false;
        }
      }
      return true;
    }
    std::vector<Point> o;
    for (const Point& v : obstacles_.at(static_cast<std::size_t>(target))) o.push_back(rel(v));
    const std::size_t m = o.size();
    if (part >= 0) {
      const Point& c0 = start[0];
      if (inside(*a.centre[part], obstacles_.at(static_cast<std::size_t>(target))) != std::optional<bool>(false)) return false;
      for (std::size_t j = 0; j < m; ++j) {
        const Point &p = o[j], &q = o[(j + 1) % m];
        for (const Point* e : {&c0, static_cast<const Point*>(&end[0])})
          if ((squared_distance_below(*e, p, q) - a.r * a.r).sign() != 1) return false;
        const Iv a0 = angle(c0);
        if (!arc_misses_segment(c0, a0, dtheta_, p, q) || !arc_misses_circle(c0, a0, dtheta_, p, a.r)) return false;
        const Iv ex = q.x - p.x, ey = q.y - p.y, len = root(ex * ex + ey * ey);
        const Iv nx = -ey / len * a.r, ny = ex / len * a.r;
        if (!arc_misses_segment(c0, a0, dtheta_, {p.x + nx, p.y + ny}, {q.x + nx, q.y + ny}) ||
            !arc_misses_segment(c0, a0, dtheta_, {p.x - nx, p.y - ny}, {q.x - nx, q.y - ny}))
          return false;
      }
      return true;
    }
    const std::size_t n = start.size();
    auto edges_apart = [&](const std::vector<Point>& poly) {
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < m; ++j) {
          const int o1 = orient(poly[i], poly[(i + 1) % n], o[j]), o2 = orient(poly[i], poly[(i + 1) % n], o[(j + 1) % m]);
          const int o3 = orient(o[j], o[(j + 1) % m], poly[i]), o4 = orient(o[j], o[(j + 1) % m], poly[(i + 1) % n]);
          const bool apart = (o1 != 2 && o2 != 2 && o1 * o2 > 0) || (o3 != 2 && o4 != 2 && o3 * o4 > 0);
          if (!apart) return false;
        }
      return true;
    };
    // The start exactly where it does not turn (θ = 0: rational), where a collinear pair of
    // edges cannot be told apart by intervals.
    if (from_[2] == 0 ? polygon_meets_exactly(Q(0), target) : !edges_apart(start)) return false;
    if (!edges_apart(end)) return false;
    const Iv back = -dtheta_;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < m; ++j) {
        if (!arc_misses_segment(start[i], angle(start[i]), dtheta_, o[j], o[(j + 1) % m])) return false;
        if (!arc_misses_segment(o[j], angle(o[j]), back, start[i], start[(i + 1) % n])) return false;
      }
    for (const Point& q : o)
      if ((from_[2] != 0 && inside(q, start) != std::optional<bool>(false)) || inside(q, end) != std::optional<bool>(false))
        return false;
    return from_[2] == 0 || inside(start[0], o) == std::optional<bool>(false);
  }

  // How fast the part's distance to anything can change per unit t: at most |ΔX| + |Δθ|·ρ, with ρ
  // the largest distance from the vertex mean of a polygon point (a vertex: the polygon is
  // convex) or, for a disc, of its centre (the disc's distance is its centre's less r; a centre
  // lies r from the polygon, so within ρ + r of the mean).
  Iv speed(int part) const {
    const Q dx = to_[0] - from_[0], dy = to_[1] - from_[1];
    Iv w = dtheta_;
    mpfi_abs(w.p(), dtheta_.p());
    return root(Iv::of(Q(dx * dx + dy * dy), prec_)) + w * reach_radius(part);
  }
  // The largest distance from the vertex mean of a point of the part (ρ), or of a disc's centre (ρ + r).
  Iv reach_radius(int part) const {
    Q rho2 = 0;
    for (const auto& o : offsets_) rho2 = std::max(rho2, Q(o[0] * o[0] + o[1] * o[1]));
    Iv rho = root(Iv::of(rho2, prec_));
    if (part >= 0) rho = rho + boundary_->radius();
    return rho;
  }

 private:
  // Whether some edge of a may cross some edge of b at an inner point of both (their ends on
  // either side of each other's line). Touching and overlapping along a line are not crossings:
  // they put an end at distance 0 from the other edge, which the distance checks catch.
  static bool may_cross_properly(const std::vector<Point>& a, const std::vector<Point>& b) {
    for (std::size_t i = 0; i < a.size(); ++i)
      for (std::size_t j = 0; j < b.size(); ++j) {
        const Point &p = a[i], &q = a[(i + 1) % a.size()], &r = b[j], &s = b[(j + 1) % b.size()];
        const int o1 = orient(p, q, r), o2 = orient(p, q, s), o3 = orient(r, s, p), o4 = orient(r, s, q);
        const bool certain = o1 != 2 && o2 != 2 && o3 != 2 && o4 != 2;
        if (!certain || (o1 * o2 < 0 && o3 * o4 < 0)) return true;
      }
    return false;
  }

  // Whether some edge of a certainly properly crosses some edge of b (want = true), or whether
  // some pair of edges may meet (want = false: true unless every pair certainly does not).
  static bool edges_cross(const std::vector<Point>& a, const std::vector<Point>& b, bool want) {
    for (std::size_t i = 0; i < a.size(); ++i)
      for (std::size_t j = 0; j < b.size(); ++j) {
        const Point &p = a[i], &q = a[(i + 1) % a.size()], &r = b[j], &s = b[(j + 1) % b.size()];
        const int o1 = orient(p, q, r), o2 = orient(p, q, s), o3 = orient(r, s, p), o4 = orient(r, s, q);
        const bool certain = o1 != 2 && o2 != 2 && o3 != 2 && o4 != 2;
        if (want && certain && o1 * o2 < 0 && o3 * o4 < 0) return true;
        const bool apart = (o1 != 2 && o2 != 2 && o1 * o2 > 0) || (o3 != 2 && o4 != 2 && o3 * o4 > 0);
        if (!want && !apart) return true;
      }
    return false;
  }

  long prec_;
  Query problem_;
  std::optional<Boundary> boundary_;
  std::array<Q, 4> grasp_, bounds_;
  std::vector<std::vector<Point>> obstacles_;
  std::vector<std::vector<QPoint>> obstacles_exact_;
  std::array<Q, 3> from_, to_;
  bool shortest_ = false;
  std::vector<std::array<Q, 2>> offsets_;
  Iv dtheta_{64};
};

std::string check_move(const json& query, const json& answer, long prec) {
  const MotionCheck m(query, prec);
  const std::string verdict = answer.at("verdict");
  auto part_of = [](const json& w) { return w.at("part") == "polygon" ? -1 : w.at("finger").get<int>(); };
  auto target_of = [](const json& w) { return w.at("obstacle") == "bounds" ? -1 : w.at("obstacle").get<int>(); };
  if (verdict == "invalid") {
    const json& w = answer.at("witness");
    const Q t = number(w.contains("t_exact") ? w.at("t_exact") : w.at("t"));
    if (!m.meets(t, part_of(w), target_of(w))) return "the witness's part does not certainly meet its target at t = " + w.at("t").dump();
    return "";
  }
  if (verdict != "valid") return "";
  std::map<std::pair<int, int>, std::vector<std::pair<Q, Q>>> ranges;
  for (const json& c : answer.at("certificate").at("clearances")) {
    const Q t = number(c.at(0)), until = number(c.at(1)), clearance = number(c.at(4)), speed = number(c.at(5));
    const int target = c.at(2), part = c.at(3);
    if (sgn(clearance) <= 0 || until < t) return "a certificate check with no clearance or an empty range: " + c.dump();
    if (!certainly_ge(Iv::of(speed, prec), m.speed(part))) return "a certificate check's speed is below the motion's: " + c.dump();
    if ((until - t) * speed > clearance) return "a certificate check's range is longer than its clearance allows: " + c.dump();
    if (!m.clear(t, part, target, clearance)) return "a certificate check's clearance does not hold: " + c.dump();
    ranges[{target, part}].push_back({t, until});
  }
  for (const json& c : answer.at("certificate").value("separations", json::array())) {
    const Q t = number(c.at(0)), until = number(c.at(1)), gap = number(c.at(4)), speed = number(c.at(5));
    const int target = c.at(2), part = c.at(3);
    const std::array<Q, 2> n{number(c.at(6)), number(c.at(7))};
    if (target < 0 || sgn(gap) <= 0 || until < t) return "a separation with no gap, no obstacle or an empty range: " + c.dump();
    if (!certainly_ge(Iv::of(speed, prec), m.speed_along(part, n))) return "a separation's speed is below the motion's: " + c.dump();
    if ((until - t) * speed > gap) return "a separation's range is longer than its gap allows: " + c.dump();
    if (!m.separated(t, part, target, n, gap)) return "a separation does not hold: " + c.dump();
    ranges[{target, part}].push_back({t, until});
  }
  for (const json& c : answer.at("certificate").value("swept", json::array())) {
    const Q t = number(c.at(0)), until = number(c.at(1));
    const int target = c.at(2), part = c.at(3);
    if (until < t || !m.swept_clear(t, until, part, target, number(c.at(4))))
      return "a certificate's swept stretch is not apart: " + c.dump();
    ranges[{target, part}].push_back({t, until});
  }
  // A target without ranges must be out of the certificate's reach: its box apart from the box
  // of the capsule of radius `reach` about the vertex mean's path, `reach` at least ρ + 2r.
  const json& cert = answer.at("certificate");
  const int targets = static_cast<int>(query.at("environment").at("obstacles").size());
  int out_of_reach = 0;
  for (int target = -1; target < targets; ++target) {
    bool listed = false;
    for (int part = -1; part < 4; ++part) listed |= ranges.count({target, part}) > 0;
    if (listed) continue;
    if (!cert.contains("reach") || !m.out_of_reach(target, number(cert.at("reach"))))
      return "the certificate does not check every part against target " + std::to_string(target);
    ++out_of_reach;
  }
  if (out_of_reach != cert.value("out_of_reach", 0)) return "the certificate's out_of_reach does not count the targets left out";
  if (ranges.size() != 5 * static_cast<std::size_t>(targets + 1 - out_of_reach))
    return "the certificate does not check every part against every target";
  for (auto& [key, r] : ranges) {
    std::sort(r.begin(), r.end());
    Q covered = 0;
    for (const auto& [t0, t1] : r) {
      if (t0 > covered) return "the certificate leaves a gap for target " + std::to_string(key.first);
      covered = std::max(covered, t1);
    }
    if (covered < 1) return "the certificate stops short of t = 1 for target " + std::to_string(key.first);
  }
  return "";
}

}  // namespace

Query read_query(const json& j) {
  Query q;
  if (!j.at("polygon").is_array()) throw std::runtime_error("give the polygon by its vertices");
  for (const json& v : j["polygon"]) q.vertices.push_back({number(v.at(0)), number(v.at(1))});
  const json& r = j.at("radius");
  q.relative = r.is_object();
  q.radius = q.relative ? number(r.at("factor")) : number(r);
  q.regrasp = j.at("query") == "regrasp";
  if (!q.regrasp) {
    q.grasp = fingers_of(j.at("grasp"));
    return q;
  }
  q.from = fingers_of(j.at("from"));
  q.to = fingers_of(j.at("to"));
  q.sequential = j.at("method") == "sequential";
  if (j.contains("order")) q.order = j["order"].get<Order>();
  q.thesis_mapping = j.value("mapping", "given") == "thesis";
  q.direct = j.value("interpolation", "shortest") == "direct";
  return q;
}

Order mapping_of(const Query& q) {
  Order identity{0, 1, 2, 3};
  if (!q.thesis_mapping || is_contact(q.from[0])) return identity;
  std::array<Q, 4> a, b;
  for (int i = 0; i < 4; ++i) a[i] = q.from[i].s, b[i] = q.to[i].s;
  const std::array<int, 4> before = around(ranks(a)), to_rank = ranks(b);
  std::optional<Order> best;
  Q best_first, best_second;
  bool best_keeps = false;
  Order pi = identity;
  do {
    Q sum = 0, largest = 0;
    for (int i = 0; i < 4; ++i) {
      const Q d = abs(travel(a[i], b[pi[i]], q.direct));
      sum += d, largest = std::max(largest, d);
    }
    const Q first = q.sequential ? sum : largest, second = q.sequential ? largest : sum;
    const bool keeps = rotation_of(before, around({to_rank[pi[0]], to_rank[pi[1]], to_rank[pi[2]], to_rank[pi[3]]}));
    // Permutations come in lexicographic order, so a later one wins only by a strictly better key.
    const bool better = !best || first < best_first || (first == best_first && second < best_second) ||
                        (first == best_first && second == best_second && keeps && !best_keeps);
    if (better) best = pi, best_first = first, best_second = second, best_keeps = keeps;
  } while (std::next_permutation(pi.begin(), pi.end()));
  return *best;
}

std::string check_answer(const Query& q, const json& answer, long precision, int extra_depth) {
  try {
    return q.regrasp ? check_regrasp(q, answer, precision, extra_depth) : check_grasp(q, answer, precision);
  } catch (const std::exception& e) {
    return std::string("cannot re-check: ") + e.what();
  }
}

std::string check_move_answer(const json& query, const json& answer, long precision) {
  try {
    return check_move(query, answer, precision);
  } catch (const std::exception& e) {
    return std::string("cannot re-check: ") + e.what();
  }
}

bool certainly_invalid(const Query& q, const std::optional<Order>& order, int stage, const Q& t0, const Q& t1,
                       long precision) {
  const Boundary b(q, precision);
  const Conditions c = conditions(q, b, order, stage, t0, t1);
  for (int p = 0; p < 6; ++p)
    if (c.sign[4 + p] == -1 || (t0 == t1 && c.sign[4 + p] == 0)) return true;
  if (mixed(c.sign)) return true;
  if (t0 == t1)
    for (int k = 0; k < 4; ++k)
      if (c.sign[k] == 0) return true;
  return false;
}

ConditionValues condition_values(const Query& q, const std::optional<Order>& order, int stage, const Q& t,
                                 long precision) {
  const Boundary b(q, precision);
  const Conditions c = conditions(q, b, order, stage, t, t);
  ConditionValues out;
  for (int k = 0; k < 10; ++k) {
    mpfr_t m, w;
    mpfr_inits2(precision, m, w, static_cast<mpfr_ptr>(nullptr));
    mpfi_mid(m, c.value[k]->p());
    mpfi_diam_abs(w, c.value[k]->p());
    mpq_t x;
    mpq_init(x);
    mpfr_get_q(x, m);
    out.mid[k] = Q(x);
    mpq_clear(x);
    out.width = std::max(out.width, mpfr_get_d(w, MPFR_RNDU));
    mpfr_clears(m, w, static_cast<mpfr_ptr>(nullptr));
  }
  return out;
}

std::array<Q, 10> exact_contact_conditions(const Query& q, const std::optional<Order>& order, int stage, const Q& t) {
  const auto out = rational_contact_conditions(q, order, stage, t);
  if (!out) throw std::runtime_error("the finger centres are not rational");
  return *out;
}

}  // namespace recheck
