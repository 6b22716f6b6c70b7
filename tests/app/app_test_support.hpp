#pragma once
// Helpers for tests that run the built pdw command (PDW_BINARY) and read what it wrote.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <unistd.h>

#include "shared/file_text.hpp"
#include "shared/test_folder.hpp"

namespace pdw_test {

inline std::string read(const std::filesystem::path& p) { return file_text(p); }

// A scratch path of this test process, in a folder made for it (mkdtemp) and removed at exit:
// other tests and other checkouts run the same tests on the machine at once.
inline std::filesystem::path scratch(const std::string& name) {
  static const TestFolder folder("pdw-app-test");
  return folder / name;
}

struct CommandRun {
  int code;
  std::string output;
};

// Runs `pdw ARGS` (the built one, or `binary`) with stderr joined to stdout; with a time limit,
// a hang ends as exit code 124 (a failure, not a stuck suite).
inline CommandRun pdw(const std::string& args, int timeout_seconds = 0, const std::string& binary = PDW_BINARY) {
  const std::string limit = timeout_seconds > 0 ? "timeout " + std::to_string(timeout_seconds) + " " : "";
  const std::string command = limit + binary + " " + args + " 2>&1";
  FILE* p = popen(command.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = pclose(p);
  return {WEXITSTATUS(status), out};
}

}  // namespace pdw_test
