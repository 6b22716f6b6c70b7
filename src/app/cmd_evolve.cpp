// pdw evolve: the paper's GA over the walker's genes, checkpointed every generation.
#include <iostream>

#include "app/command_registry.hpp"
#include "app/evolve_into.hpp"
#include "app/flags.hpp"
#include "io/experiment_config_toml.hpp"
#include "io/output_schema.hpp"
#include "io/walker_file.hpp"

namespace {

struct Options {
  std::string config;
  std::vector<std::string> start_from;
  std::string out = "evolve-out";
  std::shared_ptr<pdw::app::FieldFlags> fields = std::make_shared<pdw::app::FieldFlags>();
  bool resume = false;
};

void add(CLI::App& app) {
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("evolve", "Evolve walkers with the paper's genetic algorithm (sections 5-6)");
  cmd->add_option("--config", o->config, "Experiment config: TOML, or the config.json of a run; default: the paper's values (assets/configs/paper.toml)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "Output folder: evolution.csv, best.json, population.json, config.json, checkpoint.json")
      ->capture_default_str();
  for (const char* key : {"ga.seed", "ga.threads", "ga.population", "ga.generations"}) pdw::app::add_field_flag(*cmd, key, o->fields);
  cmd->add_option("--start-from", o->start_from,
                  "Walker file(s) whose genes, and mutated clones of them, make the first population (overrides walker.start_from)")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--resume", o->resume, "Continue from OUT/checkpoint.json (bit-identical to an uninterrupted run)");
  cmd->callback([o] {
    pdw::evolve::ExperimentConfig c = o->config.empty() ? pdw::evolve::paper_config() : pdw::io::load_experiment_config(o->config);
    pdw::app::apply_field_flags(*o->fields, c);
    if (!o->start_from.empty()) {
      c.start_from.clear();
      for (const std::filesystem::path path : o->start_from) {
        const auto file = std::filesystem::absolute(path).lexically_normal();
        c.start_from.push_back({file, pdw::io::load_walker_file(file).walker});
      }
    }
    const auto r = pdw::app::evolve_into(c, o->out, o->resume);
    std::cout << "pdw evolve: best walker " << (std::filesystem::path(o->out) / pdw::io::schema::file::best_json).string() << " walks "
              << r.best_steps << " steps"
              << (r.robust ? " (passed the robustness check" : " (did NOT pass the robustness check")
              << (c.certify.required ? (r.robust ? " and is certified" : " and the certificate") : "")
              << (r.certificate ? "; " + r.certificate->verdict_line() : std::string()) << ")\n";
  });
}

const pdw::app::CommandRegistration reg{"evolve", 20, add};

}  // namespace
