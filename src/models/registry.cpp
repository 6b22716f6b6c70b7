#include "models/registry.hpp"

#include <functional>

#include "io/walker_json.hpp"
#include "models/mechanism/mechanism_model.hpp"
#include "models/ode_walker/ode_walker_model.hpp"
#include "models/rimless/rimless_model.hpp"
#include "models/simplest/simplest_model.hpp"

namespace pdw::models {
namespace {

using nlohmann::json;
namespace wj = io::walker_json;

using Open = std::function<std::unique_ptr<Model>(const json& doc, const std::string& source, const OpenOptions&)>;

struct Entry {
  ModelInfo info;
  Open open;
};

// The one list of models.  A new model: its folder, and a row here.
const std::vector<Entry>& entries() {
  static const std::vector<Entry> list{
      {{"ode_walker", "the paper's 11-gene walker in ODE (a gene walker file; the default for one)"}, ode_walker::open},
      {{"mechanism", "the exact planar model: a 'mechanism' file (compass gait, kneed, round feet) or a gene walker (model kneed)"},
       mechanism::open},
      {{"simplest", "the simplest walking model of Garcia et al. (1998)"},
       [](const json& d, const std::string& s, const OpenOptions&) { return simplest::open(d, s); }},
      {{"rimless_wheel", "a rimless wheel: n spokes of length l, a hub mass, a slope, plastic spoke impacts"},
       [](const json& d, const std::string& s, const OpenOptions&) { return rimless::open(d, s); }},
  };
  return list;
}

const Entry* find(const std::string& name) {
  for (const Entry& e : entries())
    if (e.info.name == name) return &e;
  return nullptr;
}

// --model's words for a gene walker's two models.
std::string gene_model(const std::string& flag) { return flag == "kneed" ? "mechanism" : "ode_walker"; }

std::string names() {
  std::string list;
  for (const Entry& e : entries()) list += (list.empty() ? "\"" : ", \"") + e.info.name + "\"";
  return list;
}

// The model the file names or implies.
std::string file_model(const json& doc, const std::string& source) {
  if (doc.contains("model")) {
    const json& m = doc["model"];
    if (m == "genes" || m == "ode") return "ode_walker";
    if (m == "kneed" || m == "exact") return "mechanism";
    if (!m.is_string() || !find(m.get<std::string>())) wj::fail(source, "'model' is " + wj::shown(m) + ", expected one of " + names());
    return m.get<std::string>();
  }
  if (doc.contains("mechanism")) return "mechanism";
  if (doc.contains("genes")) return "ode_walker";
  wj::fail(source, "names no model: expected a 'model' key (one of " + names() + "), or 'genes' (a gene walker) or 'mechanism' (the exact model)");
}

}  // namespace

const std::vector<ModelInfo>& registered_models() {
  static const std::vector<ModelInfo> infos = [] {
    std::vector<ModelInfo> v;
    for (const Entry& e : entries()) v.push_back(e.info);
    return v;
  }();
  return infos;
}

std::string models_help() {
  std::string text;
  for (const ModelInfo& m : registered_models()) text += (text.empty() ? "" : "; ") + m.name + ": " + m.what;
  return text;
}

std::unique_ptr<Model> parse_walker_model(const std::string& text, const std::string& source, const OpenOptions& o) {
  json doc = wj::parse_document(text, source);
  if (!doc.is_object()) wj::fail(source, "is " + wj::shown(doc) + ", expected a JSON object at the top level");
  std::string model = file_model(doc, source);
  // A gene walker has two models; --model (or the command's default) picks one.
  const bool genes = doc.contains("genes") && (model == "ode_walker" || model == "mechanism");
  if (genes) model = !o.model.empty() ? gene_model(o.model) : doc.contains("model") ? model : gene_model(o.gene_walker);
  else if (!o.model.empty() && gene_model(o.model) != model)
    wj::fail(source, "is a " + model + " walker, which has one model: " + field("model") + " " + o.model +
                         " picks the ODE walker or the exact model of a gene walker only (drop " + field("model") + ")");
  doc.erase("model");  // the models' own readers know their keys, not the registry's
  return find(model)->open(doc, source, o);
}

std::unique_ptr<Model> open_walker_file(const std::string& path, const OpenOptions& o) {
  return parse_walker_model(wj::read_text(path), path, o);
}

}  // namespace pdw::models
