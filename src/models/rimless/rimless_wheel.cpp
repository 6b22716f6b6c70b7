#include "models/rimless/rimless_wheel.hpp"

#include <array>
#include <boost/math/tools/toms748_solve.hpp>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <functional>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <Eigen/Geometry>

// Boost.Odeint's controlled stepper copies a default-constructed Fehlberg stepper whose scratch
// buffers are not yet written; g++ 12 warns about that copy (as in analysis/simplest_walker.cpp).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"

namespace pdw::models::rimless {
namespace {

namespace odeint = boost::numeric::odeint;
using Array = std::array<double, 4>;  // θ, ω, dθ, dω

State state_of(const Array& a) { return {a[0], a[1], a[2], a[3]}; }
Array array_of(const State& s) { return {s.theta, s.omega, s.dtheta, s.domega}; }

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Samples at k · interval for k = next, next + 1, ... up to `until`, each passed to `take`.
struct Sampler {
  double interval = 0.0, until = 0.0;
  long next = 0;
  std::function<void(double, const State&)> take;
  double next_time() const { return interval > 0 && next * interval <= until ? next * interval : HUGE_VAL; }
};

// The stance phase from `x` at time `t0` until the guard: the state just before the impact and
// its time, or why it did not get there; the sampler takes the samples it passes.
struct Stance {
  bool ok = false;
  State at_impact;
  double time = 0.0;
  std::string failure;
};

// `strike`: the stance angle at which the next spoke strikes (alpha on the slope itself).
Stance stance(const RimlessWheel& w, State x0, double t0, Sampler* sampler, double strike) {
  const auto guard = [strike](const RimlessWheel&, const State& x) { return x.theta - strike; };
  const auto system = [&w](const Array& a, Array& dadt, double) { dadt = array_of(flow(w, state_of(a))); };
  using Stepper = odeint::runge_kutta_fehlberg78<Array>;
  using Checker = odeint::default_error_checker<double, odeint::array_algebra, odeint::default_operations>;
  odeint::controlled_runge_kutta<Stepper> controlled(Checker(w.absolute_tolerance, w.relative_tolerance));
  Stepper single;  // re-takes part of an accepted step
  Array x = array_of(x0);
  double t = t0, dt = w.max_step / 4;
  Stance out;
  while (true) {
    const Array x_old = x;
    const double t_old = t;
    dt = std::min(dt, w.max_step);
    if (controlled.try_step(system, x, t, dt) == odeint::fail) continue;
    const auto state_at = [&](double tau) {
      Array y;
      single.do_step(system, x_old, t_old, y, tau);
      return y;
    };
    const bool strikes = guard(w, state_of(x_old)) < 0.0 && guard(w, state_of(x)) >= 0.0;
    double t_end = t;
    if (strikes) {
      const auto g = [&](double tau) { return tau == 0.0 ? guard(w, state_of(x_old)) : guard(w, state_of(state_at(tau))); };
      std::uintmax_t iterations = 100;
      const auto [lo, hi] = boost::math::tools::toms748_solve(g, 0.0, t - t_old, g(0.0), g(t - t_old),
                                                              boost::math::tools::eps_tolerance<double>(52), iterations);
      t_end = t_old + 0.5 * (lo + hi);
    }
    for (double ts; sampler && (ts = sampler->next_time()) <= t_end; ++sampler->next)
      sampler->take(ts, state_of(ts == t_old ? x_old : state_at(ts - t_old)));
    if (strikes) {
      out.ok = true;
      out.time = t_end;
      out.at_impact = state_of(state_at(t_end - t_old));
      return out;
    }
    out.time = t;
    if (!(x[1] > 0.0)) {
      out.failure = "stopped at t = " + number(t) + " with the stance spoke at theta = " + number(x[0]) +
                    " rad, short of the next spoke's strike: the wheel rolls back";
      return out;
    }
    if (t - t0 > w.max_stride_time) {
      out.failure = "no spoke strike within max_stride_time, stopped at t = " + number(t);
      return out;
    }
  }
}

}  // namespace

double RimlessWheel::half_angle() const { return std::numbers::pi / spokes; }

void validate(const RimlessWheel& w) {
  auto bad = [](const std::string& what) { throw std::invalid_argument(what); };
  if (w.spokes < 3) bad("spokes is " + std::to_string(w.spokes) + ", expected an integer >= 3");
  if (!(w.spoke_length > 0 && std::isfinite(w.spoke_length))) bad("spoke_length is " + number(w.spoke_length) + ", expected a length > 0 [m]");
  if (!(w.hub_mass > 0 && std::isfinite(w.hub_mass))) bad("hub_mass is " + number(w.hub_mass) + ", expected a mass > 0 [kg]");
  if (!(w.gravity > 0 && std::isfinite(w.gravity))) bad("gravity is " + number(w.gravity) + ", expected > 0 [m/s^2]");
  if (!(w.slope > 0 && w.slope < 0.5 * std::numbers::pi))
    bad("slope is " + number(w.slope) + ", expected 0 < slope < pi/2 [rad] (the wheel rolls down it)");
}

State flow(const RimlessWheel& w, const State& x) {
  const double k = w.gravity / w.spoke_length;
  return {x.omega, k * std::sin(x.theta + w.slope), x.domega, k * std::cos(x.theta + w.slope) * x.dtheta};
}

double guard(const RimlessWheel& w, const State& x) { return x.theta - w.half_angle(); }

State reset(const RimlessWheel& w, const State& x) {
  const double c = std::cos(2.0 * w.half_angle());
  // The impact comes when θ reaches α, earlier for a faster start (d t_impact = −dθ / ω), and ω
  // changes at ω' meanwhile.  θ restarts at −α whatever the start, so dθ is 0 after it.
  const double rate = flow(w, x).omega;  // ω' at the impact
  const double dt = -x.dtheta / x.omega;
  return {-w.half_angle(), c * x.omega, 0.0, c * (x.domega + rate * dt)};
}

double energy(const RimlessWheel& w, double theta, double omega, double foot_y) {
  const Eigen::Vector2d hub = hub_position(w, theta, foot_y);
  const double l = w.spoke_length;
  return 0.5 * w.hub_mass * l * l * omega * omega +
         w.hub_mass * w.gravity * (hub.y() * std::cos(w.slope) - hub.x() * std::sin(w.slope));
}

Eigen::Vector2d hub_position(const RimlessWheel& w, double theta, double foot_y) {
  return {foot_y + w.spoke_length * std::sin(theta), w.spoke_length * std::cos(theta)};
}

std::vector<std::string> section_coordinates() { return {"omega"}; }

analysis::StrideOutcome rimless_stride(const RimlessWheel& w, const Eigen::VectorXd& section) {
  if (section.size() != 1)
    return analysis::StrideOutcome::fell("section state has dimension " + std::to_string(section.size()) + ", expected 1 (omega)");
  if (!(section(0) > 0.0))
    return analysis::StrideOutcome::fell("omega is " + number(section(0)) + " rad/s, expected > 0 (rolling down the slope)");
  const Stance s = stance(w, {-w.half_angle(), section(0), 0.0, 1.0}, 0.0, nullptr, w.half_angle());
  if (!s.ok) return analysis::StrideOutcome::fell(s.failure);
  const State after = reset(w, s.at_impact);
  analysis::StrideOutcome o;
  o.ok = true;
  o.next = Eigen::VectorXd::Constant(1, after.omega);
  o.jacobian = Eigen::MatrixXd::Constant(1, 1, after.domega);
  o.period = s.time;
  o.step_length = 2.0 * w.spoke_length * std::sin(w.half_angle());
  const double l = w.spoke_length;
  o.energy_lost = 0.5 * w.hub_mass * l * l * (s.at_impact.omega * s.at_impact.omega - after.omega * after.omega);
  return o;
}

double step_down_strike_angle(const RimlessWheel& w, double height) {
  const double alpha = w.half_angle(), s = height * std::cos(w.slope) / (2.0 * w.spoke_length * std::sin(alpha));
  if (!(std::abs(s) < 1.0))
    throw std::invalid_argument("step-down: height " + number(height) + " is more than the next spoke can reach down (expected |height| < 2 l sin(alpha) / cos(slope) = " +
                                number(2.0 * w.spoke_length * std::sin(alpha) / std::cos(w.slope)) + ")");
  return alpha + std::asin(s);
}

std::vector<analysis::StrideOutcome> rimless_step_down(const RimlessWheel& w, double height, const Eigen::VectorXd& section) {
  const double alpha = w.half_angle(), l = w.spoke_length, strike = step_down_strike_angle(w, height);
  std::vector<analysis::StrideOutcome> steps;
  if (section.size() != 1 || !(section(0) > 0.0)) return {analysis::StrideOutcome::fell("section state is no rolling wheel's omega > 0")};
  // Onto the lower ground: the strike comes later, at `strike`; the impact is the same.
  const Stance down = stance(w, {-alpha, section(0), 0.0, 1.0}, 0.0, nullptr, strike);
  if (!down.ok) return {analysis::StrideOutcome::fell(down.failure)};
  const double c = std::cos(2.0 * alpha);
  analysis::StrideOutcome first;
  first.ok = true;
  first.period = down.time;
  first.step_length = 2.0 * l * std::sin(alpha) * std::cos(strike - alpha);  // along the slope
  first.next = Eigen::VectorXd::Constant(1, c * down.at_impact.omega);
  steps.push_back(first);
  // Off it, on the lower ground: from strike - 2 alpha (nearer upright than -alpha) to alpha.
  const Stance on = stance(w, {strike - 2.0 * alpha, c * down.at_impact.omega, 0.0, 1.0}, 0.0, nullptr, alpha);
  if (!on.ok) {
    steps.push_back(analysis::StrideOutcome::fell(on.failure));
    return steps;
  }
  analysis::StrideOutcome second;
  second.ok = true;
  second.period = on.time;
  second.step_length = 2.0 * l * std::sin(alpha);
  second.next = Eigen::VectorXd::Constant(1, c * on.at_impact.omega);
  steps.push_back(second);
  return steps;
}

analysis::StrideMap rimless_stride_map(const RimlessWheel& w) {
  return [w](const Eigen::VectorXd& section) { return rimless_stride(w, section); };
}

analysis::StrideMapFamily rimless_family(const RimlessWheel& w) {
  const auto at = [w](double slope) -> analysis::StrideMap {
    if (!(slope > 0 && slope < 0.5 * std::numbers::pi))
      return [slope](const Eigen::VectorXd&) {
        return analysis::StrideOutcome::fell("slope " + number(slope) + " is no slope the wheel rolls down (expected 0 < slope < pi/2)");
      };
    RimlessWheel at_slope = w;
    at_slope.slope = slope;
    return rimless_stride_map(at_slope);
  };
  return {at, at};
}

WheelWalk rimless_walk(const RimlessWheel& w, double start_omega, int max_steps, double max_time, double sample_interval) {
  if (max_steps <= 0 && !(max_time > 0)) throw std::invalid_argument("rimless_walk: give max_steps or max_time, or the walk never ends");
  WheelWalk walk;
  State x{-w.half_angle(), start_omega, 0.0, 1.0};
  double foot_y = 0.0;
  int spoke = 0;
  Sampler sampler{sample_interval, max_time > 0 ? max_time : HUGE_VAL, 0,
                  [&](double t, const State& s) { walk.samples.push_back({t, s.theta, s.omega, foot_y, spoke}); }};
  const double step_length = 2.0 * w.spoke_length * std::sin(w.half_angle());
  while (max_steps <= 0 || walk.steps < max_steps) {
    const Stance s = stance(w, x, walk.time, &sampler, w.half_angle());
    if (max_time > 0 && s.time > max_time) {  // still rolling at the time limit
      walk.time = max_time;
      return walk;
    }
    if (!s.ok) {
      walk.ok = false;
      walk.failure = s.failure;
      walk.time = s.time;
      return walk;
    }
    x = reset(w, s.at_impact);
    x.dtheta = 0.0, x.domega = 1.0;
    walk.time = s.time;
    foot_y += step_length;
    spoke = (spoke + 1) % w.spokes;
    ++walk.steps;
    walk.impacts.push_back({walk.time, spoke, walk.steps, foot_y, hub_position(w, x.theta, foot_y).x()});
  }
  return walk;
}

SceneSnapshot rimless_scene(const RimlessWheel& w, const WheelSample& s, int steps) {
  SceneSnapshot scene;
  scene.time = s.time;
  scene.steps = steps;
  const Eigen::Vector2d hub = hub_position(w, s.theta, s.foot_y);
  scene.hip = {0.0, hub.x(), hub.y()};
  const double l = w.spoke_length, rod = 0.04 * l;
  for (int k = 0; k < w.spokes; ++k) {
    // Spoke k (counted forward from the stance spoke) at θ + 2αk: its foot at hub − l (sin, cos).
    const double a = s.theta + 2.0 * w.half_angle() * ((k - s.spoke + w.spokes) % w.spokes);
    ShapeSnapshot sh;
    sh.kind = ShapeKind::box;
    sh.part = BodyPart::shank;
    sh.leg = k % 2;
    sh.size = {rod, rod, l};
    sh.position = scene.hip - 0.5 * l * Eigen::Vector3d(0.0, std::sin(a), std::cos(a));
    sh.rotation = Eigen::AngleAxisd(-a, Eigen::Vector3d::UnitX()).toRotationMatrix();
    scene.shapes.push_back(sh);
  }
  ShapeSnapshot hub_sphere;
  hub_sphere.kind = ShapeKind::sphere;
  hub_sphere.part = BodyPart::foot;
  hub_sphere.size = Eigen::Vector3d::Constant(0.1 * l);
  hub_sphere.position = scene.hip;
  scene.shapes.push_back(hub_sphere);
  return scene;
}

}  // namespace pdw::models::rimless
