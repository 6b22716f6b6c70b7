#include "io/data_table_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <set>

#include "io/input_file.hpp"

namespace pdw::io {
namespace {

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> cells(std::string_view line) {
  std::vector<std::string_view> out;
  for (std::size_t start = 0;;) {
    const auto comma = line.find(',', start);
    out.push_back(trimmed(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

bool ignored(std::string_view line) {
  const auto t = trimmed(line);
  return t.empty() || t.front() == '#';
}

[[noreturn]] void table_fail(const std::string& source, const std::string& what) { throw InputError(source + ": " + what); }

std::string shown_cell(std::string_view cell) {
  std::string s(cell.substr(0, 40));
  if (cell.size() > 40) s += "...";
  return "'" + s + "'";
}

double number(std::string_view cell, const std::string& source, std::size_t line, const std::string& column) {
  double v = 0.0;
  const char* first = cell.data();
  if (!cell.empty() && cell.front() == '+') ++first;  // from_chars takes no '+'
  const auto [end, ec] = std::from_chars(first, cell.data() + cell.size(), v);
  const std::string where = "line " + std::to_string(line) + ", column '" + column + "': ";
  if (cell.empty()) table_fail(source, where + "empty cell, expected a number");
  if (ec == std::errc::result_out_of_range) table_fail(source, where + shown_cell(cell) + " is out of the range of a double");
  if (ec != std::errc() || end != cell.data() + cell.size()) table_fail(source, where + shown_cell(cell) + " is not a number");
  if (!std::isfinite(v)) table_fail(source, where + shown_cell(cell) + " is not a finite number");
  return v;
}

void check_header(analysis::DataTable& t) {
  std::set<std::string> seen;
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    if (t.columns[i].empty()) table_fail(t.source, "column " + std::to_string(i + 1) + " of the header has no name");
    if (!seen.insert(t.columns[i]).second) table_fail(t.source, "the header names column '" + t.columns[i] + "' twice");
  }
}

}  // namespace

analysis::DataTable parse_csv_table(std::istream& in, const std::string& source, std::size_t expected_lines) {
  analysis::DataTable t;
  t.source = source;
  std::string line;
  std::size_t number_of_line = 0;
  while (std::getline(in, line)) {
    ++number_of_line;
    if (!ignored(line)) break;
  }
  if (ignored(line)) table_fail(source, "no header row (expected column names, e.g. 'time,theta,theta_rate')");
  for (auto c : cells(line)) t.columns.emplace_back(c);
  check_header(t);
  const std::size_t width = t.columns.size();
  if (expected_lines > number_of_line) t.values.reserve((expected_lines - number_of_line) * width);
  bool skipped = number_of_line > 1;  // rows and lines part from here on: keep each row's line
  while (std::getline(in, line)) {
    ++number_of_line;
    if (ignored(line)) {
      if (!skipped)  // the rows so far sat on lines 2, 3, ...: record them before the first gap
        for (std::size_t r = 0, n = t.rows(); r < n; ++r) t.lines.push_back(r + 2);
      skipped = true;
      continue;
    }
    const auto row = cells(line);
    if (row.size() != width)
      table_fail(source, "line " + std::to_string(number_of_line) + " has " + std::to_string(row.size()) + " cells, the header " +
                       std::to_string(width) + " (ragged rows)");
    for (std::size_t c = 0; c < width; ++c) t.values.push_back(number(row[c], source, number_of_line, t.columns[c]));
    if (skipped) t.lines.push_back(number_of_line);
  }
  if (in.bad()) table_fail(source, "read error after line " + std::to_string(number_of_line));
  if (t.rows() == 0) table_fail(source, "a header but no rows of numbers");
  return t;
}

analysis::DataTable parse_json_table(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = parse_json_input(text);
  } catch (const InputError& e) {
    table_fail(source, e.what());
  }
  analysis::DataTable t;
  t.source = source;
  if (!j.is_object()) table_fail(source, "expected an object {\"columns\": [...], \"rows\": [[...], ...]}");
  auto numbers = [&](const nlohmann::json& row, std::size_t r, const char* what, std::size_t expected) {
    const std::string at = std::string(what) + "[" + std::to_string(r) + "]";
    if (!row.is_array()) table_fail(source, at + " is not an array");
    if (row.size() != expected)
      table_fail(source, at + " has " + std::to_string(row.size()) + " numbers, expected " + std::to_string(expected) + " (ragged rows)");
    std::vector<double> out;
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (!row[c].is_number()) table_fail(source, at + "[" + std::to_string(c) + "] = " + row[c].dump() + " is not a number");
      out.push_back(row[c].get<double>());
    }
    return out;
  };
  if (j.contains("sections")) {  // pdw analyse's gait.json
    if (!j.contains("section_coordinates") || !j["section_coordinates"].is_array())
      table_fail(source, "a gait.json needs section_coordinates");
    t.columns.push_back("time");
    for (const auto& c : j["section_coordinates"]) {
      if (!c.is_string()) table_fail(source, "section_coordinates holds " + c.dump() + ", expected names");
      t.columns.push_back(c.get<std::string>());
    }
    check_header(t);
    const auto& sections = j["sections"];
    const auto& times = j.value("heel_strike_times", nlohmann::json::array());
    if (!sections.is_array() || !times.is_array() || times.size() != sections.size())
      table_fail(source, "sections and heel_strike_times must be arrays of the same length");
    for (std::size_t r = 0; r < sections.size(); ++r) {
      const auto x = numbers(sections[r], r, "sections", t.columns.size() - 1);
      if (!times[r].is_number()) table_fail(source, "heel_strike_times[" + std::to_string(r) + "] is not a number");
      t.values.push_back(times[r].get<double>());
      t.values.insert(t.values.end(), x.begin(), x.end());
    }
  } else {
    if (!j.contains("columns") || !j["columns"].is_array() || !j.contains("rows") || !j["rows"].is_array())
      table_fail(source, "expected {\"columns\": [...], \"rows\": [[...], ...]}");
    for (const auto& c : j["columns"]) {
      if (!c.is_string()) table_fail(source, "columns holds " + c.dump() + ", expected names");
      t.columns.push_back(c.get<std::string>());
    }
    if (t.columns.empty()) table_fail(source, "no columns");
    check_header(t);
    const auto& rows = j["rows"];
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const auto x = numbers(rows[r], r, "rows", t.columns.size());
      t.values.insert(t.values.end(), x.begin(), x.end());
    }
  }
  if (t.rows() == 0) table_fail(source, "no rows of numbers");
  t.row_word = j.contains("sections") ? "sections" : "rows";
  return t;
}

analysis::DataTable read_data_table(const std::filesystem::path& file) {
  const std::string source = file.string();
  if (file.extension() == ".json") return parse_json_table(read_input_file(file, kMaxJsonTableBytes, "JSON table"), source);
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) table_fail(source, "is a folder, expected a file");
  std::ifstream in(file, std::ios::binary);
  if (!in) table_fail(source, "cannot be opened");
  // A first pass counts the lines, so the numbers are stored once, in a block of the right size
  // (a growing vector would peak at 1.5 - 3x).
  std::size_t lines = 0;
  std::vector<char> buffer(std::size_t{1} << 20);
  while (in.read(buffer.data(), static_cast<std::streamsize>(buffer.size())) || in.gcount() > 0)
    lines += static_cast<std::size_t>(std::count(buffer.begin(), buffer.begin() + in.gcount(), '\n'));
  in.clear();
  in.seekg(0);
  return parse_csv_table(in, source, lines + 1);
}

analysis::MeasuredSections series_from_csv(const std::filesystem::path& file, const std::vector<std::string>& columns) {
  return analysis::MeasuredSections(analysis::series_from_table(read_data_table(file), columns));
}

}  // namespace pdw::io
