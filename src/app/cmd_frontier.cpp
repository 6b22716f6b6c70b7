// `pdw frontier --out DIR [--push] [--starts N] [--seed S] ...`: the multi-start CMA-ES search for
// the steepest slope a gene walker's gait is stable on and reached from its start, in the exact
// model (docs/frontier.md).  The work is commands::frontier; this file defines the flags and
// reports.
#include <charconv>
#include <sstream>

#include "app/command_registry.hpp"
#include "app/flags.hpp"
#include "app/terminal.hpp"
#include "commands/frontier.hpp"

namespace {

// The shortest text that reads back as `v` (0.05, not 0.050000000000000003).
struct Shortest {
  double v;
  friend std::ostream& operator<<(std::ostream& o, Shortest s) {
    char b[32];
    const auto end = std::to_chars(b, b + sizeof b, s.v).ptr;
    return o << std::string_view(b, static_cast<std::size_t>(end - b));
  }
};

// The command as typed, rebuilt from the request (the walker files' provenance echoes it).
std::string command_line(const pdw::commands::FrontierRequest& r) {
  const auto& s = r.settings;
  const auto& o = s.objective;
  using N = Shortest;
  std::ostringstream c;
  c << "pdw frontier --out " << r.out.string() << (s.with_push ? " --push" : "") << " --starts " << s.starts << " --seed " << s.seed
    << " --population " << s.population << " --generations " << s.generations << " --sigma " << N{s.sigma} << " --theta-max "
    << N{s.theta_max} << " --slope-min " << N{o.slope_min} << " --slope-max " << N{o.slope_max} << " --slope-step " << N{o.slope_step}
    << " --misses " << o.misses << " --bisections " << o.bisections << " --walk-steps " << o.gait.walk_steps << " --max-period " << o.gait.max_period
    << " --settle-tolerance " << N{o.gait.settle_tolerance};
  if (o.gait.start_perturbation > 0) c << " --start-perturbation " << N{o.gait.start_perturbation};
  if (!r.start_from.empty()) {
    c << " --start-from";
    for (const auto& f : r.start_from) c << ' ' << f.file;
    c << " --start-spread " << N{s.seed_spread};
  }
  return c.str();
}

void run_frontier(pdw::commands::FrontierRequest request, const std::vector<std::string>& start_from, bool allow) {
  for (const auto& f : start_from) request.start_from.push_back({f, allow});
  request.command_line = command_line(request);
  const auto f = pdw::commands::frontier(request, pdw::app::note_printer("pdw frontier"));
  for (const auto& why : f.skipped_figures) std::cerr << "pdw frontier: figure skipped: " << why << "\n";
  std::cerr << "pdw frontier: wrote " << f.written.size() << " files into " << request.out.string() << "\n";
  for (const auto& row : f.table)
    if (row.start >= 0)
      std::cout << "  slope " << row.slope << ": " << row.walkers_reaching << " walker(s) reach it; best start " << row.start
                << ", period " << row.gait.period << ", max |λ| " << row.gait.max_multiplier << "\n";
  std::cout << "pdw frontier: " << f.summary << "\n";
}

void add_frontier(CLI::App& app) {
  using pdw::app::add_setting_flag, pdw::app::integer_setting, pdw::app::number_setting;
  auto o = std::make_shared<pdw::commands::FrontierRequest>();
  auto files = std::make_shared<std::vector<std::string>>();
  auto allow = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand("frontier", "Optimiser search for the steepest slope a gait is stable on and reached from its start");
  auto& s = o->settings;
  auto& obj = s.objective;
  cmd->add_option("--out", o->out, "Folder for the checkpoints, the walkers, the tables and figures")->required();
  cmd->add_flag("--push", s.with_push, "Evolve the initial push too (default: from rest, push 0)");
  cmd->add_flag("--resume", o->resume, "Continue the search already in --out (the same settings), skipping its finished starts");
  add_setting_flag(*cmd, "--starts", s.starts, integer_setting(1, 100000, "starts", "Independent CMA-ES runs"));
  add_setting_flag(*cmd, "--seed", s.seed, integer_setting(0, 4294967295LL, "", "Seed of the search (each start mixes its own from it)"));
  add_setting_flag(*cmd, "--population", s.population, integer_setting(5, 1000, "walkers", "CMA-ES population (lambda) per start"));
  add_setting_flag(*cmd, "--generations", s.generations, integer_setting(0, 100000, "generations", "CMA-ES generations per start"));
  add_setting_flag(*cmd, "--sigma", s.sigma, number_setting(1e-6, 1.0, "x range", "CMA-ES initial step, a fraction of each gene's range"));
  add_setting_flag(*cmd, "--theta-max", s.theta_max, number_setting(0.3, 1.2, "rad", "Upper bound of the theta gene (the paper's 0.3 widened)"));
  cmd->add_option("--start-from", *files, "Seed walkers (gene walker files): start i begins at file i mod n");
  cmd->add_flag("--allow-out-of-range", *allow, "Accept seed walkers with genes outside the paper's ranges (clamped into the box)");
  add_setting_flag(*cmd, "--start-spread", s.seed_spread,
                   number_setting(1e-6, 1.0, "x range", "A seeded start's first population: within this fraction of each range of the seed"));
  add_setting_flag(*cmd, "--slope-min", obj.slope_min, number_setting(1e-6, 1.5, "rad", "The ladder's first slope"));
  add_setting_flag(*cmd, "--slope-max", obj.slope_max, number_setting(1e-6, 1.5, "rad", "The ladder's last slope"));
  add_setting_flag(*cmd, "--slope-step", obj.slope_step, number_setting(1e-6, 1.5, "rad", "The ladder's step"));
  add_setting_flag(*cmd, "--misses", obj.misses, integer_setting(1, 1000, "rungs", "Ladder rungs in a row not reached that end the climb"));
  add_setting_flag(*cmd, "--bisections", obj.bisections, integer_setting(0, 30, "", "Bisections between the highest reached ladder slope and the one above"));
  add_setting_flag(*cmd, "--walk-steps", obj.gait.walk_steps, integer_setting(3, 100000, "strides", "Strides walked from the start at each slope"));
  add_setting_flag(*cmd, "--max-period", obj.gait.max_period, integer_setting(1, 16, "strides", "Longest gait period that counts"));
  add_setting_flag(*cmd, "--settle-tolerance", obj.gait.settle_tolerance,
                   number_setting(1e-15, 0.999, "section units", "The walk's end to its orbit that counts as reached"));
  add_setting_flag(*cmd, "--start-perturbation", obj.gait.start_perturbation,
                   number_setting(0, 0.099, "rad", "A slope counts only when the starts at theta -/+ this reach a stable gait too (0: off)"));
  add_setting_flag(*cmd, "--best", o->best, integer_setting(1, 1000, "starts", "Best starts whose walkers make the table and are written"));
  add_setting_flag(*cmd, "--table-step", o->table_step, number_setting(1e-6, 0.1, "rad", "Slope step of the frontier table"));
  add_setting_flag(*cmd, "--threads", s.threads, pdw::app::field_setting("ga.threads", "Threads (0 = all cores)"));
  cmd->add_flag_callback("--no-plot", [o] { o->plot = false; }, "Write the tables and walkers but no figures");
  cmd->footer("Model: the exact planar model (src/kneed, exact Jacobians).  Without --push every walker starts from rest.  "
              "MPI is not used: the starts run on threads.");
  cmd->callback([o, files, allow] { run_frontier(*o, *files, *allow); });
}

const pdw::app::CommandRegistration frontier_registration{"frontier", 58, add_frontier};

}  // namespace
