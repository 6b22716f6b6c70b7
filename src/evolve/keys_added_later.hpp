#pragma once
// Config keys added after runs were made without them.  A run's echo (config.json) from before a
// key lacks it, and reading the key as today's default would resume another run than the one
// made: stability.max_period (8) scores periods up to 8 where the score had looked at 1 and 2.  Each
// key added later whose default changes what a run does has a row here: the settings that
// reproduce a run made before it.  A key whose default is what runs before it did needs no row.

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "evolve/experiment_config.hpp"

namespace pdw::evolve {

struct KeyAddedLater {
  std::string key;  // the key an older echo lacks
  // The settings (key, value as a config writes it) of a run made before the key: the key's own
  // and any added with it later whose default is not that run's either.
  std::vector<std::pair<std::string, std::string>> legacy;
  std::string rule;  // what the run did then, in words
  std::function<bool(const ExperimentConfig&)> matters;  // the runs the key changes (others resume as they are)
};

// In the order the keys were added.
const std::vector<KeyAddedLater>& keys_added_later();

// `config` with the legacy settings of `row`; throws SettingError should a row's value be bad.
void set_legacy(ExperimentConfig& config, const KeyAddedLater& row);
// Whether `config` holds today's defaults, or the legacy values, for every setting of `row`'s list.
bool has_defaults(const ExperimentConfig& config, const KeyAddedLater& row);
bool has_legacy(const ExperimentConfig& config, const KeyAddedLater& row);

}  // namespace pdw::evolve
