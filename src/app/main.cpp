// pdw: evolve, simulate, render and analyse passive dynamic walkers.  main() only builds the CLI
// from the registered subcommands, runs the chosen one and maps failures to exit codes (under
// mpirun: on rank 0, while the other ranks serve its evaluations).
#include <iostream>
#include <optional>

#include "app/command_registry.hpp"
#include "app/field_flags.hpp"
#include "commands/failure.hpp"
#include "core/version.hpp"
#include "core/printable_text.hpp"
#include "io/interrupt_cleanup.hpp"
#include "io/shipped_assets.hpp"
#include "mpi/walker/mpi_launch.hpp"

int main(int argc, char** argv) {
  std::optional<pdw::mpi::MpiLaunch> mpi;
  try {
    mpi.emplace(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "pdw: error: " << pdw::escape_controls(e.what(), "\n") << "\n";
    return 2;
  }
  if (mpi->serves()) return mpi->serve();  // a worker rank under mpirun: rank 0 runs the command
  pdw::io::remove_registered_files_on_interrupt();

  CLI::App app{
      "pdw: evolve, simulate, render and analyse passive dynamic walkers\n"
      "(after Calderón, 'An Evolutionary Approach to Passive Dynamic Walking')"};
  app.require_subcommand(1);
  app.footer(pdw::io::assets_note());
  app.set_version_flag("--version", std::string("pdw ") + pdw::version + "\n" + pdw::io::assets_note());
  for (const auto& command : pdw::app::registered_commands()) command.add(app);
  // Only evolve and run hand work to MPI ranks.  Any other command under mpirun -n N would run on
  // rank 0 while N - 1 ranks wait, and the user would think them used.
  if (const int ranks = mpi->ranks(); ranks > 1)
    for (CLI::App* command : app.get_subcommands([](CLI::App*) { return true; }))
      if (command->get_name() != "evolve" && command->get_name() != "run")
        command->preparse_callback([ranks, name = command->get_name()](std::size_t) {
          throw std::runtime_error("mpirun -n " + std::to_string(ranks) + ": pdw " + name +
                                   " does not use MPI ranks (only pdw evolve and pdw run share their evaluations over them), "
                                   "so " + std::to_string(ranks - 1) + (ranks == 2 ? " rank" : " ranks") +
                                   " would only wait; run it without mpirun (--threads, where it has them, uses a machine's cores)");
        });
  // Messages name a request's fields; pdw names them by the flags of the command that ran.
  const auto ran = [&app]() -> const CLI::App* {
    const auto commands = app.get_subcommands();
    return commands.empty() ? nullptr : commands.front();
  };
  mpi->name_fields([ran](const std::string& field) { return pdw::app::flag_of(ran(), field); });
  const auto message = [ran](const std::exception& e) { return pdw::escape_controls(pdw::app::flag_message(e, ran()), "\n"); };
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const pdw::app::CommandFailed& e) {
    std::cerr << "pdw: " << pdw::escape_controls(e.what(), "\n") << "\n";
    return e.code;
  } catch (const pdw::commands::Failure& e) {  // a bad request exits 2, work that did not succeed 1
    std::cerr << "pdw: " << message(e) << "\n";
    return e.kind == pdw::commands::Failure::Kind::bad_request ? 2 : 1;
  } catch (const std::exception& e) {
    std::cerr << "pdw: error: " << message(e) << "\n";
    return 2;
  }
  return 0;
}
