#include "commands/basin.hpp"

#include "commands/failure.hpp"
#include "io/basin_files.hpp"
#include "io/output_schema.hpp"
#include "io/slope_range.hpp"
#include "commands/walker_input.hpp"

namespace pdw::commands {
namespace {

std::vector<double> grid(const std::string& name, const std::string& text) {
  try {
    return io::parse_slope_range(text, 10000, {"value", "values"}).slopes;
  } catch (const io::SlopeRangeError& e) {
    bad_request("pdw basin: " + field(name) + " " + e.what());
  }
}

}  // namespace

BasinResult basin(const BasinRequest& r, const Note& note) {
  // The grid first, its size with it: a grid too large to hold is refused before any work.
  const std::vector<double> thetas = grid("theta", r.theta), pushes = grid("push", r.push);
  if (const auto problem = evolve::basin_grid_problem(thetas.size(), pushes.size()))
    bad_request("pdw basin: " + field("theta") + " x " + field("push") + ": " + *problem);
  // A gene walker in the exact model unless --model ode: the basin's default since it was written.
  const auto model = open_model(r.walker, {.model = r.model, .gene_walker = "kneed", .sim = r.settings.sim}, note);
  const std::optional<Walker> walker = model->genes();
  if (!walker)
    bad_request("pdw basin: " + r.walker.file + " is a " + model->name() + " walker: the basin's grid varies a gene walker's start "
                "(its theta gene and initial push, section 4), which this model does not have; pdw basin takes gene walkers");
  BasinResult result;
  evolve::BasinSettings& s = result.settings = r.settings;
  s.model = model->name() == "ode_walker" ? evolve::BasinModel::ode : evolve::BasinModel::exact;
  result.model = s.model == evolve::BasinModel::ode ? "ode" : "kneed";
  s.thetas = thetas;
  s.pushes = pushes;
  try {
    result.basin = evolve::measure_basin(*walker, s);
  } catch (const std::runtime_error& e) {
    unsuccessful("pdw basin: " + r.walker.file + ": " + e.what());
  }
  result.summary = io::basin_summary(result.basin);
  if (!r.out.empty()) {
    const nlohmann::json source{{"walker_file", r.walker.file}, {"theta", r.theta}, {"push", r.push}, {"dt", s.sim.dt},
                                {"coulomb_friction", s.sim.coulomb_friction}};
    io::write_basin_files(r.out, result.basin, s, source);
    namespace file = io::schema::file;
    result.written = {r.out / file::basin_csv, r.out / file::basin_json};
  }
  return result;
}

}  // namespace pdw::commands
