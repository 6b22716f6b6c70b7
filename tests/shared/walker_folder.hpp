#pragma once
// The folder of the shipped walker files, assets/walkers/ (with its trailing slash).
#include <string>

namespace pdw_test {

inline const std::string shipped_walkers_dir = std::string(PDW_SOURCE_ROOT) + "/assets/walkers/";

}  // namespace pdw_test
