#include "io/atomic_file.hpp"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <regex>
#include <stdexcept>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

#include "core/exclusive_file.hpp"

namespace pdw::io {

namespace fs = std::filesystem;

fs::path temporary_path_for(const fs::path& path) {
  auto name = path.filename().string();
  return path.parent_path() / ("." + name + ".tmp" + std::to_string(::getpid()));
}

void write_file_atomically(const fs::path& path, std::string_view content) {
  const auto tmp = temporary_path_for(path);
  int fd = -1;
  auto fail = [&](const std::string& what) {
    const std::string reason = std::strerror(errno);
    if (fd >= 0) ::close(fd);
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot write '" + path.string() + "': " + what + ": " + reason);
  };
  if (!path.parent_path().empty()) {
    std::error_code ec;
    fs::create_directories(path.parent_path(), ec);
  }
  try {
    fd = create_exclusively(tmp);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("cannot write '" + path.string() + "': " + e.what());
  }
  for (std::size_t done = 0; done < content.size();) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("write");
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) fail("flush");
  const int closed = ::close(fd);
  fd = -1;
  if (closed != 0) fail("close");
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("rename");
  sync_folder(path.parent_path());
}

int remove_stale_temporaries(const fs::path& dir) {
  static const std::regex temporary(R"(^\..+\.(tmp|partial-)([0-9]+)$)");
  int removed = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    std::smatch m;
    if (!std::regex_match(name, m, temporary) || m[2].length() > 9) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(m[2]));
    if (pid == ::getpid() || pid <= 0 || ::kill(pid, 0) == 0 || errno != ESRCH) continue;  // running, or not ours to judge
    if (!entry.is_symlink(ec) && !entry.is_regular_file(ec)) continue;
    if (fs::remove(entry.path(), ec)) ++removed;
  }
  return removed;
}

}  // namespace pdw::io
