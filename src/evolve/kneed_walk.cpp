#include "evolve/kneed_walk.hpp"

#include <cmath>

#include "kneed/stride_map.hpp"

namespace pdw::evolve {
namespace {

Outcome outcome_of(kneed::StrideEnd end) {
  switch (end) {
    case kneed::StrideEnd::heel_strike: return Outcome::walking;
    case kneed::StrideEnd::timed_out: return Outcome::stalled;
    case kneed::StrideEnd::blew_up: return Outcome::blew_up;
    default: return Outcome::fell;
  }
}

Sample sample_of(const kneed::WalkSample& k) {
  Sample s;
  s.time = k.time;
  s.hip[1] = k.hip_y;
  s.hip[2] = k.hip_z;
  s.hip_velocity[1] = k.hip_vy;
  s.hip_velocity[2] = k.hip_vz;
  s.hip_angle = k.thigh[1] - k.thigh[0];
  s.hip_rate = k.thigh_rate[1] - k.thigh_rate[0];
  for (int i = 0; i < 2; ++i) {
    s.knee[i] = k.knee[i];
    s.knee_rate[i] = k.knee_rate[i];
    s.thigh_angle[i] = k.thigh[i];
    s.foot_contact[i] = k.foot_contact[i];
  }
  s.energy = k.energy;
  return s;
}

}  // namespace

SimResult simulate_kneed(const KneedWalker& walker, const SimSettings& settings) {
  const kneed::Model model(walker.mechanism);
  // The start's state for the hip's start (and |ΔZ| measured from it).
  const kneed::WalkSample first = kneed::sample_of(model, walker.start.state);
  const double interval = settings.sample_interval;
  // Dense samples for the hip statistics when none are asked for: every 0.01 time units.
  const kneed::WalkTrajectory w = kneed::simulate_walk(model, walker.settings, walker.start, settings.max_steps,
                                                       settings.max_time, interval > 0 ? interval : 0.01);
  SimResult r;
  r.outcome = outcome_of(w.end);
  r.reason = w.end == kneed::StrideEnd::heel_strike ? w.reason : std::string(kneed::to_string(w.end)) + ": " + w.reason;
  r.steps = w.steps;
  r.sim_time = w.time;
  r.hip_start[1] = first.hip_y;
  r.hip_start[2] = first.hip_z;
  double dz_integral = 0.0, last_t = first.time;
  for (const auto& k : w.samples) {
    const double dz = std::abs(k.hip_z - first.hip_z);
    r.hip_dz_max = std::max(r.hip_dz_max, dz);
    dz_integral += dz * (k.time - last_t);
    last_t = k.time;
    if (interval > 0) r.samples.push_back(sample_of(k));
  }
  const kneed::WalkSample& last = w.samples.empty() ? first : w.samples.back();
  r.hip_end[1] = last.hip_y;
  r.hip_end[2] = last.hip_z;
  r.distance = last.hip_y - first.hip_y;
  r.hip_dz_mean = last_t > first.time ? dz_integral / (last_t - first.time) : 0.0;
  int steps = 0;
  for (const auto& e : w.events) {
    GaitEvent g;
    switch (e.kind) {
      case kneed::EventKind::heel_strike: g.kind = GaitEventKind::heel_strike; ++steps; break;
      case kneed::EventKind::knee_strike: g.kind = GaitEventKind::knee_strike; break;
      case kneed::EventKind::toe_off: g.kind = GaitEventKind::toe_off; break;
      default: continue;  // releases, slides, falls: in the reason or not an event of the files
    }
    g.time = e.time;
    g.leg = e.leg;
    g.step = steps;
    g.foot_y = e.y;
    g.foot_z = e.z;
    g.hip_y = e.hip_y;
    r.events.push_back(g);
  }
  return r;
}

analysis::GaitSeries kneed_gait_series(const KneedWalker& walker, int steps) {
  return kneed::walk_gait_series(kneed::Model(walker.mechanism), walker.settings, walker.start, steps);
}

analysis::StrideMap kneed_section_map(const KneedWalker& walker) {
  return kneed::kneed_stride_map(walker.mechanism, walker.settings);
}

analysis::StrideMap kneed_section_jacobian(const KneedWalker& walker) {
  return kneed::kneed_stride_jacobian(walker.mechanism, walker.settings);
}

}  // namespace pdw::evolve
