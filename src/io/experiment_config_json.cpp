#include "io/experiment_config_json.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "evolve/experiment_fields.hpp"
#include "io/input_file.hpp"
#include "io/walker_file.hpp"

namespace pdw::io {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using evolve::SettingType;
using evolve::SettingValue;

json value_json(const SettingValue& value) {
  struct Json {
    json operator()(bool b) const { return b; }
    json operator()(std::int64_t i) const { return i; }
    json operator()(double d) const { return d; }
    json operator()(const std::string& s) const { return s; }
    json operator()(const std::vector<double>& v) const { return v; }
    json operator()(const std::vector<evolve::StartWalker>& v) const {
      json paths = json::array();
      for (const auto& w : v) paths.push_back(w.path.string());
      return paths;
    }
  };
  return std::visit(Json{}, value);
}

template <class Target>
json fields_json(const std::vector<evolve::Field<Target>>& fields, const Target& target, const std::string& section) {
  json out = json::object();
  for (const auto& f : fields)
    if (f.section() == section) out[f.name()] = value_json(f.get(target));
  return out;
}

// A value as the user wrote it, for messages (JSON would print NaN and infinities as null).
std::string typed_text(const json& v) {
  if (v.is_number_float() && !std::isfinite(v.get<double>()))
    return std::isnan(v.get<double>()) ? "nan" : (v.get<double>() > 0 ? "inf" : "-inf");
  return v.dump();
}

struct ConfigReader {
  const std::string& source;
  const fs::path& base_dir;

  std::string name(const std::string& key) const { return "config '" + source + "': key '" + key + "'"; }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(name(key) + " " + what);
  }

  [[noreturn]] void bad(const std::string& key, const json& v, const evolve::Setting& s) const {
    throw evolve::SettingError(name(key) + " = " + typed_text(v) + ": expected " + s.expected());
  }

  std::vector<evolve::StartWalker> walkers(const json& v, const std::string& key, const evolve::Setting& s) const {
    std::vector<std::string> paths;
    if (v.is_string()) paths.push_back(v.get<std::string>());
    else if (!v.is_array()) bad(key, v, s);
    for (const auto& p : v.is_array() ? v : json::array()) {
      if (!p.is_string()) bad(key, v, s);
      paths.push_back(p.get<std::string>());
    }
    std::vector<evolve::StartWalker> out;
    for (const auto& p : paths) {
      const fs::path file = fs::absolute(base_dir / p).lexically_normal();
      try {
        out.push_back({file, load_walker_file(file).walker});
      } catch (const NotAGeneWalker& e) {
        fail(key, "= \"" + p + "\": " + not_evolvable(e));
      } catch (const WalkerFileError& e) {
        fail(key, "= \"" + p + "\": " + e.what());
      }
    }
    return out;
  }

  // The JSON value as a value of setting `s`, its range checked.
  SettingValue value(const json& v, const std::string& key, const evolve::Setting& s) const {
    SettingValue out;
    switch (s.type) {
      case SettingType::boolean:
        if (!v.is_boolean()) bad(key, v, s);
        out = v.get<bool>();
        break;
      case SettingType::integer:
        if (!v.is_number_integer() ||
            (v.is_number_unsigned() && v.get<std::uint64_t>() > std::uint64_t(std::numeric_limits<std::int64_t>::max())))
          bad(key, v, s);
        out = v.get<std::int64_t>();
        break;
      case SettingType::number:
        if (!v.is_number()) bad(key, v, s);
        out = v.get<double>();
        break;
      case SettingType::numbers: {
        std::vector<double> list;
        if (!v.is_array()) bad(key, v, s);
        for (const auto& e : v) {
          if (!e.is_number()) bad(key, v, s);
          list.push_back(e.get<double>());
        }
        out = list;
        break;
      }
      case SettingType::text:
      case SettingType::choice:
        if (!v.is_string()) bad(key, v, s);
        out = v.get<std::string>();
        break;
      case SettingType::walker_files: out = walkers(v, key, s); break;
    }
    s.check(out, name(key), typed_text(v));
    return out;
  }

  const json* section(const json& root, const std::string& key) const {
    const auto it = root.find(key);
    if (it == root.end()) return nullptr;
    if (!it->is_object()) fail(key, "must be a table [" + key + "]");
    return &*it;
  }

  // Applies every key of `table` (section `section`, named `where` in messages) to `target`.
  template <class Target>
  void apply(const json& table, const std::string& section, const std::string& where,
             const std::vector<evolve::Field<Target>>& fields, Target& target) const {
    for (const auto& [k, v] : table.items()) {
      const evolve::Field<Target>* field = nullptr;
      std::string known;
      for (const auto& f : fields) {
        if (f.section() != section) continue;
        if (f.name() == k) field = &f;
        known += (known.empty() ? "" : ", ") + f.name();
      }
      if (!field) fail(where + k, "is unknown (expected one of: " + known + ")");
      field->set(target, value(v, where + k, field->setting));
    }
  }
};

}  // namespace

json to_json(const evolve::ExperimentConfig& config) {
  json out = json::object();
  for (const auto& s : evolve::config_sections()) {
    if (s.name != "stage") {
      out[s.name] = fields_json(evolve::config_fields(), config, s.name);
      continue;
    }
    out["stage"] = json::array();
    for (const auto& stage : evolve::stages_of(config)) out["stage"].push_back(fields_json(evolve::stage_fields(), stage, "stage"));
  }
  return out;
}

evolve::ExperimentConfig experiment_config_from_json(const json& root, const std::string& source, const fs::path& base_dir) {
  const ConfigReader r{source, base_dir};
  if (!root.is_object()) throw InputError("config '" + source + "': expected tables of keys at the top level");
  evolve::ExperimentConfig c = evolve::paper_config();
  std::string sections;
  for (const auto& s : evolve::config_sections()) sections += (sections.empty() ? "" : ", ") + s.name;
  for (const auto& item : root.items())
    if (std::ranges::none_of(evolve::config_sections(), [&](const auto& s) { return s.name == item.key(); }))
      r.fail(item.key(), "is unknown (expected one of: " + sections + ")");
  for (const auto& s : evolve::config_sections()) {
    if (s.name == "stage") continue;
    if (const json* t = r.section(root, s.name)) r.apply(*t, s.name, s.name + ".", evolve::config_fields(), c);
  }
  if (const auto it = root.find("stage"); it != root.end()) {
    if (!it->is_array() || it->empty()) r.fail("stage", "must be a non-empty array of tables [[stage]]");
    std::vector<evolve::StageSettings> stages;
    for (std::size_t i = 0; i < it->size(); ++i) {
      const std::string where = "stage[" + std::to_string(i) + "]";
      if (!(*it)[i].is_object()) r.fail(where, "must be a table");
      stages.push_back(evolve::default_stage(i));
      r.apply((*it)[i], "stage", where + ".", evolve::stage_fields(), stages.back());
    }
    evolve::set_stages(c, stages);
  }
  try {
    evolve::validate(c);
  } catch (const evolve::SettingError& e) {
    throw InputError("config '" + source + "': " + e.what());
  }
  return c;
}

}  // namespace pdw::io
