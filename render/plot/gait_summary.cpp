#include "render/plot/gait_summary.hpp"

#include <nlohmann/json.hpp>

#include "io/input_file.hpp"
#include "io/output_schema.hpp"

namespace pdw::plot {
namespace {

namespace key = io::schema::gait;

using nlohmann::json;

struct Reader {
  const json& root;
  const std::string& source;

  [[noreturn]] void fail(const std::string& key, const std::string& expected) const {
    throw GaitJsonError(source + ": key '" + key + "' should be " + expected + ", found " +
                        root.at(key).dump().substr(0, 60));
  }
  const json* find(const std::string& key) const {
    const auto it = root.find(key);
    if (it == root.end() || it->is_null()) return nullptr;
    return &*it;
  }
  std::optional<std::vector<double>> numbers(const std::string& key) const {
    const json* v = find(key);
    if (!v) return std::nullopt;
    if (!v->is_array()) fail(key, "an array of numbers");
    std::vector<double> out;
    for (const auto& e : *v) {
      if (!e.is_number()) fail(key, "an array of numbers");
      out.push_back(e.get<double>());
    }
    return out;
  }
  std::optional<int> integer(const std::string& key) const {
    const json* v = find(key);
    if (!v) return std::nullopt;
    if (!v->is_number_integer()) fail(key, "an integer");
    return v->get<int>();
  }
  std::optional<double> real(const std::string& key) const {
    const json* v = find(key);
    if (!v) return std::nullopt;
    if (!v->is_number()) fail(key, "a number");
    return v->get<double>();
  }
  std::vector<std::string> names(const std::string& key) const {
    const json* v = find(key);
    if (!v) return {};
    if (!v->is_array()) fail(key, "an array of strings");
    std::vector<std::string> out;
    for (const auto& e : *v) {
      if (!e.is_string()) fail(key, "an array of strings");
      out.push_back(e.get<std::string>());
    }
    return out;
  }
  std::vector<std::pair<double, double>> complex_pairs(const std::string& key) const {
    const json* v = find(key);
    if (!v) return {};
    if (!v->is_array()) fail(key, "an array of [re, im] pairs");
    std::vector<std::pair<double, double>> out;
    for (const auto& e : *v) {
      if (!e.is_array() || e.size() != 2 || !e[0].is_number() || !e[1].is_number()) {
        fail(key, "an array of [re, im] pairs");
      }
      out.emplace_back(e[0].get<double>(), e[1].get<double>());
    }
    return out;
  }
};

}  // namespace

GaitSummary parse_gait_summary(std::string_view json_text, const std::string& source) {
  json root;
  try {
    root = io::parse_json_input(json_text);  // the limits of every user file: depth, repeated keys
  } catch (const io::InputError& e) {
    throw GaitJsonError(source + ": " + e.what());
  }
  if (!root.is_object()) throw GaitJsonError(source + ": expected a JSON object at the top level");
  const Reader r{root, source};
  GaitSummary g;
  g.section_coordinates = r.names(key::section_coordinates);
  g.fixed_point = r.numbers(key::fixed_point).value_or(std::vector<double>{});
  if (!g.fixed_point.empty() && g.fixed_point.size() != g.section_coordinates.size()) {
    throw GaitJsonError(source + ": 'fixed_point' has " + std::to_string(g.fixed_point.size()) +
                        " values but 'section_coordinates' names " +
                        std::to_string(g.section_coordinates.size()));
  }
  g.step_periods = r.numbers(key::step_periods);
  g.step_lengths = r.numbers(key::step_lengths);
  g.period = r.integer(key::period);
  g.transient_steps = r.integer(key::transient_steps);
  g.floquet_multipliers = r.complex_pairs(key::floquet_multipliers);
  g.max_floquet_modulus = r.real(key::max_floquet_modulus);
  return g;
}

}  // namespace pdw::plot
