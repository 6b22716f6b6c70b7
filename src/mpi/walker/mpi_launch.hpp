#pragma once
// pdw under mpirun (docs/mpi.md).  Every rank runs the same command line; rank 0 runs the command
// and the others serve its evaluations until it is done, so `mpirun -n N pdw evolve ...` spreads
// each generation over N ranks and writes the same files as one process.  Started without an MPI
// launcher, pdw never touches MPI.

#include <cstddef>
#include <filesystem>

#include "core/field_error.hpp"
#include "evolve/ga_phase.hpp"

namespace pdw::mpi {

class MpiLaunch {
 public:
  // Starts MPI when an MPI launcher started this process.  Throws std::runtime_error when one did
  // but this pdw was built without MPI (each rank would run the whole command on its own).
  MpiLaunch(int& argc, char**& argv);
  ~MpiLaunch();  // rank 0 stops the other ranks; MPI ends
  MpiLaunch(const MpiLaunch&) = delete;
  MpiLaunch& operator=(const MpiLaunch&) = delete;

  bool serves() const;  // a rank other than 0: serve() instead of running the command
  int ranks() const;    // the MPI job's ranks (1 when not under an MPI launcher)
  int serve();          // returns the process's exit code
  // How the front end names a field (pdw: the flag) in the note mpi_evaluators composes.
  void name_fields(pdw::Message::NameOf name_of);

 private:
  struct Impl;
  Impl* impl_ = nullptr;
};

// For an evolution run under mpirun with more than one rank: the evaluator factory that spreads
// the walker problem's evaluations over the ranks, and a note on stderr, should the MPI runtime end
// the job (a rank died), that `out` holds the last completed generation's checkpoint.  Empty when
// not under MPI.  Throws std::runtime_error for more ranks than `population` individuals.
evolve::EvaluatorFactory mpi_evaluators(std::size_t population, const std::filesystem::path& out);

}  // namespace pdw::mpi
