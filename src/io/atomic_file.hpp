#pragma once
// Files that are never seen half-written: content goes to a temporary file beside the target,
// is flushed, then renamed over it, and the folder is flushed so the rename survives a crash.  A
// run killed at any point leaves the old file or the new one.  The temporary is created anew
// (O_CREAT | O_EXCL | O_NOFOLLOW): a file or a link already under its name is removed first, never
// written through, so a link planted in a shared folder cannot redirect the write elsewhere.

#include <filesystem>
#include <string_view>

namespace pdw::io {

// Throws std::runtime_error naming the path when the file cannot be written.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

// The temporary name write_file_atomically uses for `path` (same folder, so rename is atomic):
// ".NAME.tmp<PID>".
std::filesystem::path temporary_path_for(const std::filesystem::path& path);

// Removes the temporaries that earlier, killed pdw processes left in `dir`: ".NAME.tmp<PID>"
// (write_file_atomically) and ".NAME.partial-<PID>" (the video's) whose PID is no running
// process.  Returns how many it removed.
int remove_stale_temporaries(const std::filesystem::path& dir);

}  // namespace pdw::io
