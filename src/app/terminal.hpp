#pragma once
// What the commands print besides their results: warnings, and the progress of long work (on a
// terminal one line rewritten in place; otherwise plain lines, one per update, so logs stay
// readable).

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <unistd.h>
#include <vector>

#include "commands/evolve.hpp"
#include "core/printable_text.hpp"
#include "commands/request.hpp"
#include "commands/video.hpp"

namespace pdw::app {

// A command's notes (commands/request.hpp) as "PREFIX: NOTE" lines on stderr, as they come (no
// prefix: the note alone).
// Control characters from names are escaped (core/printable_text.hpp), line breaks kept.
inline commands::Note note_printer(const std::string& prefix) {
  return [prefix](const std::string& line) {
    std::cerr << prefix << (prefix.empty() ? "" : ": ") << escape_controls(line, "\n") << "\n";
  };
}

// "PREFIX: warning: W" on stderr for each warning, as note_printer says it.
inline void print_warnings(const std::string& prefix, const std::vector<std::string>& warnings) {
  const commands::Note note = note_printer(prefix);
  for (const auto& w : warnings) note("warning: " + w);
}

// "A, B, C": the files a command wrote.
inline std::string file_list(const std::vector<std::filesystem::path>& files) {
  std::string list;
  for (const auto& f : files) list += (list.empty() ? "" : ", ") + f.string();
  return list;
}

class Progress {
 public:
  explicit Progress(std::FILE* out = stderr) : out_(out), tty_(::isatty(fileno(out)) != 0) {}
  void update(const std::string& text) {
    const std::string line = escape_controls(text);  // one line, whatever a stage name holds
    if (tty_) std::fprintf(out_, "\r\033[K%s", line.c_str());
    else std::fprintf(out_, "%s\n", line.c_str());
    std::fflush(out_);
    dirty_ = tty_;
  }
  bool on_terminal() const { return tty_; }
  void done() {
    if (dirty_) std::fprintf(out_, "\n");
    dirty_ = false;
  }
  ~Progress() { done(); }

 private:
  std::FILE* out_;
  bool tty_;
  bool dirty_ = false;
};

// An evolution's progress: one line per generation, rewritten in place on a terminal.
inline commands::EvolveProgress evolve_progress() {
  auto progress = std::make_shared<Progress>();
  return {[progress](const evolve::GenerationProgress& p) { progress->update(p.line()); },
          [progress](const std::string&) { progress->done(); },
          [progress](const std::string& note) {
            progress->done();
            std::fprintf(stderr, "pdw: %s\n", escape_controls(note).c_str());
          }};
}

// A video's progress: on a terminal one line rewritten in place every 5 frames, in a log a plain
// line every tenth of the clip; what was written on stdout, what was simulated on stderr.
inline commands::VideoOutput video_output() {
  auto frames = [](const std::string& what) {
    auto out = std::make_shared<Progress>();
    auto last_tenth = std::make_shared<long>(-1);
    return std::function<void(long, long)>([out, what, last_tenth](long done, long total) {
      const long tenth = done * 10 / total;
      if (out->on_terminal() ? (done % 5 == 0 || done == total) : tenth != *last_tenth) {
        *last_tenth = tenth;
        out->update(what + ": frame " + std::to_string(done) + "/" + std::to_string(total));
      }
      if (done == total) out->done();
    });
  };
  return {frames, &std::cout, &std::cerr};
}

}  // namespace pdw::app
