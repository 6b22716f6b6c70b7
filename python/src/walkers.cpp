// Walkers and their stride maps: pdw.load_walker (a walker file, models::open_walker_file),
// pdw.walker (parameters, as the walker file's JSON through the same parser), what a model is
// (name, parameters, slope, section, start) and P = pdw.stride_map(walker): P(x), P.step(x),
// P.jacobian(x), each on one state or a batch (N x d).
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>

#include "analysis/fixed_point.hpp"
#include "bindings.hpp"

namespace pdw::python {

Walker::Walker(std::shared_ptr<const models::Model> model, std::string path, std::string text, models::OpenOptions options)
    : model_(std::move(model)), path_(std::move(path)), text_(std::move(text)), options_(std::move(options)) {}

Walker::~Walker() {
  if (!temporary_.empty()) std::filesystem::remove(temporary_);
}

const std::string& Walker::file() const {
  if (!path_.empty()) return path_;
  if (temporary_.empty()) {
    std::string name = (std::filesystem::temp_directory_path() / "pdw-walker-XXXXXX.json").string();
    const int fd = mkstemps(name.data(), 5);
    if (fd < 0) throw std::runtime_error("cannot create a temporary walker file in " + std::filesystem::temp_directory_path().string());
    ::close(fd);
    std::ofstream(name) << text_;
    temporary_ = name;
  }
  return temporary_;
}

namespace {

using ArrayIn = py::array_t<double, py::array::c_style | py::array::forcecast>;

models::OpenOptions open_options(const std::string& model, bool allow_out_of_range) {
  models::OpenOptions o;
  o.model = model;
  o.allow_out_of_range = allow_out_of_range;
  return o;
}

std::shared_ptr<Walker> load_walker(const std::string& path, const std::string& model, bool allow_out_of_range) {
  if (!std::filesystem::exists(path)) {
    // The library's message ("walker file 'F': cannot be opened ..."), as FileNotFoundError.
    try {
      models::open_walker_file(path, open_options(model, allow_out_of_range));
    } catch (const std::exception& e) {
      PyErr_SetObject(PyExc_FileNotFoundError, py::make_tuple(ENOENT, e.what(), path).ptr());
      throw py::error_already_set();
    }
  }
  const auto o = open_options(model, allow_out_of_range);
  return std::make_shared<Walker>(models::open_walker_file(path, o), path, "", o);
}

std::shared_ptr<Walker> parse_walker(const std::string& text, const std::string& source, const std::string& model, bool allow_out_of_range) {
  const auto o = open_options(model, allow_out_of_range);
  return std::make_shared<Walker>(models::parse_walker_model(text, source, o), "", text, o);
}

py::dict parameters_of(const models::Model& model) {
  py::dict d;
  for (const auto& p : model.parameters())
    d[py::str(p.name)] = py::dict(py::arg("value") = p.value, py::arg("unit") = p.unit, py::arg("meaning") = p.meaning);
  return d;
}

// P as Python calls it: the model's stride map and, where the model has one, the same map with
// its exact Jacobian.
class StrideMapObject {
 public:
  explicit StrideMapObject(std::shared_ptr<const models::Model> model)
      : model_(std::move(model)), map_(model_->stride_map()), dimension_(static_cast<long>(model_->section_coordinates().size())) {
    if (model_->has_exact_jacobian()) exact_ = model_->family().differentiated(model_->slope());
  }

  long dimension() const { return dimension_; }
  bool exact() const { return static_cast<bool>(exact_); }
  const models::Model& model() const { return *model_; }

  // P(x): the next section, NaN where the stride failed.
  py::array_t<double> next(const ArrayIn& x) const {
    return batched(x, false, [&](const Eigen::VectorXd& s, double* out) {
      const analysis::StrideOutcome o = map_(s);
      for (long i = 0; i < dimension_; ++i) out[i] = o.ok ? o.next[i] : std::numeric_limits<double>::quiet_NaN();
    });
  }

  // dP/dx: exact where the model has it, else finite differences with the model's analysis step.
  py::array_t<double> jacobian(const ArrayIn& x) const {
    const analysis::AnalysisSettings settings = model_->analysis_defaults();
    return batched(x, true, [&](const Eigen::VectorXd& s, double* out) {
      const analysis::JacobianResult j = exact_ ? analysis::exact_jacobian(exact_, s, 1) : analysis::finite_difference_jacobian(map_, s, 1, settings);
      for (long r = 0; r < dimension_; ++r)
        for (long c = 0; c < dimension_; ++c) out[r * dimension_ + c] = j.ok ? j.jacobian(r, c) : std::numeric_limits<double>::quiet_NaN();
    });
  }

  // One stride in full: next, period, step length, energy lost, why it failed.
  py::dict step(const ArrayIn& x) const {
    const Eigen::VectorXd s = state_of(x, dimension_, "x");
    analysis::StrideOutcome o;
    {
      py::gil_scoped_release released;
      o = map_(s);
    }
    py::dict d(py::arg("ok") = o.ok, py::arg("period") = o.period, py::arg("step_length") = o.step_length,
               py::arg("energy_lost") = o.energy_lost, py::arg("failure") = o.failure);
    d["next"] = o.ok ? py::object(vector_array(o.next)) : py::object(py::none());
    return d;
  }

 private:
  // f over one state (d,) -> out (d, or d x d values for a matrix), or over a batch (N, d) -> (N, ...),
  // without the GIL.
  template <class F>
  py::array_t<double> batched(const ArrayIn& x, bool matrix, F&& f) const {
    const long per_state = matrix ? dimension_ : 1;
    const bool one = x.ndim() == 1;
    if (!(one || x.ndim() == 2) || x.shape(x.ndim() - 1) != dimension_)
      throw py::value_error("x: expected " + std::to_string(dimension_) + " section coordinates (" +
                            py::str(py::cast(model_->section_coordinates())).cast<std::string>() +
                            "), as a 1-D array or a batch N x " + std::to_string(dimension_) + ", got shape " +
                            shape_text(x));
    const long n = one ? 1 : static_cast<long>(x.shape(0));
    std::vector<py::ssize_t> shape;
    if (!one) shape.push_back(n);
    if (matrix) shape.push_back(dimension_);
    shape.push_back(dimension_);
    py::array_t<double> result(shape);
    const double* in = x.data();
    double* out = result.mutable_data();
    {
      py::gil_scoped_release released;
      for (long i = 0; i < n; ++i) {
        if (i % 64 == 63) check_signals();  // a long batch stops on Ctrl-C
        f(Eigen::Map<const Eigen::VectorXd>(in + i * dimension_, dimension_), out + i * per_state * dimension_);
      }
    }
    return result;
  }

  std::shared_ptr<const models::Model> model_;
  analysis::StrideMap map_;
  analysis::StrideMap exact_;
  long dimension_;
};

}  // namespace

void bind_walkers(py::module_& m) {
  py::class_<Walker, std::shared_ptr<Walker>>(m, "Walker", "A walker opened as its model (docs/models.md)")
      .def_property_readonly("model", [](const Walker& w) { return w.model().name(); })
      .def_property_readonly("path", [](const Walker& w) -> py::object {
        return w.path().empty() ? py::object(py::none()) : py::object(py::str(w.path()));
      })
      .def_property_readonly("parameters", [](const Walker& w) { return parameters_of(w.model()); })
      .def_property_readonly("slope", [](const Walker& w) { return w.model().slope(); })
      .def_property_readonly("section_coordinates", [](const Walker& w) { return w.model().section_coordinates(); })
      .def_property_readonly("start", [](const Walker& w) -> py::object {
        const auto s = w.model().start();
        return s ? py::object(vector_array(*s)) : py::object(py::none());
      })
      .def_property_readonly("has_exact_jacobian", [](const Walker& w) { return w.model().has_exact_jacobian(); })
      .def_property_readonly("warnings", [](const Walker& w) { return w.model().warnings(); })
      .def_property_readonly("source", [](const Walker& w) { return python_of(w.model().source()); })
      .def("__repr__", [](const Walker& w) { return "<pdw.Walker " + w.model().name() + " from " + w.origin() + ">"; });

  m.def("_load_walker", &load_walker, py::arg("path"), py::arg("model") = "", py::arg("allow_out_of_range") = false);
  m.def("_parse_walker", &parse_walker, py::arg("text"), py::arg("source"), py::arg("model") = "", py::arg("allow_out_of_range") = false);

  py::class_<StrideMapObject>(m, "StrideMap", "The walker's stride map P: section state after one impact -> after the next")
      .def("__call__", &StrideMapObject::next, py::arg("x"), "P(x): the next section state (NaN where the stride failed); x of shape (d,) or (N, d)")
      .def("jacobian", &StrideMapObject::jacobian, py::arg("x"), "dP/dx at x, exact where the model has it: (d, d) or (N, d, d)")
      .def("step", &StrideMapObject::step, py::arg("x"), "One stride in full: ok, next, period, step_length, energy_lost, failure")
      .def_property_readonly("dimension", &StrideMapObject::dimension)
      .def_property_readonly("exact", &StrideMapObject::exact, "True when jacobian() is the model's exact Jacobian")
      .def_property_readonly("coordinates", [](const StrideMapObject& p) { return p.model().section_coordinates(); });
  m.def("stride_map", [](const Walker& w) { return StrideMapObject(w.shared_model()); }, py::arg("walker"),
        "P = stride_map(walker): the walker's stride map at its slope");
}

}  // namespace pdw::python
