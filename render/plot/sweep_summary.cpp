#include "render/plot/sweep_summary.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "io/input_file.hpp"
#include "io/output_schema.hpp"

namespace pdw::plot {
namespace {

namespace key = io::schema::sweep;

using nlohmann::json;

// A JSON value with its path, so every error says where it is.
struct Node {
  const json& value;
  std::string path;
  const std::string& source;

  [[noreturn]] void fail(const std::string& expected) const {
    throw SweepJsonError(source + ": key '" + path + "' should be " + expected + ", found " + value.dump().substr(0, 60));
  }
  const json* find(const std::string& key) const {
    const auto it = value.find(key);
    return it == value.end() || it->is_null() ? nullptr : &*it;
  }
  Node at(const std::string& key) const {
    const json* v = find(key);
    if (!v) throw SweepJsonError(source + ": key '" + path + "." + key + "' is missing");
    return {*v, path + "." + key, source};
  }
  std::vector<Node> items() const {
    if (!value.is_array()) fail("an array");
    std::vector<Node> out;
    for (std::size_t i = 0; i < value.size(); ++i) out.push_back({value[i], path + "[" + std::to_string(i) + "]", source});
    return out;
  }
  double real() const {
    if (!value.is_number()) fail("a number");
    return value.get<double>();
  }
  int integer() const {
    if (!value.is_number_integer()) fail("an integer");
    return value.get<int>();
  }
  bool boolean() const {
    if (!value.is_boolean()) fail("true or false");
    return value.get<bool>();
  }
  std::string text() const {
    if (!value.is_string()) fail("a string");
    return value.get<std::string>();
  }
  std::vector<double> reals() const {
    std::vector<double> out;
    for (const Node& e : items()) out.push_back(e.real());
    return out;
  }
  std::vector<std::vector<double>> rows() const {
    std::vector<std::vector<double>> out;
    for (const Node& e : items()) out.push_back(e.reals());
    return out;
  }
};

SweepOrbit orbit(const Node& p) {
  SweepOrbit o;
  o.slope = p.at(key::slope).real();
  o.stable = p.at(key::stable).boolean();
  o.step_periods = p.at(key::step_periods).reals();
  o.states = p.at(key::orbit).rows();
  const auto multipliers = p.at(key::multipliers).items();
  const json* pinned = p.find(key::pinned);
  for (std::size_t i = 0; i < multipliers.size(); ++i) {
    const auto pair = multipliers[i].reals();
    if (pair.size() != 2) multipliers[i].fail("a [re, im] pair");
    const bool is_pinned = pinned && pinned->is_array() && i < pinned->size() && (*pinned)[i].is_boolean() &&
                           (*pinned)[i].get<bool>();
    if (!is_pinned) o.moduli.push_back(std::hypot(pair[0], pair[1]));
  }
  if (o.step_periods.size() != o.states.size())
    p.fail("a point whose 'step_periods' and 'orbit' have the same length");
  return o;
}

}  // namespace

SweepSummary parse_sweep_summary(std::string_view json_text, const std::string& source) {
  json root;
  try {
    root = io::parse_json_input(json_text);  // the limits of every user file: depth, repeated keys
  } catch (const io::InputError& e) {
    throw SweepJsonError(source + ": " + e.what());
  }
  if (!root.is_object()) throw SweepJsonError(source + ": expected a JSON object at the top level");
  const Node top{root, "", source};
  const auto child = [&](const char* key) { return Node{*top.find(key), key, source}; };
  SweepSummary s;
  if (top.find(key::section_coordinates))
    for (const Node& n : child(key::section_coordinates).items()) s.section_coordinates.push_back(n.text());
  if (top.find(key::branches))
    for (const Node& b : child(key::branches).items()) {
      SweepBranchSummary branch;
      branch.period = b.at(key::period).integer();
      for (const Node& p : b.at(key::points).items()) branch.points.push_back(orbit(p));
      s.branches.push_back(std::move(branch));
    }
  if (top.find(key::bifurcations))
    for (const Node& f : child(key::bifurcations).items()) {
      SweepMark m;
      m.kind = f.at(key::kind).text();
      m.slope = f.at(key::slope).real();
      m.period_before = f.at(key::period_before).integer();
      if (f.find(key::period_after)) m.period_after = f.at(key::period_after).integer();
      if (f.find(key::step_periods)) m.step_periods = f.at(key::step_periods).reals();
      if (f.find(key::fixed_point)) m.fixed_point = f.at(key::fixed_point).reals();
      s.bifurcations.push_back(std::move(m));
    }
  if (top.find(key::brute_force)) {
    const Node d = child(key::brute_force);
    if (d.find(key::kept_steps)) s.kept_steps = d.at(key::kept_steps).integer();
    if (d.find(key::fell_at)) s.fell_at = d.at(key::fell_at).real();
    for (const Node& a : d.at(key::samples).items()) {
      SweepSample sample;
      sample.slope = a.at(key::slope).real();
      if (a.find(key::period)) sample.period = a.at(key::period).integer();
      sample.step_periods = a.at(key::step_periods).reals();
      sample.states = a.at(key::sections).rows();
      if (sample.step_periods.size() != sample.states.size())
        a.fail("a sample whose 'step_periods' and 'sections' have the same length");
      s.brute_force.push_back(std::move(sample));
    }
  }
  return s;
}

}  // namespace pdw::plot
