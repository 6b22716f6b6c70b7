// `pdw render` interrupted by SIGTERM or SIGINT while it encodes leaves no `.NAME.partial-PID` file
// and no half video, and still ends as killed by that signal (io/interrupt_cleanup.hpp).
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "shared/test_folder.hpp"

extern char** environ;

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> partial_files(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".partial-") != std::string::npos) out.push_back(e.path());
  return out;
}

void interrupt_while_encoding(int signal) {
  const pdw_test::TestFolder dir;
  const std::string out = (dir.path() / "gait.mp4").string();
  const std::string walker = std::string(PDW_SOURCE_ROOT) + "/assets/walkers/evolved-quick-slope0.1.json";
  std::vector<std::string> args = {PDW_BINARY, "render", walker, "--out", out, "--seconds", "60", "--size", "64x64"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  // As from an interactive shell: a shell that started this test in the background may have
  // left SIGINT ignored, and pdw keeps an ignored signal ignored.
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, PDW_BINARY, nullptr, &attr, argv.data(), environ);
  posix_spawnattr_destroy(&attr);
  ASSERT_EQ(spawned, 0);

  // The probe of preflight_mp4 exists for an instant; the video's partial file for seconds.
  bool encoding = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!encoding && std::chrono::steady_clock::now() < deadline) {
    if (!partial_files(dir.path()).empty()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      encoding = !partial_files(dir.path()).empty();
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (waitpid(pid, nullptr, WNOHANG) == pid) FAIL() << "pdw render ended before it was interrupted";
  }
  ASSERT_TRUE(encoding) << "no partial video appeared";
  ASSERT_EQ(kill(pid, signal), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "exit status " << status;
  EXPECT_EQ(WTERMSIG(status), signal);
  EXPECT_TRUE(partial_files(dir.path()).empty()) << partial_files(dir.path()).front();
  EXPECT_FALSE(fs::exists(out));
}

TEST(Interrupt, SigtermWhileEncodingLeavesNoPartialVideo) { interrupt_while_encoding(SIGTERM); }
TEST(Interrupt, SigintWhileEncodingLeavesNoPartialVideo) { interrupt_while_encoding(SIGINT); }

}  // namespace
