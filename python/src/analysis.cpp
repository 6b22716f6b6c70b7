// pdw.analyse: a walker's walk through commands::analyse (what `pdw analyse W` computes, gait.json's
// document included), or a series of section states (N x d, one row per heel strike) through
// commands::analyse_data, as `pdw analyse --data FILE` analyses a table of them (pdw/__init__.py
// writes the array as that table: no fixed point, the multipliers estimated, the noise floor and
// tolerances from the data).  The result carries the period, the transient, the fixed point,
// the Floquet multipliers as a complex array and the verdict with its reasons
// (analysis::judge, as `pdw analyse --assert-periodic` prints them).
#include <complex>
#include <limits>

#include "analysis/verdict.hpp"
#include "bindings.hpp"
#include "commands/analyse.hpp"
#include "commands/analyse_data.hpp"

namespace pdw::python {
namespace {

struct Gait {
  std::string model;  // empty for a series
  analysis::GaitAnalysis report;
  analysis::PeriodicityVerdict verdict;
  nlohmann::json gait;
};

py::object fixed_point_of(const Gait& g) {
  if (!g.report.fixed_point) return py::none();
  return vector_array(g.report.fixed_point->fixed_point);
}

py::array_t<std::complex<double>> multipliers_of(const Gait& g) {
  const std::vector<std::complex<double>> none;
  const auto& values = g.report.multipliers ? g.report.multipliers->values : none;
  py::array_t<std::complex<double>> a(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) a.mutable_data()[i] = values[i];
  return a;
}

evolve::AnalysisOverrides overrides_of(const py::object& tolerance, const py::object& fd_step, const py::object& newton_tolerance) {
  evolve::AnalysisOverrides o;
  if (!tolerance.is_none()) o.tolerance = checked_number(tolerance, "tolerance", 1e-15, 1, "section units");
  if (!fd_step.is_none()) o.fd_step = checked_number(fd_step, "fd_step", 1e-12, 1, "section units");
  if (!newton_tolerance.is_none()) o.newton_tolerance = checked_number(newton_tolerance, "newton_tolerance", 1e-15, 1, "section units");
  return o;
}

Gait analyse_walker(const Walker& walker, int steps, const evolve::AnalysisOverrides& overrides, bool roughness) {
  commands::AnalyseRequest r;
  r.steps = steps;
  r.overrides = overrides;
  r.roughness = roughness;
  r.sim = walker.options().sim;
  py::gil_scoped_release released;
  commands::AnalyseResult a = commands::analyse(walker.model(), r);
  return {a.model, std::move(a.report), std::move(a.verdict), std::move(a.gait)};
}

// `pdw analyse --data FILE` (commands::analyse_data): the sections' table as the CLI reads it.
Gait analyse_data(const std::string& file, const py::object& tolerance, const py::object& bootstrap_samples, const py::object& seed) {
  commands::AnalyseDataRequest r;
  r.data = file;
  if (!tolerance.is_none()) r.tolerance = checked_number(tolerance, "tolerance", 1e-15, 1, "section units");
  r.bootstrap_samples = checked_integer(bootstrap_samples, "bootstrap_samples", 10, 100000, "");
  r.seed = static_cast<std::uint64_t>(checked_integer(seed, "seed", 0, std::numeric_limits<int>::max(), ""));
  commands::AnalyseDataResult a = keyworded({{"data", "walker"}}, [&] { return commands::analyse_data(r); });
  return {"", std::move(a.sections->gait), std::move(a.verdict), std::move(a.gait)};
}

Gait analyse_walker_keywords(const Walker& walker, const py::object& steps, const py::object& tolerance, const py::object& fd_step,
                             const py::object& newton_tolerance, bool roughness) {
  return analyse_walker(walker, checked_integer(steps, "steps", 1, 10000000, "steps"), overrides_of(tolerance, fd_step, newton_tolerance), roughness);
}

}  // namespace

void bind_analysis(py::module_& m) {
  py::class_<Gait>(m, "Gait", "A gait analysed (pdw analyse)")
      .def_property_readonly("model", [](const Gait& g) { return g.model; })
      .def_property_readonly("outcome", [](const Gait& g) { return std::string(analysis::to_string(g.report.outcome)); })
      .def_property_readonly("period", [](const Gait& g) { return g.report.period; })
      .def_property_readonly("transient_steps", [](const Gait& g) { return g.report.transient_steps; })
      .def_property_readonly("fixed_point", &fixed_point_of)
      .def_property_readonly("fixed_point_converged", [](const Gait& g) { return g.report.fixed_point && g.report.fixed_point->converged; })
      .def_property_readonly("floquet_multipliers", &multipliers_of, "complex, largest modulus first (empty without a stride map)")
      .def_property_readonly("estimated_multipliers", [](const Gait& g) { return g.report.estimated_multipliers.values; })
      .def_property_readonly("max_floquet_modulus", [](const Gait& g) { return g.report.max_floquet_modulus; })
      .def_property_readonly("stability_known", [](const Gait& g) { return g.report.stability_known; })
      .def_property_readonly("stable", [](const Gait& g) { return g.report.stable; })
      .def_property_readonly("periodic_and_stable", [](const Gait& g) { return g.verdict.periodic_and_stable(); })
      .def_property_readonly("verdict", [](const Gait& g) { return g.verdict.reasons; }, "the reasons, the first says the verdict")
      .def_property_readonly("explanation", [](const Gait& g) { return g.verdict.explanation(); })
      .def_property_readonly("sections", [](const Gait& g) {
        return vectors_array(g.report.series.sections, g.report.series.sections.empty() ? 0 : g.report.series.sections.front().size());
      })
      .def_property_readonly("coordinates", [](const Gait& g) { return g.report.series.coordinates; })
      .def_property_readonly("gait", [](const Gait& g) { return python_of(g.gait); }, "gait.json's document")
      .def("__repr__", [](const Gait& g) { return "<pdw.Gait " + g.verdict.explanation() + ">"; });
  m.def("_analyse_walker", &analyse_walker_keywords, py::arg("walker"), py::arg("steps"), py::arg("tolerance"), py::arg("fd_step"),
        py::arg("newton_tolerance"), py::arg("roughness"));
  m.def("_analyse_data", &analyse_data, py::arg("file"), py::arg("tolerance"), py::arg("bootstrap_samples"), py::arg("seed"));
}

}  // namespace pdw::python
