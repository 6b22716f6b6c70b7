#pragma once
// The walker problem's metrics by name: what each evaluation reports besides its fitness, stored
// in ga::Evaluation::metrics (and evolution.csv's best_ columns) in the order of metric_names().

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "ga/state.hpp"

namespace pdw::evolve {

struct WalkerMetrics {
  double steps = 0;     // heel strikes of the reported simulation (the fewest over the slope offsets)
  double distance = 0;  // of the reported simulation
  double sim_time = 0;  // simulated time summed over the slope offsets (what the evaluation cost)

  static std::vector<std::string> names() { return {"steps", "distance", "sim_time"}; }
  std::vector<double> values() const { return {steps, distance, sim_time}; }
  // The metrics of `values` (in names()' order); nothing when they are not the walker's.
  static std::optional<WalkerMetrics> from(std::span<const double> values) {
    if (values.size() != 3) return std::nullopt;
    return WalkerMetrics{values[0], values[1], values[2]};
  }
};

// The steps of the last generation's fittest walker (0 before the first generation is scored).
inline int best_steps(const ga::GaState& state) {
  if (state.history.empty()) return 0;
  const auto m = WalkerMetrics::from(state.history.back().best_metrics);
  return m ? static_cast<int>(m->steps) : 0;
}

}  // namespace pdw::evolve
