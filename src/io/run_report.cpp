#include "io/run_report.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "analysis/verdict.hpp"
#include "core/number_text.hpp"
#include "io/atomic_file.hpp"
#include "io/folder_lock.hpp"
#include "io/output_schema.hpp"

namespace pdw::io {
namespace fs = std::filesystem;
namespace {

// A number for a reader: 6 significant digits, "n/a" when unknown (NaN or infinite).
std::string num(double v, int precision = 6) { return std::isfinite(v) ? significant_text(v, precision) : "n/a"; }

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> metric_rows(const RunResults& r) {
  const RunSummary s = summarise_run(r);
  const auto& g = r.gait;
  std::string multipliers;
  if (g.fixed_point && g.fixed_point->converged && g.multipliers && g.multipliers->ok)
    for (const auto& m : g.multipliers->values)
      multipliers += (multipliers.empty() ? "" : ", ") + num(m.real(), 4) + (m.imag() >= 0 ? "+" : "") + num(m.imag(), 4) + "i";
  return {{"outcome of the long simulation", s.outcome},
          {"steps walked", std::to_string(s.steps)},
          {"period (steps)", s.period ? std::to_string(*s.period) : "none"},
          {"transient (steps)", s.transient_steps ? std::to_string(*s.transient_steps) : "none"},
          {"periodic", s.periodic ? "yes" : "no"},
          {"stable", s.stable ? "yes" : "no"},
          {"max |Floquet multiplier|", num(s.max_multiplier)},
          {"Floquet multipliers", multipliers.empty() ? "n/a" : multipliers},
          {"noise floor", num(g.noise_floor)},
          {"cost of transport", num(g.cost_of_transport)},
          {"passed the robustness check", s.robust ? "yes" : "no"},
          {"certified", r.certificate ? r.certificate->verdict_line() : "not checked"},
          {"slope (rad)", num(r.walker.slope)}};
}

const char* figures[] = {"return_map_period", "step_period", "hip_height", "evolution_fitness"};

// A table cell of report.md: '|' would end the cell ("max |Floquet multiplier|").
std::string md_cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

// "return_map_period" -> "return map period"
std::string caption(std::string stem) {
  std::replace(stem.begin(), stem.end(), '_', ' ');
  return stem;
}

bool made(const RunResults& r, const std::string& file) { return std::find(r.made.begin(), r.made.end(), file) != r.made.end(); }

}  // namespace

std::string RunSummary::verdict_line() const {
  std::ostringstream s;
  s.precision(3);
  s << "walks " << steps << " steps (" << outcome << "), ";
  if (period) s << "periodic (period " << *period << "), transient " << transient_steps.value_or(0) << " steps, ";
  else s << "not periodic, ";
  if (!std::isnan(max_multiplier)) s << (stable ? "stable, " : "not stable, ");
  if (certified) s << (*certified ? "certified, " : "not certified (" + failed_check + "), ");
  if (std::isnan(max_multiplier)) s << "max |λ| unknown";
  else s << "max |λ| " << max_multiplier;
  return s.str();
}

RunSummary summarise_run(const RunResults& r) {
  RunSummary s;
  s.steps = r.walk.steps;
  s.outcome = std::string(to_string(r.walk.outcome));
  if (r.gait.period > 0) {
    s.period = r.gait.period;
    s.transient_steps = r.gait.transient_steps;
  }
  s.max_multiplier = r.gait.stability_known && std::isfinite(r.gait.max_floquet_modulus) ? r.gait.max_floquet_modulus
                                                                                           : std::nan("");
  s.periodic = r.gait.outcome == analysis::GaitOutcome::periodic;
  s.stable = analysis::judge(r.gait).stable;
  s.robust = r.robust;
  if (r.certificate) {
    s.certified = r.certificate->certified;
    if (const auto* f = r.certificate->first_failure()) s.failed_check = f->name;
  }
  return s;
}

namespace {
// A file name as a relative URL path: every byte but letters, digits and - _ . ~ percent-encoded
// (RFC 3986), so a name holding '#', '?', '%' or a space links to that file.
std::string url_path(const std::string& name) {
  static const char hex[] = "0123456789ABCDEF";
  std::string out;
  for (char c : name) {
    const auto b = static_cast<unsigned char>(c);
    if (std::isalnum(b) || c == '-' || c == '_' || c == '.' || c == '~') {
      out += c;
    } else {
      out += '%';
      out += hex[b >> 4];
      out += hex[b & 15];
    }
  }
  return out;
}
}  // namespace

std::string report_markdown(const RunResults& r) {
  const RunSummary s = summarise_run(r);
  std::ostringstream md;
  md << "# pdw run\n\n**" << s.verdict_line() << "**\n\n| metric | value |\n|---|---|\n";
  for (const auto& [k, v] : metric_rows(r)) md << "| " << md_cell(k) << " | " << md_cell(v) << " |\n";
  md << "\n";
  // Only what the run made: a run without video has no gait.mp4, a walker that fell before its
  // second heel strike has no filmstrip, and a file an earlier command left is none of these.
  if (made(r, schema::file::gait_mp4)) md << "Video: [gait.mp4](gait.mp4)\n\n";
  if (made(r, schema::file::filmstrip_png)) md << "One step: ![filmstrip](filmstrip.png)\n\n";
  for (const char* f : figures)
    if (made(r, std::string("figures/") + f + ".png")) md << "![" << f << "](figures/" << f << ".png)\n";
  md << "\nFiles: `best.json` (the walker), `evolution.csv`, `gait.json`, `return_map.csv`, `summary.json`, "
        "`trajectory.csv`, `events.csv`, `certificate.json`, `figures/` (PNG, SVG, .gp, .dat), `config.json` (the effective config).\n";
  return md.str();
}

std::string report_html(const RunResults& r) {
  const RunSummary s = summarise_run(r);
  std::ostringstream h;
  h << "<!doctype html><html lang=\"en\"><head><meta charset=\"utf-8\">"
       "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"><title>pdw run</title><style>"
       "body{font-family:sans-serif;max-width:1000px;margin:2em auto;padding:0 1em}"
       "td,th{padding:4px 10px;border-bottom:1px solid #ddd}th{text-align:left;font-weight:600}"
       "img,video{max-width:100%;height:auto}"
       ".figures{display:grid;grid-template-columns:repeat(auto-fill,minmax(420px,1fr));gap:1em}"
       "figure{margin:0}figcaption{text-align:center;color:#555;font-size:90%}"
       "</style></head><body><h1>pdw run</h1><p><b>"
    << html_escape(s.verdict_line()) << "</b></p>";
  // Only what the run made (see report_markdown).
  if (made(r, schema::file::gait_mp4)) h << "<video src=\"gait.mp4\" controls loop></video>";
  if (made(r, schema::file::filmstrip_png))
    h << "<p><img src=\"filmstrip.png\" alt=\"one step of the walker, heel strike to heel strike\"></p>";
  h << "<table>";
  for (const auto& [k, v] : metric_rows(r)) h << "<tr><th>" << html_escape(k) << "</th><td>" << html_escape(v) << "</td></tr>";
  h << "</table>";
  std::vector<fs::path> svgs;
  for (const auto& f : r.made) {
    const fs::path p(f);
    if (p.parent_path() == "figures" && p.extension() == ".svg") svgs.push_back(p.filename());
  }
  std::sort(svgs.begin(), svgs.end());
  if (!svgs.empty()) h << "<h2>Figures</h2><div class=\"figures\">";
  for (const auto& name : svgs) {
    const std::string src = "figures/" + html_escape(url_path(name.string())), title = html_escape(caption(name.stem().string()));
    h << "<figure><a href=\"" << src << "\"><img src=\"" << src << "\" alt=\"" << title << "\"></a><figcaption>" << title
      << "</figcaption></figure>";
  }
  if (!svgs.empty()) h << "</div>";
  h << "</body></html>\n";
  return h.str();
}

void write_run_report(const RunResults& results, const fs::path& dir) {
  const FolderLock lock(dir);  // creates dir; one pdw at a time writes it
  write_file_atomically(dir / schema::file::report_md, report_markdown(results));
  write_file_atomically(dir / schema::file::report_html, report_html(results));
}

}  // namespace pdw::io
