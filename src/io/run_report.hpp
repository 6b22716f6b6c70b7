#pragma once
// The report `pdw run` ends with: report.md and report.html in the output folder, built from the
// stages' results (the long simulation, the gait analysis, the best walker), the very values
// written into summary.json, gait.json and best.json; it shows the video, filmstrip and figures
// the run made (RunResults::made, its manifest), never other files the folder holds.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "analysis/gait_analysis.hpp"
#include "evolve/certify.hpp"
#include "model/walker.hpp"
#include "sim/simulate.hpp"

namespace pdw::io {

struct RunSummary {
  int steps = 0;                 // steps walked in the long simulation
  std::string outcome;
  std::optional<int> period;           // of the gait analysis; none when not periodic
  std::optional<int> transient_steps;  // none when not periodic
  double max_multiplier = 0.0;   // NaN when unknown
  bool periodic = false, stable = false, robust = false;
  std::optional<bool> certified;       // none when the walker was not certified
  std::string failed_check;            // the certificate's first failed check
  // "walks 300 steps (walking), periodic (period 1), transient 10 steps, stable, certified, max |λ| 0.37"
  std::string verdict_line() const;
};

// What one run found: its long simulation, the analysis of its best walker's gait, that walker.
struct RunResults {
  SimResult walk;
  analysis::GaitAnalysis gait;
  Walker walker;
  bool robust = false;  // the walker passed the robustness check
  std::optional<evolve::Certificate> certificate;
  // The files the run made, relative to its folder (manifest.json, io/run_outputs.hpp): the report
  // shows the video, filmstrip and figures of this list only.
  std::vector<std::string> made;
};

RunSummary summarise_run(const RunResults& results);
std::string report_markdown(const RunResults& results);
std::string report_html(const RunResults& results);
// Both into `dir`: report.md and report.html, each written atomically.
void write_run_report(const RunResults& results, const std::filesystem::path& dir);

}  // namespace pdw::io
