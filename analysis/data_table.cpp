#include "analysis/data_table.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/field_error.hpp"
#include "core/number_text.hpp"

namespace pdw::analysis {
namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out.append(out.empty() ? "" : ", ").append(n);
  return out;
}

[[noreturn]] void fail(const DataTable& t, const Message& what) {
  throw FieldError((t.source.empty() ? std::string("data") : t.source) + ": " + what);
}

}  // namespace

int DataTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

std::string DataTable::where(std::size_t row) const {
  return row_word.empty() ? "line " + std::to_string(line(row)) : row_word + "[" + std::to_string(row) + "]";
}

int DataTable::time_column() const { return column("time") >= 0 ? column("time") : column("t"); }

std::vector<int> state_columns(const DataTable& t, const std::vector<std::string>& wanted,
                               const std::vector<std::string>& except) {
  std::vector<int> use;
  for (const auto& name : wanted) {
    const int c = t.column(name);
    if (c < 0) fail(t, "no column '" + name + "' (the columns are: " + joined(t.columns) + ")");
    use.push_back(c);
  }
  if (!wanted.empty()) return use;
  for (int c = 0; c < static_cast<int>(t.columns.size()); ++c) {
    bool skip = c == t.time_column();
    for (const auto& name : except) skip = skip || t.columns[c] == name;
    if (!skip) use.push_back(c);
  }
  if (use.empty()) fail(t, "no state columns (the columns are: " + joined(t.columns) + ")");
  return use;
}

void check_analysable(const DataTable& t, const std::vector<int>& columns) {
  const std::size_t n = t.rows();
  if (t.columns.empty() || n == 0) fail(t, "no rows of data");
  for (std::size_t r = 0; r < n; ++r)
    for (std::size_t c = 0; c < t.columns.size(); ++c)
      if (!std::isfinite(t.at(r, c)))
        fail(t, t.where(r) + ", column '" + t.columns[c] + "': " +
                    significant_text(t.at(r, c), 6) + " is not a finite number");
  if (const int tc = t.time_column(); tc >= 0)
    for (std::size_t r = 1; r < n; ++r)
      if (!(t.at(r, tc) > t.at(r - 1, tc)))
        fail(t, t.where(r) + ": time " + exact_text(t.at(r, tc)) +
                    (t.at(r, tc) == t.at(r - 1, tc) ? " repeats the previous row's"
                                                    : " is before the previous row's " + exact_text(t.at(r - 1, tc))) +
                    " (times must increase strictly)");
  for (int c : columns) {
    bool constant = true;
    for (std::size_t r = 1; r < n && constant; ++r) constant = t.at(r, c) == t.at(0, c);
    if (constant && n > 1)
      fail(t, "column '" + t.columns[c] + "' is " + exact_text(t.at(0, c)) + " in every row: a constant "
              "coordinate carries no dynamics (leave it out, e.g. with " + field("columns") + ")");
  }
}

GaitSeries measured_series(std::vector<std::string> coordinates, std::vector<Eigen::VectorXd> sections,
                           std::vector<double> times) {
  GaitSeries s;
  s.coordinates = std::move(coordinates);
  s.sections = std::move(sections);
  s.heel_strike_times = std::move(times);
  for (std::size_t i = 1; i < s.heel_strike_times.size(); ++i)
    s.step_periods.push_back(s.heel_strike_times[i] - s.heel_strike_times[i - 1]);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.step_lengths.assign(s.step_periods.size(), nan);
  s.energy_lost.assign(s.step_periods.size(), nan);
  return s;
}

GaitSeries series_from_table(const DataTable& t, const std::vector<std::string>& names) {
  const std::vector<int> use = state_columns(t, names);
  check_analysable(t, use);
  const std::size_t n = t.rows();
  const int tc = t.time_column();
  std::vector<std::string> coordinates;
  for (int c : use) coordinates.push_back(t.columns[c]);
  std::vector<Eigen::VectorXd> sections;
  std::vector<double> times;
  sections.reserve(n);
  for (std::size_t r = 0; r < n; ++r) {
    Eigen::VectorXd x(static_cast<Eigen::Index>(use.size()));
    for (std::size_t i = 0; i < use.size(); ++i) x(static_cast<Eigen::Index>(i)) = t.at(r, use[i]);
    sections.push_back(std::move(x));
    times.push_back(tc >= 0 ? t.at(r, tc) : static_cast<double>(r));
  }
  return measured_series(std::move(coordinates), std::move(sections), std::move(times));
}

}  // namespace pdw::analysis
