#pragma once
// A resumed run carries on with the settings it was made with, or its files would mix two configs:
// the GA would continue the checkpoint's population of 80 while config.json and best.json's
// provenance said 20, or the robustness check would judge the checkpoint's walkers by another
// config's required_steps.  run_evolution refuses such a resume, naming every setting that differs.
// Three may differ: ga.generations and curriculum.generations_per_slope (a resume may carry a run
// further; a curriculum stops at the first slope its budget does not pass, so a larger budget only
// continues that slope) and ga.threads (results do not depend on it).  A run made before a key was
// added (its echo lacks the key) was made with that key's legacy settings (keys_added_later.hpp),
// and is resumed with them.

#include <string>
#include <vector>

#include "evolve/experiment_config.hpp"
#include "evolve/run_store.hpp"

namespace pdw::evolve {

// Every setting of `now` that differs from `run`'s, as "KEY = RUN_VALUE in the run, NOW_VALUE now"
// in the order of a config file; empty when the run may be resumed with `now`.
std::vector<std::string> settings_changed_since(const ExperimentConfig& run, const ExperimentConfig& now);

// The run's settings and the settings to resume it with.  For each key added later that matters to
// the run (keys_added_later.hpp): where the run's echo lacks it (saved.lacks) the run has the key's
// legacy settings; and a run with them (from its echo's time, or resumed so before) is resumed with
// them when `now` holds today's defaults for them (a config from before the key, or one that leaves
// it out), said in a note: "checkpoint predates K: resuming with K = V, ..., the rule it was made with
// (RULE)", or "the run was made with the rule before K: ...".  A `now` that sets them otherwise keeps
// its values, and settings_changed_since names them.
struct ResumeSettings {
  ExperimentConfig run, now;
  std::vector<std::string> notes;
};
ResumeSettings resume_settings(const SavedConfig& saved, const ExperimentConfig& now);

}  // namespace pdw::evolve
