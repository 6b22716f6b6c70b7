#pragma once
// What the binding files of the Python module share (python/src/<area>.cpp, one area each): the
// walker as Python holds it, NumPy arrays from and to Eigen and rows, the keyword checks that give
// the CLI's messages with the keyword's name, and the hook that lets Ctrl-C stop a long call.
// The bindings hold no logic of their own: each function builds the request of a command function
// (src/commands) or calls the library, and converts its result.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/complex.h>

#include <Eigen/Core>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands/failure.hpp"
#include "commands/request.hpp"
#include "evolve/config_field.hpp"
#include "models/model.hpp"
#include "models/registry.hpp"

namespace pdw::python {

namespace py = pybind11;

// A walker opened as its model, from a walker file or from parameters (their JSON text).  A
// command that reads a walker file (sweep, certify, basin, render) gets `file()`: the walker's
// own, or for one built from parameters a temporary copy of its text, removed with the walker.
class Walker {
 public:
  Walker(std::shared_ptr<const models::Model> model, std::string path, std::string text, models::OpenOptions options);
  ~Walker();
  Walker(const Walker&) = delete;
  Walker& operator=(const Walker&) = delete;

  const models::Model& model() const { return *model_; }
  std::shared_ptr<const models::Model> shared_model() const { return model_; }
  const std::string& path() const { return path_; }          // empty: built from parameters
  const models::OpenOptions& options() const { return options_; }
  commands::WalkerInput input() const { return {file(), options_.allow_out_of_range}; }
  const std::string& file() const;
  // What the summaries say the walker came from: its file, or "parameters".
  std::string origin() const { return path_.empty() ? "parameters" : path_; }

 private:
  std::shared_ptr<const models::Model> model_;
  std::string path_, text_;
  models::OpenOptions options_;
  mutable std::string temporary_;
};

// ---- Arrays.
py::array_t<double> vector_array(const Eigen::VectorXd& v);
py::array_t<double> matrix_array(const Eigen::MatrixXd& m);
py::array_t<double> rows_array(const std::vector<std::vector<double>>& rows, std::size_t columns);
py::array_t<double> vectors_array(const std::vector<Eigen::VectorXd>& rows, std::size_t columns);
// "(3,)", "(2, 6)": an array's shape as NumPy prints it.
std::string shape_text(const py::array& a);
// A 1-D array of `size` floats as a state; ValueError naming `keyword` for another shape.
Eigen::VectorXd state_of(const py::array_t<double, py::array::c_style | py::array::forcecast>& a, long size,
                         const std::string& keyword);

// ---- JSON documents as Python objects (dict, list, float, ...), through Python's json module.
py::object python_of(const nlohmann::json& document);

// ---- Keywords checked as the CLI checks its flags (evolve::Setting): ValueError
// "steps = 0: expected a whole number in [1, 10000000] (steps)".
int checked_integer(const py::object& value, const std::string& keyword, std::int64_t lo, std::int64_t hi, const std::string& unit);
double checked_number(const py::object& value, const std::string& keyword, double lo, double hi, const std::string& unit);

// ---- Interrupts.  A long call runs without the GIL; where the C++ reports progress the hook takes
// the GIL, calls the user's callback (when given) and checks for Ctrl-C: a KeyboardInterrupt (or the
// callback's exception) is thrown through the C++ call, which unwinds, and raised in Python.
void check_signals();

// A command's work without the GIL.  The library's messages name a request's fields as the request
// does (core/field_error.hpp: "slopes '0.1:0.05:0.01': ..."), which is the keyword's name but for
// the fields in `keywords` (field -> keyword: render's frames_dir is frames=); a Failure is raised
// with each field named by its keyword.
template <class F>
auto keyworded(const std::map<std::string, std::string>& keywords, F&& work) {
  try {
    py::gil_scoped_release released;
    return work();
  } catch (const commands::Failure& e) {
    throw commands::Failure(e.kind, e.message().text([&keywords](const std::string& field) {
      const auto k = keywords.find(field);
      return k == keywords.end() ? field : k->second;
    }));
  }
}

// The areas, each in its own file.
void bind_walkers(py::module_& m);
void bind_simulation(py::module_& m);
void bind_analysis(py::module_& m);
void bind_commands(py::module_& m);
void bind_frames(py::module_& m);  // in a build with render only

}  // namespace pdw::python
