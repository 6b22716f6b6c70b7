#pragma once
// What the commands print besides their results: warnings, and the progress of long work (on a
// terminal one line rewritten in place; otherwise plain lines, one per update, so logs stay
// readable).

#include <cstdio>
#include <iostream>
#include <string>
#include <unistd.h>
#include <vector>

namespace pdw::app {

// "PREFIX: warning: W" on stderr for each warning (PREFIX empty: "warning: W").
inline void print_warnings(const std::string& prefix, const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) std::cerr << prefix << (prefix.empty() ? "" : ": ") << "warning: " << w << "\n";
}

class Progress {
 public:
  explicit Progress(std::FILE* out = stderr) : out_(out), tty_(::isatty(fileno(out)) != 0) {}
  void update(const std::string& line) {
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

}  // namespace pdw::app
