// The conformance suite's categories on simple polygons (docs/conformance.md, docs/model.md §2's
// note on simple polygons): fingers passing notches of Γ, fingers in a pocket that is open at
// d/75, and a finger exactly at the origin's notch, where both its contacts count. Drawn on the
// built-in L, U, star and comb, valid and invalid cases in about equal numbers.
#include <algorithm>
#include <array>
#include <cmath>

#include "suite_builder.hpp"
#include "regrasp/model/problem.hpp"

namespace regrasp::conformance {
namespace {

const char* const kNonConvex[] = {"L", "U", "star", "comb"};

// A parameter moved by d along Γ, into [0, 1).
double wrapped(double s) { return s - std::floor(s); }

json parameters(const std::array<double, 4>& s) { return json{s[0], s[1], s[2], s[3]}; }

// Where the notches of a built-in's Γ are at r = d/K, as parameters.
std::vector<double> notches_of(const char* name, long factor) {
  return regrasp::notch_parameters(
      Problem(*builtin_polygon(name), FingerRadius::relative(Rational(factor))).boundary.locus());
}

// The stretches of Γ (as parameter ranges) along edges 3, 4 and 5 — the U's slot and the comb's
// narrow gap — at r = d/75, where the pocket is open.
std::vector<std::array<double, 2>> pocket_ranges(const char* name) {
  const Problem p(*builtin_polygon(name), FingerRadius::relative(Rational(75)));
  const FingerLocus& locus = p.boundary.locus();
  std::vector<std::array<double, 2>> out;
  double at = 0;
  for (const LocusPiece& piece : locus.pieces) {
    if (piece.kind == LocusPiece::Kind::segment && piece.feature >= 3 && piece.feature <= 5)
      out.push_back({at / locus.length, (at + piece.length) / locus.length});
    at += piece.length;
  }
  return out;
}

// Keeps a case while its kind (valid or invalid, by the exact answer) is short of half.
void keep_balanced(SuiteBuilder& b, const std::string& category, int size, const json& q, std::array<int, 2>& kinds) {
  auto answered = b.answers(q);
  if (!answered) return;
  const std::string verdict = answered->first["verdict"].get<std::string>();
  if (verdict == "degenerate") return;
  int& kind = kinds[verdict == "valid" ? 0 : 1];
  if (kind >= (size + 1) / 2) return;
  if (b.keep(category, q, std::move(*answered))) ++kind;
}

// A built-in's vertex list started at its first reflex vertex (Γ's origin then a notch).
json from_a_reflex_vertex(const char* name) {
  const Polygon p = *builtin_polygon(name);
  const std::size_t n = p.size();
  std::size_t first = 0;
  while (orientation(p.exact_vertex((first + n - 1) % n), p.exact_vertex(first), p.exact_vertex((first + 1) % n)) > 0)
    ++first;
  const json v = vertices_of(name);
  json out = json::array();
  for (std::size_t k = 0; k < n; ++k) out.push_back(v[(first + k) % n]);
  return out;
}

}  // namespace

// notch_crossings: a parallel regrasp in which finger 0 passes a notch (from up to 1/40 of Γ
// before it to up to 1/40 after) while the others move a little, at d/25 and d/75.
void add_notch_crossings(SuiteBuilder& b, int size, Rng& rng) {
  std::array<int, 2> kinds{};
  for (int k = 0; k < 400 * size && kinds[0] + kinds[1] < size; ++k) {
    const char* name = kNonConvex[k % 4];
    const long factor = (k / 4) % 2 ? 75 : 25;
    const std::vector<double> notches = notches_of(name, factor);
    const double at = notches[rng.next() % notches.size()];
    std::array<double, 4> from{}, to{};
    from[0] = wrapped(at - rng.uniform01() / 40);
    to[0] = wrapped(at + rng.uniform01() / 40);
    for (int i = 1; i < 4; ++i) {
      from[i] = rng.uniform01();
      to[i] = wrapped(from[i] + (rng.uniform01() - 0.5) / 50);
    }
    keep_balanced(
        b, "notch_crossings", size,
        regrasp_query(vertices_of(name), {{"factor", factor}}, parameters(from), parameters(to), "parallel", "given"),
        kinds);
  }
}

// fingers_in_pockets: grasps, and regrasps of one finger along the pocket's walls and floor, with
// one or two fingers in the U's slot or the comb's narrow gap, open at d/75.
void add_fingers_in_pockets(SuiteBuilder& b, int size, Rng& rng) {
  std::array<int, 2> kinds{};
  for (int k = 0; k < 400 * size && kinds[0] + kinds[1] < size; ++k) {
    const char* name = k % 2 ? "comb" : "U";
    const std::vector<std::array<double, 2>> pocket = pocket_ranges(name);
    auto in_pocket = [&] {
      const auto& range = pocket[rng.next() % pocket.size()];
      return range[0] + rng.uniform01() * (range[1] - range[0]);
    };
    std::array<double, 4> s{in_pocket(), rng.uniform01(), rng.uniform01(), rng.uniform01()};
    if (rng.next() % 2) s[1] = in_pocket();
    const json radius{{"factor", 75}};
    if (k % 3 == 0) {
      keep_balanced(b, "fingers_in_pockets", size, grasp_query(vertices_of(name), radius, parameters(s)), kinds);
      continue;
    }
    std::array<double, 4> to = s;
    to[0] = in_pocket();
    keep_balanced(b, "fingers_in_pockets", size,
                  regrasp_query(vertices_of(name), radius, parameters(s), parameters(to), "parallel", "given"), kinds);
  }
}

// two_contact_grasps: the vertex list started at a reflex vertex, so s = 0 is the origin's notch
// and a finger there touches both its features; grasps with finger 0 there, and parallel regrasps
// in which it stands there while the others move a little.
void add_two_contact_grasps(SuiteBuilder& b, int size, Rng& rng) {
  std::array<int, 2> kinds{};
  for (int k = 0; k < 400 * size && kinds[0] + kinds[1] < size; ++k) {
    const char* name = kNonConvex[k % 4];
    const json polygon = from_a_reflex_vertex(name), radius{{"factor", (k / 4) % 2 ? 75 : 25}};
    std::array<double, 4> s{0, rng.uniform01(), rng.uniform01(), rng.uniform01()};
    std::sort(s.begin() + 1, s.end());
    if (k % 2 == 0) {
      keep_balanced(b, "two_contact_grasps", size, grasp_query(polygon, radius, parameters(s)), kinds);
      continue;
    }
    std::array<double, 4> to = s;
    for (int i = 1; i < 4; ++i) to[i] = wrapped(s[i] + (rng.uniform01() - 0.5) / 50);
    keep_balanced(b, "two_contact_grasps", size,
                  regrasp_query(polygon, radius, parameters(s), parameters(to), "parallel", "given"), kinds);
  }
}

}  // namespace regrasp::conformance
