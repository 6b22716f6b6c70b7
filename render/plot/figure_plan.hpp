#pragma once
// Which figures the outputs of `pdw evolve`, `pdw simulate` and `pdw analyse` call for, built
// from the text of those files (no I/O here: plot_directory.hpp reads them).  Inputs are read by
// header name / key; a figure whose inputs are absent is skipped (listed in `skipped`), a curve
// whose column is missing is left out with a warning, and malformed input fails the figures drawn
// from it, listed in `failures` with the error that names the file, line and column (CsvError,
// GaitJsonError, SweepJsonError); the figures of the other inputs are still planned.
//
//   gait.json + return_map.csv  -> return_map_period, return_map_<coordinate> ...
//   gait.json                   -> step_period, step_length
//   trajectory.csv (+events.csv, gait.json) -> hip_height (the last readable_steps), phase_hip, phase_knees
//   evolution.csv               -> evolution_fitness, evolution_steps
//     (columns generation, stage [+ stage_name], best, mean, best_steps)
//   sweep.json                  -> bifurcation (step period), bifurcation_<first coordinate>, multipliers

#include <optional>
#include <string>
#include <vector>

#include "render/plot/figure.hpp"

namespace pdw::plot {

struct SourceText {
  std::string path;  // for messages
  std::string text;
};

struct PlotInputs {
  std::optional<SourceText> gait_json;       // gait.json
  std::optional<SourceText> return_map_csv;  // return_map.csv
  std::optional<SourceText> trajectory_csv;  // trajectory.csv
  std::optional<SourceText> events_csv;      // events.csv
  std::optional<SourceText> evolution_csv;   // evolution.csv
  std::optional<SourceText> sweep_json;      // sweep.json
};

struct FigurePlan {
  std::vector<Figure> figures;
  std::vector<std::string> skipped;   // "return maps: no return_map.csv", ...
  std::vector<std::string> warnings;  // "evolution.csv: no column 'mean': curve left out", ...
  // Figures whose input is malformed, one line each ("evolution: evolution.csv:3: 2 fields, but
  // the header has 3"): a bad input fails only the figures drawn from it.
  std::vector<std::string> failures;
};

// A figure against time draws at most this many steps: over 300 steps a curve of one step's
// shape is a solid block at any figure size.  A longer walk is drawn as its last readable_steps.
inline constexpr std::size_t readable_steps = 10;

FigurePlan plan_figures(const PlotInputs& inputs, const FigureOptions& options);

// Linear interpolation of y(x) at `at` over ascending x; clamps outside the range.
// Requires non-empty x and y of the same length.
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at);

}  // namespace pdw::plot
