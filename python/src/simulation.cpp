// pdw.simulate: commands::simulate on the walker's model, its trajectory kept (every
// sample_interval) as a 2-D float64 array with its column names, its events, outcome and
// summary (summary.json's document), and its section states: the walk of as many steps that
// `pdw analyse` analyses (models::Model::walk), taken when first asked for.
#include <optional>

#include "bindings.hpp"
#include "commands/simulate.hpp"
#include "io/sim_outputs.hpp"

namespace pdw::python {
namespace {

class Simulation {
 public:
  Simulation(commands::SimulateResult result, std::shared_ptr<const models::Model> model)
      : result_(std::move(result)), model_(std::move(model)) {
    trajectory_ = rows_array(result_.walk.rows, result_.walk.columns.size());
    py::list events;
    for (const GaitEvent& e : result_.walk.events)
      events.append(py::dict(py::arg("kind") = std::string(io::event_kind_name(e.kind)), py::arg("time") = e.time, py::arg("leg") = e.leg,
                             py::arg("step") = e.step, py::arg("foot_x") = e.foot_x, py::arg("foot_y") = e.foot_y,
                             py::arg("foot_z") = e.foot_z, py::arg("hip_y") = e.hip_y));
    events_ = events;
  }

  const commands::SimulateResult& result() const { return result_; }
  py::object trajectory() const { return trajectory_; }
  py::object events() const { return events_; }
  py::object sections() {
    if (sections_.is_none()) {
      analysis::GaitSeries series;
      {
        py::gil_scoped_release released;
        series = model_->walk(result_.walk.steps).series;
      }
      sections_ = vectors_array(series.sections, series.coordinates.size());
    }
    return sections_;
  }

 private:
  commands::SimulateResult result_;
  std::shared_ptr<const models::Model> model_;
  py::object trajectory_, events_, sections_ = py::none();
};

Simulation simulate(const Walker& walker, const py::object& steps, const py::object& seconds, const py::object& sample_interval) {
  commands::SimulateRequest r;
  r.keep_trajectory = true;
  r.sim = walker.options().sim;
  // The ranges of pdw simulate's --steps, --seconds and --sample-interval.
  if (!steps.is_none()) r.sim.max_steps = checked_integer(steps, "steps", 0, 10000000, "steps");
  if (!seconds.is_none()) r.seconds = checked_number(seconds, "seconds", 0, 1e7, "time units");
  r.sample_interval = checked_number(sample_interval, "sample_interval", 1e-6, 1e6, "time units");
  commands::SimulateResult result;
  result = keyworded({}, [&] { return commands::simulate(walker.model(), r, walker.origin()); });
  return Simulation(std::move(result), walker.shared_model());
}

}  // namespace

void bind_simulation(py::module_& m) {
  py::class_<Simulation>(m, "Simulation", "A simulated walk (pdw simulate)")
      .def_property_readonly("trajectory", &Simulation::trajectory, "rows x columns, float64: one row per sample_interval")
      .def_property_readonly("columns", [](const Simulation& s) { return s.result().walk.columns; })
      .def_property_readonly("events", &Simulation::events, "heel strikes, knee strikes, toe-offs: a dict each")
      .def_property_readonly("sections", &Simulation::sections, "section states after each heel strike: (steps + 1) x d")
      .def_property_readonly("outcome", [](const Simulation& s) { return s.result().walk.outcome; })
      .def_property_readonly("reason", [](const Simulation& s) { return s.result().walk.reason; })
      .def_property_readonly("steps", [](const Simulation& s) { return s.result().walk.steps; })
      .def_property_readonly("time", [](const Simulation& s) { return s.result().walk.time; })
      .def_property_readonly("model", [](const Simulation& s) { return s.result().model; })
      .def_property_readonly("warnings", [](const Simulation& s) { return s.result().warnings; })
      .def_property_readonly("summary", [](const Simulation& s) { return python_of(s.result().summary); }, "summary.json's document")
      .def("__repr__", [](const Simulation& s) {
        return "<pdw.Simulation " + s.result().model + ": " + s.result().walk.outcome + " after " + std::to_string(s.result().walk.steps) + " steps>";
      });
  m.def("simulate", &simulate, py::arg("walker"), py::kw_only(), py::arg("steps") = py::none(), py::arg("seconds") = py::none(),
        py::arg("sample_interval") = 0.01, "The walker's walk until `steps` heel strikes or `seconds` (pdw simulate)");
}

}  // namespace pdw::python
