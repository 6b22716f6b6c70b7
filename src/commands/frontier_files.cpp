#include "commands/frontier_files.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/walker_file.hpp"
#include "model/walker_genes.hpp"

namespace pdw::commands {
namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
double number_of(const nlohmann::json& j) { return j.is_null() ? std::numeric_limits<double>::quiet_NaN() : j.get<double>(); }

std::string csv_number(double v) {
  if (!std::isfinite(v)) return "";
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

nlohmann::json gait_json(const search::GaitAtSlope& g) {
  return {{"slope", g.slope},
          {"reached", g.reached},
          {"steps", g.steps},
          {"period", g.period},
          {"max_multiplier", number(g.max_multiplier)},
          {"end_distance", number(g.end_distance)},
          {"cost_of_transport", number(g.cost_of_transport)},
          {"failure", g.failure}};
}

search::GaitAtSlope gait_of(const nlohmann::json& j) {
  search::GaitAtSlope g;
  g.slope = j.at("slope").get<double>();
  g.reached = j.at("reached").get<bool>();
  g.steps = j.at("steps").get<int>();
  g.period = j.at("period").get<int>();
  g.max_multiplier = number_of(j.at("max_multiplier"));
  g.end_distance = number_of(j.at("end_distance"));
  g.cost_of_transport = number_of(j.at("cost_of_transport"));
  g.failure = j.at("failure").get<std::string>();
  return g;
}

}  // namespace

nlohmann::json search_settings_json(const search::SearchSettings& s) {
  const auto& o = s.objective;
  nlohmann::json seeds = nlohmann::json::array();
  for (const Walker& w : s.seeds) seeds.push_back(io::walker_to_json(w));
  return {{"starts", s.starts},
          {"seed", s.seed},
          {"population", s.population},
          {"generations", s.generations},
          {"sigma", s.sigma},
          {"with_push", s.with_push},
          {"theta_max", s.theta_max},
          {"seed_walkers", seeds},
          {"seed_spread", s.seed_spread},
          {"gravity", s.base.gravity},
          {"stance_knee_latch", s.base.options.stance_knee_latch},
          {"objective",
           {{"slope_min", o.slope_min},
            {"slope_max", o.slope_max},
            {"slope_step", o.slope_step},
            {"misses", o.misses},
            {"bisections", o.bisections},
            {"walk_steps", o.gait.walk_steps},
            {"max_period", o.gait.max_period},
            {"settle_tolerance", o.gait.settle_tolerance},
            {"start_perturbation", o.gait.start_perturbation},
            {"tie_break", search::tie_break}}},
          {"model", "exact (src/kneed)"},
          {"optimiser", "pagmo2 cmaes (force_bounds, one generation per call with memory)"}};
}

nlohmann::json start_json(const search::StartResult& r) {
  nlohmann::json convergence = nlohmann::json::array();
  for (const auto& g : r.convergence) convergence.push_back({g.generation, g.evaluations, g.best_score});
  return {{"format", "pdw-frontier-start/1"},
          {"start", r.start},
          {"seed", r.seed},
          {"genome", r.genome},
          {"score", r.value.score},
          {"reached", r.value.reached},
          {"slopes_tried", r.value.slopes_tried},
          {"top", gait_json(r.value.top)},
          {"evaluations", r.evaluations},
          {"convergence", convergence}};
}

search::StartResult start_from_json(const nlohmann::json& j, const std::string& source) {
  try {
    if (j.at("format") != "pdw-frontier-start/1") throw std::runtime_error("format is not pdw-frontier-start/1");
    search::StartResult r;
    r.start = j.at("start").get<int>();
    r.seed = j.at("seed").get<std::uint64_t>();
    r.genome = j.at("genome").get<std::vector<double>>();
    r.value.score = j.at("score").get<double>();
    r.value.reached = j.at("reached").get<bool>();
    r.value.slopes_tried = j.at("slopes_tried").get<int>();
    r.value.top = gait_of(j.at("top"));
    r.evaluations = j.at("evaluations").get<long long>();
    for (const auto& g : j.at("convergence")) r.convergence.push_back({g.at(0).get<int>(), g.at(1).get<long long>(), g.at(2).get<double>()});
    return r;
  } catch (const std::exception& e) {
    throw std::runtime_error(source + ": not a frontier start: " + e.what());
  }
}

std::filesystem::path start_file(const std::filesystem::path& dir, int start) {
  char name[32];
  std::snprintf(name, sizeof name, "start-%04d.json", start);
  return dir / "starts" / name;
}

void write_start_file(const std::filesystem::path& dir, const search::StartResult& r) {
  std::filesystem::create_directories(dir / "starts");
  io::write_file_atomically(start_file(dir, r.start), start_json(r).dump(1) + "\n");
}

std::vector<search::StartResult> read_start_files(const std::filesystem::path& dir) {
  std::vector<search::StartResult> starts;
  if (!std::filesystem::is_directory(dir / "starts")) return starts;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir / "starts"))
    if (e.path().extension() == ".json" && e.path().filename().string().rfind("start-", 0) == 0) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    std::ifstream in(f);
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(in);
    } catch (const std::exception& e) {
      throw std::runtime_error(f.string() + ": not JSON: " + e.what());
    }
    starts.push_back(start_from_json(j, f.string()));
  }
  return starts;
}

std::string starts_csv(const std::vector<search::StartResult>& starts, const search::SearchSettings& settings) {
  std::ostringstream o;
  o << "start,seed,score,reached,frontier_slope,period,max_multiplier,cost_of_transport,evaluations";
  for (const WalkerGene& g : genome_genes(settings.with_push)) o << ',' << g.info.name;
  o << '\n';
  for (const auto& r : starts) {
    o << r.start << ',' << r.seed << ',' << csv_number(r.value.score) << ',' << (r.value.reached ? 1 : 0) << ','
      << (r.value.reached ? csv_number(r.value.top.slope) : "") << ',' << r.value.top.period << ','
      << csv_number(r.value.top.max_multiplier) << ',' << csv_number(r.value.top.cost_of_transport) << ',' << r.evaluations;
    for (double x : r.genome) o << ',' << csv_number(x);
    o << '\n';
  }
  return o.str();
}

std::string convergence_csv(const std::vector<search::StartResult>& starts) {
  std::ostringstream o;
  o << "start,generation,evaluations,best_score\n";
  for (const auto& r : starts)
    for (const auto& g : r.convergence) o << r.start << ',' << g.generation << ',' << g.evaluations << ',' << csv_number(g.best_score) << '\n';
  return o.str();
}

std::string frontier_csv(const std::vector<FrontierRow>& rows) {
  std::ostringstream o;
  o << "slope,walkers_reaching,start,period,max_multiplier,cost_of_transport\n";
  for (const auto& r : rows)
    o << csv_number(r.slope) << ',' << r.walkers_reaching << ',' << (r.start >= 0 ? std::to_string(r.start) : "") << ','
      << (r.start >= 0 ? std::to_string(r.gait.period) : "") << ',' << csv_number(r.start >= 0 ? r.gait.max_multiplier : NAN) << ','
      << csv_number(r.start >= 0 ? r.gait.cost_of_transport : NAN) << '\n';
  return o.str();
}

}  // namespace pdw::commands
