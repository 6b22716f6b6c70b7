#pragma once
// A folder another process writes: a child forked for the purpose holds its io::FolderLock until
// the LockedFolder goes, so a test can check that a command refuses it by that process's pid.
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>

#include "io/folder_lock.hpp"

namespace pdw_test {

class LockedFolder {
 public:
  explicit LockedFolder(const std::filesystem::path& dir) {
    if (::pipe(ready_) != 0 || ::pipe(done_) != 0) throw std::runtime_error("pipe failed");
    pid_ = ::fork();
    if (pid_ == 0) {
      const pdw::io::FolderLock lock(dir);
      char c = 'x';
      (void)!::write(ready_[1], &c, 1);
      (void)!::read(done_[0], &c, 1);
      ::_exit(0);
    }
    char c;
    if (::read(ready_[0], &c, 1) != 1) throw std::runtime_error("the locking child did not start");
  }
  ~LockedFolder() {
    char c = 'x';
    (void)!::write(done_[1], &c, 1);
    ::waitpid(pid_, nullptr, 0);
    for (int fd : {ready_[0], ready_[1], done_[0], done_[1]}) ::close(fd);
  }
  LockedFolder(const LockedFolder&) = delete;
  LockedFolder& operator=(const LockedFolder&) = delete;

  pid_t pid() const { return pid_; }

 private:
  int ready_[2], done_[2];
  pid_t pid_ = -1;
};

}  // namespace pdw_test
