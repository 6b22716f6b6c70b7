// `pdw crosscheck WALKER.json... [--dts 0.001,0.0005,0.00025] [--out DIR]`: the ODE walker against
// the exact model of the same walker (evolve/crosscheck.hpp), the files by io/crosscheck_files.hpp.
#include "app/command_registry.hpp"
#include "app/flags.hpp"
#include "app/terminal.hpp"
#include "evolve/crosscheck.hpp"
#include "io/crosscheck_files.hpp"
#include "io/output_schema.hpp"
#include "io/walker_file.hpp"

namespace {

using pdw::app::CommandFailed;

struct Options {
  std::vector<std::string> walkers;
  bool allow_out_of_range = false;
  std::string out;
  pdw::evolve::CrosscheckSettings settings = pdw::evolve::default_crosscheck_settings();
};

void run(const Options& o) {
  try {
    pdw::evolve::validate(o.settings);
  } catch (const std::invalid_argument& e) {
    throw CommandFailed(std::string("pdw crosscheck: --dts: ") + e.what(), 2);
  }
  std::vector<pdw::io::WalkerFile> files;  // all read first: a bad file fails before any work
  for (const auto& path : o.walkers) files.push_back(pdw::io::load_walker_file(path, o.allow_out_of_range));
  std::vector<pdw::io::NamedCrosscheck> results;
  for (std::size_t i = 0; i < files.size(); ++i) {
    pdw::app::print_warnings("pdw crosscheck", files[i].warnings);
    std::cerr << "pdw crosscheck: " << o.walkers[i] << "\n";
    try {
      results.push_back({o.walkers[i], pdw::evolve::crosscheck_walker(files[i].walker, o.settings)});
    } catch (const std::invalid_argument& e) {
      throw CommandFailed("pdw crosscheck: " + o.walkers[i] + ": " + e.what(), 2);
    }
  }
  std::cout << pdw::io::crosscheck_table(results);
  if (!o.out.empty()) {
    pdw::io::write_crosscheck_files(o.out, results, o.settings);
    namespace file = pdw::io::schema::file;
    std::cerr << "pdw crosscheck: wrote " << o.out << "/" << file::crosscheck_json << ", " << o.out << "/" << file::crosscheck_csv << "\n";
  }
}

void add(CLI::App& app) {
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "crosscheck", "The ODE walker against the exact model: first step, one stride and limit cycle at several dt, with the order");
  cmd->add_option("walkers", o->walkers, "Gene walker files (JSON)")->required()->check(CLI::ExistingFile);
  pdw::app::add_allow_out_of_range(*cmd, o->allow_out_of_range);
  cmd->add_option("--dts", o->settings.dts, "The ODE walker's time steps, comma-separated (largest first for the orders)")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--out", o->out, "Folder for crosscheck.json and crosscheck.csv (default: the table only)");
  pdw::app::add_setting_flag(*cmd, "--steps", o->settings.exact_steps,
                             pdw::app::integer_setting(2, 10000000, "steps", "The exact model's free walk that finds its orbit"));
  pdw::app::add_sim_flags(*cmd, o->settings.sim, pdw::app::coulomb_friction_flag);
  cmd->callback([o] { run(*o); });
}

const pdw::app::CommandRegistration registration{"crosscheck", 52, add};

}  // namespace
