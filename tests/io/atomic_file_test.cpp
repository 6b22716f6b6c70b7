#include "io/atomic_file.hpp"

#include <gtest/gtest.h>
#include <fstream>
#include <string>
#include <vector>
#include <sys/wait.h>
#include <unistd.h>

#include "shared/file_text.hpp"
#include "shared/test_folder.hpp"

namespace pdw::io {
namespace {

void put(const std::filesystem::path& path, const std::string& text) { std::ofstream(path) << text; }

TEST(AtomicFile, WritesReplacesAndLeavesNoTemporary) {
  const pdw_test::TestFolder dir;
  const auto path = dir / "sub" / "a.txt";
  write_file_atomically(path, "first");
  write_file_atomically(path, "second");
  EXPECT_EQ(pdw_test::file_text(path), "second");
  EXPECT_FALSE(std::filesystem::exists(temporary_path_for(path)));
}

TEST(AtomicFile, UnwritablePathNamesThePath) {
  try {
    write_file_atomically("/proc/pdw/none.txt", "x");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/pdw/none.txt"), std::string::npos);
  }
}

// A link planted under the temporary's name (in a folder others can write) is removed, not
// written through: the link's target keeps its content.
TEST(AtomicFile, ALinkPlantedUnderTheTemporaryNameIsNotFollowed) {
  const pdw_test::TestFolder dir;
  const auto target = dir / "victim.txt";
  put(target, "precious");
  const auto path = dir / "out.txt";
  std::filesystem::create_symlink(target, temporary_path_for(path));
  write_file_atomically(path, "new");
  EXPECT_EQ(pdw_test::file_text(path), "new");
  EXPECT_EQ(pdw_test::file_text(target), "precious");
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::symlink_status(temporary_path_for(path))));
  // A link under the final name is replaced by the file, its target untouched.
  std::filesystem::remove(path);
  std::filesystem::create_symlink(target, path);
  write_file_atomically(path, "newer");
  EXPECT_FALSE(std::filesystem::is_symlink(path));
  EXPECT_EQ(pdw_test::file_text(target), "precious");
}

// The temporaries of a process that is gone are removed; those of a running one (this test's),
// other files, and names that only look alike stay.
TEST(AtomicFile, StaleTemporariesOfDeadProcessesAreRemoved) {
  const pdw_test::TestFolder dir;
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ::waitpid(child, nullptr, 0);  // a pid that is no running process now
  const std::string dead = std::to_string(child), alive = std::to_string(::getpid());
  const std::vector<std::string> stale = {".evolution.csv.tmp" + dead, ".gait.mp4.partial-" + dead};
  const std::vector<std::string> kept = {".checkpoint.json.tmp" + alive, "evolution.csv", ".notes.tmp", "x.tmp" + dead};
  for (const auto& name : stale) put(dir / name, "x");
  for (const auto& name : kept) put(dir / name, "x");
  EXPECT_EQ(remove_stale_temporaries(dir.path()), 2);
  for (const auto& name : stale) EXPECT_FALSE(std::filesystem::exists(dir / name)) << name;
  for (const auto& name : kept) EXPECT_TRUE(std::filesystem::exists(dir / name)) << name;
}

}  // namespace
}  // namespace pdw::io
