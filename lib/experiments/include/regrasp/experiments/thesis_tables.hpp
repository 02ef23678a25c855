// The thesis's published tables (3.1–3.3, 4.1–4.5), compiled in from examples/data/thesis/, for
// the reproductions to print beside their own numbers.
#pragma once

#include <string_view>

#include "regrasp/io/text_table.hpp"

namespace regrasp::experiments {

/// The CSV text of a thesis table ("3_1" … "3_3", "4_1" … "4_5"); empty for an unknown name.
std::string_view thesis_table_text(std::string_view name);
/// The same table, parsed.
CsvTable thesis_table(std::string_view name);

}  // namespace regrasp::experiments
