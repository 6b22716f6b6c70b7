#pragma once
// An output folder written by one pdw at a time.  Two runs into one folder would leave one run's
// checkpoint beside the other's best.json; so a command that writes a folder holds an exclusive
// flock on DIR/.pdw.lock (which also holds the holder's pid, for the message) while it writes.
// The kernel drops the lock when the process ends, however it ends, so a killed run never
// leaves the folder locked.  Within one process the lock is reentrant: `pdw run` holds its
// folder for the whole pipeline and the writers it calls lock it again at no cost.

#include <filesystem>
#include <stdexcept>
#include <string>

namespace pdw::io {

// "DIR is in use by pid N (lock DIR/.pdw.lock)".
struct FolderInUse : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline constexpr char folder_lock_name[] = ".pdw.lock";

class FolderLock {
 public:
  // Creates `dir` when missing and locks it; throws FolderInUse when another process holds it,
  // std::runtime_error naming the lock file when it cannot be made (an unwritable folder).
  explicit FolderLock(const std::filesystem::path& dir);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  std::string key_;  // the folder's canonical path
};

}  // namespace pdw::io
