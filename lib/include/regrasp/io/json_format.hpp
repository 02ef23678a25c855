// The JSON forms of the model's inputs: numbers (exact strings allowed), polygons, grasps,
// workspaces.
#pragma once

#include <nlohmann/json.hpp>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "regrasp/model/polygon.hpp"
#include "regrasp/model/environment.hpp"
#include "regrasp/model/grasp.hpp"
#include "regrasp/model/placement.hpp"
#include "regrasp/model/problem.hpp"
#include "regrasp/model/rational.hpp"

namespace regrasp {

/// A JSON number (its exact binary double) or a string "p/q", "-1.25", "3e-2" (that exact
/// rational). Throws InputError naming `what` for anything else or a non-finite number.
Rational rational_from_json(const nlohmann::json& value, std::string_view what);

/// A JSON integer as an int64: InputError naming `what` ("`what`: expected `expected`") for another
/// value, and for an integer beyond the int64 range (2^63 is not read as -2^63).
std::int64_t integer_from_json(const nlohmann::json& value, std::string_view what, std::string_view expected);

/// InputError naming the first string under `value` (keys "id" left out) whose number would
/// have more than `max_digits` digits (decimal_size): "polygon.vertices[3][0]: an exact number of
/// 100001 digits, over the limit of 4000". `what` is the path of `value` itself ("" for a query).
void check_number_sizes(const nlohmann::json& value, std::size_t max_digits, const std::string& what = "");

/// An array of [x, y] pairs; throws InputError naming the vertex and coordinate at fault.
std::vector<RationalPoint> vertices_from_json(const nlohmann::json& value, std::string_view what);

/// A polygon as files and queries give it: an array of [x, y] pairs, or an object with a
/// "vertices" array (and optionally "name" and "description"; any other key is an InputError).
std::vector<RationalPoint> polygon_from_json(const nlohmann::json& value, std::string_view what);

/// InputError naming `what` when `object` has a key not in `allowed` (a typo would otherwise
/// be ignored silently).
void check_keys(const nlohmann::json& object, std::initializer_list<std::string_view> allowed, std::string_view what);

/// Four finger parameters, each in [0,1).
Grasp grasp_from_json(const nlohmann::json& value, std::string_view what);

/// Four fingers, each a parameter or an exact contact of `polygon`: {"edge": i, "lambda": λ}
/// or {"vertex": j, "direction": [dx, dy]} (numbers or exact strings), in any mix.
Grasp grasp_from_json(const nlohmann::json& value, const Polygon& polygon, std::string_view what);
/// The same on `problem`: on a polygon that is not convex every exact contact is then on Γ and
/// every notch one of Γ's (require_on_locus), or InputError names the finger and why.
Grasp grasp_from_json(const nlohmann::json& value, const Problem& problem, std::string_view what);
/// True iff some entry of a four-finger array is an object (an exact contact).
bool has_exact_contacts(const nlohmann::json& value);

/// Four distinct finger indices 0–3.
std::array<int, 4> permutation_from_json(const nlohmann::json& value, std::string_view what);

/// A rational as JSON: a number when it is exactly a double, else its exact "p/q" text.
nlohmann::json rational_to_json(const Rational& q);
/// A grasp as JSON, as grasp_from_json reads it: a parameter as rational_to_json gives it, an
/// exact contact as {"edge": i, "lambda": λ} or {"vertex": j, "direction": [dx, dy]}.
nlohmann::json grasp_to_json(const Grasp& g);
nlohmann::json vertices_to_json(const std::vector<RationalPoint>& vertices);

/// {"bounds": [[xmin, ymin], [xmax, ymax]], "obstacles": [[[x, y], ...], ...]}, numbers or
/// exact strings, optionally "name" and "description". InputError names the field, obstacle and
/// vertex at fault, and any other key.
Environment environment_from_json(const nlohmann::json& value, std::string_view what);
/// A built-in environment's name ("open", "cluttered", "narrow_passage") or an environment
/// object as environment_from_json reads it.
Environment environment_from_query(const nlohmann::json& value, std::string_view what);
/// A placement [x, y, θ] of three finite JSON numbers (θ in radians, each its exact double).
Placement placement_from_json(const nlohmann::json& value, std::string_view what);
/// An environment as environment_from_json reads it back exactly: {"bounds", "obstacles"}.
nlohmann::json environment_to_json(const Environment& environment);

}  // namespace regrasp
