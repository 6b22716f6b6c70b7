#include "models/mechanism/mechanism_model.hpp"

#include "evolve/gait_walks.hpp"
#include "evolve/walker_sweep.hpp"
#include "io/gait_files.hpp"
#include "io/mechanism_file.hpp"
#include "io/sim_outputs.hpp"
#include "kneed/scene_clip.hpp"
#include "kneed/stride_map.hpp"
#include "models/legged_trajectory.hpp"

namespace pdw::models::mechanism {
namespace {

std::vector<Parameter> segment(const std::string& name, const kneed::Segment& s) {
  const std::string k = "mechanism." + name + ".";
  return {{k + "length", s.length, "length", name + " length along its axis"},
          {k + "mass", s.mass, "mass", name + " mass"},
          {k + "com_along", s.com_along, "length", "centre of mass down the axis from the upper joint"},
          {k + "com_across", s.com_across, "length", "centre of mass forward of the axis"},
          {k + "inertia", s.inertia, "mass length^2", "about the centre of mass"}};
}

class MechanismModel final : public Model {
 public:
  MechanismModel(io::KneedWalkerFile file, std::string source, const OpenOptions& o)
      : file_(std::move(file)), walker_(io::kneed_walker(file_)), source_(std::move(source)), sim_(o.sim) {}

  std::string name() const override { return "mechanism"; }
  std::vector<Parameter> parameters() const override {
    const kneed::Mechanism& m = file_.mechanism;
    std::vector<Parameter> p = segment("thigh", m.thigh);
    for (auto& q : segment("shank", m.shank)) p.push_back(q);
    p.push_back({"mechanism.foot.radius", m.foot.radius, "length", "0 = point foot"});
    p.push_back({"mechanism.foot.forward", m.foot.forward, "length", "foot centre forward of the shank axis"});
    p.push_back({"mechanism.hip_mass", m.hip_mass, "mass", "point mass at the hip"});
    p.push_back({"slope", m.slope, "rad", "γ"});
    p.push_back({"gravity", m.gravity, "length/time^2", "|g|"});
    return p;
  }
  double slope() const override { return file_.mechanism.slope; }
  std::vector<std::string> section_coordinates() const override { return kneed::section_coordinates(); }
  std::optional<Eigen::VectorXd> start() const override {
    if (!walker_.start.on_section) return std::nullopt;
    return kneed::section_of(walker_.start.state);
  }
  analysis::StrideMap stride_map() const override { return evolve::kneed_section_map(walker_); }
  analysis::StrideMapFamily family() const override { return evolve::kneed_stride_map_family(walker_); }
  Trajectory simulate(const SimulationLimits& limits) const override {
    const SimSettings s = with_limits(sim_, limits);
    Trajectory t = legged_trajectory(evolve::simulate_kneed(walker_, s), io::kneed_walker_echo(file_),
                                     io::kneed_model_echo(walker_.settings), s);
    if (limits.frame_interval > 0) t.frames = frames(limits);
    return t;
  }
  std::unique_ptr<Model> tightened(const Tightening& t) const override {
    auto tight = std::make_unique<MechanismModel>(*this);
    tighten_integrator(tight->walker_.settings, t);
    return tight;
  }
  std::string numerical_settings() const override { return integrator_settings(walker_.settings); }
  std::vector<std::string> warnings() const override { return file_.warnings; }
  std::optional<Walker> genes() const override { return file_.genes; }
  // The exact model samples its walk at one interval: the frames are the same walk sampled again.
  std::vector<SceneSnapshot> frames(const SimulationLimits& limits) const {
    const kneed::WalkTrajectory w = kneed::simulate_walk(kneed::Model(walker_.mechanism), walker_.settings, walker_.start,
                                                         limits.max_steps, limits.max_time, limits.frame_interval);
    return kneed::scene_snapshots(walker_.mechanism, w);
  }

  nlohmann::json source() const override { return io::kneed_gait_source(source_, file_, walker_.settings); }
  Walk walk(int steps) const override {
    evolve::GaitWalk w = evolve::kneed_gait_walk(walker_, steps);
    return {std::move(w.series), std::move(w.map), std::move(w.exact), source(), {}};
  }
  evolve::SweepModel sweep_model(double start_slope, double first_slope, int walk_steps) const override {
    return evolve::kneed_sweep_model(walker_, start_slope, first_slope, walk_steps);
  }

 private:
  io::KneedWalkerFile file_;
  evolve::KneedWalker walker_;
  std::string source_;
  SimSettings sim_;
};

}  // namespace

std::unique_ptr<Model> open(const nlohmann::json& doc, const std::string& source, const OpenOptions& options) {
  return std::make_unique<MechanismModel>(io::parse_kneed_walker(doc.dump(), source, options.allow_out_of_range), source, options);
}

}  // namespace pdw::models::mechanism
