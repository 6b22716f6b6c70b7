// Users' tables (io/data_table_file.hpp, analysis/data_table.hpp, analysis/trajectory_sections.hpp):
// any bytes, read as CSV (first byte even) or JSON (odd), either give a table of finite numbers that
// writes back as CSV and reads again to the same bits, or an io::InputError naming the file.  An
// accepted table then gives a GaitSeries or a std::invalid_argument naming the file; a series long
// enough is analysed (analyse_sections, a short bootstrap) to finite or failed estimates; the first
// column as an event ("crosses" its first value) gives sections or an error naming the file or
// the event; the last line as an --event is parsed or refused saying what was expected.
#include <cmath>
#include <sstream>

#include "analysis/data_analysis.hpp"
#include "analysis/trajectory_sections.hpp"
#include "core/number_text.hpp"
#include "fuzz_target.hpp"
#include "io/data_table_file.hpp"
#include "io/input_file.hpp"

using pdw_fuzz::require;
using pdw_fuzz::starts_with;

namespace {

std::string as_csv(const pdw::analysis::DataTable& t) {
  std::string out;
  for (std::size_t c = 0; c < t.columns.size(); ++c) out.append(c ? "," : "").append(t.columns[c]);
  out += '\n';
  for (std::size_t r = 0; r < t.rows(); ++r) {
    for (std::size_t c = 0; c < t.columns.size(); ++c) out.append(c ? "," : "").append(pdw::exact_text(t.at(r, c)));
    out += '\n';
  }
  return out;
}

void check_table(const pdw::analysis::DataTable& t) {
  require(!t.columns.empty() && t.values.size() == t.rows() * t.columns.size() && t.rows() > 0, "table of the wrong shape");
  for (double v : t.values) require(std::isfinite(v), "a non-finite number was accepted");
}

bool header_writes_back(const pdw::analysis::DataTable& t) {
  // A JSON column name may hold what a CSV header cannot (a comma, a line end, spaces at its ends).
  for (const auto& c : t.columns)
    if (c.find_first_of(",\n\r#") != std::string::npos || c.empty() || c.front() == ' ' || c.back() == ' ' ||
        c.front() == '\t' || c.back() == '\t')
      return false;
  return true;
}

void analyse(const pdw::analysis::DataTable& t) {
  try {
    const auto series = pdw::analysis::series_from_table(t);
    pdw::analysis::check_consistent(series);
    pdw::analysis::DataAnalysisSettings settings;
    settings.fit.bootstrap_samples = 20;
    if (static_cast<int>(series.sections.size()) >= pdw::analysis::sections_needed(series, settings)) {
      const auto d = pdw::analysis::analyse_sections(series, settings);
      if (d.multipliers.estimate.ok)
        for (auto v : d.multipliers.estimate.values) require(std::isfinite(std::abs(v)), "an estimate is not finite");
    }
  } catch (const std::invalid_argument& e) {
    require(starts_with(e.what(), "fuzz: "), std::string("series error without the file: ") + e.what());
  }
  try {
    pdw::analysis::SectionEvent event;
    event.column = t.columns.front();
    event.value = t.at(0, 0);
    const auto sections = pdw::analysis::sections_from_trajectory(t, event);
    pdw::analysis::check_consistent(sections);
  } catch (const std::invalid_argument& e) {
    require(starts_with(e.what(), "fuzz: "), std::string("trajectory error without the file: ") + e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(pdw_fuzz::as_text(data, size));
  const auto last_line = text.substr(text.find_last_of('\n') == std::string::npos ? 0 : text.find_last_of('\n') + 1);
  try {
    (void)pdw::analysis::parse_section_event(last_line);
  } catch (const std::invalid_argument& e) {
    require(starts_with(e.what(), "event '"), std::string("event error without the event: ") + e.what());
  }
  pdw::analysis::DataTable t;
  try {
    if (size > 0 && (data[0] & 1)) {
      t = pdw::io::parse_json_table(text, "fuzz");
    } else {
      std::istringstream in(text);
      t = pdw::io::parse_csv_table(in, "fuzz");
    }
  } catch (const pdw::io::InputError& e) {
    require(starts_with(e.what(), "fuzz: "), std::string("table error without the file: ") + e.what());
    return 0;
  }
  check_table(t);
  if (header_writes_back(t)) {
    std::istringstream again(as_csv(t));
    const auto u = pdw::io::parse_csv_table(again, "again");
    require(u.columns == t.columns && u.values == t.values, "a table changed in a CSV round trip");
  }
  analyse(t);
  return 0;
}
