#include "mpi/walker/mpi_launch.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include "core/field_error.hpp"
#include "mpi/launched.hpp"
#if PDW_HAS_MPI
#include "evolve/walker_problem.hpp"
#include "io/walker_problem_bytes.hpp"
#include "mpi/mpi_evaluator.hpp"
#include "mpi/mpi_session.hpp"
#include "mpi/worker.hpp"
#endif

namespace pdw::mpi {

#if PDW_HAS_MPI

namespace {

// Written by the SIGTERM handler (so composed beforehand): Open MPI's mpirun sends SIGTERM to
// every rank when one dies or when it is interrupted.
char termination_note[1024];
std::size_t termination_note_length = 0;

extern "C" void note_termination(int signal) {
  const ssize_t ignored = write(STDERR_FILENO, termination_note, termination_note_length);
  (void)ignored;
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

pdw::Message::NameOf note_names = [](const std::string& field) { return field; };

// Where the run stands when its job ends early.
Message checkpoint_note(const std::filesystem::path& out, int ranks) {
  return out.string() + " holds the checkpoint of the last completed generation: continue with the same command and " +
         field("resume") + ", on any number of ranks (" + std::to_string(ranks) + " now)";
}

void note_checkpoint_on_termination(const std::filesystem::path& out, int ranks) {
  const std::string note =
      ("pdw: the MPI job is being ended (a rank died, or mpirun was interrupted); " + checkpoint_note(out, ranks) + "\n").text(note_names);
  termination_note_length = std::min(note.size(), sizeof termination_note);
  std::memcpy(termination_note, note.data(), termination_note_length);
  std::signal(SIGTERM, note_termination);
}

MpiSession* session = nullptr;  // the process's MPI session, while MpiLaunch has one

// PDW_MPI_RANK_TIMEOUT: seconds a worker rank may hold one evaluation (docs/mpi.md).
std::chrono::duration<double> rank_timeout() {
  const char* text = std::getenv("PDW_MPI_RANK_TIMEOUT");
  if (!text) return default_rank_timeout;
  char* end = nullptr;
  const double seconds = std::strtod(text, &end);
  if (end == text || *end != '\0' || !(seconds >= 0.1 && seconds <= 1e6))
    throw std::runtime_error("PDW_MPI_RANK_TIMEOUT = '" + std::string(text) +
                             "': expected a number of seconds in [0.1, 1000000] (default " +
                             std::to_string(default_rank_timeout.count()) + ")");
  return std::chrono::duration<double>(seconds);
}

}  // namespace

struct MpiLaunch::Impl {
  MpiSession session;
  Impl(int& argc, char**& argv) : session(argc, argv) {}
};

MpiLaunch::MpiLaunch(int& argc, char**& argv) {
  if (!MpiSession::launched()) return;
  impl_ = new Impl(argc, argv);
  session = &impl_->session;
}

MpiLaunch::~MpiLaunch() {
  if (!impl_) return;
  try {
    if (impl_->session.rank() == master_rank) stop_workers(impl_->session);
  } catch (...) {
    // MPI is ending anyway; the runtime reports ranks that do not finish.
  }
  session = nullptr;
  delete impl_;
}

bool MpiLaunch::serves() const { return impl_ && impl_->session.rank() != master_rank; }
int MpiLaunch::ranks() const { return impl_ ? impl_->session.size() : 1; }

void MpiLaunch::name_fields(pdw::Message::NameOf name_of) { note_names = std::move(name_of); }

int MpiLaunch::serve() {
  serve_evaluations(impl_->session, [](std::string_view bytes) -> std::unique_ptr<ga::Problem> {
    return std::make_unique<evolve::WalkerProblem>(io::walker_problem_settings_from_bytes(bytes));
  });
  return 0;
}

evolve::EvaluatorFactory mpi_evaluators(std::size_t population, const std::filesystem::path& out) {
  if (!session || session->size() < 2) return {};
  const auto ranks = static_cast<std::size_t>(session->size());
  if (ranks > population)
    throw FieldRefused("mpirun -n " + std::to_string(ranks) + ": more MPI ranks than the " + std::to_string(population) +
                             " individuals of a generation, so some ranks would never evaluate; run at most " +
                             std::to_string(population) + " ranks (or raise " + field("ga.population") + ")");
  MpiEvaluator::Options options;
  if (const char* master = std::getenv("PDW_MPI_MASTER")) {
    const std::string m = master;
    if (m != "evaluates" && m != "dedicated")
      throw std::runtime_error("PDW_MPI_MASTER = '" + m + "': expected 'evaluates' (the default) or 'dedicated'");
    options.master_evaluates = m == "evaluates";
  }
  options.rank_timeout = rank_timeout();
  options.on_timeout = ("; " + checkpoint_note(out, session->size())).text(note_names);
  note_checkpoint_on_termination(out, session->size());
  return [options](const evolve::WalkerProblem& problem, std::size_t) -> std::unique_ptr<ga::Evaluator> {
    return std::make_unique<MpiEvaluator>(problem, io::walker_problem_bytes(problem.settings()), *session, options);
  };
}

#else  // built without MPI

MpiLaunch::MpiLaunch(int&, char**&) {
  if (launched_by_mpi_launcher())
    throw std::runtime_error("started by mpirun, but this pdw was built without MPI: every rank would run the whole "
                             "command on its own; install libopenmpi-dev and rebuild (docs/mpi.md)");
}
MpiLaunch::~MpiLaunch() = default;
bool MpiLaunch::serves() const { return false; }
int MpiLaunch::ranks() const { return 1; }
int MpiLaunch::serve() { return 0; }
void MpiLaunch::name_fields(pdw::Message::NameOf) {}
evolve::EvaluatorFactory mpi_evaluators(std::size_t, const std::filesystem::path&) { return {}; }

#endif

}  // namespace pdw::mpi
