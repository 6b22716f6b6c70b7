#include "commands/pareto_files.hpp"

#include <cmath>
#include <numeric>
#include <sstream>

#include "core/number_text.hpp"
#include "io/atomic_file.hpp"
#include "io/folder_lock.hpp"
#include "io/json_numbers.hpp"
#include "io/output_schema.hpp"
#include "io/walker_file.hpp"

namespace pdw::commands {
namespace {

std::string cell(double v) { return std::isfinite(v) ? exact_text(v) : ""; }

// A failure in one CSV cell: no commas or quotes to escape.
std::string csv_words(std::string text) {
  for (char& c : text)
    if (c == ',' || c == '"' || c == '\n') c = ';';
  return text;
}

std::vector<std::string> genome_names(const search::MassParetoSettings& s) {
  std::vector<std::string> names;
  for (const GeneInfo& g : gene_table) names.emplace_back(g.name);
  if (s.push_max > 0.0) names.emplace_back(push_gene.name);
  return names;
}

}  // namespace

std::string mass_points_csv(const std::vector<search::MassPoint>& points, const std::vector<std::size_t>& rows,
                            const search::MassParetoSettings& settings) {
  std::ostringstream s;
  s << "index,feasible,objective_cost,objective_max_multiplier,period,max_multiplier,cost_of_transport,speed,lowest_slope,"
       "lowest_cost_of_transport,steps,total_mass,thigh_mass,shank_mass,thigh_share,leg_com,leg_length";
  for (const std::string& n : genome_names(settings)) s << "," << n;
  s << ",failure\n";
  for (std::size_t i : rows) {
    const search::MassPoint& p = points[i];
    s << i << "," << (p.feasible ? 1 : 0) << "," << cell(p.objectives[0]) << "," << cell(p.objectives[1]) << "," << p.period
      << "," << cell(p.max_multiplier) << "," << cell(p.cost_of_transport) << "," << cell(p.speed) << ","
      << cell(p.lowest_slope) << "," << cell(p.lowest_cost_of_transport) << "," << p.steps << "," << cell(p.mass.total_mass)
      << "," << cell(p.mass.thigh_mass) << "," << cell(p.mass.shank_mass) << "," << cell(p.mass.thigh_share) << ","
      << cell(p.mass.leg_com) << "," << cell(p.mass.leg_length);
    for (double g : p.genome) s << "," << exact_text(g);
    s << "," << csv_words(p.failure) << "\n";
  }
  return s.str();
}

nlohmann::json mass_pareto_settings_json(const search::MassParetoSettings& s) {
  return {{"slope", s.slope},
          {"gravity", s.gravity},
          {"theta_max", s.theta_max},
          {"push_max", s.push_max},
          {"walk_steps", s.walk_steps},
          {"max_period", s.max_period},
          {"settle_tolerance", s.settle_tolerance},
          {"cost", search::to_string(s.cost)},
          {"low_end", {{"step", s.low_end.step}, {"tolerance", s.low_end.tolerance}, {"floor", s.low_end.floor}}},
          {"population", s.population},
          {"generations", s.generations},
          {"seed", s.seed},
          {"algorithm", "pagmo2 nsga2 (cr 0.95, eta_c 10, m 0.01, eta_m 50)"},
          {"model", "exact (src/kneed)"}};
}

nlohmann::json mass_point_json(const search::MassPoint& p, const search::MassParetoSettings& settings) {
  nlohmann::json genes;
  const auto names = genome_names(settings);
  for (std::size_t i = 0; i < names.size() && i < p.genome.size(); ++i) genes[names[i]] = p.genome[i];
  return {{"objectives", {io::json_number(p.objectives[0]), io::json_number(p.objectives[1])}},
          {"period", p.period},
          {"max_multiplier", io::json_number(p.max_multiplier)},
          {"cost_of_transport", io::json_number(p.cost_of_transport)},
          {"speed", io::json_number(p.speed)},
          {"lowest_slope", io::json_number(p.lowest_slope)},
          {"lowest_cost_of_transport", io::json_number(p.lowest_cost_of_transport)},
          {"mass",
           {{"total", io::json_number(p.mass.total_mass)},
            {"thigh", io::json_number(p.mass.thigh_mass)},
            {"shank", io::json_number(p.mass.shank_mass)},
            {"thigh_share", io::json_number(p.mass.thigh_share)},
            {"leg_com", io::json_number(p.mass.leg_com)},
            {"leg_length", io::json_number(p.mass.leg_length)}}},
          {"genes", genes}};
}

void write_pareto_files(const std::filesystem::path& dir, const search::MassParetoResult& r,
                        const search::MassParetoSettings& settings, const nlohmann::json& json) {
  const io::FolderLock lock(dir);  // creates dir; one pdw at a time writes it
  std::vector<std::size_t> all(r.evaluations.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  io::write_file_atomically(dir / io::schema::file::pareto_csv, mass_points_csv(r.evaluations, r.front, settings));
  io::write_file_atomically(dir / io::schema::file::evaluations_csv, mass_points_csv(r.evaluations, all, settings));
  io::write_file_atomically(dir / io::schema::file::pareto_json, json.dump(2) + "\n");
}

}  // namespace pdw::commands
