#include "app/analyse_data_flags.hpp"

#include <iostream>

#include "app/command_registry.hpp"
#include "app/flags.hpp"
#include "app/terminal.hpp"

namespace pdw::app {

void add_analyse_data_flags(CLI::App& cmd, commands::AnalyseDataRequest& o) {
  cmd.add_option("--data", o.data,
                 "A table of Poincare sections, one per row (CSV with a header of coordinate names and an optional "
                 "time column, or JSON; docs/analysis.md): analysed with no model");
  cmd.add_option("--trajectory", o.trajectory,
                 "A sampled trajectory (CSV: time plus state columns, or JSON): the Lyapunov exponent, and with "
                 "--event its sections analysed as --data");
  cmd.add_option("--event", o.event, "The section's event on a trajectory: \"COLUMN crosses VALUE [up|down]\" or \"COLUMN switches [up|down]\"");
  cmd.add_option("--columns", o.columns, "The state columns of --data / --trajectory (default: all but time and the event column)")
      ->delimiter(',');
  add_setting_flag(cmd, "--bootstrap", o.bootstrap_samples, integer_setting(0, 100000, "resamples", "Bootstrap resamples of the multipliers' intervals"));
  add_setting_flag(cmd, "--seed", o.seed, integer_setting(0, 4000000000, "", "Seed of the bootstrap"));
  cmd.add_option("--embed", o.embed, "Trajectory: delay-embed this one column for the Lyapunov exponent (default: the state columns as they are)");
  add_setting_flag(cmd, "--embedding-dimension", o.lyapunov.dimension,
                   integer_setting(0, 50, "", "With --embed: the embedding dimension (0: false nearest neighbours)"));
  add_setting_flag(cmd, "--delay", o.lyapunov.delay, integer_setting(0, 100000, "samples", "With --embed: the delay (0: first minimum of the mutual information)"));
  add_setting_flag(cmd, "--theiler-window", o.lyapunov.theiler_window,
                   integer_setting(0, 1000000, "samples", "Neighbours closer in time are not neighbours (0: the mean period)"));
}

bool wants_data(const commands::AnalyseDataRequest& r) { return !r.data.empty() || !r.trajectory.empty(); }

void run_analyse_data(commands::AnalyseDataRequest request, const std::optional<double>& tolerance,
                      const std::filesystem::path& out, bool assert_periodic) {
  request.tolerance = tolerance;
  request.out = out;
  const auto a = commands::analyse_data(request);
  if (out.empty()) std::cout << a.gait.dump(2) << "\n";
  else std::cerr << "pdw analyse: wrote " << file_list(a.written) << "\n";
  if (a.lyapunov && !a.lyapunov->ok) std::cerr << "pdw analyse: no Lyapunov exponent: " << a.lyapunov->failure << "\n";
  if (!assert_periodic) return;
  if (!a.verdict.periodic_and_stable()) throw CommandFailed("not periodic and stable: " + a.verdict.explanation(), 1);
  std::cerr << "pdw analyse: periodic and stable: " << a.verdict.explanation() << "\n";
}

}  // namespace pdw::app
