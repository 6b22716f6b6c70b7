#pragma once
// A table of numbers with named columns, as a user's file holds it (Poincare sections one per row,
// or a sampled trajectory one sample per row), and the GaitSeries made from it in one call.  Plain
// values: reading the file is io/data_table_file.hpp's; here the checks that make a table
// analysable (finite cells, strictly increasing times, no constant coordinate), each failing with
// std::invalid_argument naming the source, the column or row, the value and what was expected.

#include <cstddef>
#include <string>
#include <vector>

#include "analysis/gait_series.hpp"

namespace pdw::analysis {

struct DataTable {
  std::string source;                  // where the table came from ("walk.csv"), for messages
  std::vector<std::string> columns;    // header names, in file order
  std::vector<double> values;          // row-major: rows() x columns.size()
  std::vector<std::size_t> lines;      // the file line of each row (1-based; empty: row + 2)
  std::string row_word;                // empty: rows are lines of a file; else rows are ROW_WORD[i] (JSON)

  std::size_t rows() const { return columns.empty() ? 0 : values.size() / columns.size(); }
  double at(std::size_t row, std::size_t column) const { return values[row * columns.size() + column]; }
  std::size_t line(std::size_t row) const { return lines.empty() ? row + 2 : lines[row]; }
  std::string where(std::size_t row) const;  // "line 7" or "rows[5]"
  int column(const std::string& name) const;  // index, or -1
  // The time column: "time", else "t" (pdw simulate's trajectory.csv); -1 if neither.
  int time_column() const;
};

// The columns a series is made of: `wanted` (each must exist) or, when empty, every column but the
// time column and those in `except`.  Throws naming a missing column and the columns there are.
std::vector<int> state_columns(const DataTable& table, const std::vector<std::string>& wanted,
                               const std::vector<std::string>& except = {});

// Throws unless every cell is finite, the time column (if any) increases strictly, and no column
// of `columns` is constant (a constant coordinate carries no dynamics and makes the fit singular).
void check_analysable(const DataTable& table, const std::vector<int>& columns);

// Sections with their times and nothing else known: step periods the times' differences, step
// lengths and energies lost NaN.
GaitSeries measured_series(std::vector<std::string> coordinates, std::vector<Eigen::VectorXd> sections,
                           std::vector<double> times);

// One section per row: the `columns` (default: all but time) in order, heel-strike times from the
// time column (else the row number), step periods their differences, step lengths and energies
// unknown (NaN).  Checks the table with check_analysable first.
GaitSeries series_from_table(const DataTable& table, const std::vector<std::string>& columns = {});

}  // namespace pdw::analysis
