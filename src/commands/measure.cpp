#include "commands/measure.hpp"

#include <cmath>
#include <fstream>
#include <optional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "analysis/gait_analysis.hpp"
#include "commands/failure.hpp"
#include "commands/walker_input.hpp"
#include "core/number_text.hpp"

namespace pdw::commands {
namespace {

std::string text(double v, int digits = 4) { return std::isinf(v) ? (v > 0 ? "inf" : "-inf") : significant_text(v, digits); }

// The walker's orbit: Newton from its own walk, as `pdw analyse` finds it.
void find_orbit(const models::Model& model, int steps, MeasureResult& r, Eigen::MatrixXd& jacobian) {
  const models::Walk w = model.walk(steps);
  const analysis::GaitAnalysis g = analysis::analyse_gait(w.series, &w.map, model.analysis_defaults(), w.exact ? &*w.exact : nullptr);
  if (g.series.fell)
    unsuccessful("pdw measure: the walker falls from its start after " + std::to_string(g.series.steps()) + " steps (" +
                 g.series.failure + "): no gait to measure");
  if (!g.fixed_point || !g.fixed_point->converged)
    unsuccessful("pdw measure: no orbit found from the walker's walk of " + std::to_string(steps) + " steps" +
                 (g.fixed_point ? " (" + g.fixed_point->failure + ")" : std::string(" (not periodic)")));
  r.period = g.orbit_period;
  r.max_multiplier = g.max_floquet_modulus;
  r.orbit = analysis::orbit_points(w.map, g.fixed_point->fixed_point, r.period);
  jacobian = g.fixed_point->jacobian;
}

double mean_step_length(const analysis::StrideMap& map, const std::vector<Eigen::VectorXd>& orbit) {
  double sum = 0;
  for (const Eigen::VectorXd& x : orbit) sum += map(x).step_length;
  return sum / static_cast<double>(orbit.size());
}

// Cells of 1 / resolution of the range the Monte Carlo walks covered; a coordinate that did not
// move (a constraint) gets one cell.
Eigen::VectorXd cell_widths(const analysis::FirstPassageMonteCarlo& m, int resolution) {
  Eigen::VectorXd w = (m.high - m.low) / resolution;
  for (Eigen::Index i = 0; i < w.size(); ++i)
    if (!(w(i) > 1e-12 * std::max(1.0, std::max(std::abs(m.low(i)), std::abs(m.high(i)))))) w(i) = 1.0;
  return w;
}

std::string compare(const analysis::FirstPassageChain& c, const analysis::FirstPassageMonteCarlo& m) {
  const double chain = c.mfpt_start;
  if (m.falls == 0)
    return chain >= m.lower ? "agree: Monte Carlo saw no fall, MFPT > " + text(m.lower) + " steps, and the chain's " + text(chain) + " is above it"
                            : "disagree: Monte Carlo saw no fall (MFPT > " + text(m.lower) + " steps) but the chain says " + text(chain);
  if (chain >= m.lower && chain <= m.upper)
    return "agree: the chain's " + text(chain) + " steps lies in Monte Carlo's interval [" + text(m.lower) + ", " + text(m.upper) + "]";
  return "disagree: the chain's " + text(chain) + " steps lies outside Monte Carlo's interval [" + text(m.lower) + ", " + text(m.upper) +
         "] (the mesh's cells or the slope bins too coarse?)";
}

nlohmann::json to_json(const analysis::GaitSensitivity& g) {
  nlohmann::json phases = nlohmann::json::array();
  for (const auto& r : g.responses)
    phases.push_back({{"phase", r.phase}, {"norm", r.norm}, {"decayed", r.decayed}, {"fell", r.fell}, {"failure", r.failure},
                      {"steps", r.step_time.size()}, {"step_time_response", r.step_time}, {"step_length_response", r.step_length}});
  return {{"height", g.height}, {"ok", g.ok}, {"norm", g.norm}, {"phase", g.phase}, {"step_length_known", g.step_length_known},
          {"failure", g.failure}, {"responses", phases}};
}

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(v > 0 ? "inf" : "-inf"); }

void write(const MeasureRequest& q, const MeasureResult& r) {
  std::filesystem::create_directories(q.out);
  nlohmann::json orbit = nlohmann::json::array();
  for (const auto& x : r.orbit) orbit.push_back(std::vector<double>(x.data(), x.data() + x.size()));
  const auto& m = r.monte_carlo;
  const auto& c = r.chain;
  nlohmann::json j{
      {"walker_file", q.walker.file}, {"model", r.model}, {"slope", r.slope}, {"period", r.period},
      {"max_multiplier", r.max_multiplier}, {"orbit", orbit},
      {"gait_sensitivity",
       {{"disturbance", r.disturbance}, {"slope_change", r.slope_change}, {"at_height", to_json(r.gsn)},
        {"at_second_height", to_json(r.gsn_second)},
        {"slope_step_at_height", r.gsn_slope_step ? to_json(*r.gsn_slope_step) : nlohmann::json()}, {"linear", r.linear}, {"agreement", q.agreement},
        {"max_steps", q.gsn.max_steps}, {"decay", q.gsn.decay}}},
      {"first_passage",
       {{"sigma", q.sigma},
        {"monte_carlo", {{"walks", m.walks}, {"max_steps", q.monte_carlo.max_steps}, {"seed", q.monte_carlo.seed}, {"falls", m.falls},
                         {"steps", m.steps}, {"mfpt", number(m.mfpt)}, {"lower", number(m.lower)}, {"upper", number(m.upper)},
                         {"confidence", m.confidence}}},
        {"markov_chain", {{"refused", r.chain_failure}, {"slope_bins", q.chain.slope_bins}, {"span_sigma", q.chain.span},
                          {"mesh_resolution", q.mesh_resolution}, {"cells", c.cells}, {"transitions", c.transitions},
                          {"memory_mb", c.memory_mb}, {"lambda_2", c.lambda}, {"escape", c.escape},
                          {"mfpt_eigenvalue", number(c.mfpt_eigenvalue)}, {"mfpt_start", number(c.mfpt_start)},
                          {"power_iteration_converged", c.converged}, {"iterations", c.iterations}}},
        {"agreement", r.agreement}}},
      {"basin", {{"half_width", q.basin.half_width}, {"dimension", r.basin.dimension}, {"samples", r.basin.samples},
                 {"converged", r.basin.converged}, {"fell", r.basin.fell}, {"undecided", r.basin.undecided},
                 {"share", r.basin.share}, {"lower", r.basin.lower}, {"upper", r.basin.upper}, {"max_steps", q.basin.max_steps},
                 {"tolerance", q.basin.tolerance}, {"seed", q.basin.seed}}}};
  std::ofstream(q.out / "measures.json") << j.dump(2) << "\n";
}

std::string gsn_line(const analysis::GaitSensitivity& g) {
  if (!g.ok) return "h " + text(g.height) + ": " + g.failure;
  return "h " + text(g.height) + ": GSN " + text(g.norm, 6) + (g.step_length_known ? "" : " (step time only)");
}

}  // namespace

MeasureResult measure(const MeasureRequest& request, const Note& note) {
  MeasureRequest q = request;
  if (q.second_height == 0) q.second_height = q.height / 4;
  if (!(q.second_height > 0 && q.second_height < q.height))
    bad_request("pdw measure: " + field("second_height") + " " + text(q.second_height) + ", expected > 0 and below " + field("height") +
                " " + text(q.height));
  const auto model = open_model(q.walker, {.model = q.model, .gene_walker = "kneed"}, note);
  const double chain_memory = analysis::memory_per_cell(static_cast<int>(model->section_coordinates().size()), q.chain.slope_bins) *
                              static_cast<double>(q.chain.max_cells) / 1e6;
  if (chain_memory > q.chain.max_memory_mb)
    bad_request("pdw measure: " + field("mesh_cells") + " " + std::to_string(q.chain.max_cells) + " with " + field("slope_bins") + " " +
                std::to_string(q.chain.slope_bins) + " needs an estimated " + text(chain_memory) + " MB, more than the " +
                text(q.chain.max_memory_mb) + " MB allowed (" + field("max_memory") + "): allow fewer cells or fewer bins");
  MeasureResult r;
  r.model = model->name();
  r.slope = model->slope();
  Eigen::MatrixXd jacobian;
  find_orbit(*model, q.walk_steps, r, jacobian);
  const analysis::StrideMap map = model->stride_map();
  const analysis::StrideMapFamily family = model->family();
  std::vector<std::string>& out = r.summary;
  out.push_back("orbit: period " + std::to_string(r.period) + ", max |lambda| " + text(r.max_multiplier) + " (" + r.model + " model, slope " +
                text(r.slope) + ")");

  // Gait sensitivity: the model's own step-down where its section can take one, else one step on
  // the steeper slope whose foot lands h lower (docs/measures.md).
  try {
    const double length = mean_step_length(map, r.orbit);
    const auto slope_step = [&](double h, double& delta) {
      delta = analysis::step_down_slope_change(r.slope, length, h);
      return analysis::gait_sensitivity(map, r.orbit, analysis::slope_step(family, r.slope, delta), h, q.gsn);
    };
    double second_delta = 0;
    if (const auto exact = model->step_down(q.height)) {
      r.gsn = analysis::gait_sensitivity(map, r.orbit, *exact, q.height, q.gsn);
      r.gsn_second = analysis::gait_sensitivity(map, r.orbit, *model->step_down(q.second_height), q.second_height, q.gsn);
      r.gsn_slope_step = slope_step(q.height, r.slope_change);
      r.disturbance = "exact step-down: the next foot lands " + text(q.height) + " lower (the model's own)";
    } else {
      r.gsn = slope_step(q.height, r.slope_change);
      r.gsn_second = slope_step(q.second_height, second_delta);
      r.disturbance = "one step on slope + " + text(r.slope_change) + " rad (its foot lands " + text(q.height) + " lower after a step of " +
                      text(length) + ")";
    }
  } catch (const std::invalid_argument& e) {
    bad_request(std::string("pdw measure: ") + e.what());
  }
  r.linear = r.gsn.ok && r.gsn_second.ok && std::abs(r.gsn.norm - r.gsn_second.norm) <= q.agreement * r.gsn_second.norm;
  out.push_back("gait sensitivity norm: " + gsn_line(r.gsn) + "; " + gsn_line(r.gsn_second) + "; " +
                (r.linear ? "linear (agree within " + text(100 * q.agreement) + "%)"
                          : "NOT linear: the two heights disagree by more than " + text(100 * q.agreement) + "%"));
  if (r.gsn_slope_step) out.push_back("  the slope-step equivalent (one step on slope + " + text(r.slope_change) + " rad): " + gsn_line(*r.gsn_slope_step));

  // Mean first-passage time.
  const analysis::RandomSlope slope{r.slope, q.sigma};
  try {
    r.monte_carlo = analysis::first_passage_monte_carlo(family, r.orbit[0], slope, q.monte_carlo);
    analysis::MarkovChainSettings chain = q.chain;
    chain.cell_widths = cell_widths(r.monte_carlo, q.mesh_resolution);
    try {
      r.chain = analysis::first_passage_chain(family, r.orbit[0], slope, chain);
      r.agreement = compare(r.chain, r.monte_carlo);
    } catch (const analysis::MeshTooLarge&) {  // its words are the library's; these are the user's
      r.chain_failure = "the mesh reached " + std::to_string(chain.max_cells) + " cells, the most allowed, and still grows (estimated " +
                        text(chain_memory) + " MB at that limit): a lower mesh resolution or more mesh cells would let it finish";
      r.agreement = "no chain: " + r.chain_failure;
    }
  } catch (const std::invalid_argument& e) {
    bad_request(std::string("pdw measure: ") + e.what());
  }
  const auto& m = r.monte_carlo;
  out.push_back("mean first-passage time, slope ~ N(" + text(r.slope) + ", " + text(q.sigma) + "^2): Monte Carlo " + text(m.mfpt) +
                " steps [" + text(m.lower) + ", " + text(m.upper) + "] (" + std::to_string(m.falls) + " falls in " +
                std::to_string(m.steps) + " steps, " + std::to_string(m.walks) + " walks)");
  if (r.chain_failure.empty())
    out.push_back("  Markov chain (" + std::to_string(r.chain.cells) + " cells, " + std::to_string(q.chain.slope_bins) + " slope bins): from the start " +
                  text(r.chain.mfpt_start) + " steps, 1 / (1 - lambda_2) " + text(r.chain.mfpt_eigenvalue) + " steps; " + r.agreement);
  else
    out.push_back("  Markov chain refused: " + r.chain_failure);

  // Basin size.
  try {
    r.basin = analysis::section_basin(map, r.orbit, jacobian, q.basin);
  } catch (const std::invalid_argument& e) {
    bad_request(std::string("pdw measure: ") + e.what());
  }
  const auto& b = r.basin;
  out.push_back("basin: " + text(100 * b.share) + "% [" + text(100 * b.lower) + ", " + text(100 * b.upper) + "] of a box of half-width " +
                text(q.basin.half_width) + " in " + std::to_string(b.dimension) + " free directions converge (" + std::to_string(b.converged) +
                " of " + std::to_string(b.samples) + "; " + std::to_string(b.fell) + " fell, " + std::to_string(b.undecided) + " undecided)");
  if (!q.out.empty()) {
    write(q, r);
    r.written = q.out / "measures.json";
  }
  return r;
}

}  // namespace pdw::commands
