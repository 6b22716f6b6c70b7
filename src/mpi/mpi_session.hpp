#pragma once
// MPI for pdw, entered in one place: a process started by mpirun (or srun) makes one MpiSession,
// which initialises MPI and finalises it when it goes.  Only the thread that made the session calls
// MPI (MPI_THREAD_FUNNELED); errors come back as exceptions naming the call (MPI_ERRORS_RETURN),
// except where the MPI runtime itself ends the job (a rank that died).

#include <string>

namespace pdw::mpi {

// The rank that runs the command and hands out the work; every other rank serves it.
inline constexpr int master_rank = 0;

class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  // Ends the session by MPI_Abort instead of MPI_Finalize, which waits for every rank: for a
  // rank that does not answer (mpi::RankTimeout).  mpirun then ends the other ranks.
  void end_by_abort() const { abort_ = true; }

  int rank() const { return rank_; }
  int size() const { return size_; }
  std::string processor_name() const;

  // Whether this process was started by an MPI launcher (its environment says so); without one,
  // pdw runs as a single process and never touches MPI.
  static bool launched();

 private:
  int rank_ = 0;
  int size_ = 1;
  mutable bool abort_ = false;
};

// Throws std::runtime_error "MPI: WHAT failed: <MPI's error string>" unless `code` is MPI_SUCCESS.
void check(int code, const std::string& what);

}  // namespace pdw::mpi
