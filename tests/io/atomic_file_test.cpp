#include "io/atomic_file.hpp"

#include <gtest/gtest.h>
#include "shared/file_text.hpp"
#include "shared/test_folder.hpp"

namespace pdw::io {
namespace {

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

}  // namespace
}  // namespace pdw::io
