#pragma once
// The exact model's free walk: strides in a row from a start, as the analyser's GaitSeries (one
// section just after each heel strike) and as a trajectory sampled at fixed times with its events
// (what `pdw simulate --model kneed` writes).  The walk carries the full hybrid state from stride
// to stride (kneed/stride_map.hpp's full-state map), nothing reset in between.

#include <string>
#include <vector>

#include "analysis/gait_series.hpp"
#include "kneed/stride.hpp"

namespace pdw::kneed {

// Where a walk starts.  `on_section`: just after a heel strike (the swing foot on or above the
// ground); otherwise section 4's start with both feet on the ground, whose back foot must lift off.
struct WalkStart {
  HybridState<double> state;
  bool on_section = false;
};

// Checks a start; returns "" or why the walk cannot start from it ("the swing foot starts 0.01
// below the ground", "the walker starts in double support: ...").
std::string check_start(const Model& model, const WalkStart& start);

// The walk as the analyser sees it.  sections[0] is the start when it is on the section, else the
// state after the first heel strike (as the ODE walker's series).  A failing stride ends the series
// with `fell` and the stride's outcome and reason.
analysis::GaitSeries walk_gait_series(const Model& model, const Settings& settings, const WalkStart& start, int steps);

struct WalkSample {
  double time = 0.0;
  double hip_y = 0.0, hip_z = 0.0, hip_vy = 0.0, hip_vz = 0.0;
  std::array<double, 2> thigh{}, thigh_rate{}, knee{}, knee_rate{};  // physical legs 0, 1
  std::array<bool, 2> foot_contact{false, false};
  double energy = 0.0;
  int stance_leg = 0;
};

struct WalkTrajectory {
  StrideEnd end = StrideEnd::heel_strike;  // heel_strike: still walking when a limit was reached
  std::string reason;
  int steps = 0;                           // heel strikes
  double time = 0.0;
  std::vector<WalkSample> samples;         // at exact multiples of the interval (none if 0)
  std::vector<WalkSample> sections;        // just after each heel strike's impact (walk_gait_series' sections)
  std::vector<StrideEvent> events;
};

// Walks until `max_steps` heel strikes or `max_time` (0 = no limit on either; not both 0) or a
// stride fails; samples every `sample_interval`.
WalkTrajectory simulate_walk(const Model& model, const Settings& settings, const WalkStart& start, int max_steps,
                             double max_time, double sample_interval);

// The sample of a single-support state (positions along the slope from its contact point).
WalkSample sample_of(const Model& model, const HybridState<double>& x);

}  // namespace pdw::kneed
