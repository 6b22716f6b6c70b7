#include "commands/pareto.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "commands/failure.hpp"
#include "commands/pareto_files.hpp"
#include "core/number_text.hpp"
#include "io/certificate_json.hpp"
#include "io/output_schema.hpp"
#include "io/walker_file.hpp"
#include "render/plot/gnuplot_runner.hpp"
#include "render/plot/pareto_figure.hpp"

namespace pdw::commands {
namespace {

std::string cost_words(search::Cost cost) {
  return cost == search::Cost::lowest_slope ? "cost of transport at the lowest stable slope"
                                            : "cost of transport at the slope";
}

std::string front_name(std::size_t rank) {
  char name[32];
  std::snprintf(name, sizeof name, "front-%02zu.json", rank);
  return name;
}

std::string point_line(const search::MassPoint& p) {
  std::string line = "cost " + significant_text(p.objectives[0], 5) + ", max |λ| " + significant_text(p.max_multiplier, 3) +
                     ", period " + std::to_string(p.period) + ", cost at the slope " + significant_text(p.cost_of_transport, 6);
  if (std::isfinite(p.lowest_slope)) line += ", stable down to slope " + significant_text(p.lowest_slope, 4);
  return line + ", thigh share " + significant_text(p.mass.thigh_share, 3) + ", leg centre of mass " +
         significant_text(p.mass.leg_com, 3) + " leg lengths below the hip";
}

void write_outputs(const ParetoRequest& r, ParetoResult& result, const Note& note) {
  const auto& s = result.settings;
  const auto& ev = result.search.evaluations;
  nlohmann::json front = nlohmann::json::array();
  for (std::size_t rank = 0; rank < result.search.front.size(); ++rank) {
    const search::MassPoint& p = ev[result.search.front[rank]];
    nlohmann::json j = mass_point_json(p, s);
    j["index"] = result.search.front[rank];
    j["walker_file"] = "walkers/" + front_name(rank);
    front.push_back(j);
    const nlohmann::json provenance{{"made_by", "pdw pareto"},
                                    {"seed", s.seed},
                                    {"front_rank", rank},
                                    {"settings", mass_pareto_settings_json(s)}};
    io::save_walker_file(r.out / "walkers" / front_name(rank), search::walker_of(p.genome, s), s.theta_max, provenance,
                         mass_point_json(p, s));
  }
  nlohmann::json certificates = nlohmann::json::array();
  for (std::size_t i = 0; i < result.certificates.size(); ++i)
    certificates.push_back({{"index", result.ends[i]}, {"certificate", io::certificate_summary_json(result.certificates[i])},
                            {"verdict", result.certificates[i].verdict_line()}});
  std::size_t feasible = 0;
  for (const auto& p : ev) feasible += p.feasible ? 1 : 0;
  const nlohmann::json json{{"settings", mass_pareto_settings_json(s)},
                            {"start_from", r.start_from},
                            {"objectives", {cost_words(s.cost), "max |multiplier| at the slope"}},
                            {"evaluations", ev.size()},
                            {"feasible", feasible},
                            {"generations", result.search.generations},
                            {"front", front},
                            {"end_point_certificates", certificates}};
  write_pareto_files(r.out, result.search, s, json);
  result.written = {r.out / io::schema::file::pareto_csv, r.out / io::schema::file::evaluations_csv,
                    r.out / io::schema::file::pareto_json, r.out / "walkers"};
  if (!r.plot || result.search.front.empty()) return;
  plot::ParetoData d{cost_words(s.cost), "max |λ| at slope " + significant_text(s.slope, 4), {}, {}, {}, {}};
  for (const auto& p : ev)
    if (p.feasible) d.x.push_back(p.objectives[0]), d.y.push_back(p.objectives[1]);
  for (std::size_t i : result.search.front) d.front_x.push_back(ev[i].objectives[0]), d.front_y.push_back(ev[i].objectives[1]);
  try {
    const auto drawn = plot::draw_figure(plot::pareto_figure("pareto", d, {}), r.out / "figures");
    result.written.push_back(drawn.script);
    for (const auto& image : drawn.images) result.written.push_back(image);
  } catch (const plot::GnuplotError& e) {
    say(note, std::string("the figure was not drawn: ") + e.what());
  }
}

}  // namespace

ParetoResult pareto(const ParetoRequest& r, const Note& note) {
  ParetoResult result;
  result.settings = r.settings;
  try {
    result.settings.cost = search::parse_cost(r.cost);
    search::check(result.settings);
  } catch (const std::invalid_argument& e) {
    bad_request(std::string("pdw pareto: ") + e.what());
  }
  for (const std::string& file : r.start_from) {
    try {
      result.settings.start_from.push_back(io::load_walker_file(file, true).walker);
    } catch (const std::exception& e) {
      bad_request("pdw pareto: start_from " + file + ": " + e.what() + " (expected a gene walker file)");
    }
  }
  const auto& s = result.settings;
  say(note, "NSGA-II: population " + std::to_string(s.population) + ", " + std::to_string(s.generations) +
                " generations, seed " + std::to_string(s.seed) + ", slope " + significant_text(s.slope, 6) + ", objectives: " +
                cost_words(s.cost) + ", max |λ|");
  result.search = search::mass_pareto(s, [&](int generation, std::size_t evaluations) {
    say(note, "generation " + std::to_string(generation) + ": " + std::to_string(evaluations) + " evaluations");
  });
  const auto& front = result.search.front;
  if (front.empty()) {
    if (!r.out.empty()) write_outputs(r, result, note);  // evaluations.csv says why each failed
    unsuccessful("pdw pareto: none of the " + std::to_string(result.search.evaluations.size()) +
                 " genomes evaluated walks onto a stable gait at slope " + significant_text(s.slope, 6) +
                 " (more generations, a larger population, walkers to start from or a push may find one)");
  }
  result.ends = {front.front()};
  if (front.back() != front.front()) result.ends.push_back(front.back());
  result.summary.push_back(std::to_string(front.size()) + " walkers on the front of " +
                           std::to_string(result.search.evaluations.size()) + " evaluations");
  for (std::size_t e : result.ends) {
    const search::MassPoint& p = result.search.evaluations[e];
    result.summary.push_back((e == front.front() ? "lowest cost: " : "lowest max |λ|: ") + point_line(p));
    if (!r.certify) continue;
    say(note, "certifying the end point " + std::to_string(e) + " (two models, 15-30 s)");
    result.certificates.push_back(evolve::certify_walker(search::walker_of(p.genome, s)));
    result.summary.push_back("  " + result.certificates.back().verdict_line());
  }
  if (!r.out.empty()) write_outputs(r, result, note);
  return result;
}

}  // namespace pdw::commands
