#pragma once
// The whole of a file a test wrote, as text (empty when the file cannot be opened).
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace pdw_test {

inline std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace pdw_test
