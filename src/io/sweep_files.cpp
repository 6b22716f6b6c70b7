#include "io/sweep_files.hpp"

#include <cstdio>
#include <sstream>

#include "analysis/simplest_walker.hpp"
#include "io/atomic_file.hpp"
#include "io/output_schema.hpp"
#include "core/number_text.hpp"
#include "io/analysis_settings_json.hpp"
#include "io/json_numbers.hpp"

namespace pdw::io {
namespace {

using nlohmann::json;
namespace sweep_key = schema::sweep;

json states_json(const std::vector<Eigen::VectorXd>& states) {
  json out = json::array();
  for (const auto& x : states) out.push_back(json_vector(x));
  return out;
}

json point_json(const analysis::OrbitPoint& p) {
  const auto& m = p.multipliers;
  return {{sweep_key::slope, p.slope},
          {sweep_key::fixed_point, json_vector(p.x)},
          {sweep_key::orbit, states_json(p.orbit)},
          {sweep_key::step_periods, json_numbers(p.step_periods)},
          {sweep_key::multipliers, m.ok ? json_complex(m.values) : json::array()},
          {sweep_key::pinned, m.ok ? json(m.pinned) : json::array()},
          {"max_modulus", m.ok ? json_number(m.max_modulus) : json(nullptr)},
          {sweep_key::stable, m.ok && m.stable},
          {"residual", json_number(p.residual)}};
}

json branch_json(const analysis::Branch& b, std::size_t index) {
  json points = json::array();
  for (const auto& p : b.points) points.push_back(point_json(p));
  return {{"index", index},
          {sweep_key::period, b.period},
          {"parent", b.parent >= 0 ? json(b.parent) : json(nullptr)},
          {"origin", b.origin},
          {"ends", b.ends},
          {"strides", b.strides},
          {sweep_key::points, std::move(points)}};
}

json bifurcation_json(const analysis::Bifurcation& f) {
  return {{sweep_key::kind, analysis::to_string(f.kind)},
          {sweep_key::slope, f.slope},
          {sweep_key::period_before, f.period_before},
          {sweep_key::period_after, f.period_after > 0 ? json(f.period_after) : json(nullptr)},
          {"slope_bracket", f.slope_bracket},
          {"multiplier", json_complex({f.multiplier}).at(0)},
          {"branch", f.branch},
          {sweep_key::fixed_point, json_vector(f.point.x)},
          {sweep_key::step_periods, json_numbers(f.point.step_periods)}};
}

json brute_force_json(const analysis::BruteForceDiagram& d, const analysis::BruteForceSettings& s) {
  json samples = json::array();
  for (const auto& a : d.samples)
    samples.push_back({{sweep_key::slope, a.slope},
                       {sweep_key::period, a.period > 0 ? json(a.period) : json(nullptr)},
                       {sweep_key::sections, states_json(a.sections)},
                       {sweep_key::step_periods, json_numbers(a.step_periods)}});
  return {{"transient_steps", s.transient_steps},
          {sweep_key::kept_steps, s.kept_steps},
          {sweep_key::fell_at, d.fell_at ? json(*d.fell_at) : json(nullptr)},
          {"failure", d.fell_at ? json(d.failure) : json(nullptr)},
          {"strides", d.strides},
          {sweep_key::samples, std::move(samples)}};
}

// "period 1 at 0.009..0.01505; not settled at 0.0151; period 2 at ..." from the brute-force samples.
std::string brute_force_summary(const analysis::BruteForceDiagram& d) {
  std::ostringstream s;
  std::size_t i = 0;
  while (i < d.samples.size()) {
    std::size_t j = i;
    while (j + 1 < d.samples.size() && d.samples[j + 1].period == d.samples[i].period) ++j;
    const int p = d.samples[i].period;
    s << "\n  " << (p > 0 ? "period " + std::to_string(p) : std::string("no period <= 16 (chaotic or not settled)"))
      << ": " << d.samples[i].slope;
    if (j > i) s << " .. " << d.samples[j].slope;
    i = j + 1;
  }
  if (d.fell_at) s << "\n  falls at slope " << *d.fell_at << ": " << d.failure;
  else s << "\n  walks at every slope";
  return s.str();
}

}  // namespace

json sweep_settings_json(const analysis::SweepSettings& s) {
  const auto& c = s.continuation;
  return {{"follow_branches", s.follow_branches},
          {"brute_force", s.brute_force},
          {"max_period", s.max_period},
          {"max_branches", s.max_branches},
          {"slope_tolerance", s.slope_tolerance},
          {"continuation",
           {{"max_slope_step", c.max_slope_step},
            {"max_state_step", c.max_state_step},
            {"min_step_ratio", c.min_step_ratio},
            {"max_points", c.max_points},
            {"corrector_max_iterations", c.corrector.max_iterations},
            {"slope_difference_step", c.corrector.slope_difference_step},
            {"analysis", analysis_settings_json(c.corrector.analysis)}}},
          {"brute",
           {{"transient_steps", s.brute.transient_steps},
            {"kept_steps", s.brute.kept_steps},
            {"analysis", analysis_settings_json(s.brute.analysis)}}}};
}

json sweep_json(const analysis::SweepResult& r, const analysis::SweepSettings& settings,
                const SweepContext& context) {
  json j;
  j["source"] = context.source;
  j["slopes"] = context.slopes;
  j["settings"] = sweep_settings_json(settings);
  j[sweep_key::section_coordinates] = context.coordinates;
  j[sweep_key::branches] = json::array();
  for (std::size_t i = 0; i < r.branches.size(); ++i) j[sweep_key::branches].push_back(branch_json(r.branches[i], i));
  j[sweep_key::bifurcations] = json::array();
  for (const auto& f : r.bifurcations) j[sweep_key::bifurcations].push_back(bifurcation_json(f));
  j[sweep_key::brute_force] = r.brute_force ? brute_force_json(*r.brute_force, settings.brute) : json(nullptr);
  j["warnings"] = context.warnings;
  j["notes"] = r.notes;
  j["strides"] = r.strides;
  return j;
}

std::string sweep_csv(const analysis::SweepResult& r, const std::vector<std::string>& coordinates) {
  // append() rather than operator+ chains: g++ 12 raises a false -Wrestrict on the latter.
  std::string out = "kind,branch,period,slope,step,stable,max_modulus,step_period";
  for (const auto& c : coordinates) out.append(",").append(c);
  out.append("\n");
  const auto row = [&](const std::string& head, double slope, std::size_t step, const std::string& stability,
                       double period, const Eigen::VectorXd& x) {
    out.append(head).append(",").append(exact_text(slope)).append(",").append(std::to_string(step));
    out.append(",").append(stability).append(",").append(exact_text(period));
    for (Eigen::Index i = 0; i < x.size(); ++i) out.append(",").append(exact_text(x(i)));
    out.append("\n");
  };
  for (std::size_t b = 0; b < r.branches.size(); ++b) {
    const auto& branch = r.branches[b];
    const std::string head = "branch," + std::to_string(b) + "," + std::to_string(branch.period);
    for (const auto& p : branch.points) {
      const bool known = p.multipliers.ok;
      const std::string stability =
          known ? std::string(p.multipliers.stable ? "1," : "0,") + exact_text(p.multipliers.max_modulus) : ",";
      for (std::size_t j = 0; j < p.orbit.size(); ++j) row(head, p.slope, j, stability, p.step_periods[j], p.orbit[j]);
    }
  }
  if (r.brute_force) {
    for (const auto& a : r.brute_force->samples) {
      const std::string head = "brute_force,," + (a.period > 0 ? std::to_string(a.period) : std::string());
      for (std::size_t j = 0; j < a.sections.size(); ++j) row(head, a.slope, j, ",", a.step_periods[j], a.sections[j]);
    }
  }
  return out;
}

void write_sweep_files(const std::filesystem::path& dir, const analysis::SweepResult& result,
                        const analysis::SweepSettings& settings, const SweepContext& context) {
  std::filesystem::create_directories(dir);
  write_file_atomically(dir / schema::file::sweep_json, sweep_json(result, settings, context).dump(1) + "\n");
  write_file_atomically(dir / schema::file::sweep_csv, sweep_csv(result, context.coordinates));
}

std::string sweep_report(const analysis::SweepResult& r) {
  std::ostringstream out;
  for (std::size_t i = 0; i < r.branches.size(); ++i) {
    const auto& b = r.branches[i];
    out << "branch " << i << ": period " << b.period << ", " << b.points.size() << " points, slopes "
        << b.points.front().slope << " .. " << b.points.back().slope << "; " << b.origin << "\n";
    for (const auto& e : b.ends) out << "  ends " << e << "\n";
  }
  out << "bifurcations:" << (r.bifurcations.empty() ? " none found" : "") << "\n";
  for (const auto& f : r.bifurcations) {
    char line[200];
    std::snprintf(line, sizeof line, "  %-14s slope %.10f (bracket %.1e)  period %d -> %s  multiplier %.6f%+.6fi\n",
                  analysis::to_string(f.kind), f.slope, f.slope_bracket, f.period_before,
                  f.period_after > 0 ? std::to_string(f.period_after).c_str() : "none", f.multiplier.real(),
                  f.multiplier.imag());
    out << line;
  }
  for (const auto& n : r.notes) out << "note: " << n << "\n";
  if (r.brute_force) out << "brute force:" << brute_force_summary(*r.brute_force) << "\n";
  out << r.strides << " strides simulated\n";
  return out.str();
}

nlohmann::json simplest_sweep_source(double start_slope) {
  const analysis::SimplestWalker walker;
  return {{"model", "simplest"},
          {"start_slope", start_slope},
          {"gait", "long"},
          {"absolute_tolerance", walker.absolute_tolerance},
          {"relative_tolerance", walker.relative_tolerance},
          {"jacobian", "finite_differences"}};
}

nlohmann::json walker_sweep_source(nlohmann::json source, double start_slope, int walk_steps, const std::string& jacobian) {
  source["start_slope"] = start_slope;
  source["walk_steps"] = walk_steps;
  source["jacobian"] = jacobian;
  return source;
}

nlohmann::json slopes_json(const SlopeRange& r) {
  return {{"spec", r.spec}, {"count", r.slopes.size()}, {"first", r.slopes.front()}, {"last", r.slopes.back()}, {"step", r.step}};
}

}  // namespace pdw::io
