// A table written twice, as Markdown for people and as CSV for programs (the reports).
#pragma once

#include <string>
#include <vector>

namespace regrasp::cli {

class TextTable {
 public:
  /// The first `text_columns` columns are left-aligned in Markdown, the others right-aligned.
  explicit TextTable(std::vector<std::string> header, std::size_t text_columns = 1);
  void row(std::vector<std::string> cells);
  /// A Markdown table.
  std::string markdown() const;
  /// CSV with the header; cells are written as given (they hold no commas or quotes).
  std::string csv() const;
  std::size_t rows() const { return rows_.size(); }

 private:
  std::vector<std::string> header_;
  std::size_t text_columns_;
  std::vector<std::vector<std::string>> rows_;
};

/// `v` with `digits` digits after the point ("%.*f").
std::string fixed(double v, int digits = 2);
/// `v` with `digits` significant digits ("%.*g").
std::string significant(double v, int digits = 3);

}  // namespace regrasp::cli
