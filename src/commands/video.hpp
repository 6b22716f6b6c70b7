#pragma once
// Where a command that draws a walker's video (`pdw render`, `pdw run`) reports while it draws:
// each output's frames as they are written, what was written and how long it took, and what was
// simulated (render::make_video's streams).  A caller that does not listen leaves them empty.

#include <functional>
#include <ostream>
#include <string>

namespace pdw::commands {

struct VideoOutput {
  // For each output ("render OUT.mp4", "frames DIR"), a function told (frames done, frames in all).
  std::function<std::function<void(long done, long total)>(const std::string& what)> frames;
  std::ostream* wrote = nullptr;      // "wrote gait.mp4 (...)", "took 3.2 s"
  std::ostream* simulated = nullptr;  // "simulated 10 time units, 12 steps", blank-frame notes
};

}  // namespace pdw::commands
