#include "io/evolution_csv.hpp"

#include "core/number_text.hpp"
#include "io/output_schema.hpp"

namespace pdw::io {

namespace {
// A cell of text as a CSV field (RFC 4180: the whole cell quoted when it holds a comma, a quote
// or a line break).  Text a spreadsheet would run as a formula (starting with = + - @, a tab or a
// CR: OWASP's list for CSV injection) gets a leading apostrophe, which spreadsheets show as text.
std::string csv_field(const std::string& text) {
  const bool formula = !text.empty() && std::string_view("=+-@\t\r").find(text.front()) != std::string_view::npos;
  const std::string s = formula ? "'" + text : text;
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}
}  // namespace

std::string evolution_csv_header(const ga::GaState& state) {
  namespace column = schema::evolution;
  std::string h = std::string(column::generation) + "," + column::stage + "," + column::stage_name + "," + column::best +
                  "," + column::mean + ",std";
  // Appends, not `"," + (a + b)`: g++ 12 raises a false -Wrestrict on that form (GCC PR 105651).
  // A prefixed column is one cell: quoted whole when its name needs it.
  for (const auto& m : state.metric_names) {
    h += ',';
    h += csv_field(column::best_metric + m);
  }
  h += ",evaluations,total_evaluations,failures";
  for (const auto& o : state.outcome_names) {
    h += ',';
    h += csv_field("outcome_" + o);
  }
  return h + ",advanced\n";
}

std::string evolution_csv_row(const ga::GenerationStats& s) {
  std::string r;
  // Appends, not `"," + x`: g++ 12 raises a false -Wrestrict on that form (GCC PR 105651).
  auto field = [&r](const std::string& x) {
    if (!r.empty()) r += ',';
    r += x;
  };
  field(std::to_string(s.generation));
  field(std::to_string(s.stage));
  field(csv_field(s.stage_name));
  field(exact_text(s.best));
  field(exact_text(s.mean));
  field(exact_text(s.std));
  for (double m : s.best_metrics) field(exact_text(m));
  field(std::to_string(s.evaluations));
  field(std::to_string(s.total_evaluations));
  field(std::to_string(s.failures));
  for (auto c : s.outcome_counts) field(std::to_string(c));
  field(s.advanced ? "1" : "0");
  r += '\n';
  return r;
}

std::string evolution_csv(const ga::GaState& state) {
  std::string out = evolution_csv_header(state);
  for (const auto& h : state.history) out += evolution_csv_row(h);
  return out;
}

}  // namespace pdw::io
