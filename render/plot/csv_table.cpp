#include "render/plot/csv_table.hpp"

#include <charconv>
#include <cstdlib>
#include <system_error>

namespace pdw::plot {
namespace {

std::string at(const std::string& source, std::size_t line) {
  return source + ":" + std::to_string(line) + ": ";
}

// One record of RFC 4180 CSV from `text` at `pos`, which it moves past the record's line break.
// A quoted field may hold commas, quotes ("") and line breaks, so a record may span lines; `line`
// counts them.  An unquoted CR before the LF is part of the line break.
std::vector<std::string> read_record(std::string_view text, std::size_t& pos, std::size_t& line,
                                     const std::string& source) {
  const std::size_t first_line = line;
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  bool was_quoted = false;
  while (pos < text.size()) {
    const char c = text[pos++];
    if (quoted) {
      if (c == '"' && pos < text.size() && text[pos] == '"') {
        field += '"';
        ++pos;
      } else if (c == '"') {
        quoted = false;
      } else {
        if (c == '\n') ++line;
        field += c;
      }
    } else if (c == '"' && field.empty() && !was_quoted) {
      quoted = true;
      was_quoted = true;
    } else if (c == ',') {
      fields.push_back(std::move(field));
      field.clear();
      was_quoted = false;
    } else if (c == '\n') {
      ++line;
      break;
    } else if (c == '\r' && (pos == text.size() || text[pos] == '\n')) {
      continue;
    } else {
      field += c;
    }
  }
  if (quoted) {
    throw CsvError(at(source, first_line) + "unterminated quoted field " + std::to_string(fields.size() + 1));
  }
  fields.push_back(std::move(field));
  return fields;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::optional<double> parse_number(std::string_view text) {
  text = trim(text);
  if (text.empty()) return std::nullopt;
  if (text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec == std::errc::result_out_of_range && end == text.data() + text.size()) {
    // 1e-400 or 1e400: a number, just not a representable one; strtod gives 0 or +-inf.
    return std::strtod(std::string(text).c_str(), nullptr);
  }
  if (ec != std::errc{} || end != text.data() + text.size()) return std::nullopt;
  return value;
}

}  // namespace

CsvTable CsvTable::parse(std::string_view text, std::string source) {
  CsvTable table;
  table.source_ = std::move(source);
  std::size_t line = 1;
  std::size_t pos = 0;
  bool have_header = false;
  while (pos < text.size()) {
    const std::size_t line_number = line;
    auto fields = read_record(text, pos, line, table.source_);
    if (fields.size() == 1 && trim(fields[0]).empty()) continue;  // a blank line
    if (!have_header) {
      for (std::size_t k = 0; k < fields.size(); ++k) {
        const std::string name(trim(fields[k]));
        if (name.empty()) {
          throw CsvError(at(table.source_, line_number) + "header field " + std::to_string(k + 1) +
                         " is empty");
        }
        if (table.has(name)) {
          throw CsvError(at(table.source_, line_number) + "header names column '" + name +
                         "' twice");
        }
        table.header_.push_back(name);
      }
      have_header = true;
      continue;
    }
    if (fields.size() != table.header_.size()) {
      throw CsvError(at(table.source_, line_number) + std::to_string(fields.size()) +
                     " fields, but the header has " + std::to_string(table.header_.size()));
    }
    table.cells_.push_back(std::move(fields));
    table.lines_.push_back(line_number);
  }
  if (!have_header) throw CsvError(table.source_ + ": empty file, expected a header line");
  return table;
}

std::optional<std::size_t> CsvTable::index_of(std::string_view column) const {
  for (std::size_t k = 0; k < header_.size(); ++k) {
    if (header_[k] == column) return k;
  }
  return std::nullopt;
}

std::size_t CsvTable::require(std::string_view column) const {
  const auto k = index_of(column);
  if (!k) throw CsvError(source_ + ": no column '" + std::string(column) + "' in the header");
  return *k;
}

std::vector<double> CsvTable::numbers(std::string_view column) const {
  const std::size_t k = require(column);
  std::vector<double> values;
  values.reserve(cells_.size());
  for (std::size_t r = 0; r < cells_.size(); ++r) {
    const auto value = parse_number(cells_[r][k]);
    if (!value) {
      throw CsvError(at(source_, lines_[r]) + "column '" + std::string(column) + "' (field " +
                     std::to_string(k + 1) + "): '" + cells_[r][k] + "' is not a number");
    }
    values.push_back(*value);
  }
  return values;
}

std::vector<std::string> CsvTable::strings(std::string_view column) const {
  const std::size_t k = require(column);
  std::vector<std::string> values;
  values.reserve(cells_.size());
  for (const auto& row : cells_) values.emplace_back(trim(row[k]));
  return values;
}

}  // namespace pdw::plot
