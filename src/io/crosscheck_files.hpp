#pragma once
// The files of `pdw crosscheck` (evolve/crosscheck.hpp): crosscheck.json (every figure, the
// settings echoed), crosscheck.csv (one row per walker and time step) and the table the command
// prints.  Relative differences and orders as the library defines them; unknown numbers are null
// in JSON and empty in CSV.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "evolve/crosscheck.hpp"

namespace pdw::io {

struct NamedCrosscheck {
  std::string walker;  // the walker file as given
  evolve::WalkerCrosscheck result;
};

nlohmann::json crosscheck_json(const std::vector<NamedCrosscheck>& walkers, const evolve::CrosscheckSettings& settings);
std::string crosscheck_csv(const std::vector<NamedCrosscheck>& walkers);
// For a reader: per walker, the exact model's figures, then one line per time step with the
// relative differences and the largest multipliers, then the orders.
std::string crosscheck_table(const std::vector<NamedCrosscheck>& walkers);

// crosscheck.json and crosscheck.csv into `dir` (created), each written atomically.
void write_crosscheck_files(const std::filesystem::path& dir, const std::vector<NamedCrosscheck>& walkers,
                            const evolve::CrosscheckSettings& settings);

}  // namespace pdw::io
