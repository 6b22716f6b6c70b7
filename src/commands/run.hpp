#pragma once
// `pdw run` as a function, the main job: a typed pipeline over the libraries, all in one folder:
//   evolve -> analyse and certify the best walker -> simulate it long -> render its MP4 and
//   filmstrip -> draw every figure -> report.md / report.html.
// Every setting is checked, and the config read, before the first stage.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "commands/evolve.hpp"
#include "commands/request.hpp"
#include "commands/video.hpp"
#include "io/run_report.hpp"

namespace pdw::commands {

struct RunRequest {
  std::string config;                 // TOML or a run's config.json; empty: the shipped configs/quick.toml
  std::filesystem::path out = "results";
  int steps = 300;                    // the long simulation of the best walker
  int analyse_steps = 150;            // the analyser's walk
  double video_seconds = 30;          // simulated time shown in gait.mp4
  std::string size = "960x540";       // the video's WIDTHxHEIGHT
  bool resume = false;                // continue an interrupted evolution
  bool force = false;                 // replace a run already in out (else a checkpoint there is refused)
  bool no_video = false;              // no MP4, no filmstrip
};

inline constexpr int run_stages = 6;

// What the pipeline says while it runs: each stage as it starts (1 .. run_stages), a note per
// stage's files ("wrote ...", "figure failed: ..."), the evolution's progress and the video's.
struct RunProgress {
  std::function<void(int stage, const std::string& what)> stage;
  Note note;
  EvolveProgress evolve;
  VideoOutput video;
};

struct RunResult {
  io::RunResults results;              // what report.md shows: the walker, its gait, walk and certificate
  std::filesystem::path dir, config;   // the folder, and the config file run
  std::vector<std::string> figure_failures;
  std::string verdict_line;            // the best walker's, as the report summarises it
};

// The config file `pdw run` runs: `config`, else the shipped configs/quick.toml beside this pdw;
// Failure::bad_request when there is none.
std::string run_config_file(const std::string& config);

// Failure::bad_request for a size that does not parse or cannot be encoded, or video asked of a
// pdw built without it, before the first stage; Failure::unsuccessful for a filmstrip of a walker
// that falls first.  The stages' own errors pass through.
RunResult run(const RunRequest& request, const RunProgress& progress = {});

}  // namespace pdw::commands
