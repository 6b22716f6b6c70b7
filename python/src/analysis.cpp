// pdw.analyse: a walker's walk through commands::analyse (what `pdw analyse W` computes, gait.json's
// document included), or a series of section states (N x d, one row per heel strike) through the
// analyser alone (analysis::analyse_gait without a stride map: no fixed point, stability from the
// least-squares multipliers).  The result carries the period, the transient, the fixed point,
// the Floquet multipliers as a complex array and the verdict with its reasons
// (analysis::judge, as `pdw analyse --assert-periodic` prints them).
#include <complex>
#include <limits>

#include "analysis/verdict.hpp"
#include "bindings.hpp"
#include "commands/analyse.hpp"
#include "io/gait_files.hpp"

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

Gait analyse_sections(const py::object& data, const py::object& coordinates, const evolve::AnalysisOverrides& overrides) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(data);
  if (!a || a.ndim() != 2 || a.shape(0) < 1 || a.shape(1) < 1)
    throw py::value_error("walker: expected a pdw.Walker or the section states as an N x d array (one row per heel strike), got " +
                          py::repr(data).cast<std::string>().substr(0, 200));
  analysis::GaitSeries s;
  const long n = static_cast<long>(a.shape(0)), d = static_cast<long>(a.shape(1));
  for (long i = 0; i < n; ++i) s.sections.push_back(Eigen::Map<const Eigen::VectorXd>(a.data() + i * d, d));
  if (coordinates.is_none()) {
    for (long j = 0; j < d; ++j) s.coordinates.push_back("x" + std::to_string(j));
  } else {
    s.coordinates = coordinates.cast<std::vector<std::string>>();
    if (static_cast<long>(s.coordinates.size()) != d)
      throw py::value_error("coordinates: " + std::to_string(s.coordinates.size()) + " names for sections of dimension " + std::to_string(d));
  }
  // A bare series says nothing of time, length or energy.
  const double unknown = std::numeric_limits<double>::quiet_NaN();
  s.heel_strike_times.assign(n, unknown);
  s.step_periods.assign(n - 1, unknown);
  s.step_lengths.assign(n - 1, unknown);
  s.energy_lost.assign(n - 1, unknown);
  const analysis::AnalysisSettings settings = evolve::with_overrides({}, overrides);
  Gait g;
  {
    py::gil_scoped_release released;
    g.report = analysis::analyse_gait(s, nullptr, settings);
  }
  g.verdict = analysis::judge(g.report);
  g.gait = io::gait_json(g.report, {{"kind", "sections"}, {"steps", n - 1}});
  return g;
}

Gait analyse(const py::object& walker, const py::object& steps, const py::object& tolerance, const py::object& fd_step,
             const py::object& newton_tolerance, bool roughness, const py::object& coordinates) {
  const evolve::AnalysisOverrides o = overrides_of(tolerance, fd_step, newton_tolerance);
  if (py::isinstance<Walker>(walker))
    return analyse_walker(walker.cast<const Walker&>(), checked_integer(steps, "steps", 1, 10000000, "steps"), o, roughness);
  return analyse_sections(walker, coordinates, o);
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
  m.def("analyse", &analyse, py::arg("walker"), py::kw_only(), py::arg("steps") = 80, py::arg("tolerance") = py::none(),
        py::arg("fd_step") = py::none(), py::arg("newton_tolerance") = py::none(), py::arg("roughness") = false,
        py::arg("coordinates") = py::none(),
        "The gait of a walker's walk of `steps` steps (pdw analyse), or of a series of section states (N x d)");
}

}  // namespace pdw::python
