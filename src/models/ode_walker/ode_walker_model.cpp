#include "models/ode_walker/ode_walker_model.hpp"

#include "evolve/gait_walks.hpp"
#include "evolve/walker_analysis.hpp"
#include "evolve/walker_sweep.hpp"
#include "io/gait_files.hpp"
#include "io/walker_file.hpp"
#include "models/legged_trajectory.hpp"
#include "core/number_text.hpp"
#include "model/genes.hpp"

namespace pdw::models::ode_walker {
namespace {

class OdeWalkerModel final : public Model {
 public:
  OdeWalkerModel(io::WalkerFile file, std::string source, const OpenOptions& o)
      : file_(std::move(file)), source_(std::move(source)), sim_(o.sim), full_state_(o.full_state) {}

  std::string name() const override { return "ode_walker"; }
  std::vector<Parameter> parameters() const override {
    std::vector<Parameter> p;
    const auto values = to_array(file_.walker.genes);
    for (std::size_t i = 0; i < gene_count; ++i) p.push_back({"genes." + std::string(gene_table[i].name), values[i], "", "gene (the paper's units)"});
    p.push_back({"slope", file_.walker.slope, "rad", "γ"});
    p.push_back({"gravity", file_.walker.gravity, "", "|g| (the paper's units)"});
    p.push_back({"options.initial_push", file_.walker.options.initial_push, "rad/time", "push of the start (equation 1)"});
    return p;
  }
  double slope() const override { return file_.walker.slope; }
  std::vector<std::string> section_coordinates() const override { return evolve::walker_section_coordinates(); }
  std::optional<Eigen::VectorXd> start() const override { return std::nullopt; }  // from rest, section 4
  analysis::StrideMap stride_map() const override { return evolve::walker_stride_map(file_.walker, sim_); }
  analysis::StrideMapFamily family() const override { return evolve::walker_stride_map_family(file_.walker, sim_); }
  Trajectory simulate(const SimulationLimits& limits) const override {
    const SimSettings s = with_limits(sim_, limits);
    return legged_trajectory(pdw::simulate(file_.walker, s), io::walker_to_json(file_.walker), {{"model", "ode"}}, s);
  }
  // ODE steps at a fixed time step: no tolerance to tighten.
  std::unique_ptr<Model> tightened(const Tightening& t) const override {
    auto tight = std::make_unique<OdeWalkerModel>(*this);
    tight->sim_.dt *= t.step_factor;
    return tight;
  }
  std::string numerical_settings() const override { return "dt " + significant_text(sim_.dt, 3); }
  std::vector<std::string> warnings() const override { return file_.warnings; }
  std::optional<Walker> genes() const override { return file_.walker; }

  nlohmann::json source() const override { return io::walker_gait_source(source_, file_.walker, sim_); }
  Walk walk(int steps) const override {
    evolve::WalkerGaitWalk w = evolve::ode_gait_walk(file_.walker, sim_, steps, full_state_);
    Walk out{std::move(w.series), std::move(w.map), std::move(w.exact), source(), {}};
    if (w.because == evolve::CoordinatesBecause::knee_released)
      out.notes.push_back("the heel strikes release the stance knee: analysing the full state (8 coordinates)");
    out.source["coordinates"] = w.coordinates == evolve::WalkerCoordinates::section ? "section" : "full_state";
    out.source["coordinates_because"] = evolve::to_string(w.because);
    return out;
  }
  analysis::AnalysisSettings analysis_defaults() const override { return evolve::walker_analysis_settings(); }
  evolve::SweepModel sweep_model(double start_slope, double first_slope, int walk_steps) const override {
    return evolve::ode_sweep_model(file_.walker, sim_, start_slope, first_slope, walk_steps);
  }

 private:
  io::WalkerFile file_;
  std::string source_;
  SimSettings sim_;
  bool full_state_;
};

}  // namespace

std::unique_ptr<Model> open(const nlohmann::json& doc, const std::string& source, const OpenOptions& options) {
  return std::make_unique<OdeWalkerModel>(io::parse_walker(doc.dump(), source, options.allow_out_of_range), source, options);
}

}  // namespace pdw::models::ode_walker
