#include "kneed/stride.hpp"

#include <algorithm>
#include <boost/math/tools/toms748_solve.hpp>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

#include "core/number_text.hpp"
#include "kneed/impact.hpp"

// Boost.Odeint's Fehlberg stepper copies scratch buffers before they are written (harmless).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace pdw::kneed {

const char* to_string(StrideEnd end) {
  switch (end) {
    case StrideEnd::heel_strike: return "heel_strike";
    case StrideEnd::scuff: return "scuff";
    case StrideEnd::lift_off: return "lift_off";
    case StrideEnd::double_support: return "double_support";
    case StrideEnd::fell: return "fell";
    case StrideEnd::timed_out: return "timed_out";
    case StrideEnd::too_many_impacts: return "too_many_impacts";
    case StrideEnd::missed_event: return "missed_event";
    case StrideEnd::no_active_set: return "no_active_set";
    case StrideEnd::blew_up: return "blew_up";
  }
  return "?";
}

namespace {

namespace odeint = boost::numeric::odeint;

template <class T>
using Vec8 = std::array<T, 8>;

template <class T>
Vec8<T> pack(const std::array<T, 4>& q, const std::array<T, 4>& rate) {
  return {q[0], q[1], q[2], q[3], rate[0], rate[1], rate[2], rate[3]};
}

template <class T>
SupportState<T> support_state(const Vec8<T>& x) {
  return {{x[0], x[1], x[2], x[3]}, {x[4], x[5], x[6], x[7]}};
}

Vec8<double> values(const Vec8<double>& x) { return x; }
Vec8<double> values(const Vec8<Dual>& x) {
  Vec8<double> v;
  for (int i = 0; i < 8; ++i) v[i] = x[i].v;
  return v;
}

template <class T>
struct Flow {
  const Model* model;
  std::array<bool, 2> held;
  SwingFoot swing_foot = SwingFoot::air;
  void operator()(const Vec8<T>& x, Vec8<T>& dxdt, double /*t*/) const {
    const Support<T> s = support_dynamics(*model, support_state(x), held, swing_foot);
    for (int i = 0; i < 4; ++i) {
      dxdt[i] = x[4 + i];
      dxdt[4 + i] = s.ok ? s.acceleration[i] : T(std::numeric_limits<double>::quiet_NaN());
    }
  }
};

template <class T>
using Stepper = odeint::runge_kutta_fehlberg78<Vec8<T>, double, Vec8<T>, double, odeint::array_algebra>;

// One 7(8) step of length tau: events and samples re-take part of an accepted step with it, so a
// located state has the integrator's accuracy, not an interpolant's.
Vec8<double> one_step(const Model& model, const std::array<bool, 2>& held, SwingFoot swing_foot,
                      const Vec8<double>& x, double tau) {
  if (tau == 0.0) return x;
  const Flow<double> flow{&model, held, swing_foot};
  Stepper<double> single;
  Vec8<double> out;
  single.do_step(flow, x, 0.0, out, tau);
  return out;
}

// What the events watch, all crossing from > 0 to <= 0.
enum Watch {
  swing_gap, swing_normal, swing_friction, swing_slip, knee_a_angle, knee_b_angle, knee_a_force, knee_b_force,
  normal_force, hip_height, watch_count
};

// `slip_sign`: the friction force's sign while leg B's foot slides (it must oppose the slip).
template <class S>
S watch_value(int w, const Support<S>& d, const SupportState<S>& x, double fall_height, double slip_sign) {
  switch (w) {
    case swing_gap: return d.swing_gap;
    case swing_normal: return d.swing_normal_force;
    case swing_friction: return slip_sign * d.swing_tangential_force;
    case swing_slip: return -slip_sign * d.swing_slip_rate;
    case knee_a_angle: return x.q[knee_a];
    case knee_b_angle: return x.q[knee_b];
    case knee_a_force: return d.knee_force[0];
    case knee_b_force: return d.knee_force[1];
    case normal_force: return d.normal_force;
    case hip_height: return d.hip_height - fall_height;
  }
  return S(0.0);
}

std::string at(double t) {
  std::ostringstream s;
  s.precision(10);
  s << " at t = " << t;
  return s.str();
}

const char* leg_name(int model_leg) { return model_leg == 0 ? "stance" : "swing"; }

template <class T>
class StrideRunner {
 public:
  StrideRunner(const Model& model, const Settings& settings, Recorder* recorder)
      : model_(model),
        settings_(settings),
        recorder_(std::is_same_v<T, double> ? recorder : nullptr),
        fall_height_(settings.fall_fraction * (model.mechanism.leg_length() + model.mechanism.foot.radius)) {}

  // The stride as a hybrid system: the flow (a 7(8) step under error control), the guards (the
  // watches' crossings within the step, the earliest first) and the resets (what each event does).
  StrideResult<T> run(const HybridState<T>& start) {
    if (auto stop = begin(start)) return *stop;
    while (true) {
      if (t_ > settings_.max_stride_time)
        return finish(StrideEnd::timed_out, "no heel strike within " + significant_text(settings_.max_stride_time, 6) +
                                                " time units" + at(start_time_ + t_));
      Trial trial;
      if (auto stop = flow_step(trial)) return *stop;
      if (!trial.accepted) continue;
      const Crossing crossing = first_crossing(trial);
      if (auto stop = crossing.watch < 0 ? accept(trial) : reach_event(crossing)) return *stop;
    }
  }

 private:
  // A step of the flow from x_ over h_: its end, the error estimate's norm, the support there.
  struct Trial {
    bool accepted = false;
    Vec8<T> next;
    Vec8<double> xv, nv;  // values at the step's start and end
    double err = 0.0;
    Support<double> after;
  };
  struct Crossing {
    int watch = -1;    // none
    double tau = 0.0;  // into the step
    Vec8<double> xv;   // the step's start
  };

  std::optional<StrideResult<T>> begin(const HybridState<T>& start) {
    r_.state = start;
    r_.period = T(0.0);
    start_time_ = start.time;
    start_contact_y_ = start.contact_y;
    r_.energy_start = energy(value_state(start));
    y_ref_ = start.contact_y + model_.mechanism.foot.radius * (value(start.q[0]) - value(start.q[1]));
    PhaseStart phase = phase_start(model_, value_state(r_.state));
    if (!phase.ok) return finish(phase.end, phase.failure + at(start.time));
    apply_phase(phase);
    h_ = settings_.max_step / 4;
    x_ = pack(r_.state.q, r_.state.rate);
    now_ = support_dynamics(model_, support_state(values(x_)), held_, foot_);
    if (!now_.ok) return finish(StrideEnd::blew_up, "singular mass matrix" + at(start.time));
    start_gap_ = now_.swing_gap;
    start_knee_ = {value(r_.state.q[knee_a]), value(r_.state.q[knee_b])};
    return std::nullopt;
  }

  // The largest component of the error estimate in units of its tolerance; `finite`: the step's end is.
  double error_norm(const Trial& s, const Vec8<T>& error, bool& finite) const {
    double err = 0.0;
    finite = true;
    for (int i = 0; i < 8; ++i) {
      finite = finite && std::isfinite(s.nv[i]);
      const double scale = settings_.absolute_tolerance +
                           settings_.relative_tolerance * std::max(std::abs(s.xv[i]), std::abs(s.nv[i]));
      err = std::max(err, std::abs(value(error[i])) / scale);
    }
    return err;
  }

  // The flow: one trial step; a rejected one shrinks h_ (trial.accepted stays false).
  std::optional<StrideResult<T>> flow_step(Trial& s) {
    h_ = std::min(h_, settings_.max_step);
    const Flow<T> flow{&model_, held_, foot_};
    Vec8<T> error;
    if (!have_rate_) {
      flow(x_, dxdt_, 0.0);
      have_rate_ = true;
    }
    stepper_.do_step(flow, x_, dxdt_, t_, s.next, h_, error);
    s.xv = values(x_);
    s.nv = values(s.next);
    bool finite = true;
    s.err = error_norm(s, error, finite);
    if (!finite || !std::isfinite(s.err)) {
      if (h_ < 1e-12) return finish(StrideEnd::blew_up, "the state became non-finite" + at(start_time_ + t_));
      h_ /= 8;
      return std::nullopt;
    }
    if (s.err > 1.0) {
      h_ *= std::max(0.2, 0.9 * std::pow(s.err, -1.0 / 8.0));
      if (h_ < 1e-14) return finish(StrideEnd::blew_up, "step size underflow" + at(start_time_ + t_));
      return std::nullopt;
    }
    s.after = support_dynamics(model_, support_state(s.nv), held_, foot_);
    if (!s.after.ok) return finish(StrideEnd::blew_up, "singular mass matrix" + at(start_time_ + t_ + h_));
    s.accepted = true;
    return std::nullopt;
  }

  // The guards: every watch's crossing in the accepted step, the earliest first; a scuff the
  // settings ignore is passed over.
  Crossing first_crossing(const Trial& s) const {
    std::vector<std::pair<double, int>> crossings;
    for (int w = 0; w < watch_count; ++w) {
      if (!watched(w)) continue;
      const double g0 = watch_value(w, now_, support_state(s.xv), fall_height_, slip_sign_);
      const double g1 = watch_value(w, s.after, support_state(s.nv), fall_height_, slip_sign_);
      if (!(g1 <= 0.0)) continue;
      if (g0 > 0.0) {
        crossings.push_back({locate(w, s.xv, 0.0, h_, g0, g1), w});
      } else if (g0 == 0.0 && watch_rate(w, s.xv) > 0.0) {
        // It starts on its boundary moving away (a knee or foot an impact just set moving) and is
        // back within the step: the return is the event.
        if (const auto root = locate_return(w, s.xv, h_, g1)) crossings.push_back({*root, w});
      }
    }
    std::sort(crossings.begin(), crossings.end());
    for (const auto& [root, w] : crossings) {
      if (w == swing_gap && settings_.ignore_mid_stance_scuff) {
        const Support<double> g = support_dynamics(model_, support_state(single_step(s.xv, root)), held_, foot_);
        if (g.swing_ahead < settings_.min_step_fraction * model_.mechanism.leg_length()) continue;
      }
      return {w, root, s.xv};
    }
    return {-1, h_, s.xv};
  }

  // No event in the step: take it, and grow the next one.
  std::optional<StrideResult<T>> accept(const Trial& s) {
    if (recorder_) recorder_->step(as_state(s.xv, t_), h_, held_);
    ++r_.steps;
    x_ = s.next;
    have_rate_ = false;
    t_ += h_;
    r_.period += T(h_);
    now_ = s.after;
    if (s.after.swing_gap > 0.0) airborne_ = true;
    if (auto bad = missed(s.nv, s.after, airborne_)) return *bad;
    h_ *= std::min(5.0, 0.9 * std::pow(std::max(s.err, 1e-30), -1.0 / 8.0));
    return std::nullopt;
  }

  // The event: the state at it, with the event time's derivative from the implicit-function
  // theorem (for T = Dual), then its reset, then the flow resumes from the new state.
  std::optional<StrideResult<T>> reach_event(const Crossing& c) {
    if (recorder_ && c.tau > 0.0) recorder_->step(as_state(c.xv, t_), c.tau, held_);
    ++r_.steps;
    Vec8<T> at_event;
    {
      const Flow<T> flow{&model_, held_, foot_};
      Vec8<T> dx;
      flow(x_, dx, 0.0);
      Stepper<T> single;
      single.do_step(flow, x_, dx, t_, at_event, c.tau);
    }
    T dtau = correct_event_time(c.watch, at_event);
    t_ += c.tau;
    r_.period += T(c.tau) + dtau;
    set_state(at_event, start_time_ + value(r_.period));
    const double event_time = r_.state.time;
    if (auto end = reset(c.watch)) return end;
    if (r_.impacts > settings_.max_impacts)
      return finish(StrideEnd::too_many_impacts, "more than " + std::to_string(settings_.max_impacts) +
                                                     " impacts in one stride" + at(event_time));
    x_ = pack(r_.state.q, r_.state.rate);
    have_rate_ = false;
    now_ = support_dynamics(model_, support_state(values(x_)), held_, foot_);
    if (!now_.ok) return finish(StrideEnd::blew_up, "singular mass matrix" + at(event_time));
    h_ = std::max(h_, 1e-6);
    return std::nullopt;
  }

  // The resets: what the event that watch `first` saw does; a result when it ends the stride.
  std::optional<StrideResult<T>> reset(int first) {
    const double event_time = r_.state.time;
    switch (first) {
      case swing_gap: return foot_lands(event_time);
      case knee_a_angle:
      case knee_b_angle: return knee_strike(first == knee_a_angle ? 0 : 1);
      case knee_a_force:
      case knee_b_force: {
        const int k = first == knee_a_force ? 0 : 1;
        event(EventKind::knee_release, k, hip_y(), 0.0);
        unilateral_[k] = false;
        held_[k] = false;
        return std::nullopt;
      }
      case swing_normal: return unload();
      case swing_friction:
        // The friction holding the sliding foot up has fallen to zero: it leaves the ground.
        event(EventKind::toe_off, 1, swing_contact_y(), 0.0);
        foot_ = SwingFoot::air;
        r_.state.swing_foot = foot_;
        return std::nullopt;
      case swing_slip:
        return finish(StrideEnd::no_active_set, "the unloading back foot stopped sliding before it left the ground" +
                                                    at(event_time));
      case normal_force:
        event(EventKind::lift_off, 0, r_.state.contact_y, 0.0);
        return finish(StrideEnd::lift_off, "the stance foot's normal force reached zero" + at(event_time));
      case hip_height:
        event(EventKind::fall, 0, hip_y(), 0.0);
        return finish(StrideEnd::fell, "the hip fell below " + significant_text(settings_.fall_fraction, 6) +
                                           " of the standing hip height" + at(event_time));
    }
    return std::nullopt;
  }

  // The swing foot reached the ground: a heel strike far enough ahead, else a scuff.
  StrideResult<T> foot_lands(double event_time) {
    const HybridState<double> v = value_state(r_.state);
    const Support<double> s = support_dynamics(model_, SupportState<double>{v.q, v.rate}, held_, foot_);
    if (s.swing_ahead < settings_.min_step_fraction * model_.mechanism.leg_length()) {
      event(EventKind::scuff, 1, swing_contact_y(), 0.0);
      return finish(StrideEnd::scuff, "the swing foot touched the ground " + significant_text(s.swing_ahead, 6) +
                                          " ahead of the stance foot (a heel strike needs " +
                                          significant_text(settings_.min_step_fraction, 6) + " leg lengths)" + at(event_time));
    }
    return heel_strike();
  }

  const Model& model_;
  const Settings& settings_;
  Recorder* recorder_;
  const double fall_height_;
  StrideResult<T> r_;
  double y_ref_ = 0.0;     // leg A's foot centre is at y_ref − R·α_shankA throughout the stride
  double start_time_ = 0.0;
  double start_contact_y_ = 0.0;  // the stance foot's contact at the stride's start
  // The flow's state: x_ at t_ (since the stride's start), the next step's length, the support at
  // x_, the flow there (reused by the retries of a rejected step) and whether it is current.
  Vec8<T> x_{};
  double t_ = 0.0;
  double h_ = 0.0;
  Support<double> now_;
  Vec8<T> dxdt_{};
  bool have_rate_ = false;
  bool airborne_ = false;  // the swing foot has been above the ground
  Stepper<T> stepper_;
  double start_gap_ = 0.0;  // the swing foot's height at the stride's start
  std::array<double, 2> start_knee_{0.0, 0.0};  // the knees' flexion at the stride's start
  std::array<bool, 2> held_{false, false};        // knee coordinate frozen at κ = 0
  std::array<bool, 2> unilateral_{false, false};  // ... by a stop that may release (not a lock or latch)
  SwingFoot foot_ = SwingFoot::air;               // leg B's foot
  double slip_sign_ = 1.0;                         // sign of the friction force while it slides

  static HybridState<double> value_state(const HybridState<T>& x) {
    HybridState<double> v;
    for (int i = 0; i < 4; ++i) {
      v.q[i] = value(x.q[i]);
      v.rate[i] = value(x.rate[i]);
    }
    v.contact_y = x.contact_y;
    v.stance_leg = x.stance_leg;
    v.time = x.time;
    v.latched = x.latched;
    v.swing_foot = x.swing_foot;
    return v;
  }

  HybridState<double> as_state(const Vec8<double>& x, double t) const {
    HybridState<double> s = value_state(r_.state);
    for (int i = 0; i < 4; ++i) {
      s.q[i] = x[i];
      s.rate[i] = x[4 + i];
    }
    s.time = start_time_ + t;
    s.contact_y = y_ref_ - model_.mechanism.foot.radius * (x[0] - x[1]);
    return s;
  }

  void apply_phase(const PhaseStart& phase) {
    const bool locked = model_.mechanism.knees_locked;
    foot_ = phase.swing_foot;
    r_.state.swing_foot = foot_;
    for (int k = 0; k < 2; ++k) {
      held_[k] = phase.held[k];
      unilateral_[k] = held_[k] && !locked && !r_.state.latched[k];
      if (held_[k]) {  // exactly on the stop, value and derivatives
        r_.state.q[1 + 2 * k] = T(0.0);
        r_.state.rate[1 + 2 * k] = T(0.0);
      }
    }
  }

  double energy(const HybridState<double>& x) const {
    return support_energy(model_, {x.q, x.rate}, x.contact_y + model_.mechanism.foot.radius * (x.q[0] - x.q[1]));
  }

  bool watched(int w) const {
    switch (w) {
      case knee_a_angle: return !held_[0];
      case knee_b_angle: return !held_[1];
      case knee_a_force: return held_[0] && unilateral_[0];
      case knee_b_force: return held_[1] && unilateral_[1];
      case swing_gap: return foot_ == SwingFoot::air;
      case swing_normal: return foot_ == SwingFoot::rolling;
      case swing_friction:
      case swing_slip: return foot_ == SwingFoot::sliding;
      default: return true;
    }
  }

  Vec8<double> single_step(const Vec8<double>& x, double tau) const { return one_step(model_, held_, foot_, x, tau); }

  double watch_at(int w, const Vec8<double>& x, double tau) const {
    const Vec8<double> y = single_step(x, tau);
    return watch_value(w, support_dynamics(model_, support_state(y), held_, foot_), support_state(y), fall_height_, slip_sign_);
  }

  // The root of a watch inside [a, b] where it falls from g(a) > 0 to g(b) <= 0: Newton on the
  // re-taken step's length with the watch's exact rate along the flow, kept inside the bracket
  // (bisection when it would leave it), to the last bits of the time.
  double locate(int w, const Vec8<double>& x, double a, double b, double ga, double gb,
                double guess = std::numeric_limits<double>::quiet_NaN()) const {
    if (gb == 0.0) return b;
    double lo = a, hi = b;
    double tau = guess > a && guess < b ? guess : a + (b - a) * ga / (ga - gb);  // else regula falsi
    for (int iteration = 0; iteration < 60; ++iteration) {
      const Vec8<double> y = single_step(x, tau);
      const double g = watch_value(w, support_dynamics(model_, support_state(y), held_, foot_), support_state(y), fall_height_, slip_sign_);
      if (g == 0.0) return tau;
      (g > 0.0 ? lo : hi) = tau;
      const double rate = watch_rate(w, y);
      const double next = tau - g / rate;
      if (std::abs(next - tau) <= 4.0 * std::numeric_limits<double>::epsilon() * std::abs(tau)) return tau;
      if (hi - lo <= 4.0 * std::numeric_limits<double>::epsilon() * hi) return hi;
      tau = next > lo && next < hi ? next : 0.5 * (lo + hi);
    }
    return hi;
  }

  // A watch that starts at 0 rising and ends the step <= 0 (a knee an impact set moving, back on
  // its stop within the step): bracket its return from a point where it is positive, the apex of
  // the parabola through g(0) = 0, g'(0) and g(h), halving towards the start if that misses.
  std::optional<double> locate_return(int w, const Vec8<double>& x, double h, double gh) const {
    const double rate = watch_rate(w, x);
    const double curvature = (gh - rate * h) / (h * h);  // < 0
    double a = curvature < 0.0 ? std::min(0.5 * h, -rate / (2.0 * curvature)) : 0.5 * h;
    for (; a > h * 1e-14; a /= 2) {
      const double ga = watch_at(w, x, a);
      // Start Newton at the parabola's second root, the return's estimate.
      if (ga > 0.0) return locate(w, x, a, h, ga, gh, curvature < 0.0 ? -rate / curvature : h);
    }
    return std::nullopt;
  }

  // d/dt of a watch along the flow, at x.
  double watch_rate(int w, const Vec8<double>& x) const {
    Vec8<double> f;
    Flow<double>{&model_, held_, foot_}(x, f, 0.0);
    using D1 = DualN<1>;
    Vec8<D1> along;
    for (int i = 0; i < 8; ++i) {
      along[i] = D1(x[i]);
      along[i].d[0] = f[i];
    }
    return watch_value(w, support_dynamics(model_, support_state(along), held_, foot_), support_state(along), fall_height_, slip_sign_).d[0];
  }

  // dτ = −(∇g·δx) / (∇g·f): the event time's derivative; the state's derivative gets f·dτ.
  T correct_event_time(int w, Vec8<T>& x) const {
    if constexpr (std::is_same_v<T, double>) {
      (void)w;
      (void)x;
      return 0.0;
    } else {
      const Vec8<double> xv = values(x);
      Vec8<double> f;
      Flow<double>{&model_, held_, foot_}(xv, f, 0.0);
      const Dual g = watch_value(w, support_dynamics(model_, support_state(x), held_, foot_), support_state(x), fall_height_, slip_sign_);
      const double rate = watch_rate(w, xv);
      Dual dtau(0.0);
      for (int j = 0; j < dual_directions; ++j) dtau.d[j] = -g.d[j] / rate;
      for (int i = 0; i < 8; ++i)
        for (int j = 0; j < dual_directions; ++j) x[i].d[j] += f[i] * dtau.d[j];
      return dtau;
    }
  }

  void set_state(const Vec8<T>& x, double time) {
    for (int i = 0; i < 4; ++i) {
      r_.state.q[i] = x[i];
      r_.state.rate[i] = x[4 + i];
    }
    r_.state.time = time;
    r_.state.contact_y = y_ref_ - model_.mechanism.foot.radius * (value(x[0]) - value(x[1]));
  }

  // Positions for event records.
  double hip_y() const {
    const HybridState<double> x = value_state(r_.state);
    return support_point(model_, {x.q, x.rate}, y_ref_, Point::hip).y;
  }
  double swing_contact_y() const {
    const HybridState<double> x = value_state(r_.state);
    return support_point(model_, {x.q, x.rate}, y_ref_, Point::foot_b).y;
  }

  int physical_leg(int model_leg) const { return model_leg == 0 ? r_.state.stance_leg : 1 - r_.state.stance_leg; }

  void event(EventKind kind, int model_leg, double y, double z) {
    r_.events.push_back({kind, r_.state.time, physical_leg(model_leg), y, z, hip_y()});
  }

  // Leg B's foot rolling in double support unloads (its normal force reached zero).  It lifts
  // off if, freed, it rises.  With infinitely rough ground its friction force need not vanish with
  // the normal force, and freed it may accelerate into the ground: then, as in the limit μ → ∞ of
  // Coulomb friction, it slides, held up by friction alone (opposing the slip) until that force
  // falls to zero.  If the slip would not oppose the friction, no continuation is consistent.
  std::optional<StrideResult<T>> unload() {
    const HybridState<double> v = value_state(r_.state);
    const SupportState<double> s{v.q, v.rate};
    const Mechanism& m = model_.mechanism;
    const double tolerance = 1e-9 * m.gravity;
    const Support<double> free = support_dynamics(model_, s, held_, SwingFoot::air);
    if (free.swing_gap_acceleration >= -tolerance) {
      event(EventKind::toe_off, 1, swing_contact_y(), 0.0);
      foot_ = SwingFoot::air;
      r_.state.swing_foot = foot_;
      return std::nullopt;
    }
    const Support<double> slide = support_dynamics(model_, s, held_, SwingFoot::sliding);
    // At the unloading instant the sliding and the rolling solutions coincide (the rolling one
    // already has zero normal force), so the slip starts from zero velocity and acceleration: its
    // direction shows a short sliding step later, and friction must oppose it.
    const double probe = 1e-4 * std::sqrt(m.leg_length() / m.gravity);
    const Vec8<double> later = one_step(model_, held_, SwingFoot::sliding, pack(v.q, v.rate), probe);
    const Support<double> after = support_dynamics(model_, support_state(later), held_, SwingFoot::sliding);
    const double slip = after.swing_slip_rate;
    if (!(slide.ok && after.ok && slide.swing_tangential_force * slip < 0.0)) {
      std::ostringstream why;
      why << "the back foot unloads with a friction force of " << slide.swing_tangential_force
          << "; freed it would sink into the ground (at " << free.swing_gap_acceleration
          << ") and sliding under friction alone would not oppose the slip (slip velocity " << slip << " after "
          << probe << "): no consistent contact";
      return finish(StrideEnd::no_active_set, why.str() + at(r_.state.time));
    }
    event(EventKind::slide, 1, swing_contact_y(), 0.0);
    slip_sign_ = slide.swing_tangential_force > 0.0 ? 1.0 : -1.0;
    foot_ = SwingFoot::sliding;
    r_.state.swing_foot = foot_;
    return std::nullopt;
  }

  std::optional<StrideResult<T>> missed(const Vec8<double>& x, const Support<double>& s, bool airborne) {
    // As for the foot: a free knee a little past its stop at the start (a perturbed state) must
    // not go further; past it by more than where it started is a strike the events missed.
    for (int k = 0; k < 2; ++k)
      if (!held_[k] && x[1 + 2 * k] < std::min(start_knee_[k], 0.0) - 1e-9)
        return finish(StrideEnd::missed_event, std::string("the ") + leg_name(k) + " knee is past its stop without a knee strike" +
                                                   at(r_.state.time));
    // A start a little below the ground (a perturbed section state) that rises is fine; one that
    // sinks further is the foot staying down.
    if (foot_ == SwingFoot::air && !settings_.ignore_mid_stance_scuff && !airborne && s.swing_gap < std::min(start_gap_, 0.0) - 1e-9)
      return finish(StrideEnd::double_support,
                    "the swing foot sank back into the ground right after leaving it (the walker stays in double support)" +
                        at(r_.state.time));
    return std::nullopt;
  }

  StrideResult<T> finish(StrideEnd end, std::string why) {
    r_.end = end;
    r_.reason = std::move(why);
    r_.energy_end = energy(value_state(r_.state));
    return r_;
  }

  // The impact in the floating coordinates, from the current single-support state.
  struct Impact {
    ImpactChoice choice;
    ImpactSolution<T> solution;
  };
  Impact impact(const ImpactCandidates& candidates) const {
    const SupportState<T> s{r_.state.q, r_.state.rate};
    const Chain<T> chain =
        Chain<T>::rolling(segment_angles(s.q), segment_angles(s.rate), 0.0, model_.mechanism.foot.radius);
    PointState<T> hip = chain.point(model_.rolling[static_cast<int>(Point::hip)]);
    to_model_coordinates(hip, 0);
    T vy{}, vz{};
    for (int j = 0; j < 4; ++j) {
      vy += hip.jy[j] * s.rate[j];
      vz += hip.jz[j] * s.rate[j];
    }
    const std::array<T, 6> v_minus{vy, vz, s.rate[0], s.rate[1], s.rate[2], s.rate[3]};
    const Floating<T> f = floating_dynamics(model_, hip.y, hip.z, s.q);
    Impact out;
    if constexpr (std::is_same_v<T, double>) {
      out.choice = choose_active_set(f, v_minus, candidates);
    } else {
      std::array<double, 6> vm;
      for (int i = 0; i < 6; ++i) vm[i] = v_minus[i].v;
      const Floating<double> fv = floating_dynamics(model_, hip.y.v, hip.z.v, value_state(r_.state).q);
      out.choice = choose_active_set(fv, vm, candidates);
    }
    if (out.choice.ok) out.solution = solve_impact(f, v_minus, out.choice.set);
    return out;
  }

  KneeMode mode(int k) const {
    if (model_.mechanism.knees_locked || r_.state.latched[k]) return KneeMode::held;
    return held_[k] ? KneeMode::on_stop : KneeMode::free;
  }

  std::optional<StrideResult<T>> knee_strike(int k) {
    ++r_.impacts;
    event(EventKind::knee_strike, k, hip_y(), 0.0);
    ImpactCandidates c;
    c.foot = {true, foot_ != SwingFoot::air};
    c.knee = {mode(0), mode(1)};
    c.knee[k] = KneeMode::on_stop;
    const Impact i = impact(c);
    if (!i.choice.ok || !i.solution.ok)
      return finish(StrideEnd::no_active_set, "knee strike: " + (i.choice.ok ? std::string("singular impact equations") : i.choice.failure) +
                                                  at(r_.state.time));
    if (!i.choice.set.foot[0]) {
      event(EventKind::lift_off, 0, r_.state.contact_y, 0.0);
      return finish(StrideEnd::lift_off, std::string("the ") + leg_name(k) +
                                             " knee's strike would pull the stance foot off the ground" + at(r_.state.time));
    }
    for (int j = 0; j < 4; ++j) r_.state.rate[j] = i.solution.velocity[2 + j];
    if (foot_ != SwingFoot::air) {  // leg B's foot stays (rolling) or the strike lifts it
      if (!i.choice.set.foot[1]) event(EventKind::toe_off, 1, swing_contact_y(), 0.0);
      r_.state.swing_foot = i.choice.set.foot[1] ? SwingFoot::rolling : SwingFoot::air;
    }
    if (model_.mechanism.stance_knee_latch) r_.state.latched[k] = true;
    std::array<bool, 2> engaged = i.choice.set.knee;
    for (int j = 0; j < 2; ++j)
      if (engaged[j]) {
        r_.state.q[1 + 2 * j] = T(0.0);
        r_.state.rate[1 + 2 * j] = T(0.0);
      }
    const PhaseStart p = phase_start(model_, value_state(r_.state));
    if (!p.ok) return finish(p.end, p.failure + at(r_.state.time));
    apply_phase(p);
    return std::nullopt;
  }

  StrideResult<T> heel_strike() {
    ++r_.impacts;
    const double landing_y = swing_contact_y();
    ImpactCandidates c;
    c.foot = {true, true};
    // The old stance knee's latch lets go as its leg starts to swing: before the impulse (a
    // unilateral stop meets it), or after it (the bilateral latch: it holds even if the impulse pulls).
    if (!model_.mechanism.latch_holds_heel_strike) r_.state.latched[0] = false;
    c.knee = {mode(0), mode(1)};
    const Impact i = impact(c);
    event(EventKind::heel_strike, 1, landing_y, 0.0);
    if (!i.choice.ok || !i.solution.ok)
      return finish(StrideEnd::no_active_set, "heel strike: " + (i.choice.ok ? std::string("singular impact equations") : i.choice.failure) +
                                                  at(r_.state.time));
    if (!i.choice.set.foot[1])
      return finish(StrideEnd::no_active_set, "heel strike: the landing foot does not stay on the ground" + at(r_.state.time));
    if (i.choice.set.foot[0])
      return finish(StrideEnd::double_support,
                    "heel strike: the old stance foot stays on the ground (double support)" + at(r_.state.time));
    event(EventKind::toe_off, 0, r_.state.contact_y, 0.0);
    // The role swap: the landed leg stands.
    const auto& v = i.solution.velocity;
    HybridState<T> next = r_.state;
    next.q = {r_.state.q[2], r_.state.q[3], r_.state.q[0], r_.state.q[1]};
    next.rate = {v[4], v[5], v[2], v[3]};
    for (int j = 0; j < 2; ++j)
      if (i.choice.set.knee[j]) {
        const int model_leg_after = 1 - j;  // leg A (old stance) swings now
        next.q[1 + 2 * model_leg_after] = T(0.0);
        next.rate[1 + 2 * model_leg_after] = T(0.0);
      }
    next.stance_leg = 1 - r_.state.stance_leg;
    next.latched = {r_.state.latched[1], false};
    next.contact_y = landing_y;
    r_.state = next;
    r_.step_length = landing_y - start_contact_y_;
    return finish(StrideEnd::heel_strike, "");
  }
};

}  // namespace

HybridState<double> advance(const Model& model, const HybridState<double>& start, double tau,
                            const std::array<bool, 2>& held) {
  const Vec8<double> x = one_step(model, held, start.swing_foot, pack(start.q, start.rate), tau);
  HybridState<double> out = start;
  for (int i = 0; i < 4; ++i) {
    out.q[i] = x[i];
    out.rate[i] = x[4 + i];
  }
  const double R = model.mechanism.foot.radius;
  out.contact_y = start.contact_y + R * ((start.q[0] - start.q[1]) - (x[0] - x[1]));
  out.time = start.time + tau;
  return out;
}

namespace {

// The force-level complementarity problem's candidates: knees that may hold or bend, and leg B's
// foot that may stay loaded or lift, with the tolerances of its conditions.
struct PhaseCandidates {
  double L, force_tolerance, acceleration_tolerance, rate_tolerance;
  std::array<bool, 2> fixed{false, false}, knee{false, false};
  bool foot = false;
};

PhaseStart failed(StrideEnd end, std::string why) {
  PhaseStart out;
  out.end = end;
  out.failure = std::move(why);
  return out;
}

// Whether an assignment's motion satisfies every candidate's condition: a held stop pushes, a
// released knee bends; a loaded foot is pushed up, a lifted one rises.
bool consistent(const PhaseCandidates& c, const Support<double>& d, const std::array<bool, 2>& held, bool down) {
  bool ok = true;
  for (int k = 0; k < 2; ++k) {
    if (!c.knee[k]) continue;
    ok = ok && (held[k] ? d.knee_force[k] >= -c.force_tolerance : d.acceleration[1 + 2 * k] >= -c.acceleration_tolerance);
  }
  if (c.foot)
    ok = ok && (down ? d.swing_normal_force >= -c.force_tolerance / c.L : d.swing_gap_acceleration >= -c.acceleration_tolerance * c.L);
  return ok;
}

}  // namespace

PhaseStart phase_start(const Model& model, const HybridState<double>& x) {
  const Mechanism& m = model.mechanism;
  const double L = m.leg_length();
  PhaseCandidates c{L, 1e-12 * m.total_mass() * m.gravity * L, 1e-12 * m.gravity / L, 1e-12 * std::sqrt(m.gravity / L)};
  for (int k = 0; k < 2; ++k) {
    c.fixed[k] = m.knees_locked || x.latched[k];
    c.knee[k] = !c.fixed[k] && x.q[1 + 2 * k] == 0.0 && std::abs(x.rate[1 + 2 * k]) <= c.rate_tolerance;
  }
  // Leg B's foot down and at rest on the ground may stay loaded; moving up, it leaves.
  if (x.swing_foot == SwingFoot::rolling) {
    const Vec2 v = support_point_velocity(model, {x.q, x.rate}, Point::foot_b);
    if (v.z < -c.rate_tolerance * L) return failed(StrideEnd::no_active_set, "leg B's foot moves into the ground");
    c.foot = v.z <= c.rate_tolerance * L;
  }
  // Assignments, most engaged first: bit 0/1 releases knee A/B, bit 2 lifts the foot.
  for (int released = 0; released < 8; ++released) {
    const bool lift = released & 4;
    if (lift && !c.foot) continue;
    std::array<bool, 2> held = c.fixed;
    bool skip = false;
    for (int k = 0; k < 2; ++k) {
      const bool release = released & (1 << k);
      if (release && !c.knee[k]) skip = true;
      if (c.knee[k] && !release) held[k] = true;
    }
    if (skip) continue;
    const bool down = c.foot && !lift;
    SupportState<double> s{x.q, x.rate};
    for (int k = 0; k < 2; ++k)
      if (held[k]) s.rate[1 + 2 * k] = 0.0;
    const Support<double> d = support_dynamics(model, s, held, down ? SwingFoot::rolling : SwingFoot::air);
    if (!d.ok) return failed(StrideEnd::blew_up, "singular equations of motion");
    if (!consistent(c, d, held, down)) continue;
    if (!(d.normal_force > 0.0))
      return failed(StrideEnd::lift_off, "the stance foot's normal force is not compressive (" + significant_text(d.normal_force, 6) + ")");
    PhaseStart out;
    out.ok = true;
    out.held = held;
    out.swing_foot = down ? SwingFoot::rolling : SwingFoot::air;
    return out;
  }
  return failed(StrideEnd::no_active_set, "no set of held knee stops and loaded feet is consistent");
}

template <class T>
StrideResult<T> run_stride(const Model& model, const Settings& settings, const HybridState<T>& start, Recorder* recorder) {
  return StrideRunner<T>(model, settings, recorder).run(start);
}

template StrideResult<double> run_stride(const Model&, const Settings&, const HybridState<double>&, Recorder*);
template StrideResult<Dual> run_stride(const Model&, const Settings&, const HybridState<Dual>&, Recorder*);

}  // namespace pdw::kneed
