#pragma once
// What every reader of a user's file goes through before its own checks: the file is a file (not a
// folder), no larger than its format allows, and, for JSON, well formed, no deeper than
// kMaxJsonDepth levels and without a key given twice in one object.  Limits keep a hostile or
// mistaken input (a 10^6-deep array, /dev/zero given as a walker) from exhausting the stack or the
// memory: it gets a message instead.  Messages name no file; the caller's own error puts its
// "walker file 'F': " (etc.) in front.

#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>

namespace pdw::io {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Arrays and objects inside each other; pdw's own files nest at most 6 deep.
inline constexpr int kMaxJsonDepth = 64;

// Walker files and configs are a few kB; a checkpoint of the largest population (100,000) with a
// long history is some 100 MB.
inline constexpr std::size_t kMaxWalkerFileBytes = std::size_t{16} << 20;
inline constexpr std::size_t kMaxConfigBytes = std::size_t{16} << 20;
inline constexpr std::size_t kMaxCheckpointBytes = std::size_t{1} << 30;

// The whole content of `path`.  Throws InputError "cannot be opened", "is a folder, expected a
// file", "is larger than N MiB (the most a FORMAT may have)".  `format` names the kind of file
// ("walker file") in the size message.
std::string read_input_file(const std::filesystem::path& path, std::size_t max_bytes, std::string_view format);

// Parses `text` as JSON, all of it: anything after the value but whitespace, a NUL byte too, is
// refused.  Throws InputError "not valid JSON: ...", "nested deeper than 64 levels" or
// "duplicate key 'genes.theta'".
nlohmann::json parse_json_input(std::string_view text);

}  // namespace pdw::io
