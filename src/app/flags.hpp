#pragma once
// The flags of pdw's commands, each written once.  A flag's text is checked by a Setting
// (evolve/config_field.hpp) while the command line is parsed, before the command does anything,
// and a bad value names the flag, the text and what was expected:
//     --seconds = nan: expected a number in [0, 10000000] (time units)
//     --population = 0: expected a whole number in [2, 100000]
// A flag that means a config field takes that field's Setting (field_setting, add_field_flag), so
// the flag and the config key accept the same values.  The flags several commands share are added
// by one call each: a walker file with --allow-out-of-range, and the ODE walker's settings.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands/evolve.hpp"
#include "commands/request.hpp"
#include "evolve/config_field.hpp"
#include "evolve/experiment_config.hpp"
#include "sim/simulate.hpp"

namespace pdw::app {

// Config field `key`'s Setting, with `doc` as the flag's help.
evolve::Setting field_setting(const std::string& key, std::string doc);
// A flag's own Setting: a finite number in [lo, hi], or a whole number in [lo, hi].
evolve::Setting number_setting(double lo, double hi, std::string unit, std::string doc);
evolve::Setting integer_setting(std::int64_t lo, std::int64_t hi, std::string unit, std::string doc);
// Heel strikes to simulate, a whole number in [1, 10000000]; simulated time a video shows, a
// number in [0.001, render::max_video_time] time units.
evolve::Setting steps_setting(std::string doc);
evolve::Setting video_seconds_setting(std::string doc);

// Adds `flag` setting `target` (an integer or floating type, or an optional of one) to the value
// `setting` accepts; a bad value throws CommandFailed (exit code 2).  The help shows the setting's
// doc, what it expects and, for a plain target, its current value as the default.
template <class T>
CLI::Option* add_setting_flag(CLI::App& command, const std::string& flag, T& target, const evolve::Setting& setting);

// Adds --NAME (NAME: the field's name after its section) for config field `key`: what the user
// types goes into `fields`, for the command to put over the config it reads (pdw evolve's --seed
// sets ga.seed).
void add_field_flag(CLI::App& command, const std::string& key, std::vector<commands::FieldText>& fields);

// A walker file and whether genes outside the paper's ranges are accepted (--allow-out-of-range).
using commands::WalkerInput;
// Adds the positional `name` (its help `doc`) and --allow-out-of-range; returns the positional.
void add_allow_out_of_range(CLI::App& command, bool& allow);
CLI::Option* add_walker_input(CLI::App& command, WalkerInput& input, const std::string& name, const std::string& doc);

// --resume (its help `resume_doc`) and --force, which exclude each other, for a command that
// evolves into a folder: without either, a folder that holds a run is refused.
void add_run_folder_flags(CLI::App& command, bool& resume, bool& force, const std::string& resume_doc);

// `command()`'s result; a refusal of a folder that holds a run (commands::RunInFolder) says which
// flags continue or replace it.
template <class F>
auto with_run_folder_flags(F&& command) {
  try {
    return command();
  } catch (const commands::RunInFolder& e) {
    throw commands::Failure(commands::Failure::Kind::bad_request,
                            std::string(e.what()) + " (--resume continues it, --force replaces it)");
  }
}

// The ODE walker's settings a command lets the user change.
enum SimFlag : unsigned {
  dt_flag = 1,                // --dt: sim.dt
  coulomb_friction_flag = 2,  // --coulomb-friction: sim.coulomb_friction
  no_impact_steps_flag = 4,   // --no-impact-steps: the earlier step loop
  plain_stepping_flag = 8,    // --plain-stepping: impacts not located inside the step
};
void add_sim_flags(CLI::App& command, SimSettings& sim, unsigned flags);

}  // namespace pdw::app
