#include "regrasp/io/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "regrasp/io/markup_text.hpp"
#include "regrasp/io/text_table.hpp"

namespace regrasp {
namespace {

constexpr double kPanelWidth = 360, kPanelHeight = 240;
constexpr double kLeft = 62, kRight = 24, kTop = 28, kBottom = 44;
constexpr double kHeader = 64, kLegendRow = 18;

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

std::string decade_label(int e) {
  if (e == 0) return "1";
  if (e == 1) return "10";
  if (e == -1) return "0.1";
  return "1e" + std::to_string(e);
}

}  // namespace

std::string svg_panel_grid(const std::vector<PlotPanel>& panels, const PlotLayout& layout) {
  // The shared ranges.
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (const auto& p : panels)
    for (const auto& s : p.series)
      for (auto [x, y] : s.points) {
        xmin = std::min(xmin, x), xmax = std::max(xmax, x);
        if (!layout.log_y || y > 0) ymin = std::min(ymin, y), ymax = std::max(ymax, y);
      }
  for (const auto& t : layout.x_ticks) xmin = std::min(xmin, t.first), xmax = std::max(xmax, t.first);
  if (xmin > xmax) xmin = 0, xmax = 1;
  if (xmax == xmin) xmax = xmin + 1;
  int e0 = 0, e1 = 1;
  if (layout.log_y) {
    if (ymin > ymax) ymin = 1, ymax = 10;
    e0 = static_cast<int>(std::floor(std::log10(ymin))) - 1;
    e1 = static_cast<int>(std::ceil(std::log10(ymax)));
    if (e1 <= e0 + 1) e1 = e0 + 2;
  } else {
    if (ymin > ymax) ymin = 0, ymax = 1;
    ymin = std::min(ymin, 0.0);
    if (ymax == ymin) ymax = ymin + 1;
  }
  const int columns = std::max(1, layout.columns);
  const int rows = static_cast<int>((panels.size() + columns - 1) / columns);
  const std::size_t legend_entries = panels.empty() ? 0 : panels.front().series.size();
  const double legend_height = kLegendRow * static_cast<double>((legend_entries + 1) / 2) + 8;
  const double width = columns * kPanelWidth, height = kHeader + rows * kPanelHeight + legend_height;

  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width) << "\" height=\"" << num(height)
      << "\" viewBox=\"0 0 " << num(width) << ' ' << num(height) << "\" font-family=\"sans-serif\" font-size=\"11\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << num(width / 2) << "\" y=\"20\" text-anchor=\"middle\" font-size=\"15\">"
      << markup_escaped(layout.title) << "</text>\n<text x=\"" << num(width / 2)
      << "\" y=\"38\" text-anchor=\"middle\" fill=\"#555\">" << markup_escaped(layout.note) << "</text>\n";

  for (std::size_t k = 0; k < panels.size(); ++k) {
    const double ox = static_cast<double>(k % columns) * kPanelWidth;
    const double oy = kHeader + static_cast<double>(k / columns) * kPanelHeight;
    const double pw = kPanelWidth - kLeft - kRight, ph = kPanelHeight - kTop - kBottom;
    const auto X = [&](double x) { return ox + kLeft + (x - xmin) / (xmax - xmin) * pw; };
    const auto Y = [&](double y) {
      const double f = layout.log_y ? (std::log10(y) - e0) / (e1 - e0) : (y - ymin) / (ymax - ymin);
      return oy + kTop + (1 - f) * ph;
    };
    const double floor_y = layout.log_y ? Y(std::pow(10.0, e0)) : Y(ymin);
    svg << "<g>\n<text x=\"" << num(ox + kLeft + pw / 2) << "\" y=\"" << num(oy + 16)
        << "\" text-anchor=\"middle\" font-size=\"12\">" << markup_escaped(panels[k].title) << "</text>\n"
        << "<rect x=\"" << num(ox + kLeft) << "\" y=\"" << num(oy + kTop) << "\" width=\"" << num(pw) << "\" height=\""
        << num(ph) << "\" fill=\"none\" stroke=\"#999\"/>\n";
    if (layout.log_y)
      for (int e = e0; e <= e1; ++e) {
        const double y = Y(std::pow(10.0, e));
        svg << "<line x1=\"" << num(ox + kLeft) << "\" y1=\"" << num(y) << "\" x2=\"" << num(ox + kLeft + pw)
            << "\" y2=\"" << num(y) << "\" stroke=\"#eee\"/>\n<text x=\"" << num(ox + kLeft - 4) << "\" y=\""
            << num(y + 4) << "\" text-anchor=\"end\">" << (e == e0 ? "0" : decade_label(e)) << "</text>\n";
      }
    else
      for (int s = 0; s <= 4; ++s) {
        const double v = ymin + (ymax - ymin) * s / 4.0;
        svg << "<text x=\"" << num(ox + kLeft - 4) << "\" y=\"" << num(Y(v) + 4) << "\" text-anchor=\"end\">"
            << significant(v) << "</text>\n";
      }
    for (const auto& [x, label] : layout.x_ticks)
      svg << "<text x=\"" << num(X(x)) << "\" y=\"" << num(oy + kTop + ph + 14) << "\" text-anchor=\"middle\">"
          << markup_escaped(label) << "</text>\n";
    svg << "<text x=\"" << num(ox + kLeft + pw / 2) << "\" y=\"" << num(oy + kTop + ph + 32)
        << "\" text-anchor=\"middle\" fill=\"#555\">" << markup_escaped(layout.x_label) << "</text>\n"
        << "<text transform=\"translate(" << num(ox + 14) << ',' << num(oy + kTop + ph / 2)
        << ") rotate(-90)\" text-anchor=\"middle\" fill=\"#555\">" << markup_escaped(layout.y_label) << "</text>\n";
    for (const auto& s : panels[k].series) {
      std::ostringstream path;
      for (std::size_t i = 0; i < s.points.size(); ++i) {
        const auto [x, y] = s.points[i];
        const double py = layout.log_y && y <= 0 ? floor_y : Y(y);
        path << (i ? " L" : "M") << num(X(x)) << ' ' << num(py);
      }
      svg << "<path d=\"" << path.str() << "\" fill=\"none\" stroke=\"" << s.colour << "\" stroke-width=\"1.6\""
          << (s.dashed ? " stroke-dasharray=\"5 3\"" : "") << "/>\n";
      for (auto [x, y] : s.points) {
        const bool on_floor = layout.log_y && y <= 0;
        svg << "<circle cx=\"" << num(X(x)) << "\" cy=\"" << num(on_floor ? floor_y : Y(y)) << "\" r=\"2.6\" fill=\""
            << (on_floor ? "white" : s.colour) << "\" stroke=\"" << s.colour << "\"/>\n";
      }
    }
    svg << "</g>\n";
  }
  if (!panels.empty()) {
    const double ly = kHeader + rows * kPanelHeight + 12;
    for (std::size_t k = 0; k < legend_entries; ++k) {
      const auto& s = panels.front().series[k];
      const double x = 20 + static_cast<double>(k % 2) * (width / 2), y = ly + kLegendRow * static_cast<double>(k / 2);
      svg << "<line x1=\"" << num(x) << "\" y1=\"" << num(y) << "\" x2=\"" << num(x + 28) << "\" y2=\"" << num(y)
          << "\" stroke=\"" << s.colour << "\" stroke-width=\"1.6\"" << (s.dashed ? " stroke-dasharray=\"5 3\"" : "")
          << "/>\n<text x=\"" << num(x + 34) << "\" y=\"" << num(y + 4) << "\">" << markup_escaped(s.label)
          << "</text>\n";
    }
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace regrasp
