// Small line charts as SVG, in a grid of panels (the study's plots).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace regrasp {

struct PlotSeries {
  std::string label;
  std::string colour;  ///< any SVG colour
  bool dashed = false;
  std::vector<std::pair<double, double>> points;  ///< (x, y); on a log axis, y ≤ 0 is drawn on the floor
};

struct PlotPanel {
  std::string title;
  std::vector<PlotSeries> series;
};

struct PlotLayout {
  std::string title, x_label, y_label, note;
  std::vector<std::pair<double, std::string>> x_ticks;  ///< positions (in x) and labels
  bool log_y = true;
  int columns = 2;
};

/// A self-contained SVG: one panel per entry, `columns` per row, a shared legend (from the first
/// panel's series) and a note under the title. On a log axis the range runs from the decade
/// below the smallest positive value to the decade above the largest; values ≤ 0 are drawn as
/// hollow markers on the floor, labelled "0".
std::string svg_panel_grid(const std::vector<PlotPanel>& panels, const PlotLayout& layout);

}  // namespace regrasp
