#pragma once
// What `pdw run` makes after it evolves, kept apart from what earlier commands left in its folder.
// A run into a folder that already held an analysis, a walk, figures or a video of another walker
// used to show them as its own (report.html embedded every figures/*.svg present, and an old
// gait.mp4 under --no-video).  So before its first stage a run removes those files, and at its end
// it lists what it made in manifest.json: the report shows the files of that list and nothing else.

#include <filesystem>
#include <string>
#include <vector>

namespace pdw::io {

inline constexpr char run_manifest_json[] = "manifest.json";
inline constexpr char figures_folder[] = "figures";  // pdw plot's, in the folder it plots

// Removes from `dir` the files a run writes after evolving, and the other outputs its figures
// would be drawn from, as earlier commands left them: gait.json, return_map.csv, certificate.json,
// summary.json, trajectory.csv, events.csv, sweep.json, sweep.csv, gait.mp4, filmstrip.png,
// report.md, report.html, manifest.json and the figures pdw plot draws in figures/ (.png, .svg,
// .gp, .dat).  The evolution's files stay (a fresh run over an old one is io::RunFolder's to
// refuse or clear).  Returns what it removed, relative to `dir`, for the run to say.
std::vector<std::string> remove_earlier_outputs(const std::filesystem::path& dir);

// manifest.json in `dir`: {"files": [...]}, each a path relative to `dir`, in the order made.
void write_run_manifest(const std::filesystem::path& dir, const std::vector<std::string>& files);

}  // namespace pdw::io
