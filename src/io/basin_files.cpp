#include "io/basin_files.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/number_text.hpp"
#include "io/atomic_file.hpp"
#include "io/folder_lock.hpp"
#include "io/json_numbers.hpp"
#include "io/output_schema.hpp"

namespace pdw::io {
namespace {

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) { lo = std::min(lo, v), hi = std::max(hi, v); }
  bool empty() const { return lo > hi; }
};

struct Counts {
  int converged = 0, other_gait = 0, fell = 0;
  Range theta, push;
};

Counts count(const evolve::Basin& b) {
  Counts c;
  for (const auto& cell : b.cells) {
    if (cell.outcome == evolve::BasinOutcome::converged) {
      ++c.converged;
      c.theta.add(cell.theta);
      c.push.add(cell.push);
    } else if (cell.outcome == evolve::BasinOutcome::other_gait) {
      ++c.other_gait;
    } else {
      ++c.fell;
    }
  }
  return c;
}

nlohmann::json range_json(const Range& r) { return r.empty() ? nlohmann::json(nullptr) : nlohmann::json{r.lo, r.hi}; }

}  // namespace

std::string basin_csv(const evolve::Basin& b) {
  std::ostringstream s;
  s << "theta,push,outcome,steps,distance\n";
  for (const auto& c : b.cells)
    s << exact_text(c.theta) << "," << exact_text(c.push) << "," << to_string(c.outcome) << "," << c.steps << ","
      << (std::isfinite(c.distance) ? exact_text(c.distance) : "") << "\n";
  return s.str();
}

nlohmann::json basin_json(const evolve::Basin& b, const evolve::BasinSettings& s, const nlohmann::json& source) {
  const Counts c = count(b);
  nlohmann::json orbit = nlohmann::json::array();
  for (const auto& x : b.orbit) orbit.push_back(json_vector(x));
  return {{"source", source},
          {"model", s.model == evolve::BasinModel::exact ? "kneed" : "ode"},
          {"steps", s.steps},
          {"tolerance", s.tolerance},
          {"thetas", s.thetas},
          {"pushes", s.pushes},
          {"orbit", {{"period", b.period}, {"states", orbit}, {"max_multiplier", json_number(b.max_multiplier)}}},
          {"counts", {{"converged", c.converged}, {"other_gait", c.other_gait}, {"fell", c.fell}}},
          {"converged_theta", range_json(c.theta)},
          {"converged_push", range_json(c.push)}};
}

std::string basin_summary(const evolve::Basin& b) {
  const Counts c = count(b);
  std::ostringstream s;
  s << "orbit: period " << b.period << ", max |λ| " << significant_text(b.max_multiplier, 3) << "; " << b.cells.size()
    << " starts: " << c.converged << " converged, " << c.other_gait << " another gait, " << c.fell << " fell";
  if (!c.theta.empty())
    s << "; converged for theta " << significant_text(c.theta.lo, 4) << "-" << significant_text(c.theta.hi, 4) << ", push "
      << significant_text(c.push.lo, 4) << "-" << significant_text(c.push.hi, 4) << " (bounding box of the converged cells)";
  return s.str();
}

void write_basin_files(const std::filesystem::path& dir, const evolve::Basin& basin, const evolve::BasinSettings& settings,
                       const nlohmann::json& source) {
  const FolderLock lock(dir);  // creates dir; one pdw at a time writes it
  write_file_atomically(dir / schema::file::basin_csv, basin_csv(basin));
  write_file_atomically(dir / schema::file::basin_json, basin_json(basin, settings, source).dump(2) + "\n");
}

}  // namespace pdw::io
