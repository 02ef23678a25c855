#include "regrasp/io/json_format.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>

#include "regrasp/io/builtin_data.hpp"
#include "regrasp/model/finger_state.hpp"
#include "regrasp/model/input_error.hpp"

namespace regrasp {
namespace {

std::string type_name(const nlohmann::json& v) { return v.type_name(); }

// "what[i]", made for every entry a reader reads (it names the entry if it is wrong): in place,
// without the temporaries of a chain of string additions.
std::string at(std::string_view what, std::size_t i) {
  std::string out;
  out.reserve(what.size() + 22);
  out.append(what).push_back('[');
  char digits[20];
  const auto end = std::to_chars(digits, digits + sizeof digits, i).ptr;
  out.append(digits, end).push_back(']');
  return out;
}

}  // namespace

Rational rational_from_json(const nlohmann::json& value, std::string_view what) {
  if (value.is_string()) return parse_rational(value.get<std::string>(), what);
  if (value.is_number()) {
    // docs/model.md §1: a JSON number means the exact value of the binary double it parses to.
    const double d = value.get<double>();
    if (!std::isfinite(d)) throw InputError(std::string(what) + ": number is not finite");
    return exact_rational(d);
  }
  throw InputError(std::string(what) + ": expected a number or an exact number string, got " + type_name(value));
}

std::int64_t integer_from_json(const nlohmann::json& value, std::string_view what, std::string_view expected) {
  if (!value.is_number_integer()) throw InputError(std::string(what) + ": expected " + std::string(expected));
  if (value.is_number_unsigned() && value.get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX))
    throw InputError(std::string(what) + ": " + value.dump() + " is too large (expected " + std::string(expected) +
                     ")");
  return value.get<std::int64_t>();
}

namespace {

// The digits of the first string under `value` over `max_digits` (0 if none), its path below
// `value` built in `path` as the search unwinds: nothing is built for a query within the limit.
std::size_t oversized_number(const nlohmann::json& value, std::size_t max_digits, std::string& path) {
  if (value.is_string()) {
    const std::size_t digits = decimal_size(value.get_ref<const std::string&>());
    return digits > max_digits ? digits : 0;
  }
  if (value.is_array())
    for (std::size_t k = 0; k < value.size(); ++k)
      if (const std::size_t digits = oversized_number(value[k], max_digits, path)) {
        path.insert(0, "[" + std::to_string(k) + "]");
        return digits;
      }
  if (value.is_object())
    for (const auto& [key, field] : value.items())
      if (key != "id")
        if (const std::size_t digits = oversized_number(field, max_digits, path)) {
          path.insert(0, "." + key);
          return digits;
        }
  return 0;
}

}  // namespace

void check_number_sizes(const nlohmann::json& value, std::size_t max_digits, const std::string& what) {
  std::string path;
  if (const std::size_t digits = oversized_number(value, max_digits, path)) {
    if (what.empty() && !path.empty() && path[0] == '.') path.erase(0, 1);
    path.insert(0, what);
    throw InputError((path.empty() ? std::string("the query") : path) + ": an exact number of " +
                     std::to_string(digits) + " digits, over the limit of " + std::to_string(max_digits) +
                     " (--max-digits)");
  }
}

std::vector<RationalPoint> vertices_from_json(const nlohmann::json& value, std::string_view what) {
  if (!value.is_array())
    throw InputError(std::string(what) + ": expected an array of [x, y] vertices, got " + type_name(value));
  std::vector<RationalPoint> out;
  out.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) {
    const auto& v = value[i];
    const std::string here = std::string(what) + ": vertex " + std::to_string(i);
    if (!v.is_array() || v.size() != 2) throw InputError(here + ": expected [x, y]");
    out.push_back({rational_from_json(v[0], here + " x"), rational_from_json(v[1], here + " y")});
  }
  return out;
}

void check_keys(const nlohmann::json& object, std::initializer_list<std::string_view> allowed, std::string_view what) {
  for (const auto& [key, value] : object.items()) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string list;
    for (const auto a : allowed) list += (list.empty() ? "\"" : ", \"") + std::string(a) + "\"";
    throw InputError(std::string(what) + ": unknown key \"" + key + "\" (the keys are " + list + ")");
  }
}

std::vector<RationalPoint> polygon_from_json(const nlohmann::json& value, std::string_view what) {
  if (value.is_object()) {
    check_keys(value, {"vertices", "name", "description"}, what);
    if (!value.contains("vertices")) throw InputError(std::string(what) + ": object has no \"vertices\" field");
    return vertices_from_json(value["vertices"], what);
  }
  return vertices_from_json(value, what);
}

Grasp grasp_from_json(const nlohmann::json& value, std::string_view what) {
  if (!value.is_array() || value.size() != 4)
    throw InputError(std::string(what) + ": expected an array of four finger parameters");
  const auto finger = [&](std::size_t i) -> FingerPosition {
    const std::string here = at(what, i);
    // A JSON number is its double exactly (docs/model.md §1): no rational to round back.
    return value[i].is_number_float() ? FingerParameter::make(value[i].get<double>(), here)
                                      : FingerParameter::make(rational_from_json(value[i], here), here);
  };
  // Made in place, left to right: a default position would hold a rational made only to be freed.
  return Grasp{finger(0), finger(1), finger(2), finger(3)};
}

// "edge i" or "arc j": a feature a finger touches, as `explain` names it.
static TouchFeature touch_feature_from_json(const nlohmann::json& value, const std::string& what) {
  const std::string expected = ": expected \"edge i\" or \"arc j\" (i, j indices)";
  if (!value.is_string()) throw InputError(what + expected);
  const std::string& text = value.get_ref<const std::string&>();
  const bool edge = text.rfind("edge ", 0) == 0;
  if (!edge && text.rfind("arc ", 0) != 0) throw InputError(what + expected);
  const std::string digits = text.substr(edge ? 5 : 4);
  if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos)
    throw InputError(what + expected);
  return {edge, static_cast<std::size_t>(std::stoul(digits))};
}

bool has_exact_contacts(const nlohmann::json& value) {
  if (!value.is_array()) return false;
  for (const auto& v : value)
    if (v.is_object()) return true;
  return false;
}

Grasp grasp_from_json(const nlohmann::json& value, const Polygon& polygon, std::string_view what) {
  // Without an exact contact it is a grasp of parameters, read (and its errors named) as such.
  if (!has_exact_contacts(value)) return grasp_from_json(value, what);
  if (value.size() != 4)
    throw InputError(std::string(what) + ": expected an array of four fingers (parameters or exact contacts)");
  Grasp g;
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& v = value[i];
    const std::string here = at(what, i);
    if (!v.is_object()) {
      g[i] = FingerParameter::make(rational_from_json(v, here), here);
      continue;
    }
    auto integer = [&](const char* key) -> long {
      return static_cast<long>(integer_from_json(v[key], here + "." + key, "an integer index"));
    };
    if (v.contains("edge") && v.contains("lambda") && v.size() == 2) {
      g[i] = FingerPosition::on_edge(polygon, integer("edge"), rational_from_json(v["lambda"], here + ".lambda"), here);
    } else if (v.contains("vertex") && v.contains("direction") && v.size() == 2) {
      const auto& d = v["direction"];
      if (!d.is_array() || d.size() != 2) throw InputError(here + ".direction: expected [dx, dy]");
      g[i] = FingerPosition::at_vertex(polygon, integer("vertex"), rational_from_json(d[0], here + ".direction[0]"),
                                       rational_from_json(d[1], here + ".direction[1]"), here);
    } else if (v.contains("notch") && v.size() == 1) {
      const auto& f = v["notch"];
      if (!f.is_array() || f.size() != 2)
        throw InputError(here + ".notch: expected the two features that meet there, e.g. [\"edge 3\", \"arc 5\"]");
      g[i] = FingerPosition::at_notch(polygon, touch_feature_from_json(f[0], here + ".notch[0]"),
                                      touch_feature_from_json(f[1], here + ".notch[1]"), here);
    } else {
      throw InputError(here +
                       ": an exact contact is {\"edge\": i, \"lambda\": l}, {\"vertex\": j, \"direction\": [dx, dy]} "
                       "or {\"notch\": [\"edge i\" or \"arc j\", the other feature]}");
    }
  }
  return g;
}

Grasp grasp_from_json(const nlohmann::json& value, const Problem& problem, std::string_view what) {
  Grasp g = grasp_from_json(value, problem.polygon, what);
  require_on_locus(problem, g, what);
  return g;
}

std::array<int, 4> permutation_from_json(const nlohmann::json& value, std::string_view what) {
  if (!value.is_array() || value.size() != 4)
    throw InputError(std::string(what) + ": expected an array of the four finger indices 0-3");
  std::array<int, 4> p{};
  for (std::size_t i = 0; i < 4; ++i) {
    const std::int64_t k = integer_from_json(value[i], at(what, i), "an integer finger index 0-3");
    if (k < 0 || k > 3) throw InputError(at(what, i) + ": " + std::to_string(k) + " is not a finger index 0-3");
    p[i] = static_cast<int>(k);
  }
  check_permutation(p, what);
  return p;
}

nlohmann::json rational_to_json(const Rational& q) {
  const double d = to_double(q);
  if (std::isfinite(d) && exact_rational(d) == q) return d;
  return to_string(q);
}

nlohmann::json grasp_to_json(const Grasp& g) {
  nlohmann::json out = nlohmann::json::array();
  for (const FingerPosition& p : g) {
    switch (p.kind()) {
      case FingerPosition::Kind::parameter:
        out.push_back(rational_to_json(p.parameter().exact));
        break;
      case FingerPosition::Kind::edge:
        out.push_back({{"edge", p.index()}, {"lambda", rational_to_json(p.lambda())}});
        break;
      case FingerPosition::Kind::vertex:
        out.push_back({{"vertex", p.index()}, {"direction", {rational_to_json(p.dx()), rational_to_json(p.dy())}}});
        break;
      case FingerPosition::Kind::notch:
        out.push_back({{"notch", {to_string(p.notch_features()[0]), to_string(p.notch_features()[1])}}});
        break;
    }
  }
  return out;
}

nlohmann::json vertices_to_json(const std::vector<RationalPoint>& vertices) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& v : vertices) out.push_back({rational_to_json(v.x), rational_to_json(v.y)});
  return out;
}

Environment environment_from_json(const nlohmann::json& value, std::string_view what) {
  const std::string w(what);
  if (!value.is_object() || !value.contains("bounds"))
    throw InputError(w + ": expected an object with \"bounds\" and \"obstacles\"");
  check_keys(value, {"bounds", "obstacles", "name", "description"}, w);
  const auto corners = vertices_from_json(value.at("bounds"), w + ".bounds");
  if (corners.size() != 2) throw InputError(w + ".bounds: expected two corners [[xmin, ymin], [xmax, ymax]]");
  BoundingRectangle b{corners[0].x, corners[0].y, corners[1].x, corners[1].y};
  std::vector<Obstacle> obstacles;
  if (value.contains("obstacles")) {
    const auto& list = value.at("obstacles");
    if (!list.is_array()) throw InputError(w + ".obstacles: expected an array of polygons");
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::string here = w + ".obstacles[" + std::to_string(k) + "]";
      obstacles.emplace_back(vertices_from_json(list[k], here), here);
    }
  }
  return Environment(std::move(b), std::move(obstacles), w);
}

nlohmann::json environment_to_json(const Environment& e) {
  const auto& b = e.bounds();
  nlohmann::json obstacles = nlohmann::json::array();
  for (const auto& o : e.obstacles()) {
    nlohmann::json poly = nlohmann::json::array();
    // Explicit arrays: a braced pair of a string and a value would read as an object's field.
    for (const auto& v : o.exact_vertices())
      poly.push_back(nlohmann::json::array({rational_to_json(v.x), rational_to_json(v.y)}));
    obstacles.push_back(poly);
  }
  return {
      {"bounds", nlohmann::json::array({nlohmann::json::array({rational_to_json(b.xmin), rational_to_json(b.ymin)}),
                                        nlohmann::json::array({rational_to_json(b.xmax), rational_to_json(b.ymax)})})},
      {"obstacles", obstacles}};
}

}  // namespace regrasp

namespace regrasp {

Environment environment_from_query(const nlohmann::json& value, std::string_view what) {
  if (value.is_string()) {
    auto builtin = builtin_environment(value.get<std::string>());
    if (!builtin)
      throw InputError(std::string(what) + ": \"" + value.get<std::string>() +
                       "\" is not a built-in environment (open, cluttered, narrow_passage, slot)");
    return std::move(*builtin);
  }
  if (!value.is_object())
    throw InputError(std::string(what) + ": expected a built-in environment's name or {\"bounds\", \"obstacles\"}");
  return environment_from_json(value, what);
}

Placement placement_from_json(const nlohmann::json& value, std::string_view what) {
  if (!value.is_array() || value.size() != 3)
    throw InputError(std::string(what) + ": expected a placement [x, y, theta] (theta in radians)");
  std::array<double, 3> v{};
  static constexpr const char* kNames[] = {"x", "y", "theta"};
  for (std::size_t k = 0; k < 3; ++k) {
    if (value[k].is_string())
      throw InputError(std::string(what) + "." + kNames[k] +
                       ": expected a number, not a string (a placement is in "
                       "doubles, written as JSON numbers)");
    if (!value[k].is_number() || !std::isfinite(value[k].get<double>()))
      throw InputError(std::string(what) + "." + kNames[k] + ": expected a finite number");
    v[k] = value[k].get<double>();
  }
  return {v[0], v[1], v[2]};
}

}  // namespace regrasp
