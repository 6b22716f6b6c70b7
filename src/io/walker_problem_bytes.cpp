#include "io/walker_problem_bytes.hpp"

#include <concepts>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "core/bytes.hpp"

namespace pdw::io {
namespace {

// Each struct's members, in declaration order.  The structured bindings must name every member:
// one added to the struct makes "... decomposes into N elements" here, so add it to its line.
template <class S, class F>
  requires std::same_as<std::remove_const_t<S>, evolve::FitnessWeights>
void members(S& s, F&& f) {
  auto& [alpha, beta, gamma, mu, rho] = s;
  f(alpha), f(beta), f(gamma), f(mu), f(rho);
}

template <class S, class F>
  requires std::same_as<std::remove_const_t<S>, evolve::StageSimulation>
void members(S& s, F&& f) {
  auto& [max_time, max_steps, weights] = s;
  f(max_time), f(max_steps), f(weights);
}

template <class S, class F>
  requires std::same_as<std::remove_const_t<S>, SimSettings>
void members(S& s, F&& f) {
  auto& [dt, max_time, max_steps, locate_impacts, align_steps_to_impacts, impact_steps, persistent_contacts, coulomb_friction,
         fall_fraction, hip_rise_limit, stall_time, min_step_fraction, box_contact_is_fall, sample_interval, scene_interval,
         section_samples] = s;
  f(dt), f(max_time), f(max_steps), f(locate_impacts), f(align_steps_to_impacts), f(impact_steps), f(persistent_contacts),
      f(coulomb_friction), f(fall_fraction), f(hip_rise_limit), f(stall_time), f(min_step_fraction), f(box_contact_is_fall), f(sample_interval),
      f(scene_interval), f(section_samples);
}

template <class S, class F>
  requires std::same_as<std::remove_const_t<S>, evolve::StabilitySettings>
void members(S& s, F&& f) {
  auto& [ode_steps, walk_steps, settle_tolerance, orbit_tolerance, multiplier_tolerance, max_period, period_rule, margin_step,
         margin_steps] = s;
  f(ode_steps), f(walk_steps), f(settle_tolerance), f(orbit_tolerance), f(multiplier_tolerance), f(max_period), f(period_rule),
      f(margin_step), f(margin_steps);
}

template <class S, class F>
  requires std::same_as<std::remove_const_t<S>, evolve::WalkerProblemSettings>
void members(S& s, F&& f) {
  auto& [slope, gravity, evolve_push, theta_max, stance_knee_latch, fixed_push, push_max, slope_offsets, sim, stages, fitness,
         stability] = s;
  f(slope), f(gravity), f(evolve_push), f(theta_max), f(stance_knee_latch), f(fixed_push), f(push_max),
      f(slope_offsets), f(sim), f(stages), f(fitness), f(stability);
}

template <class T>
concept Structured = requires(T& t) { members(t, [](auto&) {}); };

template <class T>
struct is_vector : std::false_type {};
template <class T>
struct is_vector<std::vector<T>> : std::true_type {};

struct Write {
  ByteWriter& out;
  template <class T>
  void operator()(const T& value) const {
    if constexpr (Structured<T>) {
      members(value, *this);
    } else if constexpr (is_vector<T>::value) {
      out.put(static_cast<std::uint64_t>(value.size()));
      for (const auto& v : value) (*this)(v);
    } else {
      static_assert(std::is_arithmetic_v<T> || std::is_enum_v<T>, "a member type walker_problem_bytes cannot send");
      out.put(value);
    }
  }
};

struct Read {
  ByteReader& in;
  template <class T>
  void operator()(T& value) const {
    if constexpr (Structured<T>) {
      members(value, *this);
    } else if constexpr (is_vector<T>::value) {
      const auto n = in.get<std::uint64_t>();
      if (n > 1'000'000) throw std::runtime_error("walker problem settings: a list of " + std::to_string(n) + " entries");
      value.resize(static_cast<std::size_t>(n));
      for (auto& v : value) (*this)(v);
    } else {
      in.get(value);
    }
  }
};

}  // namespace

std::string walker_problem_bytes(const evolve::WalkerProblemSettings& settings) {
  ByteWriter out;
  Write{out}(settings);
  return out.take();
}

evolve::WalkerProblemSettings walker_problem_settings_from_bytes(std::string_view bytes) {
  ByteReader in(bytes, "walker problem settings");
  evolve::WalkerProblemSettings settings;
  Read{in}(settings);
  in.expect_end();
  return settings;
}

}  // namespace pdw::io
