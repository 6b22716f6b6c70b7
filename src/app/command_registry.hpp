#pragma once
// Subcommands of `pdw` register themselves here; main() builds the CLI from the registry.  Each
// cmd_*.cpp defines one `static const pdw::app::CommandRegistration reg{"name", order, add_fn};`
// whose add_fn adds a CLI11 subcommand and sets its callback.  A callback that fails throws
// pdw::app::CommandFailed (a message and an exit code), a commands::Failure (exit code 2 for a bad
// request, 1 for work that did not succeed), or any std::exception (exit code 2).

#include <CLI/CLI.hpp>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace pdw::app {

struct CommandFailed : std::runtime_error {
  CommandFailed(const std::string& message, int exit_code)
      : std::runtime_error(message), code(exit_code) {}
  int code;
};

using AddCommand = std::function<void(CLI::App& parent)>;

struct CommandRegistration {
  CommandRegistration(std::string name, int order, AddCommand add);
};

struct RegisteredCommand {
  std::string name;
  int order;
  AddCommand add;
};

// Sorted by order, then name.
std::vector<RegisteredCommand> registered_commands();

}  // namespace pdw::app
