#pragma once
// What several command requests share: the walker file a command reads, and where a command says
// what it is doing while it works (a caller that does not listen passes nothing).

#include <functional>
#include <string>

namespace pdw::commands {

// A walker file and whether genes outside the paper's ranges are accepted (with a warning).
struct WalkerInput {
  std::string file;
  bool allow_out_of_range = false;
};

// A line said while the work runs, before its result: "3 slopes 0.05 .. 0.052, ...",
// "warning: ...".  pdw prints each on stderr as it comes, after the command's name.
using Note = std::function<void(const std::string& line)>;

inline void say(const Note& note, const std::string& line) {
  if (note) note(line);
}

}  // namespace pdw::commands
