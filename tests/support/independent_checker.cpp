#include "independent_checker.hpp"

#include <mpfi.h>

#include <array>
#include <stdexcept>
#include <vector>

#include "regrasp/model/feasibility.hpp"

namespace regrasp::test {
namespace {

// An MPFI interval at a fixed precision.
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
  static Iv of(const Rational& q, long prec) {
    Iv r(prec);
    mpfi_set_q(r.x_, q.get_mpq_t());
    return r;
  }
  static Iv range(const Rational& a, const Rational& b, long prec) {
    Iv r(prec);
    mpfi_interv_q(r.x_, a.get_mpq_t(), b.get_mpq_t());
    return r;
  }
  bool pos() const { return mpfi_is_strictly_pos(x_) > 0; }
  bool neg() const { return mpfi_is_strictly_neg(x_) > 0; }
  bool zero() const { return mpfi_is_zero(x_) > 0; }

 private:
  mpfi_t x_;
};

Iv operator+(const Iv& a, const Iv& b) { Iv r(a.prec()); mpfi_add(r.p(), a.p(), b.p()); return r; }
Iv operator-(const Iv& a, const Iv& b) { Iv r(a.prec()); mpfi_sub(r.p(), a.p(), b.p()); return r; }
Iv operator*(const Iv& a, const Iv& b) { Iv r(a.prec()); mpfi_mul(r.p(), a.p(), b.p()); return r; }
Iv operator/(const Iv& a, const Iv& b) { Iv r(a.prec()); mpfi_div(r.p(), a.p(), b.p()); return r; }
Iv operator-(const Iv& a) { Iv r(a.prec()); mpfi_neg(r.p(), a.p()); return r; }
Iv join(const Iv& a, const Iv& b) { Iv r(a.prec()); mpfi_union(r.p(), a.p(), b.p()); return r; }

struct IvPoint {
  Iv x, y;
};
struct State {
  IvPoint contact, normal, centre;
  int segment = -1;  // the edge, when certainly on one segment feature
};

class Boundary {
 public:
  Boundary(const Problem& problem, long prec) : prec_(prec), r_(prec), length_(prec) {
    const auto& poly = problem.polygon;
    n_ = poly.size();
    // Positions relative to the vertices' centroid (the backend uses v_0): the cofactors do not
    // depend on the moment centre (proofs/cofactor_test.md), and a near one keeps a small
    // polygon far from the origin from multiplying every error in a normal by its lever arm.
    Rational cx(0), cy(0);
    for (std::size_t i = 0; i < n_; ++i) cx += poly.exact_vertex(i).x, cy += poly.exact_vertex(i).y;
    cx /= static_cast<long>(n_);
    cy /= static_cast<long>(n_);
    for (std::size_t i = 0; i < n_; ++i)
      v_.push_back({Iv::of(poly.exact_vertex(i).x - cx, prec), Iv::of(poly.exact_vertex(i).y - cy, prec)});
    if (problem.radius_spec.is_relative()) {
      const Rational k = problem.radius_spec.value();
      Iv d2 = Iv::of(poly.squared_diameter() / (k * k), prec);
      mpfi_sqrt(r_.p(), d2.p());
    } else {
      r_ = Iv::of(problem.radius_spec.value(), prec);
    }
    Iv at = Iv::of(Rational(0), prec);
    Iv total = at;
    for (std::size_t i = 0; i < n_; ++i) {
      IvPoint e{v_[(i + 1) % n_].x - v_[i].x, v_[(i + 1) % n_].y - v_[i].y};
      Iv len(prec);
      Iv sq = e.x * e.x + e.y * e.y;
      mpfi_sqrt(len.p(), sq.p());
      edge_.push_back(e);
      len_.push_back(len);
      out_.push_back({e.y / len, -e.x / len});
    }
    for (std::size_t i = 0; i < n_; ++i) {
      start_.push_back(at);
      at = at + len_[i];
      total = total + len_[i];
      // The exterior angle at vertex i+1 by acos of the normals' dot product (β ∈ (0, π)).
      const std::size_t j = (i + 1) % n_;
      Iv dotp = out_[i].x * out_[j].x + out_[i].y * out_[j].y;
      Iv clamp(prec);
      mpfi_interv_si(clamp.p(), -1, 1);
      mpfi_intersect(dotp.p(), dotp.p(), clamp.p());
      Iv beta(prec);
      mpfi_acos(beta.p(), dotp.p());
      arc_start_.push_back(at);
      arc_len_.push_back(r_ * beta);
      at = at + arc_len_.back();
    }
    Iv pi(prec);
    mpfi_const_pi(pi.p());
    length_ = total + Iv::of(Rational(2), prec) * pi * r_;
  }
  const Iv& radius() const { return r_; }

  State state(const Rational& lo, const Rational& hi) const {
    const Iv pos = Iv::range(lo, hi, prec_) * length_;
    State out{{Iv(prec_), Iv(prec_)}, {Iv(prec_), Iv(prec_)}, {Iv(prec_), Iv(prec_)}, -1};
    int found = 0, seg = -1;
    auto take = [&](const State& s) {
      if (found++ == 0) {
        out = s;
        return;
      }
      out.contact = {join(out.contact.x, s.contact.x), join(out.contact.y, s.contact.y)};
      out.normal = {join(out.normal.x, s.normal.x), join(out.normal.y, s.normal.y)};
      out.centre = {join(out.centre.x, s.centre.x), join(out.centre.y, s.centre.y)};
    };
    for (std::size_t i = 0; i < n_; ++i) {
      Iv local = pos - start_[i];
      if (clip(local, len_[i])) {
        const Iv lambda = local / len_[i];
        IvPoint c{v_[i].x + lambda * edge_[i].x, v_[i].y + lambda * edge_[i].y};
        const IvPoint& o = out_[i];
        take({c, {-o.x, -o.y}, {c.x + r_ * o.x, c.y + r_ * o.y}, -1});
        seg = static_cast<int>(i);
      }
      Iv alocal = pos - arc_start_[i];
      if (clip(alocal, arc_len_[i])) {
        const std::size_t j = (i + 1) % n_;
        Iv phi = alocal / r_, c(prec_), s(prec_);
        mpfi_cos(c.p(), phi.p());
        mpfi_sin(s.p(), phi.p());
        // u = cos φ · o_i + sin φ · (o_i turned a quarter counter-clockwise)
        const IvPoint& o = out_[i];
        IvPoint u{c * o.x - s * o.y, c * o.y + s * o.x};
        take({v_[j], {-u.x, -u.y}, {v_[j].x + r_ * u.x, v_[j].y + r_ * u.y}, -1});
        seg = -2;
      }
    }
    out.segment = found == 1 && seg >= 0 ? seg : -1;
    if (found == 0) {
      // Off every feature: only if enclosures are too wide to say anything; decide nothing.
      Iv everything(prec_);
      mpfr_set_inf(&everything.p()->left, -1);
      mpfr_set_inf(&everything.p()->right, 1);
      out = {{everything, everything}, {everything, everything}, {everything, everything}, -1};
    }
    return out;
  }

 private:
  // local ∩ [0, upper(len)]; false when empty.
  bool clip(Iv& local, const Iv& len) const {
    Iv window(prec_);
    mpfr_set_zero(&window.p()->left, 1);
    mpfr_set(&window.p()->right, &len.p()->right, MPFR_RNDU);
    mpfi_intersect(local.p(), local.p(), window.p());
    return !mpfi_is_empty(local.p());
  }
  long prec_;
  std::size_t n_ = 0;
  std::vector<IvPoint> v_, edge_, out_;
  std::vector<Iv> len_, start_, arc_start_, arc_len_;
  Iv r_, length_;
};

// Parameter ranges of a stage finger over [t0, t1], at most two inside [0, 1].
std::vector<std::array<Rational, 2>> ranges(const StageFinger& f, const Rational& t0, const Rational& t1) {
  if (!f.moves()) return {{f.start().parameter().exact, f.start().parameter().exact}};
  Rational a = f.travel->start.parameter().exact + t0 * f.travel->delta, b = f.travel->start.parameter().exact + t1 * f.travel->delta;
  if (b < a) std::swap(a, b);
  std::vector<std::array<Rational, 2>> out;
  for (int shift = -1; shift <= 1; ++shift) {
    const Rational lo = a + shift, hi = b + shift;
    const Rational clo = lo < 0 ? Rational(0) : lo, chi = hi > 1 ? Rational(1) : hi;
    if (clo <= chi) out.push_back({clo, chi});
  }
  return out;
}

struct Conditions {
  std::vector<Iv> cofactor, distance;
  std::array<int, 4> segment{};
};

Conditions conditions(const Boundary& b, const Stage& stage, const Rational& t0, const Rational& t1, long prec) {
  std::vector<State> f;
  Conditions out;
  for (int i = 0; i < 4; ++i) {
    const auto rs = ranges(stage.fingers[i], t0, t1);
    State s = b.state(rs[0][0], rs[0][1]);
    for (std::size_t k = 1; k < rs.size(); ++k) {
      const State more = b.state(rs[k][0], rs[k][1]);
      s.contact = {join(s.contact.x, more.contact.x), join(s.contact.y, more.contact.y)};
      s.normal = {join(s.normal.x, more.normal.x), join(s.normal.y, more.normal.y)};
      s.centre = {join(s.centre.x, more.centre.x), join(s.centre.y, more.centre.y)};
      s.segment = -1;
    }
    out.segment[i] = s.segment;
    f.push_back(s);
  }
  // Wrench rows: f_x, f_y, torque; the cofactor without finger k is ± the 3×3 determinant of
  // the other three, expanded here along the first row (the backend expands differently).
  auto det = [&](int a, int bb, int c) {
    auto tq = [&](int i) { return f[i].contact.x * f[i].normal.y - f[i].contact.y * f[i].normal.x; };
    const Iv ta = tq(a), tb = tq(bb), tc = tq(c);
    const Iv& xa = f[a].normal.x; const Iv& xb = f[bb].normal.x; const Iv& xc = f[c].normal.x;
    const Iv& ya = f[a].normal.y; const Iv& yb = f[bb].normal.y; const Iv& yc = f[c].normal.y;
    return xa * (yb * tc - yc * tb) - xb * (ya * tc - yc * ta) + xc * (ya * tb - yb * ta);
  };
  out.cofactor = {det(1, 2, 3), -det(0, 2, 3), det(0, 1, 3), -det(0, 1, 2)};
  const Iv four_r2 = Iv::of(Rational(4), prec) * b.radius() * b.radius();
  for (const auto& pr : kFingerPairs) {
    const Iv dx = f[pr[0]].centre.x - f[pr[1]].centre.x, dy = f[pr[0]].centre.y - f[pr[1]].centre.y;
    out.distance.push_back(dx * dx + dy * dy - four_r2);
  }
  return out;
}

bool parallel_edges(const ConvexPolygon& p, int i, int j) {
  const std::size_t n = p.size();
  const auto& a0 = p.exact_vertex(i); const auto& a1 = p.exact_vertex((i + 1) % n);
  const auto& b0 = p.exact_vertex(j); const auto& b1 = p.exact_vertex((j + 1) % n);
  return (a1.x - a0.x) * (b1.y - b0.y) == (a1.y - a0.y) * (b1.x - b0.x);
}

}  // namespace

bool witness_holds(const Problem& problem, const Stage& stage, const Witness& w, std::string* why, long prec) {
  const Boundary b(problem, prec);
  const Rational t = parse_rational(w.t_exact, "witness t");
  const Conditions c = conditions(b, stage, t, t, prec);
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (w.reason == FailureReason::finger_overlap) {
    for (int q = 0; q < 6; ++q)
      if (kFingerPairs[q] == w.fingers)
        return c.distance[q].neg() || c.distance[q].zero() ? true : fail("the pair is not certainly within 2r");
    return fail("no such finger pair");
  }
  if (w.cofactor < 0 || w.cofactor > 3) return fail("no such cofactor");
  if (c.cofactor[w.cofactor].zero()) return true;
  std::array<int, 3> others{};
  for (int i = 0, m = 0; i < 4; ++i)
    if (i != w.cofactor) others[m++] = c.segment[i];
  if (others[0] >= 0 && others[1] >= 0 && others[2] >= 0 && parallel_edges(problem.polygon, others[0], others[1]) &&
      parallel_edges(problem.polygon, others[0], others[2]))
    return true;
  bool pos = false, neg = false;
  for (const Iv& m : c.cofactor) pos |= m.pos(), neg |= m.neg();
  return pos && neg ? true : fail("the cofactors are not certainly of mixed sign");
}

bool certainly_invalid_at(const Problem& problem, const Stage& stage, const Rational& t, long prec) {
  const Boundary b(problem, prec);
  const Conditions c = conditions(b, stage, t, t, prec);
  for (const Iv& d : c.distance)
    if (d.neg() || d.zero()) return true;
  bool pos = false, neg = false;
  for (const Iv& m : c.cofactor) {
    if (m.zero()) return true;
    pos |= m.pos(), neg |= m.neg();
  }
  return pos && neg;
}

namespace {

Rational exact_root(const Rational& q) {
  mpz_class n = q.get_num(), d = q.get_den();
  if (!mpz_perfect_square_p(n.get_mpz_t()) || !mpz_perfect_square_p(d.get_mpz_t()))
    throw std::runtime_error("not a rational square: " + to_string(q));
  mpz_sqrt(n.get_mpz_t(), n.get_mpz_t());
  mpz_sqrt(d.get_mpz_t(), d.get_mpz_t());
  return Rational(n, d);
}

}  // namespace

std::array<Rational, 10> exact_contact_conditions(const Problem& problem, const Grasp& g) {
  const ConvexPolygon& poly = problem.polygon;
  const std::size_t n = poly.size();
  const Rational r = exact_root(problem.squared_radius());
  struct Row {
    Rational fx, fy, torque, cx, cy;
  };
  std::array<Row, 4> w;
  for (int i = 0; i < 4; ++i) {
    const FingerPosition& c = g[i];
    const RationalPoint& v = poly.exact_vertex(c.index());
    Rational px = v.x, py = v.y, ux, uy;  // contact point, outward direction
    if (c.kind() == FingerPosition::Kind::edge) {
      const RationalPoint& v1 = poly.exact_vertex((c.index() + 1) % n);
      px += c.lambda() * (v1.x - v.x);
      py += c.lambda() * (v1.y - v.y);
      ux = v1.y - v.y;
      uy = v.x - v1.x;
    } else {
      ux = c.dx();
      uy = c.dy();
    }
    const Rational k = r / exact_root(ux * ux + uy * uy);
    // Inward normal −u (unnormalised); torque c × n.
    w[i] = {-ux, -uy, px * -uy - py * -ux, px + k * ux, py + k * uy};
  }
  auto det = [&](int a, int b, int c) -> Rational {
    return w[a].fx * (w[b].fy * w[c].torque - w[c].fy * w[b].torque) -
           w[b].fx * (w[a].fy * w[c].torque - w[c].fy * w[a].torque) +
           w[c].fx * (w[a].fy * w[b].torque - w[b].fy * w[a].torque);
  };
  std::array<Rational, 10> out{det(1, 2, 3), -det(0, 2, 3), det(0, 1, 3), -det(0, 1, 2)};
  for (int q = 0; q < 6; ++q) {
    const auto& pr = kFingerPairs[q];
    const Rational dx = w[pr[0]].cx - w[pr[1]].cx, dy = w[pr[0]].cy - w[pr[1]].cy;
    out[4 + q] = dx * dx + dy * dy - 4 * r * r;
  }
  return out;
}

bool contact_witness_holds(const Problem& problem, const Grasp& contacts, const Witness& w, std::string* why) {
  const std::array<Rational, 10> v = exact_contact_conditions(problem, contacts);
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (w.reason == FailureReason::finger_overlap) {
    for (int q = 0; q < 6; ++q)
      if (kFingerPairs[q] == w.fingers) return sgn(v[4 + q]) <= 0 ? true : fail("the pair is more than 2r apart");
    return fail("no such finger pair");
  }
  if (w.cofactor < 0 || w.cofactor > 3) return fail("no such cofactor");
  bool pos = false, neg = false;
  for (int k = 0; k < 4; ++k) pos |= sgn(v[k]) > 0, neg |= sgn(v[k]) < 0;
  return sgn(v[w.cofactor]) == 0 || (pos && neg) ? true : fail("the cofactors have one non-zero sign");
}

bool certainly_invalid_on(const Problem& problem, const Stage& stage, const Rational& t0, const Rational& t1,
                          long prec) {
  const Boundary b(problem, prec);
  const Conditions c = conditions(b, stage, t0, t1, prec);
  for (const Iv& d : c.distance)
    if (d.neg()) return true;
  bool pos = false, neg = false;
  for (const Iv& m : c.cofactor) pos |= m.pos(), neg |= m.neg();
  return pos && neg;
}

ConditionValues condition_values(const Problem& problem, const Stage& stage, const Rational& t, long prec) {
  const Boundary b(problem, prec);
  const Conditions c = conditions(b, stage, t, t, prec);
  ConditionValues out;
  for (int k = 0; k < 10; ++k) {
    const Iv& v = k < 4 ? c.cofactor[k] : c.distance[k - 4];
    mpfr_t m, w;
    mpfr_inits2(prec, m, w, static_cast<mpfr_ptr>(nullptr));
    mpfi_mid(m, v.p());
    mpfi_diam_abs(w, v.p());
    mpq_t q;
    mpq_init(q);
    mpfr_get_q(q, m);
    out.mid[k] = Rational(q);
    mpq_clear(q);
    out.width = std::max(out.width, mpfr_get_d(w, MPFR_RNDU));
    mpfr_clears(m, w, static_cast<mpfr_ptr>(nullptr));
  }
  return out;
}

bool certificate_holds(const Problem& problem, const Stage& stage, const CertifiedStage& certified, std::string* why,
                       long prec, int extra_depth) {
  const Boundary b(problem, prec);
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (certified.ranges.empty()) return fail("no ranges");
  Rational expected(0);
  for (const auto& r : certified.ranges) {
    const Rational t0(r[0]), t1(r[1]);
    if (t0 != expected || !(t0 < t1)) return fail("ranges do not tile [0, 1] at " + to_string(t0));
    expected = t1;
    std::vector<std::array<Rational, 3>> todo{{t0, t1, Rational(0)}};
    while (!todo.empty()) {
      auto [a, z, depth] = todo.back();
      todo.pop_back();
      const Conditions c = conditions(b, stage, a, z, prec);
      bool ok = true;
      for (const Iv& m : c.cofactor) ok &= certified.cofactor_sign > 0 ? m.pos() : m.neg();
      for (const Iv& d : c.distance) ok &= d.pos();
      if (ok) continue;
      if (depth >= extra_depth)
        return fail("range [" + to_string(t0) + ", " + to_string(t1) + "] does not re-check");
      const Rational mid = (a + z) / 2;
      todo.push_back({mid, z, depth + 1});
      todo.push_back({a, mid, depth + 1});
    }
  }
  return expected == 1 ? true : fail("ranges stop before t = 1");
}

}  // namespace regrasp::test
