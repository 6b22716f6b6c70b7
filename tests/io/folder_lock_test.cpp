// One pdw at a time in an output folder: a second process is refused naming the holder's pid,
// the same process may lock again (pdw run's writers inside its own lock), and the lock goes
// with its holder.
#include "io/folder_lock.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "io/certificate_json.hpp"
#include "shared/test_folder.hpp"

namespace pdw::io {
namespace {

// Runs `f` in a child process; its exit status (0 when f returns true).
template <class F>
int in_child(F f) {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(f() ? 0 : 1);
  int status = 0;
  ::waitpid(child, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 99;
}

bool is_refused_naming(const std::filesystem::path& dir, pid_t holder) {
  try {
    const FolderLock lock(dir);
  } catch (const FolderInUse& e) {
    const std::string expected = "'" + dir.string() + "' is in use by pid " + std::to_string(holder) + " (lock ";
    return std::string(e.what()).rfind(expected, 0) == 0;
  }
  return false;
}

TEST(FolderLock, ASecondProcessIsRefusedNamingTheHoldersPid) {
  const pdw_test::TestFolder scratch;
  const auto dir = scratch / "run";
  const pid_t me = ::getpid();
  {
    const FolderLock lock(dir);
    EXPECT_TRUE(std::filesystem::is_directory(dir));
    EXPECT_EQ(in_child([&] { return is_refused_naming(dir, me); }), 0);
    const FolderLock again(dir);  // reentrant within the process
    EXPECT_EQ(in_child([&] { return is_refused_naming(dir, me); }), 0);
  }
  // Released: another process takes it.
  EXPECT_EQ(in_child([&] {
              const FolderLock lock(dir);
              return true;
            }),
            0);
}

TEST(FolderLock, TheLockGoesWithAKilledHolder) {
  const pdw_test::TestFolder scratch;
  const auto dir = scratch / "run";
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  if (child == 0) {
    const FolderLock lock(dir);
    (void)!::write(ready[1], "x", 1);
    ::pause();
    ::_exit(0);
  }
  char c;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  EXPECT_TRUE(is_refused_naming(dir, child));
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  EXPECT_NO_THROW(FolderLock{dir});
  ::close(ready[0]);
  ::close(ready[1]);
}

// The writers of the commands' outputs take the lock too: a folder another process holds is
// refused before a file is written.
TEST(FolderLock, TheOutputWritersTakeIt) {
  const pdw_test::TestFolder scratch;
  const auto dir = scratch / "out";
  const FolderLock lock(dir);
  const pid_t me = ::getpid();
  EXPECT_EQ(in_child([&] {
              try {
                write_certificate(dir, evolve::Certificate{});
              } catch (const FolderInUse& e) {
                return std::string(e.what()).find("in use by pid " + std::to_string(me)) != std::string::npos;
              }
              return false;
            }),
            0);
  EXPECT_FALSE(std::filesystem::exists(dir / "certificate.json"));
  write_certificate(dir, evolve::Certificate{});  // the holder itself writes
  EXPECT_TRUE(std::filesystem::exists(dir / "certificate.json"));
}

TEST(FolderLock, ALinkPlantedAsTheLockFileIsRefused) {
  const pdw_test::TestFolder scratch;
  std::filesystem::create_symlink(scratch / "elsewhere", scratch / folder_lock_name);
  EXPECT_THROW(FolderLock{scratch.path()}, std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(scratch / "elsewhere"));
}

}  // namespace
}  // namespace pdw::io
