#include "evolve/keys_added_later.hpp"

#include <algorithm>
#include <stdexcept>

#include "evolve/experiment_fields.hpp"

namespace pdw::evolve {

const std::vector<KeyAddedLater>& keys_added_later() {
  // stability.max_period (commit 4e0b6c3): before it the score tried the orbits of periods 1 and 2,
  // the one the walk's last section repeats more closely first.  That is the closest-lag rule over
  // lags 1 and 2, not max_period 2 with today's smallest-repeat rule (a period-1 walk with a
  // negative multiplier repeats more closely after 2 steps: the old rule solved P^2 first and
  // reduced it, a Newton from another guess).  An echo with max_period and without period_rule
  // was made with smallest-repeat, its default.
  static const std::vector<KeyAddedLater> rows{
      {"stability.max_period",
       {{"stability.max_period", "2"}, {"stability.period_rule", "closest-lag"}},
       "the orbit of period 1 or 2, the one the walk's last section repeats more closely first",
       [](const ExperimentConfig& c) { return c.problem.fitness == FitnessMode::stability; }},
  };
  return rows;
}

void set_legacy(ExperimentConfig& config, const KeyAddedLater& row) {
  for (const auto& [key, text] : row.legacy) set_from_flag(config, key, key, text);
}

namespace {

const ConfigField& field_of(const std::string& key) {
  const ConfigField* f = find_config_field(key);
  if (!f) throw std::logic_error("keys_added_later: no config field '" + key + "'");
  return *f;
}

}  // namespace

bool has_defaults(const ExperimentConfig& config, const KeyAddedLater& row) {
  return std::ranges::all_of(row.legacy, [&](const auto& setting) {
    const ConfigField& f = field_of(setting.first);
    return setting_text(f.get(config)) == setting_text(f.paper);
  });
}

bool has_legacy(const ExperimentConfig& config, const KeyAddedLater& row) {
  ExperimentConfig legacy = config;
  set_legacy(legacy, row);
  return std::ranges::all_of(row.legacy, [&](const auto& setting) {
    const ConfigField& f = field_of(setting.first);
    return setting_text(f.get(config)) == setting_text(f.get(legacy));
  });
}

}  // namespace pdw::evolve
