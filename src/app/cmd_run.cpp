// pdw run: the main job, a typed pipeline over the libraries, all in one folder:
//   evolve -> analyse the best walker -> simulate it long -> render its MP4 and filmstrip
//   -> draw every figure -> report.md / report.html.
// Every flag is checked, and the config read, before the first stage.
#include <chrono>

#include "app/command_registry.hpp"
#include "app/evolve_into.hpp"
#include "app/flags.hpp"
#include "app/walker_video.hpp"
#include "core/pixel_size.hpp"
#include "evolve/certify.hpp"
#include "evolve/walker_analysis.hpp"
#include "evolve/winner.hpp"
#include "io/certificate_json.hpp"
#include "io/experiment_config_toml.hpp"
#include "io/gait_files.hpp"
#include "io/output_schema.hpp"
#include "io/run_report.hpp"
#include "io/shipped_assets.hpp"
#include "io/sim_outputs.hpp"
#include "render/plot/plot_directory.hpp"
#include "render/walker/walker_video.hpp"  // VideoJob, a plain value also without video

namespace {

namespace fs = std::filesystem;
namespace file = pdw::io::schema::file;
using pdw::app::CommandFailed;

struct Options {
  std::string config;  // empty: the shipped configs/quick.toml
  std::string out = "results";
  int steps = 300, analyse_steps = 150;
  double video_seconds = 30;
  std::string size = "960x540";
  bool resume = false, no_video = false;
};

// The job, every flag checked (the flags' Settings checked the numbers).
struct Job {
  Options o;
  pdw::evolve::ExperimentConfig config;
  fs::path dir;
  pdw::render::VideoJob video;  // gait.mp4, at the asked size and length
};

// The config to run: --config, else the shipped quick.toml beside this pdw.
std::string config_file(const Options& o) {
  if (!o.config.empty()) return o.config;
  const auto assets = pdw::io::assets_dir();
  if (!assets) throw CommandFailed("no --config given, and the shipped configs/quick.toml is not found (" + pdw::io::assets_note() + ")", 2);
  return (*assets / "configs" / "quick.toml").string();
}

Job prepare(const Options& o) {
  Job job{o, {}, o.out, {}};
  const auto size = pdw::parse_pixel_size(o.size);
  if (!size) throw CommandFailed("--size = " + o.size + ": expected WIDTHxHEIGHT, e.g. 960x540", 2);
  job.video.render.width = size->width;
  job.video.render.height = size->height;
  job.video.seconds = o.video_seconds;
  job.video.mp4 = (job.dir / file::gait_mp4).string();
  job.config = pdw::io::load_experiment_config(config_file(o));
  fs::create_directories(job.dir);
  if (o.no_video) return job;
#if defined(PDW_HAS_RENDER)
  try {
    pdw::app::check_video_job(job.video);
  } catch (const CommandFailed& e) {
    throw CommandFailed(std::string("--size ") + o.size + ": " + e.what(), 2);
  }
#else
  throw CommandFailed("this pdw was built without video (libav*); run with --no-video", 2);
#endif
  return job;
}

void stage(int n, const std::string& what) { std::cerr << "pdw run [" << n << "/6] " << what << "\n"; }

// The analysis and the certificate of the best walker, at the analyser's dt.
void analyse(const Job& job, const pdw::Walker& walker, const std::string& walker_file, pdw::io::RunResults& results) {
  pdw::evolve::CertifySettings settings = pdw::evolve::certify_settings(job.config.problem.sim);
  settings.steps = job.o.analyse_steps;
  results.gait = pdw::evolve::analyse_walker(walker, settings.sim, job.o.analyse_steps);
  pdw::io::write_gait_files(job.dir, results.gait, pdw::io::walker_gait_source(walker_file, walker, settings.sim));
  results.certificate = pdw::evolve::certify_walker(walker, settings, &results.gait);
  pdw::io::write_certificate(job.dir, *results.certificate);
  std::cerr << "pdw run: wrote " << (job.dir / file::gait_json).string() << ", " << file::return_map_csv << ", "
            << file::certificate_json << " (" << results.certificate->verdict_line() << ")\n";
}

pdw::SimResult simulate(const Job& job, const pdw::Walker& walker, const std::string& walker_file) {
  pdw::SimSettings s;
  s.max_steps = job.o.steps;
  s.max_time = 0;
  s.sample_interval = 0.02;
  const auto t0 = std::chrono::steady_clock::now();
  const pdw::SimResult r = pdw::simulate(walker, s);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  pdw::io::write_simulation(job.dir, r, pdw::io::simulation_summary(r, walker_file, walker, s, wall));
  std::cerr << "pdw run: " << pdw::io::simulation_line(r) << "; wrote " << file::summary_json << ", " << file::trajectory_csv
            << ", " << file::events_csv << "\n";
  return r;
}

void run(const Options& o) {
  const Job job = prepare(o);
  stage(1, "evolve (" + config_file(o) + ")");
  const auto evolved = pdw::app::evolve_into(job.config, job.dir, o.resume);
  const std::string best = (job.dir / file::best_json).string();
  stage(2, "analyse and certify the best walker: period, transient, Floquet multipliers, the exact model, other settings");
  pdw::io::RunResults results{{}, {}, evolved.walker, evolved.robust, {}};
  analyse(job, evolved.walker, best, results);
  stage(3, "simulate it for " + std::to_string(o.steps) + " steps");
  results.walk = simulate(job, evolved.walker, best);
#if defined(PDW_HAS_RENDER)
  if (!o.no_video) {
    // A filmstrip shows one complete step: only a walker that took one can have it.
    const bool stepped = results.walk.steps >= 2;
    stage(4, stepped ? "render gait.mp4 and filmstrip.png" : "render gait.mp4 (no filmstrip: fewer than 2 steps)");
    pdw::render::VideoJob video = job.video;
    video.walker_name = best;
    video.walker = evolved.walker;
    if (stepped) video.filmstrip = (job.dir / file::filmstrip_png).string();
    pdw::app::make_video(video);
  }
#endif
  stage(5, "draw the figures");
  for (const auto& f : pdw::plot::plot_directory(job.dir).failures) std::cerr << "pdw run: figure failed: " << f << "\n";
  stage(6, "write report.md and report.html");
  pdw::io::write_run_report(results, job.dir);
  std::cout << "pdw run: results in " << job.dir.string() << "/ (" << file::report_html << ", " << file::report_md << ", "
            << file::best_json << ", " << file::gait_mp4 << ", figures/)\n"
            << "pdw run: the best walker " << pdw::io::summarise_run(results).verdict_line() << "\n";
}

void add(CLI::App& app) {
  using pdw::app::add_setting_flag, pdw::app::steps_setting;
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("run", "The main job: evolve, analyse, render and plot the best walker, and write a report");
  const auto assets = pdw::io::assets_dir();
  cmd->add_option("--config", o->config,
                  "Experiment config: TOML, or the config.json of a run (default: " +
                      (assets ? (*assets / "configs" / "quick.toml").string() : "the shipped quick.toml, not found") + ")")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "Output folder")->capture_default_str();
  add_setting_flag(*cmd, "--steps", o->steps, steps_setting("Steps of the long simulation of the best walker"));
  add_setting_flag(*cmd, "--analyse-steps", o->analyse_steps, steps_setting("Steps the analyser simulates"));
  add_setting_flag(*cmd, "--video-seconds", o->video_seconds, pdw::app::seconds_setting("Simulated time shown in gait.mp4"));
  cmd->add_option("--size", o->size, "Video size WIDTHxHEIGHT (even numbers)")->capture_default_str();
  cmd->add_flag("--resume", o->resume, "Continue an interrupted evolution from OUT/checkpoint.json");
  cmd->add_flag("--no-video", o->no_video, "Skip the MP4 and filmstrip");
  cmd->callback([o] { run(*o); });
}

const pdw::app::CommandRegistration reg{"run", 5, add};

}  // namespace
