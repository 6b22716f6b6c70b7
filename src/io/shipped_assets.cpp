#include "io/shipped_assets.hpp"

#include <system_error>

namespace pdw::io {
namespace fs = std::filesystem;
namespace {

fs::path binary_dir() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::path{} : exe.parent_path();
}

bool has_configs(const fs::path& dir) {
  std::error_code error;
  return fs::is_directory(dir / "configs", error) && fs::is_directory(dir / "walkers", error);
}

}  // namespace

std::optional<fs::path> assets_dir() {
  const fs::path start = binary_dir();
  for (fs::path d = start; !d.empty(); d = d.parent_path()) {
    if (has_configs(d / "share" / "pdw")) return d / "share" / "pdw";
    std::error_code error;
    if (has_configs(d / "assets") && fs::exists(d / "CMakeLists.txt", error)) return d / "assets";
    if (d == d.root_path()) break;
  }
  return std::nullopt;
}

std::string assets_note() {
  if (const auto dir = assets_dir()) return "assets: " + dir->string();
  return "assets: not found (no share/pdw or source tree's assets/ above " + binary_dir().string() + ")";
}

}  // namespace pdw::io
