// The checks of a grasp's or regrasp's answer: its witness at its exact instant, a touch at an
// irrational instant (a polynomial's only zero), every range of a certificate by subdivision. Part
// of the independent re-checker (recheck.hpp).
#include "recheck_parts.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>
#include <utility>

namespace recheck {
namespace detail {

namespace {

// A state with a finger exactly at a notch of Γ (a grasp by parameters at the origin's, s = 0, or
// a route's notch instant): its form-closure claim by the positive span of every contact's
// wrench, the separating pair it names.
std::string check_notch_grasp(const Conditions::Choice& c, const json& a) {
  const json fc = a.value("form_closure", json());
  if (a.contains("contacts") && a["contacts"].get<std::array<int, 4>>() != c.contacts)
    return "the contact counts differ";
  if (fc == true && c.span == 0) return "form closure is not certain";
  if (fc == true && c.span == 2) return "cannot re-check: the positive span is not settled here";
  if (fc != false) return "";
  if (!a.contains("separating_pair")) return "no separating pair is named";
  const int s = separates(c.wrenches, a["separating_pair"].get<std::array<int, 2>>());
  if (s == 0) return "the separating pair does not separate";
  return s == 2 ? "cannot re-check: the separating pair's sides are not settled here" : "";
}

// The failure a witness claims at its instant; "" when it holds. Which cofactor or pair the
// backend names depends on the signs it settled (docs/model.md §3, §4: a certified backend
// ignores the conditions it has not settled), so the name is checked for what it claims: the
// named pair is within 2r, or the named cofactor is zero or certainly opposite to another.
std::string check_failure(const Conditions& c, const json& w) {
  if (w.at("reason") == "finger_overlap") {
    const std::array<int, 2> pair = w.at("fingers").get<std::array<int, 2>>();
    for (int p = 0; p < 6; ++p)
      if (kPairs[p] == pair)
        return c.sign[4 + p] == -1 || c.sign[4 + p] == 0 ? "" : "the pair is not certainly within 2r";
    return "no such finger pair";
  }
  if (w.contains("contacts")) {
    // A finger at a notch there, touching twice: the state's wrenches do not positively span.
    if (c.choices.size() != 1 || !c.choices.front().at_notch) return "no finger is certainly at a notch there";
    json claim{{"form_closure", false}, {"contacts", w["contacts"]}};
    if (w.contains("separating_pair")) claim["separating_pair"] = w["separating_pair"];
    return check_notch_grasp(c.choices.front(), claim);
  }
  const int k = w.at("cofactor").get<int>();
  if (k < 0 || k > 3) return "no such cofactor";
  if (!c.single()) return "cannot re-check: a finger may be at a notch of the finger locus there";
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
std::string check_touch(const Query& q, const Boundary& bd, const std::optional<Order>& order, int stage,
                        const json& w) {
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
  const std::array<Travel, 4>& tr = bd.travels();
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
  const std::array<ContactRow, 4> ra = contact_rows(q, tr, order, stage, ta),
                                  rb = contact_rows(q, tr, order, stage, tb);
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
  if (!remainder(n.k[0], phi).empty())
    return "root_of: the polynomial's zero is not one of the pair's squared-out separation";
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
    if (const int sx = at_z(x).sign(); sx == 1 || sx == -1)
      return "root_of: the pair's separation is not 2r at the zero";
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

// An invalid regrasp's witness at its exact instant (docs/model.md §8).
std::string check_witness(const Query& q, const Boundary& b, const json& a, bool all_orders) {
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
    const std::string why = check_touch(q, b, order, stage, w);
    return why.empty() ? "" : "witness at stage " + std::to_string(stage) + ": " + why;
  }
  if (w.contains("sign_change")) {
    // A loss by continuity (docs/model.md §8): the cofactor is certainly of one sign at the
    // earlier instant and certainly of the other at t, so it is zero in between — provided no
    // finger passes a notch of Γ in between, where the cofactors jump.
    const Q from = parse_text(w["sign_change"].at("t_exact").get<std::string>());
    const int sign = w["sign_change"].at("sign").get<int>();
    const int k = w.at("cofactor").get<int>();
    if (k < 0 || k > 3) return "no such cofactor";
    if (sign != 1 && sign != -1) return "the sign change's sign is not +1 or -1";
    if (from < 0 || from >= t) return "the sign change's instants are not ordered in [0, 1]";
    if (!conditions(q, b, order, stage, from, t).single())
      return "sign change: a finger may be at a notch between its instants";
    if (conditions(q, b, order, stage, from, from).sign[k] != sign)
      return "sign change: the cofactor's sign at " + from.get_str() + " is not certainly the one claimed";
    if (conditions(q, b, order, stage, t, t).sign[k] != -sign)
      return "sign change: the cofactor's sign at " + t.get_str() + " is not certainly the opposite";
    return "";
  }
  const std::string why = check_failure(conditions(q, b, order, stage, t, t), w);
  return why.empty() ? "" : "witness at stage " + std::to_string(stage) + ", t = " + t.get_str() + ": " + why;
}

// Whether every state of [t0, t1] certainly holds what a certificate's part claims: the pairs
// apart and, for every choice of side of a finger that may be at a notch, all four cofactors of
// the part's sign (of one sign each, for a part across a notch: docs/model.md §8).
bool range_holds(const Query& q, const Boundary& b, const std::optional<Order>& order, int stage, const Q& t0,
                 const Q& t1, int sign) {
  const Conditions c = conditions(q, b, order, stage, t0, t1);
  for (int p = 0; p < 6; ++p)
    if (c.sign[4 + p] != 1) return false;
  bool holds = true;
  for (const Conditions::Choice& choice : c.choices) {
    // A finger at a notch touches twice: its state is proved by the positive span of them all.
    if (choice.at_notch) {
      holds = holds && choice.span == 1;
      continue;
    }
    const int want = sign == 0 ? choice.sign[0] : sign;
    for (int k = 0; k < 4; ++k) holds = holds && (want == 1 || want == -1) && choice.sign[k] == want;
  }
  if (holds || !c.affine_cofactors || sign == 0 || !c.single()) return holds;
  // A cofactor too near zero for a range enclosure: its two ends decide.
  const Conditions lower = conditions(q, b, order, stage, t0, t0);
  const Conditions upper = conditions(q, b, order, stage, t1, t1);
  for (int k = 0; k < 4; ++k)
    if (!(c.sign[k] == sign || (lower.sign[k] == sign && upper.sign[k] == sign))) return false;
  return true;
}

// A valid regrasp's certificate: every stage's parts tile [0, 1], and each range re-checks by
// subdivision down to `extra_depth` halvings.
std::string check_certificate(const Query& q, const Boundary& b, const json& a, bool all_orders, int extra_depth) {
  if (!a.contains("certificate")) return "no certificate";
  const json& cert = a["certificate"];
  std::optional<Order> order = q.order;
  if (all_orders) {
    order = order_of(cert.value("order", json()));
    const auto valid = a.at("valid_orders").get<std::vector<Order>>();
    if (!order || std::find(valid.begin(), valid.end(), *order) == valid.end())
      return "the certified order is not valid";
  }
  const std::size_t stages = q.sequential ? 4 : 1;
  std::vector<std::optional<Q>> reached(stages);
  for (const json& s : cert.at("stages")) {
    const int stage = s.at("stage");
    if (stage < 0 || static_cast<std::size_t>(stage) >= stages) return "the certificate names no such stage";
    const int sign = s.at("cofactor_sign");
    const bool across = s.value("across_notch", false);
    if (across ? sign != 0 : sign != 1 && sign != -1) return "a part's cofactor sign does not fit its kind";
    Q& expected = reached[stage].emplace(reached[stage].value_or(Q(0)));
    for (const json& r : s.at("ranges")) {
      const Q t0 = parse_text(r.at(0).get<std::string>()), t1 = parse_text(r.at(1).get<std::string>());
      if (t0 != expected || !(t0 < t1 || (across && t0 == t1)))
        return "the ranges do not tile [0, 1] at " + t0.get_str();
      expected = t1;
      std::vector<std::pair<std::pair<Q, Q>, int>> todo{{{t0, t1}, 0}};
      while (!todo.empty()) {
        const auto [range, depth] = todo.back();
        todo.pop_back();
        if (range_holds(q, b, order, stage, range.first, range.second, sign)) continue;
        if (depth >= extra_depth || range.first == range.second)
          return "stage " + std::to_string(stage) + ": [" + t0.get_str() + ", " + t1.get_str() + "] does not re-check";
        const Q mid = (range.first + range.second) / 2;
        todo.push_back({{mid, range.second}, depth + 1});
        todo.push_back({{range.first, mid}, depth + 1});
      }
    }
  }
  for (const auto& r : reached) {
    if (!r) return "the certificate does not cover every stage";
    if (*r != 1) return "the ranges stop before t = 1";
  }
  return "";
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
  if (verdict == "invalid") return check_witness(q, b, a, all_orders);
  if (verdict != "valid") return "";
  return check_certificate(q, b, a, all_orders, extra_depth);
}

std::string check_grasp(const Query& q, const json& a, long prec) {
  Query still = q;
  still.regrasp = true, still.sequential = false, still.from = q.grasp, still.to = q.grasp;
  const Boundary b(still, prec);
  const Conditions c = conditions(still, b, std::nullopt, 0, Q(0), Q(0));
  const json fc = a.value("form_closure", json()), feasible = a.value("feasible", json());
  if (c.choices.size() != 1) return "cannot re-check: a finger may be at a notch of the finger locus";
  if (c.choices.front().at_notch) {
    if (const std::string why = check_notch_grasp(c.choices.front(), a); !why.empty()) return why;
  } else if (fc == true) {
    for (int k = 1; k < 4; ++k)
      if (c.sign[k] != c.sign[0] || c.sign[0] == 0 || c.sign[0] == 2) return "form closure is not certain";
  }
  if (fc == false && !c.choices.front().at_notch) {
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

// A regrasp between exact contacts on a simple polygon: every contact on this checker's Γ, not
// in a pocket closed at the radius (docs/model.md §2's note: an input error, never a verdict).
std::string contacts_on_locus(const Query& q) {
  const Locus locus(q.vertices, squared_radius(q), 128);
  for (int i = 0; i < 4; ++i)
    for (const auto& [f, which] : {std::pair{q.from[i], "start"}, std::pair{q.to[i], "end"}}) {
      const int on = locus.holds(f);
      const std::string name = "finger " + std::to_string(i) + "'s " + which;
      if (on == 0) return name + " is not on the finger locus, yet the answer is a verdict";
      if (on == 2) return "cannot re-check: whether " + name + " is on the finger locus";
    }
  return "";
}

}  // namespace

}  // namespace detail

using namespace detail;

std::string check_answer(const Query& q, const json& answer, long precision, int extra_depth) {
  try {
    if (!strictly_convex(q.vertices)) {
      // On a simple polygon parameters are re-checked on this checker's own Γ (finger_locus.cpp),
      // a grasp of exact contacts from its contacts (simple_grasps.cpp).
      auto all = [](const std::array<Finger, 4>& g, bool contacts) {
        return std::all_of(g.begin(), g.end(), [&](const Finger& f) { return is_contact(f) == contacts; });
      };
      if (q.regrasp ? all(q.from, false) && all(q.to, false) : all(q.grasp, false))
        return q.regrasp ? check_regrasp(q, answer, precision, extra_depth) : check_grasp(q, answer, precision);
      if (q.regrasp && all(q.from, true) && all(q.to, true)) {
        if (answer.contains("verdict"))
          if (const std::string why = contacts_on_locus(q); !why.empty()) return why;
        return check_regrasp(q, answer, precision, extra_depth);
      }
      if (q.regrasp || !all(q.grasp, true)) return kNotRechecked;
      return check_simple_grasp(q, answer, precision, [&] { return check_grasp(q, answer, precision); });
    }
    return q.regrasp ? check_regrasp(q, answer, precision, extra_depth) : check_grasp(q, answer, precision);
  } catch (const std::exception& e) {
    return std::string("cannot re-check: ") + e.what();
  }
}

}  // namespace recheck
