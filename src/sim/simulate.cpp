#include "sim/simulate.hpp"

#include "core/number_text.hpp"
#include <cmath>
#include <stdexcept>

#include "sim/walker_sim.hpp"

namespace pdw {
namespace {

// Records on the first integration step at or after each multiple of `interval`.
struct Schedule {
  double interval;
  long next = 0;
  bool due(double t, double dt) {
    if (interval <= 0) return false;
    if (t + 1e-9 * dt < next * interval) return false;
    ++next;
    return true;
  }
};

void require(bool ok, const char* name, double value, const std::string& expected) {
  if (ok) return;
  throw std::invalid_argument(std::string("simulation settings: ") + name + " = " + message_text(value) +
                              ", expected " + expected);
}

}  // namespace

void validate(const SimSettings& s) {
  const auto finite_at_least = [](double v, double lo) { return std::isfinite(v) && v >= lo; };
  require(std::isfinite(s.dt) && s.dt > 0, "dt", s.dt, "a finite number > 0");
  require(finite_at_least(s.max_time, 0), "max_time", s.max_time, "a finite number >= 0 (0 = no limit)");
  require(finite_at_least(s.coulomb_friction, 0), "coulomb_friction", s.coulomb_friction,
          "a finite number >= 0 (0 = unbounded friction)");
  require(s.max_steps >= 0, "max_steps", s.max_steps, "a whole number >= 0 (0 = no limit)");
  require(finite_at_least(s.sample_interval, 0), "sample_interval", s.sample_interval, "a finite number >= 0 (0 = none)");
  // Samples are rows a reader takes to be sample_interval apart, and they are taken on integration
  // steps: 1e-6 at dt 0.001 gave rows 0.001 apart (recorded as 1e-06), 0.0015 gaps of 0.001 and
  // 0.002.  So the interval is a whole number of steps (a located impact still shifts the steps
  // after it by a fraction of dt).
  const double steps = std::round(s.sample_interval / s.dt);
  require(s.sample_interval == 0 || (steps >= 1 && std::abs(s.sample_interval - steps * s.dt) <= 1e-9 * s.sample_interval),
          "sample_interval", s.sample_interval,
          "0 (none) or a whole number of time steps dt = " + message_text(s.dt) + " (rows are taken on integration steps), e.g. " +
              message_text(std::max(1.0, steps) * s.dt));
  require(finite_at_least(s.scene_interval, 0), "scene_interval", s.scene_interval, "a finite number >= 0 (0 = none)");
  require(finite_at_least(s.stall_time, 0), "stall_time", s.stall_time, "a finite number >= 0");
  require(std::isfinite(s.fall_fraction), "fall_fraction", s.fall_fraction, "a finite number");
  require(std::isfinite(s.hip_rise_limit), "hip_rise_limit", s.hip_rise_limit, "a finite number");
  require(std::isfinite(s.min_step_fraction), "min_step_fraction", s.min_step_fraction, "a finite number");
}

SimResult simulate(const Walker& walker, const SimSettings& settings) {
  SimResult r;
  WalkerSim sim(walker, settings);
  const Sample first = sim.sample();
  for (int k = 0; k < 3; ++k) r.hip_start[k] = first.hip[k];
  const double z0 = first.hip[2];
  Schedule samples{settings.sample_interval}, scenes{settings.scene_interval};
  int sections = 0;
  // `section`: the state is a Poincare section (one sample, also when the interval's is due now).
  auto record = [&](bool section = false) {
    sections += section;
    if (samples.due(sim.time(), settings.dt) || section) {
      r.samples.push_back(sim.sample());
      r.samples.back().heel_strikes = sections;
    }
    if (scenes.due(sim.time(), settings.dt)) r.scenes.push_back(sim.scene());
  };
  record();
  // As evolve/walker_stride_map.cpp takes the section: right after the advance that found the
  // heel strike when it applies the impact in its own step, else after the next advance.
  const bool impact_in_step = settings.impact_steps && settings.locate_impacts;
  int strikes_seen = 0;
  bool section_next = false;
  double dz_integral = 0.0;
  double last_t = 0.0;
  Sample now = first;
  while (sim.advance() || sim.finished()) {
    now = sim.sample();
    const double dz = std::abs(now.hip[2] - z0);
    if (std::isfinite(dz)) {
      r.hip_dz_max = std::max(r.hip_dz_max, dz);
      dz_integral += dz * (sim.time() - last_t);
    }
    last_t = sim.time();
    bool section = section_next;
    section_next = false;
    if (settings.section_samples && sim.steps() > strikes_seen) {
      strikes_seen = sim.steps();
      if (impact_in_step) section = true;
      else section_next = true;
    }
    record(section);
    if (sim.finished()) break;
  }
  r.outcome = sim.outcome();
  r.reason = sim.reason();
  r.steps = sim.steps();
  r.sim_time = sim.time();
  for (int k = 0; k < 3; ++k) r.hip_end[k] = now.hip[k];
  r.distance = now.hip[1] - r.hip_start[1];
  r.lateral = std::abs(now.hip[0] - r.hip_start[0]);
  r.hip_dz_mean = r.sim_time > 0 ? dz_integral / r.sim_time : 0.0;
  r.events = sim.events();
  return r;
}

}  // namespace pdw
