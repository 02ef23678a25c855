// The bounds of the written verdicts, read from the data file compiled in beside the thesis's
// tables (examples/data/thesis/conclusion_thresholds.csv), and what makes a polygon the thesis's.
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "regrasp/experiments/thesis_tables.hpp"
#include "regrasp/io/builtin_data.hpp"

namespace regrasp::experiments {

ConclusionThreshold conclusion_threshold(std::string_view claim) {
  static const CsvTable table = conclusion_thresholds();
  const std::vector<std::string>* row = table.find({std::string(claim)});
  if (!row) throw std::logic_error("conclusion_thresholds.csv has no claim \"" + std::string(claim) + "\"");
  auto bound = [&](const char* name) -> std::optional<double> {
    const std::size_t c = table.column(name);
    if (c >= row->size() || (*row)[c].empty()) return std::nullopt;
    return std::strtod((*row)[c].c_str(), nullptr);
  };
  return {bound("low"), bound("high")};
}

std::string holds_text(bool yes) { return yes ? "**holds**" : "**does not hold**"; }

std::string holds_text(std::size_t cases, bool yes) { return cases == 0 ? "**not applicable**" : holds_text(yes); }

bool is_thesis_polygon(std::string_view name, const Polygon& polygon) {
  const std::optional<Polygon> builtin = builtin_polygon(std::string(name));
  return builtin && builtin->exact_vertices() == polygon.exact_vertices();
}

}  // namespace regrasp::experiments
