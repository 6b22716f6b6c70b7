#pragma once
// An evolve::RunStore that keeps everything in memory, so tests call the experiment as a function
// and look at what it kept: every saved state per phase, the winners, the curriculum rows.
#include <map>
#include <string>
#include <vector>

#include "evolve/run_store.hpp"

namespace pdw_test {

class MemoryStore final : public pdw::evolve::RunStore {
 public:
  struct Kept {
    pdw::evolve::Winner winner;
    pdw::ga::GaState state;
    pdw::evolve::ExperimentConfig config;
  };
  std::vector<pdw::evolve::ExperimentConfig> configs;
  std::vector<std::string> lacks;  // the keys added later the last config is to lack, as an old echo would
  std::map<std::string, std::vector<pdw::ga::GaState>> generations;  // every save, in order
  std::map<std::string, Kept> winners;
  std::vector<pdw::evolve::CurriculumStep> curriculum;
  std::string promoted = "(none)";

  void save_config(const pdw::evolve::ExperimentConfig& c) override { configs.push_back(c); }
  std::optional<pdw::evolve::SavedConfig> load_config() override {
    if (configs.empty()) return std::nullopt;
    return pdw::evolve::SavedConfig{configs.back(), lacks};
  }
  std::string config_name() const override { return "memory:config"; }
  std::optional<pdw::ga::GaState> load_checkpoint(const std::string& phase) override {
    const auto it = generations.find(phase);
    if (it == generations.end() || it->second.empty()) return std::nullopt;
    return it->second.back();
  }
  void save_generation(const std::string& phase, const pdw::ga::GaState& s, std::optional<double>) override {
    generations[phase].push_back(s);
  }
  void save_winner(const std::string& phase, const pdw::evolve::Winner& w, const pdw::ga::GaState& s,
                   const pdw::evolve::ExperimentConfig& c) override {
    winners[phase] = {w, s, c};
  }
  void save_curriculum(const std::vector<pdw::evolve::CurriculumStep>& steps) override { curriculum = steps; }
  void promote_winner(const std::string& phase) override { promoted = phase; }
  std::string checkpoint_name(const std::string& phase) const override { return "memory:" + phase + "/checkpoint"; }
  std::string winner_name(const std::string& phase) const override { return "memory:" + phase + "/winner"; }

  const pdw::ga::GaState& last(const std::string& phase) const { return generations.at(phase).back(); }
};

}  // namespace pdw_test
