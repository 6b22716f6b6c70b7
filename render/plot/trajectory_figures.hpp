#pragma once
// Figures of one simulated walk (trajectory.csv): the height of the walker's body (a legged
// walker's hip, a rimless wheel's hub) against time with the heel strikes marked, and phase portraits (angle against its rate) in which a limit cycle shows as a
// closed curve.

#include <optional>
#include <string>
#include <vector>

#include "render/plot/figure.hpp"

namespace pdw::plot {

struct HipHeightData {
  std::vector<double> time;        // model time units
  std::vector<double> height;      // along the slope normal, same length
  std::vector<double> strike_time;    // heel strikes
  std::vector<double> strike_height;  // hip height at each strike, same length
  std::string window;                 // what part of the walk this is ("the last 10 of 300 steps"), or empty
  std::string body = "hip";        // whose height: "hip", "hub" (titles, labels, the data's comments)
};

// Throws std::invalid_argument when there are no samples or lengths differ.
Figure hip_height_figure(const std::string& name, const HipHeightData& data,
                         const FigureOptions& options);

struct PhaseCurve {
  std::string label;           // "hip", "knee 0", ... (drawn as typed)
  std::vector<double> angle;   // rad
  std::vector<double> rate;    // rad per time unit, same length as angle
};

struct PhasePortraitData {
  std::string title;
  std::vector<double> time;    // one per sample, same length as every curve
  std::vector<PhaseCurve> curves;
  // Samples before this time (the transient) are drawn thin and pale, the rest (the limit cycle)
  // bold; without it every sample is drawn bold.
  std::optional<double> cycle_start_time;
};

// Throws std::invalid_argument when there is no curve, no sample or lengths differ.
Figure phase_portrait_figure(const std::string& name, const PhasePortraitData& data,
                             const FigureOptions& options);

}  // namespace pdw::plot
