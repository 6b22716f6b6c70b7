#pragma once
// A command's walker file, read as its WalkerInput asks: a file with genes outside the paper's
// ranges is refused unless --allow-out-of-range, and then each such gene is said as a note
// ("warning: ..."), so every command that reads a walker tells its user the same.

#include "commands/request.hpp"
#include "io/mechanism_file.hpp"
#include "io/walker_file.hpp"

namespace pdw::commands {

io::WalkerFile read_walker(const WalkerInput& input, const Note& note);
io::KneedWalkerFile read_kneed_walker(const WalkerInput& input, const Note& note);

}  // namespace pdw::commands
