#include "io/input_file.hpp"

#include <fstream>
#include <set>
#include <vector>

namespace pdw::io {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string mebibytes(std::size_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }

// Checks, while nlohmann's (iterative) parser reads, the depth and that no object repeats a key:
// nlohmann would keep the last value silently.
class Checker {
 public:
  bool operator()(int depth, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        if (depth >= kMaxJsonDepth)
          throw InputError("nested deeper than " + std::to_string(kMaxJsonDepth) + " levels (arrays and objects inside each other)");
        scopes_.push_back({event == json::parse_event_t::object_start, {}, {}});
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        scopes_.pop_back();
        break;
      case json::parse_event_t::key: {
        Scope& object = scopes_.back();
        object.key = parsed.get<std::string>();
        if (!object.keys.insert(object.key).second) throw InputError("duplicate key '" + path() + "'");
        break;
      }
      case json::parse_event_t::value:
        break;
    }
    return true;
  }

 private:
  struct Scope {
    bool object;
    std::set<std::string> keys;
    std::string key;  // the key whose value is being read
  };
  // "genes.theta", "population[].genes" (array elements are not numbered).
  std::string path() const {
    std::string p;
    for (const Scope& s : scopes_) p += s.object ? (p.empty() ? "" : ".") + s.key : "[]";
    return p;
  }
  std::vector<Scope> scopes_;
};

}  // namespace

std::string read_input_file(const fs::path& path, std::size_t max_bytes, std::string_view format) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError("is a folder, expected a file");
  const auto too_large = [&] {
    return InputError("is larger than " + mebibytes(max_bytes) + " (the most a " + std::string(format) + " may have)");
  };
  if (fs::is_regular_file(path, ec) && fs::file_size(path, ec) > max_bytes && !ec) throw too_large();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot be opened");
  // Read in chunks up to the limit: a pipe or a device has no size to check beforehand.
  std::string text;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes) throw too_large();
  }
  if (in.bad()) throw InputError("cannot be read");
  return text;
}

json parse_json_input(std::string_view text) {
  // The JSON parser stops at a NUL byte as at the end of the input, so `{...}\0garbage` would
  // read as valid; JSON text holds no NUL (RFC 8259: control characters only escaped).
  if (const auto nul = text.find('\0'); nul != std::string_view::npos)
    throw InputError("not valid JSON: a NUL byte at offset " + std::to_string(nul) + " (JSON is text)");
  try {
    return json::parse(text, Checker{});
  } catch (const InputError&) {
    throw;
  } catch (const json::exception& e) {
    throw InputError(std::string("not valid JSON: ") + e.what());
  }
}

}  // namespace pdw::io
