#pragma once
// A CSV file read by header name, for the figures' inputs (return_map.csv, trajectory.csv,
// events.csv, evolution.csv).  Parsing is pure (text in, table out); every error names the
// source file, the line and the column, so a bad input is found without opening a debugger.

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace pdw::plot {

struct CsvError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class CsvTable {
 public:
  // `source` names the input in error messages (normally the file's path).  The first non-empty
  // record is the header; blank lines are ignored; fields may be "double-quoted" ("" is a quote)
  // and then hold commas and line breaks (RFC 4180), so a record may span lines.
  // Throws CsvError: no header, a duplicate or empty column name, a row whose field count
  // differs from the header's.
  static CsvTable parse(std::string_view text, std::string source);

  const std::string& source() const { return source_; }
  const std::vector<std::string>& header() const { return header_; }
  std::size_t rows() const { return cells_.size(); }
  bool has(std::string_view column) const { return index_of(column).has_value(); }
  std::optional<std::size_t> index_of(std::string_view column) const;

  // Every row's value in `column`.  Throws CsvError when the column is missing, or naming
  // "source:line: column 'name' (field k)" and the text when a cell is not a number.
  std::vector<double> numbers(std::string_view column) const;
  std::vector<std::string> strings(std::string_view column) const;

 private:
  std::size_t require(std::string_view column) const;

  std::string source_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> cells_;
  std::vector<std::size_t> lines_;  // 1-based line of each row in the source
};

}  // namespace pdw::plot
