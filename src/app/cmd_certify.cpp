// `pdw certify WALKER.json [--out DIR]`: is the walker's gait a fact?  Prints one line per check
// of commands::certify and the verdict; exit 0 only when certified, 1 when not, 2 for bad input.
// With --out, DIR/certificate.json.
#include "app/command_registry.hpp"
#include "app/flags.hpp"
#include "app/terminal.hpp"
#include "commands/certify.hpp"
#include "models/registry.hpp"

namespace {

void run_certify(const pdw::commands::CertifyRequest& request) {
  const auto& [c, written] = pdw::commands::certify(request, pdw::app::note_printer("pdw certify"));
  for (const auto& check : c.checks) std::cout << (check.passed ? "  pass  " : "  FAIL  ") << check.name << ": " << check.detail << "\n";
  for (const auto& check : c.not_applicable) std::cout << "  n/a   " << check.name << ": " << check.detail << "\n";
  for (const auto& f : written) std::cerr << "pdw certify: wrote " << f.string() << "\n";
  std::cout << "pdw certify: " << request.walker.file << ": " << c.verdict_line() << "\n";
  if (!c.certified) throw pdw::app::CommandFailed("pdw certify: " + request.walker.file + " is not certified", 1);
}

void add_certify(CLI::App& app) {
  auto o = std::make_shared<pdw::commands::CertifyRequest>();
  auto* cmd = app.add_subcommand(
      "certify",
      "Certify a walker: periodic in ODE, orbit found, stable, the same in the exact model and at other settings; "
      "a walker of one model (a mechanism file, a rimless wheel, the simplest walker): periodic, orbit, stable, exact "
      "Jacobian (or another difference step), tighter tolerances");
  pdw::app::add_walker_input(*cmd, o->walker, "walker", "Walker file (JSON), of any model")->required();
  cmd->footer("Models (the walker file's 'model', or what its content implies): " + pdw::models::models_help());
  cmd->add_option("--out", o->out, "Folder for certificate.json (default: none, the lines on stdout only)");
  pdw::app::add_setting_flag(*cmd, "--steps", o->settings.steps,
                             pdw::app::integer_setting(16, 100000, "steps", "Heel strikes of each free walk analysed"));
  pdw::app::add_setting_flag(*cmd, "--multiplier-tolerance", o->settings.multiplier_tolerance,
                             pdw::app::number_setting(1e-9, 10, "", "The two models' max |λ| this close (exact_multipliers)"));
  pdw::app::add_setting_flag(*cmd, "--fixed-point-tolerance", o->settings.fixed_point_tolerance,
                             pdw::app::number_setting(1e-9, 10, "section units",
                                                      "The two models' orbits this close, max-norm, nearest phase (exact_fixed_point)"));
  pdw::app::add_sim_flags(*cmd, o->settings.sim, pdw::app::coulomb_friction_flag);
  cmd->callback([o] { run_certify(*o); });
}

const pdw::app::CommandRegistration certify_registration{"certify", 55, add_certify};

}  // namespace
