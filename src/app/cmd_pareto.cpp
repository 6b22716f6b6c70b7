// `pdw pareto [--slope G] [--population N] [--generations N] [--seed S] [--out DIR] ...`: the
// efficient mass distribution, a Pareto front of cost of transport against max |λ| found by
// NSGA-II in the exact model, its end points certified.  The work is commands::pareto; this file
// defines the flags and prints.
#include "app/command_registry.hpp"
#include "app/flags.hpp"
#include "app/terminal.hpp"
#include "commands/pareto.hpp"

namespace {

void run_pareto(const pdw::commands::ParetoRequest& request) {
  const auto r = pdw::commands::pareto(request, pdw::app::note_printer("pdw pareto"));
  if (!r.written.empty()) std::cerr << "pdw pareto: wrote " << request.out.string() << "/{pareto.csv,evaluations.csv,pareto.json,walkers/,figures/}\n";
  for (const auto& line : r.summary) std::cout << "pdw pareto: " << line << "\n";
}

void add_pareto(CLI::App& app) {
  using pdw::app::add_setting_flag, pdw::app::integer_setting, pdw::app::number_setting;
  auto o = std::make_shared<pdw::commands::ParetoRequest>();
  auto& s = o->settings;
  auto* cmd = app.add_subcommand("pareto", "The efficient mass distribution: a Pareto front of cost of transport against max |lambda| (NSGA-II, exact model)");
  add_setting_flag(*cmd, "--slope", s.slope, number_setting(1e-4, 0.5, "rad", "The slope the gaits are scored at"));
  add_setting_flag(*cmd, "--theta-max", s.theta_max, number_setting(0.01, 1.0, "rad", "Upper bound of the theta gene"));
  add_setting_flag(*cmd, "--push-max", s.push_max,
                   number_setting(0, 0.6, "rad per time unit", "Upper bound of the initial push gene; 0: from rest (no push gene)"));
  add_setting_flag(*cmd, "--walk-steps", s.walk_steps, integer_setting(20, 100000, "steps", "Strides of the walk from the start"));
  add_setting_flag(*cmd, "--max-period", s.max_period, integer_setting(1, 16, "steps", "Longest gait period looked for"));
  cmd->add_option("--cost", o->cost,
                  "Objective 1: lowest_slope (the cost of transport at the lowest slope the gait stays stable down to, default) "
                  "or at_slope (at the slope itself: sin(slope) for every steady gait)")
      ->check(CLI::IsMember({"lowest_slope", "at_slope"}));
  add_setting_flag(*cmd, "--low-end-step", s.low_end.step,
                   number_setting(1e-6, 0.5, "rad", "lowest_slope: first step down the slope"));
  add_setting_flag(*cmd, "--low-end-tolerance", s.low_end.tolerance,
                   number_setting(1e-9, 0.5, "rad", "lowest_slope: the lowest stable slope's accuracy"));
  add_setting_flag(*cmd, "--population", s.population, integer_setting(8, 10000, "", "NSGA-II population (a multiple of 4)"));
  add_setting_flag(*cmd, "--generations", s.generations, integer_setting(0, 100000, "", "NSGA-II generations"));
  add_setting_flag(*cmd, "--seed", s.seed, integer_setting(0, 4294967295LL, "", "Seed of the initial population and of NSGA-II"));
  add_setting_flag(*cmd, "--threads", s.threads, pdw::app::field_setting("ga.threads", "Threads (0 = all cores)"));
  cmd->add_flag("--no-certify", [o](std::int64_t) { o->certify = false; }, "Do not certify the front's end points");
  cmd->add_flag("--no-plot", [o](std::int64_t) { o->plot = false; }, "Write the files but no figure");
  cmd->add_option("--start-from", o->start_from, "Gene walker files: generation 0 is their genomes and mutated clones of them");
  add_setting_flag(*cmd, "--clone-sigma", s.clone_sigma,
                   number_setting(0, 1, "gene ranges", "Mutation of the clones: a normal deviate of this x each gene's range"));
  cmd->add_option("--out", o->out, "Folder for pareto.csv, evaluations.csv, pareto.json, walkers/ and figures/");
  cmd->callback([o] { run_pareto(*o); });
}

const pdw::app::CommandRegistration pareto_registration{"pareto", 59, add_pareto};

}  // namespace
