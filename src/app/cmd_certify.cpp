// `pdw certify WALKER.json [--out DIR]`: is the walker's gait a fact?  Prints one line per check
// of evolve::certify_walker and the verdict; exit 0 only when certified, 1 when not, 2 for bad
// input.  With --out, DIR/certificate.json.
#include <iostream>
#include <memory>

#include "app/command_registry.hpp"
#include "app/setting_flags.hpp"
#include "evolve/certify.hpp"
#include "io/atomic_file.hpp"
#include "io/certificate_json.hpp"
#include "io/output_schema.hpp"
#include "io/walker_file.hpp"

namespace {

struct Options {
  std::string walker_file;
  std::string out;
  int steps = 150;
  bool allow_out_of_range = false;
};

void run(const Options& o) {
  const pdw::io::WalkerFile file = pdw::io::load_walker_file(o.walker_file, o.allow_out_of_range);
  pdw::evolve::CertifySettings settings;
  settings.steps = o.steps;
  const pdw::evolve::Certificate c = pdw::evolve::certify_walker(file.walker, settings);
  for (const auto& check : c.checks)
    std::cout << (check.passed ? "  pass  " : "  FAIL  ") << check.name << ": " << check.detail << "\n";
  if (!o.out.empty()) {
    std::filesystem::create_directories(o.out);
    pdw::io::write_file_atomically(std::filesystem::path(o.out) / pdw::io::schema::file::certificate_json,
                                   pdw::io::certificate_json(c).dump(2) + "\n");
    std::cerr << "pdw certify: wrote " << o.out << "/" << pdw::io::schema::file::certificate_json << "\n";
  }
  std::cout << "pdw certify: " << o.walker_file << ": " << c.verdict_line() << "\n";
  if (!c.certified) throw pdw::app::CommandFailed("pdw certify: " + o.walker_file + " is not certified", 1);
}

void add(CLI::App& app) {
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "certify", "Certify a walker: periodic in ODE, orbit found, stable, the same in the exact model and at other settings");
  cmd->add_option("walker", o->walker_file, "Walker file (JSON, with genes)")->required();
  cmd->add_option("--out", o->out, "Folder for certificate.json (default: none, the lines on stdout only)");
  pdw::app::add_setting_flag(*cmd, "--steps", o->steps,
                             pdw::app::integer_setting(16, 100000, "steps", "Heel strikes of each free walk analysed"));
  cmd->add_flag("--allow-out-of-range", o->allow_out_of_range, "Accept genes outside the paper's ranges");
  cmd->callback([o] { run(*o); });
}

const pdw::app::CommandRegistration registration{"certify", 55, add};

}  // namespace
