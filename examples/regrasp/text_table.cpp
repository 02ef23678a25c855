#include "text_table.hpp"

#include <cstdio>
#include <sstream>

namespace regrasp::cli {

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

}  // namespace regrasp::cli
