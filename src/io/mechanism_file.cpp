#include "io/mechanism_file.hpp"

#include <stdexcept>

#include "io/walker_json.hpp"
#include "kneed/from_genes.hpp"
#include "kneed/stride_map.hpp"

namespace pdw::io {
namespace {

using nlohmann::json;
using walker_json::fail;
using walker_json::number;
using walker_json::reject_unknown_keys;
using walker_json::shown;

kneed::Segment segment(const json& parent, const std::string& name, const std::string& source) {
  const json& s = walker_json::object(parent, name, source, "mechanism.", "length, mass, com_along, com_across, inertia");
  const std::string where = "mechanism." + name + ".";
  reject_unknown_keys(s, {"length", "mass", "com_along", "com_across", "inertia"}, source, where);
  return {number(s, "length", source, where), number(s, "mass", source, where), number(s, "com_along", source, where),
          number(s, "com_across", source, where), number(s, "inertia", source, where)};
}

kneed::Mechanism mechanism(const json& doc, const std::string& source) {
  const json& m = walker_json::object(doc, "mechanism", source, "", "thigh, shank, foot, hip_mass, knees");
  reject_unknown_keys(m, {"thigh", "shank", "foot", "hip_mass", "knees"}, source, "mechanism.");
  kneed::Mechanism out;
  out.thigh = segment(m, "thigh", source);
  out.shank = segment(m, "shank", source);
  const json& foot = walker_json::object(m, "foot", source, "mechanism.", "radius, forward");
  reject_unknown_keys(foot, {"radius", "forward"}, source, "mechanism.foot.");
  out.foot = {number(foot, "radius", source, "mechanism.foot."), number(foot, "forward", source, "mechanism.foot.")};
  out.hip_mass = number(m, "hip_mass", source, "mechanism.");
  const std::string modes = "\"free\", \"locked\", \"stance_latch\" or \"bilateral_latch\"";
  if (!m.contains("knees")) fail(source, "missing key 'mechanism.knees' (" + modes + ")");
  const json& knees = m["knees"];
  if (knees == "locked") out.knees_locked = true;
  else if (knees == "stance_latch") out.stance_knee_latch = true;
  else if (knees == "bilateral_latch") out.stance_knee_latch = out.latch_holds_heel_strike = true;
  else if (knees != "free") fail(source, "'mechanism.knees' is " + shown(knees) + ", expected " + modes);
  out.slope = number(doc, "slope", source, "");
  out.gravity = number(doc, "gravity", source, "");
  try {
    kneed::validate(out);
  } catch (const std::invalid_argument& e) {
    fail(source, e.what());
  }
  return out;
}

kneed::WalkStart section_start(const json& doc, const kneed::Mechanism& m, const std::string& source) {
  const std::vector<std::string> names = kneed::section_coordinates();
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  const json& s = walker_json::object(doc, "start", source, "", "a section state just after a heel strike: " + list);
  reject_unknown_keys(s, std::set<std::string>(names.begin(), names.end()), source, "start.");
  Eigen::VectorXd x(static_cast<Eigen::Index>(names.size()));
  for (std::size_t i = 0; i < names.size(); ++i) x(static_cast<Eigen::Index>(i)) = number(s, names[i], source, "start.");
  return {kneed::state_from_section(m, x), true};
}

}  // namespace

KneedWalkerFile parse_kneed_walker(const std::string& text, const std::string& source, bool allow_out_of_range) {
  const json doc = walker_json::parse_document(text, source);
  if (!doc.is_object()) fail(source, "is " + shown(doc) + ", expected a JSON object at the top level");
  KneedWalkerFile out;
  if (!doc.contains("mechanism")) {
    // A gene walker: the ODE walker's reader, then the same bodies as the exact model's mechanism.
    const WalkerFile genes = parse_walker(text, source, allow_out_of_range);
    out.genes = genes.walker;
    out.provenance = genes.provenance;
    out.warnings = genes.warnings;
    try {
      out.mechanism = kneed::mechanism_from_walker(genes.walker);
      kneed::validate(out.mechanism);
      out.start = {kneed::initial_state(genes.walker), false};
    } catch (const std::invalid_argument& e) {
      fail(source, std::string("the exact model cannot represent this walker: ") + e.what());
    }
    return out;
  }
  reject_unknown_keys(doc, {"format", "mechanism", "slope", "gravity", "start", "ignore_mid_stance_scuff", "provenance"},
                      source, "");
  if (doc.contains("format") && doc["format"] != "pdw-walker/1")
    fail(source, "'format' is " + shown(doc["format"]) + ", expected \"pdw-walker/1\"");
  out.mechanism = mechanism(doc, source);
  if (!(std::abs(out.mechanism.slope) < 1.5))
    fail(source, "'slope' must be an angle in radians within (-1.5, 1.5), got " + shown(doc["slope"]));
  out.start = section_start(doc, out.mechanism, source);
  if (doc.contains("ignore_mid_stance_scuff")) {
    if (!doc["ignore_mid_stance_scuff"].is_boolean())
      fail(source, "'ignore_mid_stance_scuff' is " + shown(doc["ignore_mid_stance_scuff"]) + ", expected true or false");
    out.ignore_mid_stance_scuff = doc["ignore_mid_stance_scuff"].get<bool>();
  }
  if (doc.contains("provenance")) out.provenance = doc["provenance"];
  return out;
}

KneedWalkerFile load_kneed_walker_file(const std::filesystem::path& path, bool allow_out_of_range) {
  const std::string text = walker_json::read_text(path);
  return parse_kneed_walker(text, path.string(), allow_out_of_range);
}

namespace {

const char* knees_text(const kneed::Mechanism& m) {
  if (m.knees_locked) return "locked";
  if (m.latch_holds_heel_strike) return "bilateral_latch";
  return m.stance_knee_latch ? "stance_latch" : "free";
}

}  // namespace

json mechanism_to_json(const kneed::Mechanism& m) {
  auto segment = [](const kneed::Segment& s) {
    return json{{"length", s.length}, {"mass", s.mass}, {"com_along", s.com_along}, {"com_across", s.com_across},
                {"inertia", s.inertia}};
  };
  return {{"thigh", segment(m.thigh)},
          {"shank", segment(m.shank)},
          {"foot", {{"radius", m.foot.radius}, {"forward", m.foot.forward}}},
          {"hip_mass", m.hip_mass},
          {"knees", knees_text(m)}};
}

evolve::KneedWalker kneed_walker(const KneedWalkerFile& file) {
  evolve::KneedWalker walker{file.mechanism, file.start, {}};
  walker.settings.ignore_mid_stance_scuff = file.ignore_mid_stance_scuff;
  return walker;
}

}  // namespace pdw::io
