#pragma once
// `pdw crosscheck` as a function: the ODE walker of each walker file against the exact model of
// the same walker (evolve/crosscheck.hpp), the table, and crosscheck.json and crosscheck.csv when
// a folder is given.

#include <filesystem>
#include <string>
#include <vector>

#include "commands/request.hpp"
#include "evolve/crosscheck.hpp"
#include "io/crosscheck_files.hpp"

namespace pdw::commands {

struct CrosscheckRequest {
  std::vector<std::string> walkers;  // gene walker files
  bool allow_out_of_range = false;
  evolve::CrosscheckSettings settings = evolve::default_crosscheck_settings();
  std::filesystem::path out;         // folder for the two files; empty: none
};

struct CrosscheckResult {
  std::vector<io::NamedCrosscheck> walkers;
  std::string table;                 // one row per walker and time step
  std::vector<std::filesystem::path> written;  // crosscheck.json, crosscheck.csv (with out)
};

// Every file is read before any work, so a bad one fails first.  Notes each walker's warnings and
// its name before its crosscheck.  Failure::bad_request for bad time steps (naming --dts) or a
// walker the exact model cannot take (naming the file).
CrosscheckResult crosscheck(const CrosscheckRequest& request, const Note& note = {});

}  // namespace pdw::commands
