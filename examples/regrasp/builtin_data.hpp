// Data compiled into the program: the polygons P1–P4 and the thesis's published tables.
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
/// The CSV text of a thesis table ("3_1", "3_2", "3_3").
std::string_view thesis_table(std::string_view name);

}  // namespace regrasp::cli
