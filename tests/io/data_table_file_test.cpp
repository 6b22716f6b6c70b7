// Users' tables: CSV (streamed) and JSON read into a DataTable, and every kind of bad file refused
// with the file, line, column and cell named: ragged rows, cells that are not numbers, NaN and
// infinity, empty or repeated header names, no rows.  A large CSV is parsed in about the memory of
// its numbers, not its text (measured in a child process).
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/data_table_file.hpp"
#include "io/input_file.hpp"

namespace pdw::io {
namespace {

std::string csv_error(const std::string& text) {
  std::istringstream in(text);
  try {
    parse_csv_table(in, "walk.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

std::string json_error(const std::string& text) {
  try {
    parse_json_table(text, "walk.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(DataTableFile, CsvWithCommentsSpacesAndCrlf) {
  std::istringstream in("# a comment\ntime, theta ,rate\r\n0, 0.5, -1e-3\r\n\n# gap\n1.5,+0.25,2\n");
  const auto t = parse_csv_table(in, "walk.csv");
  EXPECT_EQ(t.columns, (std::vector<std::string>{"time", "theta", "rate"}));
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.at(0, 2), -1e-3);
  EXPECT_EQ(t.at(1, 1), 0.25);
  EXPECT_EQ(t.line(0), 3u);
  EXPECT_EQ(t.line(1), 6u);
}

// Three rows before the first blank line: their lines are recorded when the gap comes (the
// fuzzer under ASan found them read from the list being filled).
TEST(DataTableFile, RowsBeforeAGapKeepTheirLines) {
  std::istringstream in("a,b\n1,2\n3,4\n5,6\n\n7,8\n");
  const auto t = parse_csv_table(in, "walk.csv");
  ASSERT_EQ(t.rows(), 4u);
  EXPECT_EQ(t.line(0), 2u);
  EXPECT_EQ(t.line(1), 3u);
  EXPECT_EQ(t.line(2), 4u);
  EXPECT_EQ(t.line(3), 6u);
}

TEST(DataTableFile, BadCsvGetsItsLineColumnAndCell) {
  EXPECT_EQ(csv_error("a,b\n1,2\n3\n"), "walk.csv: line 3 has 1 cells, the header 2 (ragged rows)");
  EXPECT_EQ(csv_error("a,b\n1,2,3\n"), "walk.csv: line 2 has 3 cells, the header 2 (ragged rows)");
  EXPECT_EQ(csv_error("a,b\n1,x2\n"), "walk.csv: line 2, column 'b': 'x2' is not a number");
  EXPECT_EQ(csv_error("a,b\n1,2.5.1\n"), "walk.csv: line 2, column 'b': '2.5.1' is not a number");
  EXPECT_EQ(csv_error("a,b\n1,NaN\n"), "walk.csv: line 2, column 'b': 'NaN' is not a finite number");
  EXPECT_EQ(csv_error("a,b\n-inf,1\n"), "walk.csv: line 2, column 'a': '-inf' is not a finite number");
  EXPECT_EQ(csv_error("a,b\n1e999,1\n"), "walk.csv: line 2, column 'a': '1e999' is out of the range of a double");
  EXPECT_EQ(csv_error("a,b\n1,\n"), "walk.csv: line 2, column 'b': empty cell, expected a number");
  EXPECT_EQ(csv_error("a,a\n1,2\n"), "walk.csv: the header names column 'a' twice");
  EXPECT_EQ(csv_error("a,,b\n1,2,3\n"), "walk.csv: column 2 of the header has no name");
  EXPECT_EQ(csv_error("a,b\n"), "walk.csv: a header but no rows of numbers");
  EXPECT_EQ(csv_error("# only a comment\n"), "walk.csv: no header row (expected column names, e.g. 'time,theta,theta_rate')");
}

TEST(DataTableFile, JsonTableAndGaitJson) {
  const auto t = parse_json_table(R"({"columns": ["time", "x"], "rows": [[0, 1.5], [1, 2.5]]})", "walk.json");
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.at(1, 1), 2.5);
  const auto g = parse_json_table(
      R"({"section_coordinates": ["theta", "rate"], "sections": [[0.1, 0.2], [0.3, 0.4]], "heel_strike_times": [0, 3.9]})",
      "gait.json");
  EXPECT_EQ(g.columns, (std::vector<std::string>{"time", "theta", "rate"}));
  EXPECT_EQ(g.at(1, 0), 3.9);
  EXPECT_EQ(g.at(1, 2), 0.4);
  EXPECT_EQ(json_error(R"({"columns": ["a", "b"], "rows": [[1, 2], [3]]})"),
            "walk.json: rows[1] has 1 numbers, expected 2 (ragged rows)");
  EXPECT_EQ(json_error(R"({"columns": ["a"], "rows": [["x"]]})"), "walk.json: rows[0][0] = \"x\" is not a number");
  EXPECT_EQ(json_error(R"({"columns": ["a"], "rows": []})"), "walk.json: no rows of numbers");
  EXPECT_EQ(json_error(R"([1, 2])"), "walk.json: expected an object {\"columns\": [...], \"rows\": [[...], ...]}");
  EXPECT_NE(json_error(R"({"columns": ["a"], "rows": [[1]})"), "no error");
}

TEST(DataTableFile, SeriesFromCsvInOneCall) {
  const auto dir = std::filesystem::temp_directory_path() / "pdw_data_table_file_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "walk.csv") << "time,theta\n0,0.1\n1.5,0.2\n3,0.15\n";
  const auto s = series_from_csv(dir / "walk.csv");
  ASSERT_EQ(s.steps(), 2);
  EXPECT_EQ(s.step_periods[1], 1.5);
  EXPECT_EQ(s.sections[2](0), 0.15);
  std::ofstream(dir / "bad.csv") << "time,theta\n0,0.1\n0,0.2\n";
  EXPECT_THROW(series_from_csv(dir / "bad.csv"), std::invalid_argument);  // a repeated time
  EXPECT_THROW(series_from_csv(dir / "missing.csv"), InputError);
  EXPECT_THROW(series_from_csv(dir), InputError);  // a folder
  std::filesystem::remove_all(dir);
}

long peak_kib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

// The growth of the peak memory while `file` is read, in a child process: its peak starts at its
// resident size when forked, whatever this process's own peak was before.
double growth_kib_reading(const std::filesystem::path& file, std::size_t& rows, std::size_t& cells) {
  int out[2];
  if (pipe(out) != 0) return -1;
  const pid_t child = fork();
  if (child == 0) {
    const long before = peak_kib();
    const auto t = read_data_table(file);
    const double result[3] = {static_cast<double>(peak_kib() - before), static_cast<double>(t.rows()),
                              static_cast<double>(t.values.size())};
    (void)!write(out[1], result, sizeof result);
    _exit(0);
  }
  double result[3] = {-1, 0, 0};
  (void)!read(out[0], result, sizeof result);
  waitpid(child, nullptr, 0);
  close(out[0]);
  close(out[1]);
  rows = static_cast<std::size_t>(result[1]);
  cells = static_cast<std::size_t>(result[2]);
  return result[0];
}

// 300,000 rows of 5 %.17g cells (~28 MB of text) parse in the memory of their numbers (12 MB, 8
// bytes a cell): reading the text whole first would need both.
TEST(DataTableFile, LargeCsvIsStreamed) {
#if defined(__SANITIZE_ADDRESS__)
  // ASan pads every allocation and keeps freed blocks in quarantine, so the process's growth
  // measures ASan rather than the reader; the release build's run of this test checks the bound.
  GTEST_SKIP() << "memory growth is not the reader's under AddressSanitizer";
#endif
  const auto file = std::filesystem::temp_directory_path() / "pdw_large_table.csv";
  {
    std::ofstream out(file);
    out << "time,a,b,c,d\n";
    char line[160];
    for (int r = 0; r < 300000; ++r) {
      std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g,%.17g\n", r * 0.01, 0.1 + r * 1e-7, -0.2 - r * 3e-7,
                    1.0 / (r + 3), 0.5 + r * 1e-9);
      out << line;
    }
  }
  const double text_kib = static_cast<double>(std::filesystem::file_size(file)) / 1024;
  std::size_t rows = 0, cells = 0;
  const double grown = growth_kib_reading(file, rows, cells);
  ASSERT_EQ(rows, 300000u);
  const double numbers_kib = 8.0 * static_cast<double>(cells) / 1024;
  EXPECT_GT(grown, 0.5 * numbers_kib);  // the measurement sees the table (freed pages it reuses are not counted)
  EXPECT_LT(grown, numbers_kib + 0.3 * text_kib) << "text " << text_kib << " KiB, numbers " << numbers_kib << " KiB";
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace pdw::io
