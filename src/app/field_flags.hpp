#pragma once
// How pdw names a request's field in a message (core/field_error.hpp): by the flag that sets it,
// so the library says "start_slope 0.5 lies outside slopes [0.1, 0.2]" and pdw prints
// "--start-slope 0.5 lies outside --slopes [0.1, 0.2]".  A field's flag is "--" and its name with
// '-' for '_' when the command has that flag; a config key (ga.population) is named as the key and
// the flag that sets it ("ga.population / --population"), as the user may have set either.  A flag
// whose name is not its field's says so where the command adds it (flag_sets_field: render's --out
// sets mp4).  A field the command has no flag for keeps its name.

#include <CLI/CLI.hpp>
#include <exception>
#include <string>

namespace pdw::app {

// In `command`, `flag` sets the request's field `field` (a flag named otherwise than its field).
void flag_sets_field(const CLI::App& command, const std::string& flag, const std::string& field);

// What pdw calls `field` in `command` (the subcommand that ran; null before one was chosen).
std::string flag_of(const CLI::App* command, const std::string& field);

// `e`'s message as pdw prints it: each field it names named by `command`'s flag.
std::string flag_message(const std::exception& e, const CLI::App* command);

}  // namespace pdw::app
