#pragma once
// The names in pdw's output files that another part of pdw reads back (render/plot's figures,
// `pdw run`'s stages): each file name, JSON key and CSV column written here once and used by its
// writer (src/io) and its readers.  Renaming one here renames it on both sides; a name only
// one side uses stays a literal beside its code.

namespace pdw::io::schema {

// Files, in the folder of the command that writes them.
namespace file {
inline constexpr char gait_json[] = "gait.json";            // pdw analyse
inline constexpr char return_map_csv[] = "return_map.csv";  // pdw analyse
inline constexpr char trajectory_csv[] = "trajectory.csv";  // pdw simulate
inline constexpr char events_csv[] = "events.csv";          // pdw simulate
inline constexpr char summary_json[] = "summary.json";      // pdw simulate
inline constexpr char evolution_csv[] = "evolution.csv";    // pdw evolve
inline constexpr char best_json[] = "best.json";            // pdw evolve
inline constexpr char sweep_json[] = "sweep.json";          // pdw sweep
inline constexpr char sweep_csv[] = "sweep.csv";            // pdw sweep
inline constexpr char certificate_json[] = "certificate.json";  // pdw certify, pdw run
inline constexpr char basin_csv[] = "basin.csv";            // pdw basin
inline constexpr char basin_json[] = "basin.json";          // pdw basin
inline constexpr char crosscheck_json[] = "crosscheck.json";  // pdw crosscheck
inline constexpr char crosscheck_csv[] = "crosscheck.csv";    // pdw crosscheck
inline constexpr char pareto_csv[] = "pareto.csv";            // pdw pareto: the front
inline constexpr char pareto_json[] = "pareto.json";          // pdw pareto
inline constexpr char evaluations_csv[] = "evaluations.csv";  // pdw pareto: every genome evaluated
inline constexpr char gait_mp4[] = "gait.mp4";              // pdw run (read by its report)
inline constexpr char filmstrip_png[] = "filmstrip.png";    // pdw run (read by its report)
inline constexpr char report_md[] = "report.md";            // pdw run
inline constexpr char report_html[] = "report.html";        // pdw run
}  // namespace file

// gait.json (io/gait_files.hpp).
namespace gait {
inline constexpr char step_periods[] = "step_periods";
inline constexpr char step_lengths[] = "step_lengths";
inline constexpr char section_coordinates[] = "section_coordinates";
inline constexpr char fixed_point[] = "fixed_point";
inline constexpr char period[] = "period";
inline constexpr char transient_steps[] = "transient_steps";
inline constexpr char floquet_multipliers[] = "floquet_multipliers";
inline constexpr char max_floquet_modulus[] = "max_floquet_modulus";
}  // namespace gait

// return_map.csv: one row per step n; each section coordinate C adds C_n, C_n1.
namespace return_map {
inline constexpr char transient[] = "transient";
inline constexpr char period_n[] = "period_n";
inline constexpr char period_n1[] = "period_n1";
inline constexpr char at_n[] = "_n";    // suffix of a coordinate at step n
inline constexpr char at_n1[] = "_n1";  // and at step n + 1
}  // namespace return_map

// trajectory.csv and events.csv (io/sim_outputs.hpp).
namespace trajectory {
inline constexpr char time[] = "t";
inline constexpr char hip_height[] = "hip_z";  // along the slope normal
inline constexpr char hip_angle[] = "hip_angle";
inline constexpr char hip_rate[] = "hip_rate";
inline constexpr char knee0[] = "knee0";
inline constexpr char knee0_rate[] = "knee0_rate";
inline constexpr char knee1[] = "knee1";
inline constexpr char knee1_rate[] = "knee1_rate";
// The rimless wheel's (models/rimless): its hub, its stance spoke's angle θ and rate ω.
inline constexpr char hub_height[] = "hub_z";  // along the slope normal
inline constexpr char spoke_angle[] = "theta";
inline constexpr char spoke_rate[] = "omega";
}  // namespace trajectory
namespace events {
inline constexpr char time[] = "t";
inline constexpr char kind[] = "kind";
inline constexpr char heel_strike[] = "heel_strike";  // a value of `kind`
}  // namespace events

// evolution.csv (io/evolution_csv.hpp): metric M of the best individual is column best_M.
namespace evolution {
inline constexpr char generation[] = "generation";
inline constexpr char stage[] = "stage";
inline constexpr char stage_name[] = "stage_name";
inline constexpr char best[] = "best";
inline constexpr char mean[] = "mean";
inline constexpr char best_metric[] = "best_";  // prefix
inline constexpr char best_steps[] = "best_steps";
}  // namespace evolution

// sweep.json (io/sweep_files.hpp).
namespace sweep {
inline constexpr char section_coordinates[] = "section_coordinates";
inline constexpr char branches[] = "branches";
inline constexpr char period[] = "period";
inline constexpr char points[] = "points";
inline constexpr char slope[] = "slope";
inline constexpr char stable[] = "stable";
inline constexpr char fixed_point[] = "fixed_point";
inline constexpr char orbit[] = "orbit";
inline constexpr char step_periods[] = "step_periods";
inline constexpr char multipliers[] = "multipliers";
inline constexpr char pinned[] = "pinned";
inline constexpr char bifurcations[] = "bifurcations";
inline constexpr char kind[] = "kind";
inline constexpr char period_before[] = "period_before";
inline constexpr char period_after[] = "period_after";
inline constexpr char brute_force[] = "brute_force";
inline constexpr char kept_steps[] = "kept_steps";
inline constexpr char fell_at[] = "fell_at";
inline constexpr char samples[] = "samples";
inline constexpr char sections[] = "sections";
}  // namespace sweep

}  // namespace pdw::io::schema
