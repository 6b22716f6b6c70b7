#pragma once
// A walker file of assets/walkers, by its name there ("slope0.05-push.json",
// "counterexamples/paper-table1.json"), as the tests of the libraries load it.
#include <string>

#include "io/walker_file.hpp"

namespace pdw_test {

inline pdw::Walker load_shipped_walker(const std::string& file, bool allow_out_of_range = false) {
  return pdw::io::load_walker_file(std::string(PDW_SOURCE_ROOT) + "/assets/walkers/" + file, allow_out_of_range).walker;
}

}  // namespace pdw_test
