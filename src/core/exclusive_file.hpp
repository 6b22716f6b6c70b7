#pragma once
// Two POSIX file primitives that the writers of temporary files share (io's atomic writes, the
// video's partial file), kept here because both layers use them: creating a file that nobody
// else can have prepared, and making a rename into a folder durable.
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <unistd.h>

namespace pdw {

// Creates `path` for writing, exclusively: an entry already under that name (a leftover of a
// killed run, or a planted link) is unlinked first, and the open neither follows a link nor
// reuses a file (O_CREAT | O_EXCL | O_NOFOLLOW).  Returns the file descriptor; throws
// std::runtime_error naming the path.
inline int create_exclusively(const std::filesystem::path& path) {
  const int flags = O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC;
  int fd = ::open(path.c_str(), flags, 0644);
  if (fd < 0 && errno == EEXIST && ::unlink(path.c_str()) == 0) fd = ::open(path.c_str(), flags, 0644);
  if (fd < 0) throw std::runtime_error("cannot create '" + path.string() + "': " + std::strerror(errno));
  return fd;
}

// fsync of `dir` itself, so that a rename into it is on disk.  Errors are ignored (some file
// systems cannot sync a folder): the rename itself has happened.
inline void sync_folder(const std::filesystem::path& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

}  // namespace pdw
