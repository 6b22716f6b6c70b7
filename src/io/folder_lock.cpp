#include "io/folder_lock.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <map>
#include <mutex>
#include <sys/file.h>
#include <unistd.h>

namespace pdw::io {
namespace {

namespace fs = std::filesystem;

// The folders this process holds: canonical path -> {lock file descriptor, holders, process}.
// A child forked without exec inherits the map but not the right to the lock: `pid` tells.
struct Held {
  int fd = -1;
  int holders = 0;
  pid_t pid = 0;
};
std::mutex held_mutex;
std::map<std::string, Held>& held() {
  static std::map<std::string, Held> folders;
  return folders;
}

std::string holder_pid(int fd) {
  char text[32] = {};
  const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
  std::string pid(text, n > 0 ? static_cast<std::size_t>(n) : 0);
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid.empty() ? "(unknown)" : pid;
}

}  // namespace

FolderLock::FolderLock(const fs::path& dir) {
  fs::create_directories(dir);
  key_ = fs::canonical(dir).string();
  const std::lock_guard<std::mutex> guard(held_mutex);
  Held& h = held()[key_];
  if (h.holders > 0 && h.pid == ::getpid()) {
    ++h.holders;
    return;
  }
  const fs::path lock = dir / folder_lock_name;
  // O_NOFOLLOW: a link planted under the lock's name is not followed to a file elsewhere.
  const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) {
    const std::string reason = std::strerror(errno);
    held().erase(key_);
    throw std::runtime_error("cannot lock '" + dir.string() + "': " + lock.string() + ": " + reason);
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    const std::string pid = holder_pid(fd);
    ::close(fd);
    held().erase(key_);
    if (error == EWOULDBLOCK)
      throw FolderInUse("'" + dir.string() + "' is in use by pid " + pid + " (lock " + lock.string() + ")");
    throw std::runtime_error("cannot lock '" + dir.string() + "': " + lock.string() + ": " + std::strerror(error));
  }
  // Without the pid the lock holds all the same; only a second run's message would lack it.
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd, 0) == 0) (void)!::pwrite(fd, pid.data(), pid.size(), 0);
  h = {fd, 1, ::getpid()};
}

FolderLock::~FolderLock() {
  const std::lock_guard<std::mutex> guard(held_mutex);
  const auto it = held().find(key_);
  if (it == held().end() || --it->second.holders > 0) return;
  ::close(it->second.fd);  // releases the flock; the file stays (removing it would race a new holder)
  held().erase(it);
}

}  // namespace pdw::io
