#include "io/experiment_config_toml.hpp"

#include <sstream>
#include <stdexcept>
#include <toml++/toml.h>

#include "io/experiment_config_json.hpp"
#include "io/input_file.hpp"

namespace pdw::io {
namespace {

using nlohmann::json;

json node_json(const toml::node& n, const std::string& source) {
  if (const auto* t = n.as_table()) {
    json out = json::object();
    for (const auto& [k, v] : *t) out[std::string(k.str())] = node_json(v, source);
    return out;
  }
  if (const auto* a = n.as_array()) {
    json out = json::array();
    for (const auto& v : *a) out.push_back(node_json(v, source));
    return out;
  }
  if (const auto* v = n.as_integer()) return v->get();
  if (const auto* v = n.as_floating_point()) return v->get();
  if (const auto* v = n.as_boolean()) return v->get();
  if (const auto* v = n.as_string()) return v->get();
  std::ostringstream s;
  s << "config '" << source << "': line " << n.source().begin.line << " holds a date or time, which no key takes";
  throw InputError(s.str());
}

}  // namespace

json toml_as_json(const std::string& text, const std::string& source) {
  try {
    return node_json(toml::parse(text, source), source);
  } catch (const toml::parse_error& e) {
    std::ostringstream s;
    s << "config '" << source << "': not valid TOML at line " << e.source().begin.line << ": " << e.description();
    throw InputError(s.str());
  }
}

evolve::ExperimentConfig parse_experiment_config(const std::string& text, const std::string& source) {
  return experiment_config_from_json(toml_as_json(text, source), source, std::filesystem::path(source).parent_path());
}

namespace {

json config_json(const std::filesystem::path& path) {
  std::string text;
  json j;
  try {
    text = read_input_file(path, kMaxConfigBytes, "config");
    j = path.extension() == ".json" ? parse_json_input(text) : toml_as_json(text, path.string());
  } catch (const InputError& e) {
    throw InputError("config '" + path.string() + "': " + e.what());
  }
  // A config that sets nothing would run the paper's full experiment (300 generations at slope
  // 0.2974) without a word: an empty file given by mistake is more likely than that wish.
  if (j.is_object() && j.empty())
    throw InputError("config '" + path.string() +
                             "' sets no key (it is empty or only comments); the paper's full experiment is "
                             "assets/configs/paper.toml, every key at the paper's value");
  return j;
}

}  // namespace

evolve::ExperimentConfig load_experiment_config(const std::filesystem::path& path) {
  return experiment_config_from_json(config_json(path), path.string(), path.parent_path());
}

ConfigAndGaps load_experiment_config(const std::filesystem::path& path, const std::vector<std::string>& keys) {
  const json j = config_json(path);
  ConfigAndGaps out{experiment_config_from_json(j, path.string(), path.parent_path()), {}};
  for (const auto& key : keys) {
    const auto dot = key.find('.');
    const auto section = j.find(key.substr(0, dot));
    if (section == j.end() || !section->contains(key.substr(dot + 1))) out.missing.push_back(key);
  }
  return out;
}

}  // namespace pdw::io
