#pragma once
// Users' tables of numbers (`pdw analyse --data FILE`, `--trajectory FILE`, series_from_csv in
// users' tests): Poincare sections one per row or a sampled trajectory one sample per row.
//   CSV   a header row of column names, then one row of numbers per line (comma-separated; spaces
//         around cells, CRLF line ends, blank lines and lines starting with '#' are ignored).
//   JSON  {"columns": ["time", "theta", ...], "rows": [[0.0, 0.2, ...], ...]}, or a gait.json of
//         pdw analyse (its section_coordinates, sections and heel_strike_times).
// The CSV is streamed line by line into the table's numbers (8 bytes a cell, about 0.4x the text
// of "%.17g" cells; a first pass counts the lines so that they are stored once), never read whole
// into memory: a 1 GB file of such cells takes ~0.45 GB.  A JSON table is read whole (at most 256 MiB).
// Every error names the file, the line, the column and the cell: a ragged row, a cell that is not
// a number, NaN or infinity, a header with an empty or repeated name, no rows.

#include <filesystem>
#include <istream>
#include <string>
#include <vector>

#include "analysis/data_analysis.hpp"
#include "analysis/data_table.hpp"
#include "analysis/gait_series.hpp"

namespace pdw::io {

inline constexpr std::size_t kMaxJsonTableBytes = std::size_t{256} << 20;

// CSV from a stream; `source` names it in messages; `expected_lines` (if known) sizes the table.
// Throws io::InputError.
analysis::DataTable parse_csv_table(std::istream& in, const std::string& source, std::size_t expected_lines = 0);

// The JSON table or gait.json.  Throws io::InputError.
analysis::DataTable parse_json_table(const std::string& text, const std::string& source);

// By extension: .json is JSON, anything else CSV.  Throws io::InputError.
analysis::DataTable read_data_table(const std::filesystem::path& file);

// The sections of a table file as a GaitSeries, in one call (analysis::series_from_table):
//   EXPECT_TRUE(pdw::analysis::IsPeriodicAndStable(pdw::io::series_from_csv("my_walker.csv")));
// Throws io::InputError for a bad file, std::invalid_argument for a table that cannot be analysed.
analysis::MeasuredSections series_from_csv(const std::filesystem::path& file, const std::vector<std::string>& columns = {});

}  // namespace pdw::io
