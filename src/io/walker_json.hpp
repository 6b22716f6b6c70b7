#pragma once
// The strict reading shared by the walker-file readers (walker_file.cpp, mechanism_file.cpp):
// every error names the file, the key, the value and what was expected.

#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "io/input_file.hpp"
#include "io/walker_file.hpp"

namespace pdw::io::walker_json {

// A value as a message shows it: its JSON, cut short when long (a 1 MB array is not echoed back).
inline std::string shown(const nlohmann::json& v) {
  std::string text = v.dump();
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

[[noreturn]] inline void fail(const std::string& source, const Message& what) {
  throw WalkerFileError("walker file '" + source + "': " + what);
}

// The file's text through the limits every user file passes (input_file.hpp).
inline std::string read_text(const std::filesystem::path& path) {
  try {
    return read_input_file(path, kMaxWalkerFileBytes, "walker file");
  } catch (const InputError& e) {
    fail(path.string(), e.what());
  }
}

// The text as JSON: well formed, not too deep, no key twice.
inline nlohmann::json parse_document(const std::string& text, const std::string& source) {
  try {
    return parse_json_input(text);
  } catch (const InputError& e) {
    fail(source, e.what());
  }
}

inline void reject_unknown_keys(const nlohmann::json& object, const std::set<std::string>& known,
                                const std::string& source, const std::string& where) {
  for (const auto& [key, value] : object.items()) {
    if (!known.count(key)) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      fail(source, "unknown key '" + where + key + "' (expected one of: " + list + ")");
    }
  }
}

inline double number(const nlohmann::json& object, const std::string& key, const std::string& source,
                     const std::string& where) {
  if (!object.contains(key)) fail(source, "missing key '" + where + key + "' (a number)");
  const nlohmann::json& v = object.at(key);
  if (!v.is_number()) fail(source, "'" + where + key + "' is " + shown(v) + ", expected a number");
  return v.get<double>();
}

inline const nlohmann::json& object(const nlohmann::json& parent, const std::string& key, const std::string& source,
                                    const std::string& where, const std::string& what) {
  if (!parent.contains(key)) fail(source, "missing object '" + where + key + "' (" + what + ")");
  const nlohmann::json& v = parent.at(key);
  if (!v.is_object()) fail(source, "'" + where + key + "' is " + shown(v) + ", expected an object (" + what + ")");
  return v;
}

}  // namespace pdw::io::walker_json
