// The thesis's published tables (3.1–3.3, 4.1–4.5), compiled in from examples/data/thesis/, for
// the reproductions to print beside their own numbers.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "regrasp/io/text_table.hpp"
#include "regrasp/model/polygon.hpp"

namespace regrasp::experiments {

/// The CSV text of a thesis table ("3_1" … "3_3", "4_1" … "4_5"); empty for an unknown name.
std::string_view thesis_table_text(std::string_view name);
/// The same table, parsed.
CsvTable thesis_table(std::string_view name);

/// The bounds of the written verdicts (examples/data/thesis/conclusion_thresholds.csv), parsed.
CsvTable conclusion_thresholds();

/// A bound on one figure by which a reproduction judges a conclusion of the thesis stated in
/// words: the conclusion holds when low < figure < high; an absent bound is open.
struct ConclusionThreshold {
  std::optional<double> low, high;
  bool holds(double figure) const { return (!low || figure > *low) && (!high || figure < *high); }
};
/// The threshold the file gives `claim`; throws std::logic_error for a claim it does not name
/// (a reproduction asking for a bound the data lack is a defect, not an input error).
ConclusionThreshold conclusion_threshold(std::string_view claim);

/// How the written comparisons mark a conclusion: "**holds**" or "**does not hold**".
std::string holds_text(bool yes);
/// The same for a conclusion judged over `cases` cases: with none it is "**not applicable**"
/// (a conclusion without data neither holds nor fails).
std::string holds_text(std::size_t cases, bool yes);

/// Whether a study polygon is the thesis's P1–P4 (docs/reproductions.md): named so and with
/// exactly the built-in's vertices. A file that is merely called P1.json is not.
bool is_thesis_polygon(std::string_view name, const Polygon& polygon);

}  // namespace regrasp::experiments
