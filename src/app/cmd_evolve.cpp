// pdw evolve: the paper's GA over the walker's genes, checkpointed every generation; the work is
// commands::evolve.  This file defines the flags and prints the progress and the best walker.
#include <iostream>

#include "app/command_registry.hpp"
#include "app/flags.hpp"
#include "app/terminal.hpp"
#include "commands/evolve.hpp"

namespace {

void add_evolve(CLI::App& app) {
  auto o = std::make_shared<pdw::commands::EvolveRequest>();
  auto* cmd = app.add_subcommand("evolve", "Evolve walkers with the paper's genetic algorithm (sections 5-6)");
  cmd->add_option("--config", o->config, "Experiment config: TOML, or the config.json of a run; default: the paper's values (assets/configs/paper.toml)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "Output folder: evolution.csv, best.json, population.json, config.json, checkpoint.json")
      ->capture_default_str();
  for (const char* key : {"ga.seed", "ga.threads", "ga.population", "ga.generations"}) pdw::app::add_field_flag(*cmd, key, o->fields);
  cmd->add_option("--start-from", o->start_from,
                  "Walker file(s) whose genes, and mutated clones of them, make the first population (overrides walker.start_from)")
      ->check(CLI::ExistingFile);
  pdw::app::add_run_folder_flags(*cmd, o->resume, o->force, "Continue from OUT/checkpoint.json (bit-identical to an uninterrupted run)");
  cmd->callback([o] {
    const auto result = pdw::app::with_run_folder_flags([&] { return pdw::commands::evolve(*o, pdw::app::evolve_progress()); });
    std::cout << "pdw evolve: " << result.verdict_line() << "\n";
  });
}

const pdw::app::CommandRegistration evolve_registration{"evolve", 20, add_evolve};

}  // namespace
