// Data compiled into the library: the polygons P1–P4 (the thesis's four shapes, §3.5), the
// non-convex L, U, star and comb (docs/model.md §1), and the workspaces of the roadmaps (open,
// cluttered, narrow_passage), from examples/data/.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "regrasp/model/polygon.hpp"
#include "regrasp/model/environment.hpp"

namespace regrasp {

/// The JSON text of built-in polygon `name` ("P1" … "P4", "L", "U", "star", "comb"), if there is one.
std::optional<std::string_view> builtin_polygon_text(std::string_view name);
/// Built-in polygon `name`, validated, if there is one.
std::optional<Polygon> builtin_polygon(std::string_view name);
/// The built-in polygon names, in order.
std::vector<std::string> builtin_polygon_names();

/// The JSON text of built-in environment `name` ("open", "cluttered", "narrow_passage").
std::optional<std::string_view> builtin_environment_text(std::string_view name);
/// Built-in environment `name`, validated, if there is one.
std::optional<Environment> builtin_environment(std::string_view name);
std::vector<std::string> builtin_environment_names();

}  // namespace regrasp
