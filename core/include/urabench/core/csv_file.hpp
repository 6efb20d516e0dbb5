#pragma once
// The one strict reader of the CSV files urabench writes itself (map_scores.csv, learning_curve.csv):
// a fixed header line, then one row per non-empty line with exactly as many comma-separated fields
// as the header (no quoting: these files hold names and numbers only). Every error is a
// core::InputError naming the file and the line:
//   "FILE:1: not a map scores file (expected the header 'dataset,split,...')"
//   "FILE:4: expected 10 fields, got 9"
//   "FILE:4: field 'recall' is not a number: '0.5x'"
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace urabench::core {

class CsvFile {
 public:
  // Reads `file`; `header` is the exact first line, `what` names the kind of file for the header
  // error ("map scores file").
  static CsvFile read(const std::filesystem::path& file, std::string_view header, std::string_view what);

  std::size_t rows() const { return rows_.size(); }
  std::size_t line(std::size_t row) const { return rows_.at(row).line; }
  const std::string& text(std::size_t row, std::size_t column) const;
  // The whole field as a number (std::from_chars: no leading blanks, no trailing characters; a
  // double may be "nan" or "inf", as fmt writes them). Throws naming the file, line and column.
  int integer(std::size_t row, std::size_t column) const;
  double number(std::size_t row, std::size_t column) const;

 private:
  struct Row {
    std::size_t line;
    std::vector<std::string> fields;
  };
  std::string file_;
  std::vector<std::string> columns_;
  std::vector<Row> rows_;
  [[noreturn]] void not_a_number(std::size_t row, std::size_t column) const;
};

}  // namespace urabench::core
