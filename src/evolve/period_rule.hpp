#pragma once
// How a walk's gait period is read from its last sections (walk_period.hpp has the rules): the
// value type alone, for the config (stability.period_rule) that names it.

namespace pdw::evolve {

enum class PeriodRule {
  smallest_repeat,  // "smallest-repeat": the smallest k whose last whole cycle repeats within a tolerance
  closest_lag,      // "closest-lag": the lag whose last section repeats most closely (the score's rule before max_period)
};

}  // namespace pdw::evolve
