// Arrays, JSON documents, keyword checks and the interrupt hook of bindings.hpp.
#include <cstring>

#include "bindings.hpp"

namespace pdw::python {

py::array_t<double> vector_array(const Eigen::VectorXd& v) {
  py::array_t<double> a(v.size());
  if (v.size()) std::memcpy(a.mutable_data(), v.data(), sizeof(double) * v.size());
  return a;
}

py::array_t<double> matrix_array(const Eigen::MatrixXd& m) {
  py::array_t<double> a({m.rows(), m.cols()});
  auto r = a.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) r(i, j) = m(i, j);
  return a;
}

py::array_t<double> rows_array(const std::vector<std::vector<double>>& rows, std::size_t columns) {
  py::array_t<double> a({rows.size(), columns});
  double* out = a.mutable_data();
  for (const auto& row : rows) {
    if (row.size() != columns) throw std::logic_error("a trajectory row has " + std::to_string(row.size()) + " values for " + std::to_string(columns) + " columns");
    std::memcpy(out, row.data(), sizeof(double) * columns);
    out += columns;
  }
  return a;
}

py::array_t<double> vectors_array(const std::vector<Eigen::VectorXd>& rows, std::size_t columns) {
  py::array_t<double> a({rows.size(), columns});
  double* out = a.mutable_data();
  for (const auto& row : rows) {
    if (static_cast<std::size_t>(row.size()) != columns) throw std::logic_error("a section has " + std::to_string(row.size()) + " coordinates for " + std::to_string(columns));
    std::memcpy(out, row.data(), sizeof(double) * columns);
    out += columns;
  }
  return a;
}

std::string shape_text(const py::array& a) {
  std::string text = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) text += (i ? ", " : "") + std::to_string(a.shape(i));
  return text + (a.ndim() == 1 ? ",)" : ")");
}

Eigen::VectorXd state_of(const py::array_t<double, py::array::c_style | py::array::forcecast>& a, long size,
                         const std::string& keyword) {
  if (a.ndim() != 1 || a.shape(0) != size)
    throw py::value_error(keyword + ": expected " + std::to_string(size) + " section coordinates (a 1-D array), got shape " +
                          shape_text(a));
  return Eigen::Map<const Eigen::VectorXd>(a.data(), size);
}

py::object python_of(const nlohmann::json& document) {
  return py::module_::import("json").attr("loads")(document.dump());
}

namespace {

// The value as the user wrote it, for the message.
std::string shown(const py::object& value) { return py::repr(value).cast<std::string>(); }

evolve::SettingValue value_of(const py::object& value, bool integer) {
  // bool is an int in Python; a setting of numbers takes neither True nor "3".
  if (py::isinstance<py::bool_>(value) || !(py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)))
    return std::string(shown(value));
  if (integer) {
    if (py::isinstance<py::int_>(value)) return value.cast<std::int64_t>();
    const double d = value.cast<double>();
    return d;
  }
  return value.cast<double>();
}

}  // namespace

int checked_integer(const py::object& value, const std::string& keyword, std::int64_t lo, std::int64_t hi, const std::string& unit) {
  const evolve::Setting s{evolve::SettingType::integer, 0, 0, lo, hi, {}, unit, ""};
  const evolve::SettingValue v = value_of(value, true);
  s.check(v, keyword, shown(value));
  return static_cast<int>(std::get<std::int64_t>(v));
}

double checked_number(const py::object& value, const std::string& keyword, double lo, double hi, const std::string& unit) {
  const evolve::Setting s{evolve::SettingType::number, lo, hi, 0, 0, {}, unit, ""};
  const evolve::SettingValue v = value_of(value, false);
  s.check(v, keyword, shown(value));
  return std::get<double>(v);
}

void check_signals() {
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

}  // namespace pdw::python
