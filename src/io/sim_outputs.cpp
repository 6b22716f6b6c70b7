#include "io/sim_outputs.hpp"

#include <sstream>

#include "io/atomic_file.hpp"
#include "io/folder_lock.hpp"
#include "io/output_schema.hpp"
#include "core/number_text.hpp"
#include "io/sim_settings_json.hpp"
#include "io/walker_file.hpp"

namespace pdw::io {
namespace {

void put(std::string& out, double v, char sep = ',') {
  out += exact_text(v);
  out += sep;
}

}  // namespace

std::string_view event_kind_name(GaitEventKind kind) {
  switch (kind) {
    case GaitEventKind::heel_strike: return schema::events::heel_strike;
    case GaitEventKind::knee_strike: return "knee_strike";
    case GaitEventKind::toe_off: return "toe_off";
  }
  return "?";
}

std::string trajectory_csv(const std::vector<Sample>& samples) {
  namespace column = schema::trajectory;
  std::string out;
  for (const char* c : {column::time, "hip_x", "hip_y", column::hip_height, "hip_vx", "hip_vy", "hip_vz", column::hip_angle,
                        column::hip_rate, column::knee0, column::knee0_rate, column::knee1, column::knee1_rate,
                        "thigh0_angle", "thigh1_angle", "contact0", "contact1", "energy"})
    out.append(out.empty() ? "" : ",").append(c);
  out += '\n';
  for (const Sample& s : samples) {
    put(out, s.time);
    for (double v : s.hip) put(out, v);
    for (double v : s.hip_velocity) put(out, v);
    put(out, s.hip_angle);
    put(out, s.hip_rate);
    for (int i = 0; i < 2; ++i) {
      put(out, s.knee[i]);
      put(out, s.knee_rate[i]);
    }
    put(out, s.thigh_angle[0]);
    put(out, s.thigh_angle[1]);
    out += s.foot_contact[0] ? "1," : "0,";
    out += s.foot_contact[1] ? "1," : "0,";
    put(out, s.energy, '\n');
  }
  return out;
}

std::string trajectory_csv(const std::vector<std::string>& columns, const std::vector<std::vector<double>>& rows) {
  std::string out;
  for (const auto& c : columns) out.append(out.empty() ? "" : ",").append(c);
  out += '\n';
  for (const auto& row : rows)
    for (std::size_t i = 0; i < row.size(); ++i) put(out, row[i], i + 1 == row.size() ? '\n' : ',');
  return out;
}

std::string events_csv(const std::vector<GaitEvent>& events) {
  std::string out = std::string(schema::events::time) + "," + schema::events::kind + ",leg,step,foot_x,foot_y,foot_z,hip_y\n";
  for (const GaitEvent& e : events) {
    put(out, e.time);
    out += std::string(event_kind_name(e.kind)) + "," + std::to_string(e.leg) + "," + std::to_string(e.step) + ",";
    put(out, e.foot_x);
    put(out, e.foot_y);
    put(out, e.foot_z);
    put(out, e.hip_y, '\n');
  }
  return out;
}

nlohmann::json simulation_summary(const SimResult& r, const std::string& walker_file, const Walker& walker,
                                  const SimSettings& settings, double wall) {
  nlohmann::json summary = summary_json(r);
  summary["walker_file"] = walker_file;
  summary["walker"] = walker_to_json(walker);
  summary["settings"] = to_json(settings);
  summary["wall_time"] = wall;
  summary["sim_seconds_per_wall_second"] = wall > 0 ? r.sim_time / wall : 0.0;
  return summary;
}

nlohmann::json kneed_walker_echo(const KneedWalkerFile& file) {
  if (file.genes) return walker_to_json(*file.genes);
  return {{"mechanism", mechanism_to_json(file.mechanism)}, {"slope", file.mechanism.slope}, {"gravity", file.mechanism.gravity}};
}

nlohmann::json kneed_model_echo(const kneed::Settings& k) {
  return {{"model", "kneed"},
          {"absolute_tolerance", k.absolute_tolerance},
          {"relative_tolerance", k.relative_tolerance},
          {"ignore_mid_stance_scuff", k.ignore_mid_stance_scuff}};
}

std::string simulation_line(const SimResult& r) { return simulation_line(std::string(to_string(r.outcome)), r.steps, r.sim_time, r.reason); }

std::string simulation_line(const std::string& outcome, int steps, double time, const std::string& reason) {
  std::ostringstream s;
  s << outcome << " after " << steps << " steps, " << time << " time units (" << reason << ")";
  return s.str();
}

void write_simulation(const std::filesystem::path& dir, const SimResult& r, const nlohmann::json& summary) {
  const FolderLock lock(dir);  // creates dir; one pdw at a time writes it
  write_file_atomically(dir / schema::file::trajectory_csv, trajectory_csv(r.samples));
  write_file_atomically(dir / schema::file::events_csv, events_csv(r.events));
  write_file_atomically(dir / schema::file::summary_json, summary.dump(2) + "\n");
}

void write_simulation(const std::filesystem::path& dir, const TrajectoryTable& t, const nlohmann::json& summary) {
  write_file_atomically(dir / schema::file::trajectory_csv, trajectory_csv(t.columns, t.rows));
  write_file_atomically(dir / schema::file::events_csv, events_csv(t.events));
  write_file_atomically(dir / schema::file::summary_json, summary.dump(2) + "\n");
}

}  // namespace pdw::io
