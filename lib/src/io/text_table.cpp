#include "regrasp/io/text_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace regrasp {

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ',')) parts.push_back(part);
  return parts;
}

TextTable::TextTable(std::vector<std::string> header, std::size_t text_columns)
    : header_(std::move(header)), text_columns_(text_columns) {}

void TextTable::row(std::vector<std::string> cells) { rows_.push_back(std::move(cells)); }

std::string TextTable::markdown() const {
  std::ostringstream md;
  auto line = [&](const std::vector<std::string>& cells) {
    md << '|';
    for (const auto& c : cells) md << ' ' << c << " |";
    md << '\n';
  };
  line(header_);
  md << '|';
  for (std::size_t k = 0; k < header_.size(); ++k) md << (k < text_columns_ ? " --- |" : " ---: |");
  md << '\n';
  for (const auto& r : rows_) line(r);
  return md.str();
}

std::string TextTable::csv() const {
  std::ostringstream out;
  auto line = [&](const std::vector<std::string>& cells) {
    for (std::size_t k = 0; k < cells.size(); ++k) out << (k ? "," : "") << cells[k];
    out << '\n';
  };
  line(header_);
  for (const auto& r : rows_) line(r);
  return out.str();
}

std::string TextTable::tidy_csv(const std::vector<std::array<std::string, 2>>& value_columns) const {
  if (value_columns.size() + text_columns_ != header_.size())
    throw std::logic_error("TextTable::tidy_csv: one (quantity, source) per value column");
  std::ostringstream out;
  for (std::size_t k = 0; k < text_columns_; ++k) out << header_[k] << ',';
  out << "quantity,source,value\n";
  for (const auto& r : rows_)
    for (std::size_t k = 0; k < value_columns.size(); ++k) {
      for (std::size_t c = 0; c < text_columns_; ++c) out << r[c] << ',';
      const std::string& v = r[text_columns_ + k];
      out << value_columns[k][0] << ',' << value_columns[k][1] << ',' << (v == "-" ? "" : v) << '\n';
    }
  return out.str();
}

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string significant(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

const std::vector<std::string>* CsvTable::find(const std::vector<std::string>& key) const {
  for (const auto& r : rows)
    if (r.size() >= key.size() && std::equal(key.begin(), key.end(), r.begin())) return &r;
  return nullptr;
}

double CsvTable::number(const std::vector<std::string>& key, std::size_t column) const {
  const auto* r = find(key);
  return r && column < r->size() ? std::stod((*r)[column]) : std::nan("");
}

std::size_t CsvTable::column(const std::string& name) const {
  return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
}

CsvTable parse_csv(std::string_view text) {
  CsvTable t;
  std::istringstream in{std::string(text)};
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells = split_commas(line);
    if (t.header.empty())
      t.header = std::move(cells);
    else
      t.rows.push_back(std::move(cells));
  }
  return t;
}

std::string thesis_cell(const std::vector<std::string>* row, std::size_t column) {
  return row && column < row->size() ? (*row)[column] : std::string("-");
}

}  // namespace regrasp
