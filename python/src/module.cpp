// The extension pdw._pdw: the areas' bindings, and the library's errors as Python's.  A bad
// request (commands::Failure bad_request), a bad walker file, bad settings or input: ValueError,
// with the library's message; work that did not succeed (no orbit, a gait not certified to draw):
// RuntimeError.  A missing file is FileNotFoundError (load_walker, walkers.cpp).
#include "bindings.hpp"

#include "commands/failure.hpp"
#include "evolve/config_field.hpp"
#include "io/input_file.hpp"
#include "io/walker_file.hpp"

PYBIND11_MODULE(_pdw, m) {
  namespace py = pybind11;
  m.doc() = "pdw: passive dynamic walkers (docs/python.md); use the package pdw, not this extension";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const pdw::commands::Failure& e) {
      if (e.kind == pdw::commands::Failure::Kind::bad_request) PyErr_SetString(PyExc_ValueError, e.what());
      else PyErr_SetString(PyExc_RuntimeError, e.what());
    } catch (const pdw::io::WalkerFileError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const pdw::io::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const pdw::evolve::SettingError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  pdw::python::bind_walkers(m);
  pdw::python::bind_simulation(m);
  pdw::python::bind_analysis(m);
  pdw::python::bind_commands(m);
#if defined(PDW_HAS_RENDER)
  pdw::python::bind_frames(m);
#endif
}
