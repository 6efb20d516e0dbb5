// Strict CSV reading; see csv_file.hpp.
#include "urabench/core/csv_file.hpp"

#include <fmt/format.h>

#include <charconv>
#include <sstream>

#include "urabench/core/error.hpp"
#include "urabench/core/input_file.hpp"

namespace urabench::core {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::size_t from = 0;
  for (std::size_t comma; (comma = line.find(',', from)) != std::string::npos; from = comma + 1) {
    out.push_back(line.substr(from, comma - from));
  }
  out.push_back(line.substr(from));
  return out;
}

template <typename T>
bool parse_whole(const std::string& s, T& out) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return !s.empty() && ec == std::errc() && end == s.data() + s.size();
}

}  // namespace

CsvFile CsvFile::read(const std::filesystem::path& file, std::string_view header, std::string_view what) {
  CsvFile out;
  out.file_ = file.string();
  std::istringstream in(read_input_file(file));
  std::string line;
  if (!std::getline(in, line) || line != header) {
    throw InputError(fmt::format("{}:1: not a {} (expected the header '{}')", out.file_, what, header));
  }
  out.columns_ = split(line);
  for (std::size_t n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    std::vector<std::string> fields = split(line);
    if (fields.size() != out.columns_.size()) {
      throw InputError(fmt::format("{}:{}: expected {} fields, got {}", out.file_, n, out.columns_.size(), fields.size()));
    }
    out.rows_.push_back({n, std::move(fields)});
  }
  return out;
}

const std::string& CsvFile::text(std::size_t row, std::size_t column) const { return rows_.at(row).fields.at(column); }

int CsvFile::integer(std::size_t row, std::size_t column) const {
  int v = 0;
  if (!parse_whole(text(row, column), v)) not_a_number(row, column);
  return v;
}

double CsvFile::number(std::size_t row, std::size_t column) const {
  double v = 0;
  if (!parse_whole(text(row, column), v)) not_a_number(row, column);
  return v;
}

void CsvFile::not_a_number(std::size_t row, std::size_t column) const {
  throw InputError(fmt::format("{}:{}: field '{}' is not a number: '{}'", file_, rows_.at(row).line, columns_.at(column),
                               text(row, column)));
}

}  // namespace urabench::core
