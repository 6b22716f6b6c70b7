#pragma once
// Where the shipped walkers and configs are, found from the running binary (never a path fixed at
// build time, so a copied or second checkout's pdw uses its own): the nearest folder above the
// binary that is an install prefix (PREFIX/bin/pdw -> PREFIX/share/pdw) or a source tree
// (SRC/build/pdw -> SRC/assets).

#include <filesystem>
#include <optional>
#include <string>

namespace pdw::io {

// The folder holding configs/ and walkers/, or nothing when no folder above the binary has them.
std::optional<std::filesystem::path> assets_dir();

// For --help and --version: "assets: /path", or where pdw looked.
std::string assets_note();

}  // namespace pdw::io
