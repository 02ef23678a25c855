// A table written twice, as Markdown for people and as CSV for programs (the reports), and the
// thesis's tables read from CSV.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace regrasp {

/// The comma-separated parts of `text` (empty parts kept).
std::vector<std::string> split_commas(const std::string& text);

class TextTable {
 public:
  /// The first `text_columns` columns are left-aligned in Markdown, the others right-aligned.
  explicit TextTable(std::vector<std::string> header, std::size_t text_columns = 1);
  void row(std::vector<std::string> cells);
  /// A Markdown table.
  std::string markdown() const;
  /// CSV with the header; cells are written as given (they hold no commas or quotes).
  std::string csv() const;
  /// The same values as tidy CSV, one a row: the first `text_columns` columns (the keys) as they
  /// are, then `quantity,source,value` with `value_columns[k]` the (quantity, source) of the k-th
  /// other column; a missing value ("-") is an empty cell.
  std::string tidy_csv(const std::vector<std::array<std::string, 2>>& value_columns) const;
  std::size_t rows() const { return rows_.size(); }

 private:
  std::vector<std::string> header_;
  std::size_t text_columns_;
  std::vector<std::vector<std::string>> rows_;
};

/// A table read from CSV (the thesis's tables): the header and its rows, comment lines dropped.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  /// The first row whose leading cells are `key`, or null.
  const std::vector<std::string>* find(const std::vector<std::string>& key) const;
  /// That row's number in `column`, NaN when there is none.
  double number(const std::vector<std::string>& key, std::size_t column) const;
  /// The index of the header's column `name`, or the header's size.
  std::size_t column(const std::string& name) const;
};
CsvTable parse_csv(std::string_view text);
/// A row's cell as written, "-" when the row or cell is missing.
std::string thesis_cell(const std::vector<std::string>* row, std::size_t column);

/// `v` with `digits` digits after the point ("%.*f").
std::string fixed(double v, int digits = 2);
/// `v` with `digits` significant digits ("%.*g").
std::string significant(double v, int digits = 3);

}  // namespace regrasp
