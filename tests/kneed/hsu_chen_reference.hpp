#pragma once
// Hsu Chen's 5-mass kneed walker written out on its own, kept apart from src/kneed so the exact
// model can be checked against it: point masses on massless rods, the equations of motion from the
// Lagrangian of the point masses, the impacts from conservation of angular momentum, the stance
// knee a latch that holds through everything (Tedrake's kneedCompassGait.m, the model of McGeer's
// "Passive walking with knees", 1990).
//
// Angles φ from the vertical, x forward down the slope, y up: a segment at φ points from its upper
// joint along d(φ) = (sin φ, −cos φ), so φ > 0 puts its lower end ahead (as pdw's angles, which are
// measured from the slope normal: θ = φ + γ).  The ground through the stance foot is y = −x tan γ.
// Phases: the 3-link swing (stance leg rigid; swing thigh φ2 and shank φ3 free, the knee bent,
// κ = φ2 − φ3 ≥ 0) until the knee strike (κ back to 0), then the 2-link swing (both legs rigid)
// until the heel strike.  Its only shared piece with pdw is Boost.Odeint's 7(8) stepper.

#include <Eigen/Dense>
#include <array>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace pdw::kneed::hsu_chen {

struct Parameters {
  double g = 9.8, thigh = 0.5, shank = 0.5;
  double hip_mass = 0.5, thigh_mass = 0.5, shank_mass = 0.05;
  double thigh_mass_below_hip = 0.3, shank_mass_below_knee = 0.15;
  double slope = std::asin(7.25 / 144);
  double leg() const { return thigh + shank; }
};

// The five point masses: stance shank, stance thigh, hip, swing thigh, swing shank.
constexpr int masses = 5;

// Each mass sits at Σ_j a[m][j] d(φ_j) from the stance foot (a chain of rods).
template <int N>
using Coefficients = std::array<std::array<double, N>, masses>;

inline std::array<double, masses> mass_values(const Parameters& p) {
  return {p.shank_mass, p.thigh_mass, p.hip_mass, p.thigh_mass, p.shank_mass};
}

inline Coefficients<3> three_link(const Parameters& p) {
  const double L = p.leg();
  return {{{-(p.shank - p.shank_mass_below_knee), 0, 0},
           {-(L - p.thigh_mass_below_hip), 0, 0},
           {-L, 0, 0},
           {-L, p.thigh_mass_below_hip, 0},
           {-L, p.thigh, p.shank_mass_below_knee}}};
}

inline Coefficients<2> two_link(const Parameters& p) {
  const Coefficients<3> a = three_link(p);
  Coefficients<2> b{};
  for (int m = 0; m < masses; ++m) b[m] = {a[m][0], a[m][1] + a[m][2]};
  return b;
}

// M(φ) φ̈ + Σ_j B_ij sin(φ_i − φ_j) φ̇_j² + ∂V/∂φ_i = 0, with B_ij = Σ_m m a_mi a_mj,
// M_ij = B_ij cos(φ_i − φ_j) (from T = ½ Σ_m m |Σ_j a_mj φ̇_j d'(φ_j)|², d'·d' = cos) and
// V = Σ_m m g y_m, y_m = −Σ_j a_mj cos φ_j, measured in the true vertical.
template <int N>
Eigen::Matrix<double, N, 1> acceleration(const Parameters& p, const Coefficients<N>& a,
                                         const Eigen::Matrix<double, N, 1>& phi,
                                         const Eigen::Matrix<double, N, 1>& rate) {
  const std::array<double, masses> mass = mass_values(p);
  Eigen::Matrix<double, N, N> M, B;
  Eigen::Matrix<double, N, 1> rhs;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) {
      B(i, j) = 0;
      for (int m = 0; m < masses; ++m) B(i, j) += mass[m] * a[m][i] * a[m][j];
      M(i, j) = B(i, j) * std::cos(phi(i) - phi(j));
    }
  for (int i = 0; i < N; ++i) {
    double potential = 0;
    for (int m = 0; m < masses; ++m) potential += mass[m] * p.g * a[m][i] * std::sin(phi(i));
    double coriolis = 0;
    for (int j = 0; j < N; ++j) coriolis += B(i, j) * std::sin(phi(i) - phi(j)) * rate(j) * rate(j);
    rhs(i) = -coriolis - potential;
  }
  return M.ldlt().solve(rhs);
}

struct Body {
  Eigen::Vector2d position, velocity;
  double mass;
};

inline Eigen::Vector2d along(double phi) { return {std::sin(phi), -std::cos(phi)}; }
inline Eigen::Vector2d turning(double phi) { return {std::cos(phi), std::sin(phi)}; }

template <int N>
std::array<Body, masses> bodies(const Parameters& p, const Coefficients<N>& a, const Eigen::Matrix<double, N, 1>& phi,
                                const Eigen::Matrix<double, N, 1>& rate) {
  const std::array<double, masses> mass = mass_values(p);
  std::array<Body, masses> out{};
  for (int m = 0; m < masses; ++m) {
    out[m] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), mass[m]};
    for (int j = 0; j < N; ++j) {
      out[m].position += a[m][j] * along(phi(j));
      out[m].velocity += a[m][j] * rate(j) * turning(phi(j));
    }
  }
  return out;
}

// Angular momentum about `point` (positive in the sense of φ) of the listed bodies.
inline double angular_momentum(const std::array<Body, masses>& b, const Eigen::Vector2d& point,
                               std::initializer_list<int> which) {
  double h = 0;
  for (int m : which) {
    const Eigen::Vector2d r = b[m].position - point;
    h += b[m].mass * (r.x() * b[m].velocity.y() - r.y() * b[m].velocity.x());
  }
  return h;
}

constexpr int stance_shank = 0, stance_thigh = 1, hip = 2, swing_thigh = 3, swing_shank = 4;

// The knee strike: the swing knee locks.  The stance foot's impulse has no moment about it, the
// hip's none about the hip on the swing leg: H_foot(all) and H_hip(swing leg) are conserved; the
// unknowns are the stance and the (now rigid) swing leg's rates.
inline Eigen::Vector2d knee_strike(const Parameters& p, const Eigen::Vector3d& phi, const Eigen::Vector3d& rate) {
  const auto before = bodies<3>(p, three_link(p), phi, rate);
  const Eigen::Vector2d hip_at = before[hip].position;
  auto momenta = [&](const std::array<Body, masses>& b) {
    return Eigen::Vector2d(angular_momentum(b, Eigen::Vector2d::Zero(), {0, 1, 2, 3, 4}),
                           angular_momentum(b, hip_at, {swing_thigh, swing_shank}));
  };
  const Eigen::Vector2d target = momenta(before);
  const Eigen::Vector2d phi2(phi(0), phi(1));  // the shank is at the thigh's angle at the strike
  Eigen::Matrix2d A;
  for (int k = 0; k < 2; ++k) A.col(k) = momenta(bodies<2>(p, two_link(p), phi2, Eigen::Vector2d::Unit(k)));
  return A.lu().solve(target);
}

struct HeelStrike {
  Eigen::Vector2d rate;    // (new stance leg, new swing leg), both rigid just after
  double latch_impulse;    // the trailing knee's latch, on its flexion coordinate (> 0 would bend it)
};

// The heel strike: the swing foot F lands (plastic, no slip), the trailing foot leaves with no
// impulse, and the trailing knee stays latched through the impulse.  H_F(all) and H_hip(trailing
// leg) are conserved.  The latch's impulse is what turns the trailing shank about the knee.
inline HeelStrike heel_strike(const Parameters& p, const Eigen::Vector2d& phi, const Eigen::Vector2d& rate) {
  const auto before = bodies<2>(p, two_link(p), phi, rate);
  const Eigen::Vector2d foot = p.leg() * (along(phi(1)) - along(phi(0)));
  const Eigen::Vector2d hip_at = before[hip].position;
  auto momenta = [&](const std::array<Body, masses>& b) {
    return Eigen::Vector2d(angular_momentum(b, foot, {0, 1, 2, 3, 4}), angular_momentum(b, hip_at, {stance_shank, stance_thigh}));
  };
  // After: the old swing leg turns about F at ω_s, the old stance leg about the hip at ω_w.
  auto after = [&](double omega_stance, double omega_swing) {
    std::array<Body, masses> b = before;
    const Eigen::Vector2d v_hip = -p.leg() * omega_stance * turning(phi(1));
    b[hip].velocity = v_hip;
    b[swing_thigh].velocity = -(p.leg() - p.thigh_mass_below_hip) * omega_stance * turning(phi(1));
    b[swing_shank].velocity = -(p.shank - p.shank_mass_below_knee) * omega_stance * turning(phi(1));
    b[stance_thigh].velocity = v_hip + p.thigh_mass_below_hip * omega_swing * turning(phi(0));
    b[stance_shank].velocity = v_hip + (p.leg() - (p.shank - p.shank_mass_below_knee)) * omega_swing * turning(phi(0));
    return b;
  };
  const Eigen::Vector2d target = momenta(before);
  Eigen::Matrix2d A;
  A.col(0) = momenta(after(1, 0));
  A.col(1) = momenta(after(0, 1));
  HeelStrike out;
  out.rate = A.lu().solve(target);
  // The latch's torque τ on the trailing shank changes its momentum about the knee; on the flexion
  // κ = φ_thigh − φ_shank it does the work −τ δκ.
  const Eigen::Vector2d knee = hip_at + p.thigh * along(phi(0));
  const auto b = after(out.rate(0), out.rate(1));
  out.latch_impulse = -(angular_momentum(b, knee, {stance_shank}) - angular_momentum(before, knee, {stance_shank}));
  return out;
}

// One stride from just after a heel strike: section (θ_stance, θ_swing, κ_swing and their rates,
// pdw's section coordinates, from the slope normal) to the section after the next heel strike.
struct Stride {
  std::array<double, 6> next{};
  double period = 0, knee_strike_time = 0, latch_impulse = 0;
};

namespace detail {

using State = std::array<double, 6>;  // φ (3) and φ̇ (3); in the 2-link phase φ3 ≡ φ2
namespace odeint = boost::numeric::odeint;
using Stepper = odeint::runge_kutta_fehlberg78<State>;

inline void flow(const Parameters& p, bool locked, const State& x, State& dx) {
  if (locked) {
    const Eigen::Vector2d a = acceleration<2>(p, two_link(p), {x[0], x[1]}, {x[3], x[4]});
    dx = {x[3], x[4], x[4], a(0), a(1), a(1)};
  } else {
    const Eigen::Vector3d a = acceleration<3>(p, three_link(p), {x[0], x[1], x[2]}, {x[3], x[4], x[5]});
    dx = {x[3], x[4], x[5], a(0), a(1), a(2)};
  }
}

// Integrates until guard(x) goes from > 0 to <= 0; the crossing by bisection on the length of a
// single 7(8) step from the last accepted state.  Returns the time taken.
inline double until(const Parameters& p, bool locked, State& x, const std::function<double(const State&)>& guard) {
  auto f = [&](const State& s, State& d, double) { flow(p, locked, s, d); };
  auto controlled = odeint::make_controlled<Stepper>(1e-13, 1e-13);
  Stepper single;
  double t = 0, h = 1e-3;
  for (int steps = 0; steps < 1000000 && t < 10; ++steps) {
    State next = x;
    double tn = t, hn = std::min(h, 0.01);
    if (controlled.try_step(f, next, tn, hn) != odeint::success) {
      h = hn;
      continue;
    }
    h = hn;
    if (guard(x) > 0 && guard(next) <= 0) {
      double lo = 0, hi = tn - t;
      for (int i = 0; i < 200 && hi - lo > 0; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (mid == lo || mid == hi) break;
        State y;
        single.do_step(f, x, t, y, mid);
        (guard(y) > 0 ? lo : hi) = mid;
      }
      State y;
      single.do_step(f, x, t, y, hi);
      x = y;
      return t + hi;
    }
    x = next;
    t = tn;
  }
  throw std::runtime_error("hsu_chen reference: no event within 10 time units");
}

}  // namespace detail

inline Stride stride(const Parameters& p, const std::array<double, 6>& section) {
  const double g = p.slope;
  // pdw's section → absolute angles: θ = φ + γ, κ = φ_thigh − φ_shank.
  detail::State x{section[0] - g, section[1] - g, section[1] - g - section[2],
                  section[3],     section[4],     section[4] - section[5]};
  Stride out;
  // The knee bends from 0 at once, so κ > 0 right after the start: the guard waits for its return.
  bool bent = false;
  out.knee_strike_time = detail::until(p, false, x, [&](const detail::State& s) {
    const double kappa = s[1] - s[2];
    if (kappa > 1e-9) bent = true;
    return bent ? kappa : 1.0;
  });
  const Eigen::Vector2d after_knee = knee_strike(p, {x[0], x[1], x[2]}, {x[3], x[4], x[5]});
  x = {x[0], x[1], x[1], after_knee(0), after_knee(1), after_knee(1)};
  const double L = p.leg();
  out.period = out.knee_strike_time + detail::until(p, true, x, [&](const detail::State& s) {
    const double foot_x = L * (std::sin(s[1]) - std::sin(s[0]));
    const double foot_y = L * (std::cos(s[0]) - std::cos(s[1]));
    const double height = (foot_y + foot_x * std::tan(g)) * std::cos(g);
    return foot_x > 0.1 * L ? height : 1.0;
  });
  const HeelStrike h = heel_strike(p, {x[0], x[1]}, {x[3], x[4]});
  out.latch_impulse = h.latch_impulse;
  // Roles swap: the landed leg stands, the trailing one swings with its knee just unlatched.
  out.next = {x[1] + g, x[0] + g, 0.0, h.rate(0), h.rate(1), 0.0};
  return out;
}

}  // namespace pdw::kneed::hsu_chen
