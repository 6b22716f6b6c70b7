#include "commands/run.hpp"

#include <chrono>

#include "commands/failure.hpp"
#include "commands/render.hpp"
#include "commands/video_models.hpp"
#include "core/pixel_size.hpp"
#include "evolve/certify.hpp"
#include "evolve/walker_analysis.hpp"
#include "evolve/winner.hpp"
#include "io/certificate_json.hpp"
#include "io/experiment_config_toml.hpp"
#include "io/folder_lock.hpp"
#include "io/gait_files.hpp"
#include "io/output_schema.hpp"
#include "io/run_outputs.hpp"
#include "io/shipped_assets.hpp"
#include "io/sim_outputs.hpp"
#include "render/plot/plot_directory.hpp"
#include "render/walker/walker_video.hpp"  // VideoJob, a plain value also without video

namespace pdw::commands {
namespace {

namespace fs = std::filesystem;
namespace file = io::schema::file;

// The job, every setting checked.
struct Job {
  RunRequest r;
  std::filesystem::path config_file;  // the --config, or the shipped quick.toml
  evolve::ExperimentConfig config;
  render::VideoJob video;  // gait.mp4, at the asked size and length
};

Job prepare(const RunRequest& r) {
  Job job{r, run_config_file(r.config), {}, {}};
  const auto size = parse_pixel_size(r.size);
  if (!size) bad_request(field("size") + " = " + r.size + ": expected WIDTHxHEIGHT, e.g. 960x540");
  job.video.render.width = size->width;
  job.video.render.height = size->height;
  job.video.seconds = r.video_seconds;
  job.video.mp4 = (r.out / file::gait_mp4).string();
  job.config = io::load_experiment_config(job.config_file);
  fs::create_directories(r.out);
  if (r.no_video) return job;
#if defined(PDW_HAS_RENDER)
  try {
    render::check_video_job(job.video);
  } catch (const render::VideoJobError& e) {
    bad_request(field("size") + " " + r.size + ": " + message_of(e));
  }
#else
  bad_request("this pdw was built without video (libav*); run with " + field("no_video"));
#endif
  return job;
}

void say_stage(const RunProgress& p, int n, const std::string& what) {
  if (p.stage) p.stage(n, what);
}

// The analysis and the certificate of the best walker, at the analyser's dt.
void analyse(const Job& job, const std::string& walker_file, io::RunResults& results, const RunProgress& p) {
  evolve::CertifySettings settings = evolve::certify_settings(job.config.problem.sim);
  settings.steps = job.r.analyse_steps;
  results.gait = evolve::analyse_walker(results.walker, settings.sim, job.r.analyse_steps);
  io::write_gait_files(job.r.out, results.gait, io::walker_gait_source(walker_file, results.walker, settings.sim));
  results.certificate = evolve::certify_walker(results.walker, settings, &results.gait);
  io::write_certificate(job.r.out, *results.certificate);
  results.made.insert(results.made.end(), {file::gait_json, file::return_map_csv, file::certificate_json});
  say(p.note, "wrote " + (job.r.out / file::gait_json).string() + ", " + file::return_map_csv + ", " + file::certificate_json +
                  " (" + results.certificate->verdict_line() + ")");
}

SimResult simulate(const Job& job, const Walker& walker, const std::string& walker_file, const RunProgress& p) {
  SimSettings s;
  s.max_steps = job.r.steps;
  s.max_time = 0;
  s.sample_interval = 0.02;
  const auto t0 = std::chrono::steady_clock::now();
  const SimResult r = pdw::simulate(walker, s);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  io::write_simulation(job.r.out, r, io::simulation_summary(r, walker_file, walker, s, wall));
  say(p.note, io::simulation_line(r) + "; wrote " + file::summary_json + ", " + file::trajectory_csv + ", " + file::events_csv);
  return r;
}

#if defined(PDW_HAS_RENDER)
void video(const Job& job, io::RunResults& results, const std::string& walker_file, const RunProgress& p) {
  // A filmstrip shows one complete step: only a walker that took one can have it.
  const bool stepped = results.walk.steps >= 2;
  say_stage(p, 4, stepped ? "render gait.mp4 and filmstrip.png" : "render gait.mp4 (no filmstrip: fewer than 2 steps)");
  render::VideoJob v = job.video;
  v.model = ode_walker_video(walker_file, results.walker);
  if (stepped) v.filmstrip = (job.r.out / file::filmstrip_png).string();
  make_video(v, p.video);
  results.made.push_back(file::gait_mp4);
  if (stepped) results.made.push_back(file::filmstrip_png);
}
#endif

}  // namespace

std::string run_config_file(const std::string& config) {
  if (!config.empty()) return config;
  const auto assets = io::assets_dir();
  if (!assets) bad_request("no " + field("config") + " given, and the shipped configs/quick.toml is not found (" + io::assets_note() + ")");
  return (*assets / "configs" / "quick.toml").string();
}

RunResult run(const RunRequest& r, const RunProgress& p) {
  const ExistingRun existing = existing_run(r.resume, r.force);
  const Job job = prepare(r);
  const io::FolderLock lock(r.out);  // the whole pipeline: no other pdw writes here meanwhile
  // What earlier commands left here would be shown beside this run's own: removed first.
  const auto removed = io::remove_earlier_outputs(r.out);
  if (!removed.empty())
    say(p.note, "removed " + std::to_string(removed.size()) + " files an earlier command left in " + r.out.string() + " (" +
                    removed.front() + (removed.size() > 1 ? ", ..." : "") + ")");
  RunResult result;
  result.dir = r.out;
  result.config = job.config_file;
  say_stage(p, 1, "evolve (" + result.config.string() + ")");
  const auto evolved = evolve_into(job.config, r.out, existing, p.evolve);
  const std::string best = (r.out / file::best_json).string();
  say_stage(p, 2, "analyse and certify the best walker: period, transient, Floquet multipliers, the exact model, other settings");
  io::RunResults& results = result.results = {{}, {}, evolved.walker, evolved.robust, {}, {}};
  analyse(job, best, results, p);
  say_stage(p, 3, "simulate it for " + std::to_string(r.steps) + " steps");
  results.walk = simulate(job, evolved.walker, best, p);
  results.made.insert(results.made.end(), {file::summary_json, file::trajectory_csv, file::events_csv});
#if defined(PDW_HAS_RENDER)
  if (!r.no_video) video(job, results, best, p);
#endif
  say_stage(p, 5, "draw the figures");
  // The figures never stop the report: whatever fails there is a note, and report.md says the rest.
  try {
    const auto figures = plot::plot_directory(r.out);
    result.figure_failures = figures.failures;
    for (const auto& f : figures.written_files()) results.made.push_back(f.lexically_relative(r.out).string());
  } catch (const std::exception& e) {
    result.figure_failures = {std::string("figures: ") + e.what()};
  }
  for (const auto& f : result.figure_failures) say(p.note, "figure failed: " + f);
  say_stage(p, 6, "write report.md and report.html");
  results.made.insert(results.made.end(), {file::report_md, file::report_html, io::run_manifest_json});
  io::write_run_report(results, r.out);
  io::write_run_manifest(r.out, results.made);
  result.verdict_line = io::summarise_run(results).verdict_line();
  return result;
}

}  // namespace pdw::commands
