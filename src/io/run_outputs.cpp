#include "io/run_outputs.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "io/atomic_file.hpp"
#include "io/folder_lock.hpp"
#include "io/output_schema.hpp"

namespace pdw::io {
namespace fs = std::filesystem;

std::vector<std::string> remove_earlier_outputs(const fs::path& dir) {
  namespace file = schema::file;
  const FolderLock lock(dir);  // creates dir; one pdw at a time writes it
  std::vector<std::string> removed;
  const auto remove = [&](const fs::path& relative) {
    std::error_code ec;
    const auto type = fs::symlink_status(dir / relative, ec).type();
    if ((type == fs::file_type::regular || type == fs::file_type::symlink) && fs::remove(dir / relative, ec))
      removed.push_back(relative.string());
  };
  for (const char* name : {file::gait_json, file::return_map_csv, file::certificate_json, file::summary_json, file::trajectory_csv,
                           file::events_csv, file::sweep_json, file::sweep_csv, file::gait_mp4, file::filmstrip_png, file::report_md,
                           file::report_html, run_manifest_json})
    remove(name);
  std::error_code ec;
  std::vector<fs::path> figures;
  for (const auto& entry : fs::directory_iterator(dir / figures_folder, ec)) {
    const auto ext = entry.path().extension();
    if (ext == ".png" || ext == ".svg" || ext == ".gp" || ext == ".dat") figures.push_back(entry.path().filename());
  }
  std::sort(figures.begin(), figures.end());
  for (const auto& f : figures) remove(fs::path(figures_folder) / f);
  return removed;
}

void write_run_manifest(const fs::path& dir, const std::vector<std::string>& files) {
  const FolderLock lock(dir);
  write_file_atomically(dir / run_manifest_json, nlohmann::json{{"files", files}}.dump(2) + "\n");
}

}  // namespace pdw::io
