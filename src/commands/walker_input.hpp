#pragma once
// A command's walker file, read as its WalkerInput asks: a file with genes outside the paper's
// ranges is refused unless --allow-out-of-range, and then each such gene is said as a note
// ("warning: ..."), so every command that reads a walker tells its user the same.

#include <memory>

#include "commands/request.hpp"
#include "io/mechanism_file.hpp"
#include "io/walker_file.hpp"
#include "models/registry.hpp"

namespace pdw::commands {

io::WalkerFile read_walker(const WalkerInput& input, const Note& note);
io::KneedWalkerFile read_kneed_walker(const WalkerInput& input, const Note& note);
// The walker file as its model (models/registry.hpp), its warnings said; `options` names the
// model asked for (--model) and the ODE walker's settings, the input its allow_out_of_range.
std::unique_ptr<models::Model> open_model(const WalkerInput& input, models::OpenOptions options, const Note& note);

}  // namespace pdw::commands
