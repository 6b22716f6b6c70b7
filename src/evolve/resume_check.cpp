#include "evolve/resume_check.hpp"

#include <algorithm>
#include <type_traits>
#include <variant>

#include "evolve/experiment_fields.hpp"
#include "evolve/keys_added_later.hpp"
#include "model/genes.hpp"

namespace pdw::evolve {
namespace {

// Start walkers are the same when their files and their walkers are (a file rewritten since counts).
bool same_walkers(const std::vector<StartWalker>& a, const std::vector<StartWalker>& b) {
  return std::ranges::equal(a, b, [](const StartWalker& x, const StartWalker& y) {
    return x.path == y.path && to_array(x.walker.genes) == to_array(y.walker.genes) && x.walker.slope == y.walker.slope &&
           x.walker.gravity == y.walker.gravity && x.walker.options.initial_push == y.walker.options.initial_push &&
           x.walker.options.stance_knee_latch == y.walker.options.stance_knee_latch;
  });
}

bool same(const SettingValue& a, const SettingValue& b) {
  if (a.index() != b.index()) return false;
  return std::visit(
      [&b](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::vector<StartWalker>>) return same_walkers(x, std::get<T>(b));
        else return x == std::get<T>(b);
      },
      a);
}

// `name` gives a field's name in the message: its key, or "stage[i].NAME" for a [[stage]] field.
template <class Target, class Name>
void compare(const std::vector<Field<Target>>& fields, const Target& run, const Target& now, Name name,
             std::vector<std::string>& changed) {
  for (const auto& f : fields) {
    if (f.key == "ga.generations" || f.key == "ga.threads" || f.key == "ga.speculate" || f.key == "curriculum.generations_per_slope") continue;
    const SettingValue a = f.get(run), b = f.get(now);
    if (!same(a, b)) changed.push_back(name(f) + " = " + setting_text(a) + " in the run, " + setting_text(b) + " now");
  }
}

}  // namespace

std::vector<std::string> settings_changed_since(const ExperimentConfig& run, const ExperimentConfig& now) {
  std::vector<std::string> changed;
  compare(config_fields(), run, now, [](const ConfigField& f) { return f.key; }, changed);
  const auto a = stages_of(run), b = stages_of(now);
  if (a.size() != b.size())
    changed.push_back("[[stage]]: " + std::to_string(a.size()) + " stages in the run, " + std::to_string(b.size()) + " now");
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    compare(stage_fields(), a[i], b[i], [i](const StageField& f) { return "stage[" + std::to_string(i) + "]." + f.name(); }, changed);
  return changed;
}

ResumeSettings resume_settings(const SavedConfig& saved, const ExperimentConfig& now) {
  ResumeSettings r{saved.config, now, {}};
  for (const auto& row : keys_added_later()) {
    if (!row.matters(r.run)) continue;
    const bool predates = std::ranges::find(saved.lacks, row.key) != saved.lacks.end();
    if (predates) set_legacy(r.run, row);
    else if (!has_legacy(r.run, row)) continue;  // a run of today's rule
    if (!has_defaults(r.now, row)) continue;     // the config says otherwise: settings_changed_since names it
    set_legacy(r.now, row);
    std::string settings;
    for (const auto& [key, text] : row.legacy)
      settings += (settings.empty() ? "" : ", ") + key + " = " + setting_text(find_config_field(key)->get(r.now));
    r.notes.push_back(predates ? "checkpoint predates " + row.key + ": resuming with " + settings + ", the rule it was made with (" +
                                     row.rule + ")"
                               : "the run was made with the rule before " + row.key + ": resuming with " + settings + " (" +
                                     row.rule + ")");
  }
  return r;
}

}  // namespace pdw::evolve
