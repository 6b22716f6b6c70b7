#pragma once
// The flags of `pdw analyse` for users' data (--data, --trajectory, --event, ...), and the run that
// takes over when one of --data / --trajectory is given (commands/analyse_data.hpp).  Kept apart
// from cmd_analyse.cpp, which defines the model flags.

#include <CLI/CLI.hpp>
#include <memory>

#include "commands/analyse_data.hpp"

namespace pdw::app {

void add_analyse_data_flags(CLI::App& command, commands::AnalyseDataRequest& request);

// True when the request names a table: then `pdw analyse` analyses it (and --tolerance, --out and
// --assert-periodic apply to it) instead of a model.
bool wants_data(const commands::AnalyseDataRequest& request);

// Runs it and prints as `pdw analyse` does; --assert-periodic exits 1 unless periodic and stable.
void run_analyse_data(commands::AnalyseDataRequest request, const std::optional<double>& tolerance,
                      const std::filesystem::path& out, bool assert_periodic);

}  // namespace pdw::app
