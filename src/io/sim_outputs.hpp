#pragma once
// The files `pdw simulate --out DIR` writes: summary.json, trajectory.csv, events.csv.
// Columns (read by name by `pdw plot`):
//   trajectory.csv  t,hip_x,hip_y,hip_z,hip_vx,hip_vy,hip_vz,hip_angle,hip_rate,knee0,knee0_rate,
//                   knee1,knee1_rate,thigh0_angle,thigh1_angle,contact0,contact1,energy
//                   [with --section-rows: ,heel_strikes,stance_thigh,stance_knee,swing_thigh,swing_knee,
//                   stance_thigh_rate,stance_knee_rate,swing_thigh_rate,swing_knee_rate, and a row at each section]
//   events.csv      t,kind,leg,step,foot_x,foot_y,foot_z,hip_y

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/mechanism_file.hpp"
#include "kneed/stride.hpp"
#include "model/walker.hpp"
#include "sim/simulate.hpp"

namespace pdw::io {

std::string trajectory_csv(const std::vector<Sample>& samples);
// Any model's trajectory (models/model.hpp): its named columns, one row per sample, as %.17g.
struct TrajectoryTable {
  const std::vector<std::string>& columns;
  const std::vector<std::vector<double>>& rows;
  const std::vector<GaitEvent>& events;
};
std::string trajectory_csv(const std::vector<std::string>& columns, const std::vector<std::vector<double>>& rows);
std::string events_csv(const std::vector<GaitEvent>& events);
std::string_view event_kind_name(GaitEventKind kind);

// summary.json: the result's scalars (io/sim_settings_json.hpp), the walker and its file, the
// settings, and the wall time (the one field that differs between identical runs).
nlohmann::json simulation_summary(const SimResult& result, const std::string& walker_file, const Walker& walker,
                                  const SimSettings& settings, double wall_seconds);

// What summary.json says of an exact-model walker (pdw simulate --model kneed): its genes when the
// file has them, else its mechanism, slope and gravity; and the exact model's settings.
nlohmann::json kneed_walker_echo(const KneedWalkerFile& file);
nlohmann::json kneed_model_echo(const kneed::Settings& settings);

// One line for the terminal: "walking after 20 steps, 12.3 time units (reached the step limit)".
std::string simulation_line(const SimResult& result);
std::string simulation_line(const std::string& outcome, int steps, double time, const std::string& reason);

// Writes trajectory.csv, events.csv and summary.json into `dir` (created if needed), atomically.
void write_simulation(const std::filesystem::path& dir, const SimResult& result, const nlohmann::json& summary);
void write_simulation(const std::filesystem::path& dir, const TrajectoryTable& table, const nlohmann::json& summary);

}  // namespace pdw::io
