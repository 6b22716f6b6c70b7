#include "app/flags.hpp"

#include <cstdint>
#include <type_traits>

#include "app/command_registry.hpp"
#include "evolve/experiment_fields.hpp"
#include "render/walker/walker_video.hpp"  // max_video_time, a plain value also without video

namespace pdw::app {
namespace {

template <class T>
struct Plain {
  using type = T;
};
template <class T>
struct Plain<std::optional<T>> {
  using type = T;
};

template <class T>
evolve::SettingValue as_setting_value(const T& v) {
  if constexpr (std::is_floating_point_v<T>) return static_cast<double>(v);
  else return static_cast<std::int64_t>(v);
}

const evolve::ConfigField& config_field(const std::string& key) {
  const evolve::ConfigField* field = evolve::find_config_field(key);
  if (!field) throw std::logic_error("no config field '" + key + "'");
  return *field;
}

}  // namespace

evolve::Setting field_setting(const std::string& key, std::string doc) {
  evolve::Setting s = config_field(key).setting;
  s.doc = std::move(doc);
  return s;
}

evolve::Setting number_setting(double lo, double hi, std::string unit, std::string doc) {
  return {evolve::SettingType::number, lo, hi, 0, 0, {}, std::move(unit), std::move(doc)};
}

evolve::Setting integer_setting(std::int64_t lo, std::int64_t hi, std::string unit, std::string doc) {
  return {evolve::SettingType::integer, 0, 0, lo, hi, {}, std::move(unit), std::move(doc)};
}

evolve::Setting steps_setting(std::string doc) { return integer_setting(1, 10000000, "steps", std::move(doc)); }
evolve::Setting video_seconds_setting(std::string doc) {
  return number_setting(1e-3, render::max_video_time, "time units", std::move(doc));
}

template <class T>
CLI::Option* add_setting_flag(CLI::App& command, const std::string& flag, T& target, const evolve::Setting& setting) {
  using V = typename Plain<T>::type;
  static_assert(std::is_arithmetic_v<V>, "add_setting_flag sets numbers");
  std::string help = setting.doc + " (" + setting.expected();
  if constexpr (std::is_same_v<T, V>) help += "; default " + evolve::setting_text(as_setting_value(target));
  help += ")";
  return command.add_option_function<std::string>(
      flag,
      [&target, setting, flag](const std::string& text) {
        try {
          const evolve::SettingValue v = setting.parse(text, flag);
          if constexpr (std::is_floating_point_v<V>) target = static_cast<V>(std::get<double>(v));
          else target = static_cast<V>(std::get<std::int64_t>(v));
        } catch (const evolve::SettingError& e) {
          throw CommandFailed(e.what(), 2);
        }
      },
      help);
}

template CLI::Option* add_setting_flag(CLI::App&, const std::string&, int&, const evolve::Setting&);
template CLI::Option* add_setting_flag(CLI::App&, const std::string&, std::size_t&, const evolve::Setting&);
template CLI::Option* add_setting_flag(CLI::App&, const std::string&, double&, const evolve::Setting&);
template CLI::Option* add_setting_flag(CLI::App&, const std::string&, std::optional<int>&, const evolve::Setting&);
template CLI::Option* add_setting_flag(CLI::App&, const std::string&, std::optional<double>&, const evolve::Setting&);

void add_field_flag(CLI::App& command, const std::string& key, std::vector<commands::FieldText>& fields) {
  const evolve::ConfigField& field = config_field(key);
  const std::string flag = "--" + field.name();
  command.add_option_function<std::string>(
      flag, [&fields, key, flag](const std::string& text) { fields.push_back({key, flag, text}); },
      field.setting.doc + " (sets " + key + "; " + field.setting.expected() + ")");
}

void add_allow_out_of_range(CLI::App& command, bool& allow) {
  command.add_flag("--allow-out-of-range", allow, "Accept genes outside the paper's ranges (with a warning)");
}

CLI::Option* add_walker_input(CLI::App& command, WalkerInput& input, const std::string& name, const std::string& doc) {
  add_allow_out_of_range(command, input.allow_out_of_range);
  return command.add_option(name, input.file, doc);
}

void add_run_folder_flags(CLI::App& command, bool& resume, bool& force, const std::string& resume_doc) {
  auto* r = command.add_flag("--resume", resume, resume_doc);
  command.add_flag("--force", force, "Replace the run already in OUT (without it or --resume, a folder holding a checkpoint is refused)")
      ->excludes(r);
}

void add_sim_flags(CLI::App& command, SimSettings& sim, unsigned flags) {
  if (flags & dt_flag) add_setting_flag(command, "--dt", sim.dt, field_setting("sim.dt", "Integration step of the ODE walker"));
  if (flags & coulomb_friction_flag)
    add_setting_flag(command, "--coulomb-friction", sim.coulomb_friction,
                     field_setting("sim.coulomb_friction", "ODE walker: friction of the feet, 0 = unbounded, else Coulomb's mu"));
  if (flags & no_impact_steps_flag)
    command.add_flag_callback("--no-impact-steps", [&sim] { sim.impact_steps = sim.persistent_contacts = false; },
                              "ODE walker: located impacts without their own impulse steps, contacts re-made by ODE each "
                              "step (the earlier step loop, for comparison)");
  if (flags & plain_stepping_flag)
    command.add_flag_callback("--plain-stepping", [&sim] { sim.locate_impacts = false; },
                              "ODE walker: do not locate impacts inside the time step (plain ODE stepping, for comparison)");
}

}  // namespace pdw::app
