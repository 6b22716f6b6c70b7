// pdw run: the main job in one folder (evolve, analyse and certify, simulate, render, figures,
// report); the pipeline is commands::run.  This file defines the flags and prints each stage.
#include "app/command_registry.hpp"
#include "app/field_flags.hpp"
#include "app/flags.hpp"
#include "app/terminal.hpp"
#include "commands/run.hpp"
#include "io/output_schema.hpp"
#include "io/shipped_assets.hpp"

namespace {

void run_pipeline(const pdw::commands::RunRequest& request) {
  pdw::commands::RunProgress progress;
  progress.stage = [](int n, const std::string& what) {
    std::cerr << "pdw run [" << n << "/" << pdw::commands::run_stages << "] " << what << "\n";
  };
  progress.note = pdw::app::note_printer("pdw run");
  progress.evolve = pdw::app::evolve_progress();
  progress.video = pdw::app::video_output();
  const auto r = pdw::app::with_run_folder_flags([&] { return pdw::commands::run(request, progress); });
  namespace file = pdw::io::schema::file;
  std::cout << "pdw run: results in " << r.dir.string() << "/ (" << file::report_html << ", " << file::report_md << ", "
            << file::best_json << (request.no_video ? "" : std::string(", ") + file::gait_mp4) << ", figures/)\n"
            << "pdw run: the best walker " << r.verdict_line << "\n";
}

void add_run(CLI::App& app) {
  using pdw::app::add_setting_flag, pdw::app::steps_setting;
  auto o = std::make_shared<pdw::commands::RunRequest>();
  auto* cmd = app.add_subcommand("run", "The main job: evolve, analyse, render and plot the best walker, and write a report");
  const auto assets = pdw::io::assets_dir();
  cmd->add_option("--config", o->config,
                  "Experiment config: TOML, or the config.json of a run (default: " +
                      (assets ? (*assets / "configs" / "quick.toml").string() : "the shipped quick.toml, not found") + ")")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "Output folder")->capture_default_str();
  pdw::app::flag_sets_field(*cmd, "--out", "mp4");  // gait.mp4 in it
  add_setting_flag(*cmd, "--steps", o->steps, steps_setting("Steps of the long simulation of the best walker"));
  add_setting_flag(*cmd, "--analyse-steps", o->analyse_steps, steps_setting("Steps the analyser simulates"));
  add_setting_flag(*cmd, "--video-seconds", o->video_seconds, pdw::app::video_seconds_setting("Simulated time shown in gait.mp4"));
  cmd->add_option("--size", o->size, "Video size WIDTHxHEIGHT (even numbers)")->capture_default_str();
  pdw::app::add_run_folder_flags(*cmd, o->resume, o->force, "Continue an interrupted evolution from OUT/checkpoint.json");
  cmd->add_flag("--no-video", o->no_video, "Skip the MP4 and filmstrip");
  cmd->callback([o] { run_pipeline(*o); });
}

const pdw::app::CommandRegistration run_registration{"run", 5, add_run};

}  // namespace
