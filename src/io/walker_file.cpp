#include "io/walker_file.hpp"

#include <set>

#include "io/atomic_file.hpp"
#include "io/input_file.hpp"
#include "io/walker_json.hpp"
#include "model/gene_check.hpp"

namespace pdw::io {
namespace {

using nlohmann::json;
using walker_json::fail;
using walker_json::number;
using walker_json::reject_unknown_keys;
using walker_json::shown;

}  // namespace

WalkerFile parse_walker(const std::string& text, const std::string& source, bool allow_out_of_range) {
  const json doc = walker_json::parse_document(text, source);
  if (!doc.is_object()) fail(source, "is " + shown(doc) + ", expected a JSON object at the top level");
  // A gene walker may say so ('model' "ode_walker", or the registry's other words for it).
  const bool named_gene = doc.contains("model") && (doc["model"] == "ode_walker" || doc["model"] == "genes" || doc["model"] == "ode");
  if (doc.contains("model") && !named_gene) {
    const std::string model = doc["model"].is_string() ? doc["model"].get<std::string>() : shown(doc["model"]);
    throw NotAGeneWalker("walker file '" + source + "': is a " + model + " walker ('model' is " + shown(doc["model"]) +
                             "), not a gene walker ('genes': the ODE walker's 11 genes)",
                         model);
  }
  if (doc.contains("mechanism"))
    throw NotAGeneWalker("walker file '" + source + "': describes a general mechanism ('mechanism', not 'genes'): only the "
                             "exact model simulates it, not a gene walker",
                         "mechanism");
  reject_unknown_keys(doc, {"format", "model", "genes", "slope", "gravity", "options", "theta_max", "provenance", "report"}, source, "");
  if (doc.contains("format") && doc["format"] != "pdw-walker/1")
    fail(source, "'format' is " + shown(doc["format"]) + ", expected \"pdw-walker/1\"");
  if (!doc.contains("genes")) fail(source, "missing object 'genes' (the 11 genes)");
  if (!doc["genes"].is_object())
    fail(source, "'genes' is " + shown(doc["genes"]) + ", expected an object of the 11 genes, e.g. {\"sphere_radius\": 0.2363, ...}");

  WalkerFile out;
  const json& genes = doc["genes"];
  std::set<std::string> gene_names;
  std::array<double, gene_count> values{};
  for (std::size_t i = 0; i < gene_count; ++i) {
    const std::string name(gene_table[i].name);
    gene_names.insert(name);
    values[i] = number(genes, name, source, "genes.");
  }
  reject_unknown_keys(genes, gene_names, source, "genes.");
  out.walker.genes = genes_from_array(values);
  out.walker.slope = number(doc, "slope", source, "");
  out.walker.gravity = number(doc, "gravity", source, "");
  if (!(out.walker.gravity > 0)) fail(source, "'gravity' must be > 0, got " + shown(doc["gravity"]));
  if (!(out.walker.slope > -1.5 && out.walker.slope < 1.5))
    fail(source, "'slope' must be an angle in radians within (-1.5, 1.5), got " + shown(doc["slope"]));

  if (doc.contains("options")) {
    const json& opt = doc["options"];
    if (!opt.is_object()) fail(source, "'options' is " + shown(opt) + ", expected an object");
    reject_unknown_keys(opt, {"initial_push", "stance_knee_latch"}, source, "options.");
    if (opt.contains("initial_push")) out.walker.options.initial_push = number(opt, "initial_push", source, "options.");
    if (opt.contains("stance_knee_latch")) {
      if (!opt["stance_knee_latch"].is_boolean())
        fail(source, "'options.stance_knee_latch' is " + shown(opt["stance_knee_latch"]) + ", expected true or false");
      out.walker.options.stance_knee_latch = opt["stance_knee_latch"].get<bool>();
    }
  }
  if (doc.contains("theta_max")) {
    out.theta_max = number(doc, "theta_max", source, "");
    if (!(out.theta_max >= theta_gene.hi && out.theta_max <= 1.5))
      fail(source, "'theta_max' is " + shown(doc["theta_max"]) + ", expected a number in [0.3, 1.5]");
  }
  for (const auto& v : gene_range_violations(out.walker, out.theta_max)) {
    if (!allow_out_of_range) fail(source, v.message() + " (pass " + field("allow_out_of_range") + " to explore outside the paper's ranges)");
    out.warnings.push_back(v.message());
  }
  if (doc.contains("provenance")) out.provenance = doc["provenance"];
  if (doc.contains("report")) out.report = doc["report"];
  return out;
}

WalkerFile load_walker_file(const std::filesystem::path& path, bool allow_out_of_range) {
  const std::string text = walker_json::read_text(path);
  return parse_walker(text, path.string(), allow_out_of_range);
}

std::string not_evolvable(const NotAGeneWalker& e) {
  return std::string(e.what()) + ": only a gene walker (model \"ode_walker\", the paper's 11 genes) can be evolved, not a " +
         e.model + " walker";
}

json walker_to_json(const Walker& walker) {
  json genes = json::object();
  const auto values = to_array(walker.genes);
  for (std::size_t i = 0; i < gene_count; ++i) genes[std::string(gene_table[i].name)] = values[i];
  return {{"format", "pdw-walker/1"},
          {"genes", genes},
          {"slope", walker.slope},
          {"gravity", walker.gravity},
          {"options",
           {{"initial_push", walker.options.initial_push}, {"stance_knee_latch", walker.options.stance_knee_latch}}}};
}

void save_walker_file(const std::filesystem::path& path, const Walker& walker, double theta_max,
                      const json& provenance, const json& report) {
  json doc = walker_to_json(walker);
  if (theta_max != theta_gene.hi) doc["theta_max"] = theta_max;
  if (!provenance.is_null()) doc["provenance"] = provenance;
  if (!report.is_null()) doc["report"] = report;
  write_file_atomically(path, doc.dump(2) + "\n");
}

}  // namespace pdw::io
