#include "io/run_folder.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/certificate_json.hpp"
#include "io/evolution_csv.hpp"
#include "evolve/keys_added_later.hpp"
#include "io/experiment_config_json.hpp"
#include "io/experiment_config_toml.hpp"
#include "io/ga_checkpoint.hpp"
#include "io/output_schema.hpp"
#include "io/walker_file.hpp"

namespace pdw::io {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json robustness_json(const evolve::RobustnessCheck& r, const evolve::RobustnessSettings& s) {
  json variants = json::array();
  for (const auto& v : r.variants)
    variants.push_back({{"variant", v.name}, {"steps", v.steps}, {"outcome", std::string(to_string(v.outcome))}, {"passed", v.passed}});
  return {{"passed", r.passed}, {"required_steps", s.required_steps}, {"nominal_steps", r.nominal_steps}, {"variants", variants}};
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + path.string() + "'");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

json winner_choice_json(const evolve::Winner& w, const ga::GaState& state, const evolve::RobustnessSettings& settings) {
  json report = {{"fitness", w.fitness},
                 {"stage", state.stage},
                 {"generation", state.generation},
                 {"robust", w.robust},
                 {"robustness", robustness_json(w.robustness, settings)},
                 {"candidates_checked", w.candidates_checked},
                 {"candidates_rejected", w.candidates_rejected}};
  if (w.curriculum_step) report["slope_curriculum_step"] = *w.curriculum_step;
  if (w.reached) report["reached"] = *w.reached;
  if (w.certificate) report["certificate"] = certificate_summary_json(*w.certificate);
  if (w.refined) report["refined"] = {{"robust", w.refined->robust}, {"steps", w.refined->steps}};
  return report;
}

RunFolder::RunFolder(fs::path dir) : dir_(std::move(dir)) {}

fs::path RunFolder::folder(const std::string& phase) const { return phase.empty() ? dir_ : dir_ / phase; }

void RunFolder::save_config(const evolve::ExperimentConfig& config) {
  fs::create_directories(dir_);
  write_file_atomically(dir_ / "config.json", to_json(config).dump(2) + "\n");
}

std::optional<evolve::SavedConfig> RunFolder::load_config() {
  const fs::path path = dir_ / "config.json";
  if (!fs::exists(path)) return std::nullopt;
  std::vector<std::string> later;
  for (const auto& k : evolve::keys_added_later()) later.push_back(k.key);
  auto [config, missing] = load_experiment_config(path, later);
  return evolve::SavedConfig{std::move(config), std::move(missing)};
}

std::string RunFolder::config_name() const { return (dir_ / "config.json").string(); }

std::optional<ga::GaState> RunFolder::load_checkpoint(const std::string& phase) {
  const fs::path path = folder(phase) / "checkpoint.json";
  if (!fs::exists(path)) return std::nullopt;
  return read_ga_checkpoint(path);
}

void RunFolder::save_generation(const std::string& phase, const ga::GaState& state, std::optional<double> wall_seconds) {
  const fs::path dir = folder(phase);
  fs::create_directories(dir);
  write_ga_checkpoint(dir / "checkpoint.json", state);
  write_file_atomically(dir / schema::file::evolution_csv, evolution_csv(state));
  if (!wall_seconds) return;
  // Rewritten whole, like every other file (a link planted under its name is replaced, not
  // written through): the earlier generations' rows, then this one's.  Rows of this generation or
  // later, left by a run killed between its timing and its checkpoint, are dropped.
  std::string timing = "generation,wall_seconds\n";
  if (state.generation > 0 && fs::is_regular_file(dir / "timing.csv")) {
    std::istringstream rows(read_text(dir / "timing.csv"));
    std::string row;
    std::getline(rows, row);  // the header
    while (std::getline(rows, row)) {
      const auto comma = row.find(',');
      if (comma == std::string::npos) continue;
      std::size_t generation = 0;
      const auto [end, ec] = std::from_chars(row.data(), row.data() + comma, generation);
      if (ec == std::errc{} && end == row.data() + comma && generation < state.generation) timing += row + "\n";
    }
  }
  std::ostringstream now;
  now << state.generation << "," << *wall_seconds << "\n";
  write_file_atomically(dir / "timing.csv", timing + now.str());
}

void RunFolder::save_winner(const std::string& phase, const evolve::Winner& winner, const ga::GaState& state,
                            const evolve::ExperimentConfig& config) {
  const fs::path dir = folder(phase);
  const json provenance = {{"made_by", "pdw evolve"}, {"seed", config.seed}, {"config", to_json(config)}};
  save_walker_file(dir / schema::file::best_json, winner.walker, config.problem.theta_max, provenance,
                   winner_choice_json(winner, state, config.robustness));
  json population = json::array();
  for (const auto& ind : state.population) population.push_back({{"genes", ind.genes}, {"fitness", ind.evaluation.fitness}});
  write_file_atomically(dir / "population.json", population.dump(1) + "\n");
}

void RunFolder::save_curriculum(const std::vector<evolve::CurriculumStep>& steps) {
  std::ostringstream csv;
  csv << "slope,push_max,theta_max,generations,best_steps,reached\n" << std::setprecision(6);
  for (const auto& s : steps)
    csv << s.slope << "," << s.push_max << "," << s.theta_max << "," << s.generations << "," << s.best_steps << ","
        << (s.reached ? 1 : 0) << "\n";
  write_file_atomically(dir_ / "curriculum.csv", csv.str());
}

void RunFolder::promote_winner(const std::string& phase) {
  if (phase.empty()) return;
  write_file_atomically(dir_ / schema::file::best_json, read_text(folder(phase) / schema::file::best_json));  // a kill never leaves half a best.json
}

namespace {
// The files of a run in DIR or in one phase folder (the header's list).
const char* const run_files[] = {"checkpoint.json", "evolution.csv", "timing.csv", "best.json", "population.json", "config.json", "curriculum.csv"};
}  // namespace

std::vector<fs::path> RunFolder::checkpoints() const {
  std::vector<fs::path> found;
  std::error_code ec;
  if (fs::exists(dir_ / "checkpoint.json", ec)) found.push_back(dir_ / "checkpoint.json");
  for (const auto& entry : fs::directory_iterator(dir_, ec))
    if (entry.is_directory(ec) && fs::exists(entry.path() / "checkpoint.json", ec)) found.push_back(entry.path() / "checkpoint.json");
  std::sort(found.begin(), found.end());
  return found;
}

void RunFolder::clear_run() {
  for (const fs::path& checkpoint : checkpoints()) {
    const fs::path dir = checkpoint.parent_path();
    for (const char* name : run_files) fs::remove(dir / name);
    if (dir != dir_ && fs::is_empty(dir)) fs::remove(dir);
  }
  for (const char* name : run_files) fs::remove(dir_ / name);
}

void RunFolder::remove_stale_temporaries() const {
  io::remove_stale_temporaries(dir_);
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir_, ec))
    if (entry.is_directory(ec)) io::remove_stale_temporaries(entry.path());
}

std::string RunFolder::checkpoint_name(const std::string& phase) const { return (folder(phase) / "checkpoint.json").string(); }
std::string RunFolder::winner_name(const std::string& phase) const { return (folder(phase) / schema::file::best_json).string(); }

}  // namespace pdw::io
