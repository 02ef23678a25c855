// Lookup in the tables of texts that CMake compiles in (cmake/EmbedFiles.cmake): the built-in
// polygons and environments, and the thesis's published tables.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace regrasp {

/// The text stored under `name` in a table of (name, text) pairs, if any.
template <class Table>
std::optional<std::string_view> find_entry(const Table& table, std::string_view name) {
  for (const auto& [n, text] : table)
    if (n == name) return text;
  return std::nullopt;
}

/// The names of a table, in order.
template <class Table>
std::vector<std::string> names_of(const Table& table) {
  std::vector<std::string> out;
  for (const auto& entry : table) out.emplace_back(entry.first);
  return out;
}

}  // namespace regrasp
