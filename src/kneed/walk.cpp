#include "kneed/walk.hpp"

#include <cmath>
#include <sstream>

#include "kneed/stride_map.hpp"

namespace pdw::kneed {

std::string check_start(const Model& model, const WalkStart& start) {
  const HybridState<double>& x = start.state;
  for (int k = 0; k < 2; ++k)
    if (!(x.q[1 + 2 * k] >= 0.0)) {
      std::ostringstream s;
      s << "the " << (k == 0 ? "stance" : "swing") << " knee starts at flexion " << x.q[1 + 2 * k]
        << ", past its stop (expected >= 0)";
      return s.str();
    }
  for (double v : x.q)
    if (!std::isfinite(v)) return "the start state is not finite";
  for (double v : x.rate)
    if (!std::isfinite(v)) return "the start state is not finite";
  const Support<double> s = support_dynamics(model, SupportState<double>{x.q, x.rate}, {true, true});
  if (!s.ok) return "the mass matrix is singular at the start";
  if (s.swing_gap < -1e-9) {
    std::ostringstream m;
    m << "the swing foot starts " << -s.swing_gap << " below the ground";
    return m.str();
  }
  const PhaseStart p = phase_start(model, x);
  if (!p.ok) return p.failure;
  return "";
}

analysis::GaitSeries walk_gait_series(const Model& model, const Settings& settings, const WalkStart& start, int steps) {
  analysis::GaitSeries series;
  series.coordinates = section_coordinates();
  series.mass = model.mechanism.total_mass();
  series.gravity = model.mechanism.gravity;
  auto fail = [&](double time, std::string why) {
    series.fell = true;
    series.fell_time = time;
    series.failure = std::move(why);
    if (series.sections.empty()) {
      series.sections.push_back(section_of(start.state));
      series.heel_strike_times.push_back(start.state.time);
    }
  };
  if (const std::string bad = check_start(model, start); !bad.empty()) {
    fail(start.state.time, bad);
    return series;
  }
  HybridState<double> x = start.state;
  if (start.on_section) {
    series.sections.push_back(section_of(x));
    series.heel_strike_times.push_back(x.time);
  }
  while (series.steps() < steps) {
    const StrideResult<double> r = run_stride(model, settings, x);
    if (!r.ok()) {
      fail(r.state.time, std::string(to_string(r.end)) + ": " + r.reason);
      break;
    }
    if (!series.sections.empty()) {
      series.step_periods.push_back(r.period);
      series.step_lengths.push_back(r.step_length);
      series.energy_lost.push_back(r.energy_start - r.energy_end);
    }
    series.sections.push_back(section_of(r.state));
    series.heel_strike_times.push_back(r.state.time);
    x = r.state;
  }
  return series;
}

WalkSample sample_of(const Model& model, const HybridState<double>& x) {
  WalkSample s;
  s.time = x.time;
  const SupportState<double> ss{x.q, x.rate};
  const double y_ref = x.contact_y + model.mechanism.foot.radius * (x.q[0] - x.q[1]);
  const Vec2 hip = support_point(model, ss, y_ref, Point::hip);
  const Vec2 v = support_point_velocity(model, ss, Point::hip);
  s.hip_y = hip.y;
  s.hip_z = hip.z;
  s.hip_vy = v.y;
  s.hip_vz = v.z;
  for (int model_leg = 0; model_leg < 2; ++model_leg) {
    const int leg = model_leg == 0 ? x.stance_leg : 1 - x.stance_leg;
    s.thigh[leg] = x.q[2 * model_leg];
    s.thigh_rate[leg] = x.rate[2 * model_leg];
    s.knee[leg] = x.q[2 * model_leg + 1];
    s.knee_rate[leg] = x.rate[2 * model_leg + 1];
    s.foot_contact[leg] = model_leg == 0 || x.swing_foot != SwingFoot::air;
  }
  s.energy = support_energy(model, ss, y_ref);
  s.stance_leg = x.stance_leg;
  return s;
}

namespace {

// Samples at exact multiples of the interval by re-taking part of each accepted step.
class Sampler : public Recorder {
 public:
  Sampler(const Model& model, double interval, double until, std::vector<WalkSample>& out)
      : model_(model), interval_(interval), until_(until), out_(out) {}
  void step(const HybridState<double>& start, double length, const std::array<bool, 2>& held) override {
    if (interval_ <= 0.0) return;
    while (true) {
      const double t = next_ * interval_;
      if (t > start.time + length || (until_ > 0.0 && t > until_ + 1e-12)) return;
      if (t >= start.time) out_.push_back(sample_of(model_, advance(model_, start, t - start.time, held)));
      ++next_;
    }
  }
  long next_ = 0;

 private:
  const Model& model_;
  double interval_, until_;
  std::vector<WalkSample>& out_;
};

}  // namespace

WalkTrajectory simulate_walk(const Model& model, const Settings& settings, const WalkStart& start, int max_steps,
                             double max_time, double sample_interval) {
  WalkTrajectory w;
  if (const std::string bad = check_start(model, start); !bad.empty()) {
    w.end = StrideEnd::no_active_set;
    w.reason = bad;
    return w;
  }
  Sampler sampler(model, sample_interval, max_time, w.samples);
  HybridState<double> x = start.state;
  w.time = x.time;
  while ((max_steps <= 0 || w.steps < max_steps) && (max_time <= 0.0 || x.time < max_time)) {
    Settings s = settings;
    if (max_time > 0.0) s.max_stride_time = std::min(s.max_stride_time, max_time - x.time);
    const StrideResult<double> r = run_stride(model, s, x, &sampler);
    w.events.insert(w.events.end(), r.events.begin(), r.events.end());
    if (!r.ok()) {
      const bool time_limit = r.end == StrideEnd::timed_out && max_time > 0.0 && s.max_stride_time < settings.max_stride_time;
      w.end = time_limit ? StrideEnd::heel_strike : r.end;
      w.reason = time_limit ? "reached the time limit" : r.reason;
      w.time = time_limit ? max_time : r.state.time;
      return w;
    }
    x = r.state;
    w.sections.push_back(sample_of(model, x));
    ++w.steps;
    w.time = x.time;
  }
  w.reason = max_steps > 0 && w.steps >= max_steps ? "reached the step limit" : "reached the time limit";
  return w;
}

}  // namespace pdw::kneed
