#include "io/sweep_files.hpp"

#include <algorithm>
#include <cstdio>
#include <optional>
#include <sstream>

#include "analysis/simplest_walker.hpp"
#include "io/atomic_file.hpp"
#include "io/folder_lock.hpp"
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

bool point_stable(const analysis::OrbitPoint& p) { return p.multipliers.ok && p.multipliers.stable; }

// The slopes a branch spans, where it turns back in slope, and its stable stretches (runs of
// consecutive stable points, reaching to the bifurcation located at either end, or the flip a
// doubled branch was born at), in the order of travel.
struct BranchShape {
  double low = 0.0, high = 0.0;
  std::vector<double> turns;
  std::vector<std::pair<double, double>> stable;  // (lowest, highest) slope of each run
};

BranchShape shape_of(const analysis::Branch& b, std::size_t index, const std::vector<analysis::Bifurcation>& bifurcations) {
  BranchShape s;
  const auto& p = b.points;
  // The slope of a bifurcation between points i and i + 1, if one was located there.
  const auto located = [&](std::size_t i) -> std::optional<double> {
    for (const auto& f : bifurcations)
      if (f.branch == static_cast<int>(index) && f.after_point == static_cast<int>(i)) return f.slope;
    if (i == 0 && b.parent >= 0) return p.front().slope;  // the birth point, at the flip
    return std::nullopt;
  };
  const auto widen = [&](double slope) {
    s.stable.back().first = std::min(s.stable.back().first, slope);
    s.stable.back().second = std::max(s.stable.back().second, slope);
  };
  if (p.empty()) return s;
  s.low = s.high = p.front().slope;
  for (std::size_t i = 0; i < p.size(); ++i) {
    s.low = std::min(s.low, p[i].slope);
    s.high = std::max(s.high, p[i].slope);
    if (i > 0 && i + 1 < p.size() && (p[i].slope - p[i - 1].slope) * (p[i + 1].slope - p[i].slope) < 0.0)
      s.turns.push_back(p[i].slope);
    if (!point_stable(p[i])) continue;
    if (i > 0 && point_stable(p[i - 1])) {
      widen(p[i].slope);
    } else {
      s.stable.emplace_back(p[i].slope, p[i].slope);
      if (i > 0)
        if (const auto at = located(i - 1)) widen(*at);
    }
    if (i + 1 < p.size() && !point_stable(p[i + 1]))
      if (const auto at = located(i)) widen(*at);
  }
  return s;
}

std::string slope_text(double v) { return significant_text(v, 6); }

// "period 2, 24 points over slopes 0.0150884 .. 0.0185, stable on 0.0151 .. 0.0176; born at ..."
std::string branch_description(const analysis::Branch& b, std::size_t index,
                               const std::vector<analysis::Bifurcation>& bifurcations) {
  const BranchShape s = shape_of(b, index, bifurcations);
  std::string text = "period " + std::to_string(b.period) + ", " + std::to_string(b.points.size()) + " points over slopes " +
                     slope_text(s.low) + " .. " + slope_text(s.high);
  for (double t : s.turns) text += ", turning back in slope at " + slope_text(t);
  if (s.stable.empty()) text += ", unstable throughout";
  for (std::size_t i = 0; i < s.stable.size(); ++i)
    text += (i ? " and " : ", stable on ") + slope_text(s.stable[i].first) + " .. " + slope_text(s.stable[i].second);
  return text + "; " + b.origin;
}

json branch_json(const analysis::Branch& b, std::size_t index, const std::vector<analysis::Bifurcation>& bifurcations) {
  json points = json::array();
  for (const auto& p : b.points) points.push_back(point_json(p));
  const BranchShape shape = shape_of(b, index, bifurcations);
  json stable = json::array();
  for (const auto& [low, high] : shape.stable) stable.push_back({low, high});
  return {{"index", index},
          {sweep_key::period, b.period},
          {"parent", b.parent >= 0 ? json(b.parent) : json(nullptr)},
          {"origin", b.origin},
          {"description", branch_description(b, index, bifurcations)},
          {"slope_span", {shape.low, shape.high}},
          {"turns_at", shape.turns},
          {"stable_on", std::move(stable)},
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

// Every disagreement between the branches and the brute force was resolved.
bool agrees(const analysis::SweepResult& r) {
  return std::all_of(r.disagreements.begin(), r.disagreements.end(), [](const auto& d) { return d.resolved(); });
}

json disagreements_json(const std::vector<analysis::Disagreement>& ds) {
  json out = json::array();
  for (const auto& d : ds)
    out.push_back({{"from", d.from},
                   {"to", d.to},
                   {sweep_key::period, d.period},
                   {sweep_key::samples, d.samples},
                   {"resolved", d.resolved()},
                   {"resolved_by", d.resolved() ? json(d.resolved_by) : json(nullptr)},
                   {"detail", d.detail}});
  return out;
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
  for (std::size_t i = 0; i < r.branches.size(); ++i) j[sweep_key::branches].push_back(branch_json(r.branches[i], i, r.bifurcations));
  j[sweep_key::bifurcations] = json::array();
  for (const auto& f : r.bifurcations) j[sweep_key::bifurcations].push_back(bifurcation_json(f));
  j[sweep_key::brute_force] = r.brute_force ? brute_force_json(*r.brute_force, settings.brute) : json(nullptr);
  // null when there is nothing to compare (no branches or no brute force)
  j["agrees_with_brute_force"] = r.branches.empty() || !r.brute_force ? json(nullptr) : json(agrees(r));
  j["disagreements"] = disagreements_json(r.disagreements);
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
  const FolderLock lock(dir);  // creates dir; one pdw at a time writes it
  write_file_atomically(dir / schema::file::sweep_json, sweep_json(result, settings, context).dump(1) + "\n");
  write_file_atomically(dir / schema::file::sweep_csv, sweep_csv(result, context.coordinates));
}

std::string sweep_report(const analysis::SweepResult& r) {
  std::ostringstream out;
  for (std::size_t i = 0; i < r.branches.size(); ++i) {
    const auto& b = r.branches[i];
    out << "branch " << i << ": " << branch_description(b, i, r.bifurcations) << "\n";
    for (const auto& e : b.ends) out << "  ends " << e << "\n";
  }
  out << "bifurcations:" << (r.bifurcations.empty() ? " none found" : "") << "\n";
  for (const auto& f : r.bifurcations) {
    char line[200];
    const std::string multiplier = significant_text(f.multiplier.real(), 7) + (f.multiplier.imag() < 0 ? " - " : " + ") +
                                   significant_text(std::abs(f.multiplier.imag()), 3) + "i";
    std::snprintf(line, sizeof line, "  %-14s slope %-13s (bracket %.1e)  period %d -> %s  multiplier %s\n",
                  analysis::to_string(f.kind), significant_text(f.slope, 10).c_str(), f.slope_bracket, f.period_before,
                  f.period_after > 0 ? std::to_string(f.period_after).c_str() : "none", multiplier.c_str());
    out << line;
  }
  for (const auto& n : r.notes) out << "note: " << n << "\n";
  if (r.brute_force) out << "brute force:" << brute_force_summary(*r.brute_force) << "\n";
  if (!r.branches.empty() && r.brute_force) {
    if (r.disagreements.empty()) out << "the branches agree with the brute force: each period it walks (up to the periods followed) is a stable branch there\n";
    for (const auto& d : r.disagreements)
      out << (d.resolved() ? "the brute force walked a gait no branch had: " : "DISAGREEMENT: ") << "period " << d.period
          << " at slopes " << slope_text(d.from) << (d.to > d.from ? " .. " + slope_text(d.to) : std::string())
          << " (" << d.samples << (d.samples == 1 ? " slope" : " slopes") << ") in the brute force, no stable period-"
          << d.period << " branch there; " << d.detail << "\n";
  }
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
