#include "io/crosscheck_files.hpp"

#include <cstdio>
#include <sstream>

#include "core/number_text.hpp"
#include "io/analysis_settings_json.hpp"
#include "io/atomic_file.hpp"
#include "io/folder_lock.hpp"
#include "io/json_numbers.hpp"
#include "io/output_schema.hpp"
#include "io/sim_settings_json.hpp"

namespace pdw::io {
namespace {

using nlohmann::json;

json each_number(const std::vector<double>& values) {
  json a = json::array();
  for (double v : values) a.push_back(json_number(v));
  return a;
}

json landing_json(const evolve::Landing& l) {
  return {{"ok", l.ok},
          {"failure", l.ok ? json(nullptr) : json(l.failure)},
          {"period", json_number(l.period)},
          {"section", l.ok ? json_vector(l.section) : json(nullptr)}};
}

json cycle_json(const evolve::Cycle& c) {
  return {{"found", c.found},
          {"failure", c.found ? json(nullptr) : json(c.failure)},
          {"period", c.period > 0 ? json(c.period) : json(nullptr)},
          {"fixed_point", c.found ? json_vector(c.fixed_point) : json(nullptr)},
          {"step_periods", c.found ? each_number(c.step_periods) : json(nullptr)},
          {"max_multiplier", json_number(c.max_multiplier)}};
}

json difference_json(const evolve::Difference& d) {
  return {{"period", json_number(d.period)}, {"section", json_number(d.section)}};
}

json walker_json(const NamedCrosscheck& w) {
  const evolve::WalkerCrosscheck& r = w.result;
  json ode = json::array();
  for (const auto& o : r.ode)
    ode.push_back({{"dt", o.dt},
                   {"first_step", landing_json(o.first_step)},
                   {"stride", landing_json(o.stride)},
                   {"cycle", cycle_json(o.cycle)},
                   {"first_step_difference", difference_json(o.first_step_difference)},
                   {"stride_difference", difference_json(o.stride_difference)},
                   {"cycle_difference", difference_json(o.cycle_difference)}});
  const auto& k = r.orders;
  return {{"walker", w.walker},
          {"coordinates", r.coordinates},
          {"exact",
           {{"first_step", landing_json(r.exact_first_step)},
            {"stride_start", r.stride_start.size() ? json_vector(r.stride_start) : json(nullptr)},
            {"stride", landing_json(r.exact_stride)},
            {"cycle", cycle_json(r.exact_cycle)}}},
          {"ode", ode},
          {"orders",
           {{"first_step_period", each_number(k.first_step_period)},
            {"first_step_section", each_number(k.first_step_section)},
            {"stride_period", each_number(k.stride_period)},
            {"stride_section", each_number(k.stride_section)},
            {"cycle_period", each_number(k.cycle_period)},
            {"cycle_section", each_number(k.cycle_section)}}}};
}

std::string csv_number(double v) { return std::isfinite(v) ? exact_text(v) : ""; }

// A relative difference or multiplier for the table: 3 significant digits, "-" when unknown.
std::string table_text(double v) {
  if (!std::isfinite(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2e", v);
  return buf;
}
std::string table_order(double v) { return std::isfinite(v) ? significant_text(v, 3) : "-"; }

std::string orders_text(const std::vector<double>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + table_order(v[i]);
  return s.empty() ? "-" : s;
}

}  // namespace

json crosscheck_json(const std::vector<NamedCrosscheck>& walkers, const evolve::CrosscheckSettings& s) {
  json list = json::array();
  for (const auto& w : walkers) list.push_back(walker_json(w));
  return {{"what", "the ODE walker against the exact model: first step from the start, one stride from the same "
                   "section state, the limit cycle; relative differences and orders of convergence in dt"},
          {"settings",
           {{"dts", s.dts},
            {"sim", to_json(s.sim)},
            {"exact_steps", s.exact_steps},
            {"exact_analysis", analysis_settings_json(s.exact_analysis)},
            {"ode_analysis", analysis_settings_json(s.ode_analysis)}}},
          {"walkers", list}};
}

std::string crosscheck_csv(const std::vector<NamedCrosscheck>& walkers) {
  std::ostringstream out;
  out << "walker,dt,first_step_period_difference,first_step_section_difference,stride_period_difference,"
         "stride_section_difference,cycle_strides,cycle_period_difference,cycle_section_difference,"
         "ode_max_multiplier,exact_max_multiplier\n";
  for (const auto& w : walkers) {
    const auto& r = w.result;
    for (const auto& o : r.ode) {
      out << w.walker << "," << exact_text(o.dt) << "," << csv_number(o.first_step_difference.period) << ","
          << csv_number(o.first_step_difference.section) << "," << csv_number(o.stride_difference.period) << ","
          << csv_number(o.stride_difference.section) << ","
          << (r.exact_cycle.found ? std::to_string(r.exact_cycle.period) : "") << ","
          << csv_number(o.cycle_difference.period) << "," << csv_number(o.cycle_difference.section) << ","
          << csv_number(o.cycle.max_multiplier) << "," << csv_number(r.exact_cycle.max_multiplier) << "\n";
    }
  }
  return out.str();
}

std::string crosscheck_table(const std::vector<NamedCrosscheck>& walkers) {
  std::ostringstream out;
  char line[256];
  for (const auto& w : walkers) {
    const auto& r = w.result;
    out << w.walker << "\n";
    if (r.exact_first_step.ok)
      out << "  exact first step " << significant_text(r.exact_first_step.period, 10);
    else
      out << "  exact first step failed: " << r.exact_first_step.failure;
    if (r.exact_cycle.found) {
      out << "; cycle of " << r.exact_cycle.period << " stride(s), step period(s)";
      for (double t : r.exact_cycle.step_periods) out << " " << significant_text(t, 10);
      out << ", max |multiplier| " << significant_text(r.exact_cycle.max_multiplier, 4) << "\n";
    } else {
      out << "; no cycle: " << r.exact_cycle.failure << "\n";
    }
    std::snprintf(line, sizeof line, "  %10s %10s %10s %10s %10s %10s %10s %9s\n", "dt", "first T", "first x", "stride T",
                  "stride x", "cycle T", "cycle x", "max|l|");
    out << line;
    for (const auto& o : r.ode) {
      std::snprintf(line, sizeof line, "  %10s %10s %10s %10s %10s %10s %10s %9s\n", significant_text(o.dt, 4).c_str(),
                    table_text(o.first_step_difference.period).c_str(), table_text(o.first_step_difference.section).c_str(),
                    table_text(o.stride_difference.period).c_str(), table_text(o.stride_difference.section).c_str(),
                    table_text(o.cycle_difference.period).c_str(), table_text(o.cycle_difference.section).c_str(),
                    std::isfinite(o.cycle.max_multiplier) ? significant_text(o.cycle.max_multiplier, 4).c_str() : "-");
      out << line;
      for (const auto* failure : {&o.first_step.failure, &o.stride.failure, &o.cycle.failure})
        if (!failure->empty() && (failure != &o.cycle.failure || r.exact_cycle.found)) out << "    " << *failure << "\n";
    }
    const auto& k = r.orders;
    out << "  order in dt: first step T " << orders_text(k.first_step_period) << "; x " << orders_text(k.first_step_section)
        << " | stride T " << orders_text(k.stride_period) << "; x " << orders_text(k.stride_section) << " | cycle T "
        << orders_text(k.cycle_period) << "; x " << orders_text(k.cycle_section) << "\n";
  }
  out << "(relative differences ODE - exact: T a step period, x a section state (max-norm over the exact state's))\n";
  return out.str();
}

void write_crosscheck_files(const std::filesystem::path& dir, const std::vector<NamedCrosscheck>& walkers,
                            const evolve::CrosscheckSettings& settings) {
  const FolderLock lock(dir);  // creates dir; one pdw at a time writes it
  write_file_atomically(dir / schema::file::crosscheck_json, crosscheck_json(walkers, settings).dump(2) + "\n");
  write_file_atomically(dir / schema::file::crosscheck_csv, crosscheck_csv(walkers));
}

}  // namespace pdw::io
