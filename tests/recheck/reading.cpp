// Reading the oracle's JSON (docs/model.md §1: a JSON double means its exact binary value):
// numbers, fingers, orders and the query. Part of the independent re-checker (recheck.hpp).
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

// ---- Numbers (docs/model.md §1: a JSON double means its exact binary value) ----

Q exact_of_double(double d) {
  Q q;
  mpq_set_d(q.get_mpq_t(), d);
  return q;
}

}  // namespace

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
  if (k < text.size() && (text[k] == 'e' || text[k] == 'E'))
    scale += std::stol(text.substr(k + 1));
  else if (k != text.size())
    throw std::runtime_error("not a number: \"" + text + "\"");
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

namespace {

Finger finger_of(const json& v) {
  Finger f;
  if (!v.is_object()) {
    f.s = number(v);
    return f;
  }
  if (v.contains("notch")) {
    // "edge i" or "arc j".
    f.kind = Finger::Kind::notch;
    for (std::size_t k = 0; k < 2; ++k) {
      const std::string text = v["notch"].at(k).get<std::string>();
      const bool edge = text.rfind("edge ", 0) == 0;
      if (!edge && text.rfind("arc ", 0) != 0) throw std::runtime_error("not a notch feature: " + text);
      f.notch[k] = {edge, std::stoul(text.substr(edge ? 5 : 4))};
    }
  } else if (v.contains("edge")) {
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

}  // namespace

std::optional<Order> order_of(const json& v) {
  if (v.is_null()) return std::nullopt;
  return v.get<Order>();
}

}  // namespace detail

using namespace detail;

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

}  // namespace recheck

namespace recheck {

bool strictly_convex(const std::vector<std::array<Q, 2>>& v) {
  const std::size_t n = v.size();
  // Each edge direction's half of the circle: 0 from the positive x axis (included) up to the
  // negative one, 1 for the rest; with every turn strictly left, the directions go round once
  // iff they pass from half 1 to half 0 once.
  auto half = [](const Q& x, const Q& y) { return y > 0 || (y == 0 && x > 0) ? 0 : 1; };
  int rounds = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto &a = v[i], &b = v[(i + 1) % n], &c = v[(i + 2) % n];
    const Q ex = b[0] - a[0], ey = b[1] - a[1], fx = c[0] - b[0], fy = c[1] - b[1];
    if (ex * fy - ey * fx <= 0) return false;
    rounds += half(ex, ey) == 1 && half(fx, fy) == 0;
  }
  return rounds == 1;
}

}  // namespace recheck
