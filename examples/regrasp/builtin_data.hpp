// Data compiled into the program: the polygons P1–P4, the environments and the thesis's tables.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace regrasp::cli {

/// The JSON text of built-in polygon `name` ("P1" … "P4"), if there is one.
std::optional<std::string_view> builtin_polygon(std::string_view name);
/// The built-in polygon names, in order.
std::vector<std::string> builtin_polygon_names();
/// The JSON text of built-in environment `name` ("open", "cluttered", "narrow_passage").
std::optional<std::string_view> builtin_environment(std::string_view name);
std::vector<std::string> builtin_environment_names();
/// The CSV text of a thesis table ("3_1" … "3_3", "4_1" … "4_5").
std::string_view thesis_table(std::string_view name);

}  // namespace regrasp::cli
