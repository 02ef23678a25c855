// Plots of the reproduced tables beside the thesis's (docs/reproductions.md), drawn from the
// tables' tidy CSV (polygon, radius, method, quantity, source, value), so that every report of
// `regrasp reproduce` shows its numbers as well as listing them.
#pragma once

#include <string>

namespace regrasp::experiments {

/// Table 3.2 (grasp-graph edges) against the overlap o: one panel per polygon, radius and
/// method; the thesis's sampled numbers, this project's sampled ones and the exact count (flat:
/// the exact backend has no o). Empty when the table holds no edges.
std::string table_3_2_plot(const std::string& table_3_2_csv);

/// Table 4.1 (roadmap edges and collisions) by connection method: one panel per quantity, the
/// thesis's numbers beside this project's sampled and exact ones (a log axis: the thesis's and
/// this workspace's counts differ by orders of magnitude). Empty when the table holds nothing.
std::string table_4_1_plot(const std::string& table_4_1_csv);

}  // namespace regrasp::experiments
