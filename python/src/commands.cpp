// pdw.sweep, pdw.certify, pdw.basin, pdw.evolve and pdw.render: the command functions of
// src/commands with their requests built from keywords, returning the documents their files hold
// (sweep.json, certificate.json, basin.json) as Python objects.  The commands check their requests
// and name the request's fields in their messages ("slopes ..."), which are the keywords here but
// for render's frames (the request's frames_dir).  Evolve and render report progress:
// there the GIL is taken back, the user's callback called and Ctrl-C honoured.

#include "bindings.hpp"
#include "commands/basin.hpp"
#include "commands/certify.hpp"
#include "commands/evolve.hpp"
#include "commands/failure.hpp"
#include "commands/sweep.hpp"
#include "core/number_text.hpp"
#include "io/basin_files.hpp"
#include "io/certificate_json.hpp"
#include "io/experiment_config_json.hpp"
#if defined(PDW_HAS_RENDER)
#include "commands/render.hpp"
#endif

namespace pdw::python {
namespace {

// A progress hook: the GIL taken, the callback (if any) told, Ctrl-C checked.  It holds a handle,
// not a reference: the C++ copies it without the GIL, and the caller's argument outlives the call.
template <class... A>
std::function<void(A...)> hook(py::handle callback) {
  return [callback](A... a) {
    py::gil_scoped_acquire gil;
    if (!callback.is_none()) callback(a...);
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  };
}

std::string slopes_text(const py::object& slopes) {
  if (py::isinstance<py::str>(slopes)) return slopes.cast<std::string>();
  std::string text;
  // Appends, not `sep + text`: g++ 12 raises a false -Wrestrict on that form (GCC PR 105651).
  for (const py::handle s : slopes) {
    if (!text.empty()) text += ',';
    text += message_text(s.cast<double>());
  }
  return text;
}

py::object sweep(const py::object& walker, const py::object& slopes, const std::string& model, const py::object& start_slope,
                 const py::object& max_period, bool follow_branches, bool brute_force, const py::object& walk_steps) {
  commands::SweepRequest r;
  if (!walker.is_none()) {
    const Walker& w = walker.cast<const Walker&>();
    r.walker = w.input();
    r.model = model.empty() ? w.options().model : model;
    r.sim = w.options().sim;
  } else {
    r.model = model;
  }
  r.slopes = slopes_text(slopes);
  if (!start_slope.is_none()) r.start_slope = checked_number(start_slope, "start_slope", -1.5, 1.5, "rad");
  r.settings.max_period = checked_integer(max_period, "max_period", 1, 64, "");
  r.settings.follow_branches = follow_branches;
  r.settings.brute_force = brute_force;
  r.walk_steps = checked_integer(walk_steps, "walk_steps", 1, 10000000, "steps");
  const auto out = keyworded({}, [&] { return commands::sweep(r); });
  py::dict d = python_of(out.sweep);
  d["report"] = out.report;
  return d;
}

py::object certify(const Walker& walker, const py::object& steps) {
  commands::CertifyRequest r;
  r.walker = walker.input();
  r.settings.steps = checked_integer(steps, "steps", 1, 10000000, "steps");
  const auto out = keyworded({}, [&] { return commands::certify(r); });
  return python_of(io::certificate_json(out.certificate));
}

py::object basin(const Walker& walker, const std::string& theta, const std::string& push, const std::string& model,
                 const py::object& steps, const py::object& tolerance, const py::object& threads) {
  commands::BasinRequest r;
  r.walker = walker.input();
  r.theta = theta;
  r.push = push;
  r.model = model;
  r.settings.steps = checked_integer(steps, "steps", 1, 10000000, "steps");
  r.settings.tolerance = checked_number(tolerance, "tolerance", 1e-15, 1, "section units");
  r.settings.threads = static_cast<std::size_t>(checked_integer(threads, "threads", 0, 4096, "threads"));
  r.settings.sim = walker.options().sim;
  const auto out = keyworded({}, [&] { return commands::basin(r); });
  // basin.json's document, with the source `pdw basin --out` gives it.
  const evolve::BasinSettings& s = out.settings;
  const nlohmann::json source{{"walker_file", walker.origin()}, {"theta", theta}, {"push", push}, {"dt", s.sim.dt},
                              {"coulomb_friction", s.sim.coulomb_friction}};
  py::dict d = python_of(io::basin_json(out.basin, s, source));
  d["summary"] = out.summary;
  return d;
}

py::object evolve(const std::string& config, const std::string& out, const std::map<std::string, std::string>& fields,
                  const std::vector<std::string>& start_from, bool resume, bool force, const py::object& progress) {
  commands::EvolveRequest r;
  r.config = config;
  r.out = out;
  r.resume = resume;
  r.force = force;
  r.start_from = start_from;
  for (const auto& [key, text] : fields) r.fields.push_back({key, key, text});
  commands::EvolveProgress p;
  const auto told = hook<const std::string&>(progress);
  p.on_generation = [told](const evolve::GenerationProgress& g) { told(g.line()); };
  // What the user should know once (a resume with the legacy settings of a key its run predates) is
  // what the CLI says on stderr, and Python says with a warning.
  p.on_note = [](const std::string& note) {
    py::gil_scoped_acquire gil;
    if (PyErr_WarnEx(PyExc_UserWarning, note.c_str(), 1) != 0) throw py::error_already_set();  // warnings as errors
  };
  const auto result = keyworded({}, [&] {
    try {
      return commands::evolve(r, p);
    } catch (const commands::RunInFolder& e) {
      throw commands::Failure(commands::Failure::Kind::bad_request, std::string(e.what()) + " (resume=True continues it, force=True replaces it)");
    }
  });
  return py::dict(py::arg("best") = result.best.string(), py::arg("verdict") = result.verdict_line(),
                  py::arg("robust") = result.outcome.robust, py::arg("best_steps") = result.outcome.best_steps,
                  py::arg("config") = python_of(io::to_json(result.config)));
}

#if defined(PDW_HAS_RENDER)
void render(const Walker& walker, const std::string& mp4, const std::string& frames, const std::string& filmstrip,
            const py::object& seconds, const py::object& steps, const std::string& size, const std::string& camera, bool shadow,
            bool overlay, const py::object& progress) {
  commands::RenderRequest r;
  r.walker = walker.input();
  r.size = size;
  r.camera = camera;
  r.shadow = shadow;
  r.overlay = overlay;
  r.job.mp4 = mp4;
  r.job.frames_dir = frames;
  r.job.filmstrip = filmstrip;
  r.job.seconds = checked_number(seconds, "seconds", 1e-3, 1e6, "time units");
  if (!steps.is_none()) r.job.steps = checked_integer(steps, "steps", 1, 10000000, "steps");
  commands::VideoOutput output;
  const py::handle callback = progress;
  output.frames = [callback](const std::string& what) -> std::function<void(long, long)> {
    const auto told = hook<const std::string&, long, long>(callback);
    return [told, what](long done, long total) { told(what, done, total); };
  };
  keyworded({{"frames_dir", "frames"}}, [&] { commands::render_walker(r, output); return 0; });
}
#endif

}  // namespace

void bind_commands(py::module_& m) {
  m.def("sweep", &sweep, py::arg("walker") = py::none(), py::kw_only(), py::arg("slopes"), py::arg("model") = "",
        py::arg("start_slope") = py::none(), py::arg("max_period") = 8, py::arg("follow_branches") = true, py::arg("brute_force") = true,
        py::arg("walk_steps") = 100, "The bifurcation diagram in the slope (pdw sweep): sweep.json's document");
  m.def("certify", &certify, py::arg("walker"), py::kw_only(), py::arg("steps") = 150,
        "Whether the walker's gait is a fact (pdw certify): certificate.json's document");
  m.def("basin", &basin, py::arg("walker"), py::kw_only(), py::arg("theta"), py::arg("push"), py::arg("model") = "",
        py::arg("steps") = 150, py::arg("tolerance") = 1e-6, py::arg("threads") = 1,
        "From which start the walk converges onto the walker's orbit (pdw basin): basin.json's document");
  m.def("evolve", &evolve, py::arg("config") = "", py::kw_only(), py::arg("out") = "evolve-out",
        py::arg("fields") = std::map<std::string, std::string>{}, py::arg("start_from") = std::vector<std::string>{},
        py::arg("resume") = false, py::arg("force") = false, py::arg("progress") = py::none(),
        "The paper's GA (pdw evolve) into folder `out`");
#if defined(PDW_HAS_RENDER)
  m.def("render", &render, py::arg("walker"), py::kw_only(), py::arg("mp4") = "", py::arg("frames") = "", py::arg("filmstrip") = "",
        py::arg("seconds") = 10.0, py::arg("steps") = py::none(), py::arg("size") = "1280x720", py::arg("camera") = "follow",
        py::arg("shadow") = true, py::arg("overlay") = true, py::arg("progress") = py::none(),
        "The walker drawn (pdw render): an MP4, PNG frames and/or a filmstrip");
  m.attr("has_render") = true;
#else
  m.attr("has_render") = false;
#endif
}

}  // namespace pdw::python
