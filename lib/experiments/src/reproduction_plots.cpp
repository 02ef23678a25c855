// Plots of the reproduced tables (reproduction_plots.hpp).
#include "regrasp/experiments/reproduction_plots.hpp"

#include <algorithm>
#include <map>
#include <sstream>
#include <vector>

#include "regrasp/io/svg_plot.hpp"

namespace regrasp::experiments {
namespace {

// One row of a tidy table: its named columns.
using Row = std::map<std::string, std::string>;

std::vector<Row> tidy_rows(const std::string& csv) {
  std::istringstream in(csv);
  std::vector<std::string> header;
  std::vector<Row> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
    if (header.empty()) {
      header = cells;
      continue;
    }
    // A row with a cell missing or empty (the thesis's "-") is not drawn.
    if (cells.size() != header.size() || std::find(cells.begin(), cells.end(), "") != cells.end()) continue;
    Row row;
    for (std::size_t k = 0; k < header.size(); ++k) row[header[k]] = cells[k];
    rows.push_back(std::move(row));
  }
  return rows;
}

const char* colour_of(const std::string& source) {
  return source == "thesis" ? "#777777" : source == "sampled" ? "#1f77b4" : "#d62728";
}

// The overlap in "edges (o = 0.80)", or -1 for the exact count's "edges".
double overlap_of(const std::string& quantity) {
  const std::size_t at = quantity.find("o = ");
  return at == std::string::npos ? -1 : std::stod(quantity.substr(at + 4));
}

using Panels = std::map<std::string, std::map<std::string, PlotSeries>>;

// The panels named in `order`, each with the series of `sources` it has, in that order.
std::vector<PlotPanel> ordered_panels(const std::vector<std::string>& order, Panels& panels,
                                      const std::vector<std::string>& sources) {
  std::vector<PlotPanel> out;
  for (const std::string& name : order) {
    PlotPanel p{name, {}};
    for (const std::string& source : sources)
      if (panels[name].count(source)) p.series.push_back(panels[name][source]);
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace

std::string table_3_2_plot(const std::string& table_3_2_csv) {
  std::vector<std::string> order;  // panels in the table's order
  Panels panels;
  std::map<std::string, double> exact;
  double lo = 1, hi = 0;
  for (const Row& row : tidy_rows(table_3_2_csv)) {
    const std::string panel = row.at("polygon") + ", " + row.at("radius") + ", " + row.at("method");
    if (!panels.count(panel)) order.push_back(panel);
    const double o = overlap_of(row.at("quantity")), value = std::stod(row.at("value"));
    if (o < 0) {
      exact[panel] = value;
      continue;
    }
    lo = std::min(lo, o), hi = std::max(hi, o);
    PlotSeries& s = panels[panel][row.at("source")];
    s.label = row.at("source") == "thesis" ? "the thesis (sampled)" : "sampled here";
    s.colour = colour_of(row.at("source"));
    s.dashed = row.at("source") == "thesis";
    s.points.emplace_back(o, value);
  }
  if (order.empty()) return "";
  std::vector<PlotPanel> out = ordered_panels(order, panels, {"thesis", "sampled"});
  for (PlotPanel& p : out)
    if (exact.count(p.title))
      p.series.push_back({"exact (no o)", colour_of("exact"), false, {{lo, exact[p.title]}, {hi, exact[p.title]}}});
  PlotLayout layout;
  layout.title = "Table 3.2: grasp-graph edges against the overlap o";
  layout.x_label = "o (sample overlap)";
  layout.y_label = "edges";
  layout.note = "means over the runs; the exact backend decides the continuum, so its count has no o";
  for (double o : {0.80, 0.90, 0.95, 0.97}) layout.x_ticks.emplace_back(o, std::to_string(o).substr(0, 4));
  layout.log_y = false;
  layout.columns = 4;
  return svg_panel_grid(out, layout);
}

std::string table_4_1_plot(const std::string& table_4_1_csv) {
  std::vector<std::string> methods, quantities;
  Panels panels;
  for (const Row& row : tidy_rows(table_4_1_csv)) {
    const std::string& method = row.at("method");
    const std::string& quantity = row.at("quantity");
    if (std::find(methods.begin(), methods.end(), method) == methods.end()) methods.push_back(method);
    if (std::find(quantities.begin(), quantities.end(), quantity) == quantities.end()) quantities.push_back(quantity);
    const std::string& source = row.at("source");
    PlotSeries& s = panels[quantity][source];
    s.label = source == "thesis" ? "the thesis" : source == "sampled" ? "sampled here" : "exact here";
    s.colour = colour_of(source);
    s.dashed = source == "thesis";
    const auto x = static_cast<double>(std::find(methods.begin(), methods.end(), method) - methods.begin());
    s.points.emplace_back(x, std::stod(row.at("value")));
  }
  if (quantities.empty()) return "";
  const std::vector<PlotPanel> out = ordered_panels(quantities, panels, {"thesis", "sampled", "exact"});
  PlotLayout layout;
  layout.title = "Table 4.1: roadmap edges and collisions by connection method";
  layout.x_label = "connection method";
  layout.y_label = "per roadmap";
  layout.note = "means over the runs; the thesis's workspace is not this one, so only the methods' order compares";
  for (std::size_t k = 0; k < methods.size(); ++k) layout.x_ticks.emplace_back(static_cast<double>(k), methods[k]);
  layout.columns = 3;
  return svg_panel_grid(out, layout);
}

}  // namespace regrasp::experiments
