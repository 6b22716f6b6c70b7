#pragma once
// What rank 0 (the master) and the other ranks (workers) say to each other, as byte strings over
// MPI_COMM_WORLD.  Master -> worker: setup (a problem to build, with the pdw version), job (one
// genome of a batch), drop (a problem no longer needed), stop.  Worker -> master: setup_done
// (built, or why not), result (a job's Evaluation), failure (what went wrong on that rank).
// Messages between two ranks arrive in the order they were sent (MPI's non-overtaking rule).

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ga/problem.hpp"
#include "mpi/mpi_session.hpp"

namespace pdw::mpi {

enum class Tag : int { setup = 1, setup_done, job, result, drop, stop, failure };

struct Message {
  int source = 0;
  Tag tag = Tag::stop;
  std::string bytes;
};

void send(int rank, Tag tag, std::string_view bytes = {});
// The next message from `source` (or MPI_ANY_SOURCE: pass any_source), if one is waiting.
inline constexpr int any_source = -1;
std::optional<Message> try_receive(int source);
// Waits for the next message from `source`, polling at the Pacing below.
Message receive(int source);

// How a rank polls while it waits: without pause for 200 µs after the last thing that happened (a
// reply is often microseconds away), then every 50 µs, and after longer quiet every twentieth of
// the quiet time so far, at most every 1 ms: a reply is then noticed at most 5 % late, and a rank
// with nothing to do (a worker while rank 0 runs the winner's checks, say) costs next to no CPU
// (Open MPI's blocking receive would spin at 100 %; polling every 50 µs cost an idle rank about a
// quarter of a core, docs/mpi.md).
class Pacing {
 public:
  // How long rank 0 may wait when no worker rank can run dry (each has work queued behind the job
  // it runs): shorter than almost any evaluation, and rank 0's main thread, which shares a core
  // with rank 0's own evaluating thread, then wakes 1000 times a second rather than every 50 µs
  // (it used 0.19 s of CPU over a 2.5 s GA, 0.05 s this way; docs/mpi.md).
  static constexpr std::chrono::microseconds unhurried{1000};

  Pacing() { something_happened(); }
  void something_happened() { last_ = Clock::now(); }
  // How long to wait before polling again.
  std::chrono::microseconds pause() const {
    using std::chrono::microseconds;
    const auto quiet = std::chrono::duration_cast<microseconds>(Clock::now() - last_);
    if (quiet < microseconds(200)) return microseconds(0);
    return std::clamp(quiet / 20, microseconds(50), microseconds(1000));
  }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point last_;
};

struct Setup {
  std::string version;  // the master's pdw version: every rank must run the same pdw
  std::uint32_t problem = 0;
  std::string problem_bytes;
};
std::string encode(const Setup& s);
Setup decode_setup(std::string_view bytes);

struct SetupDone {
  std::uint32_t problem = 0;
  std::string error;  // empty: the problem is built and this rank's thread prepared
};
std::string encode(const SetupDone& s);
SetupDone decode_setup_done(std::string_view bytes);

struct Job {
  std::uint32_t problem = 0;
  std::uint64_t index = 0;  // the genome's slot in the batch
  ga::EvaluationContext context;
  std::vector<double> genes;
};
std::string encode_job(std::uint32_t problem, std::uint64_t index, const ga::EvaluationContext& context,
                       std::span<const double> genes);
Job decode_job(std::string_view bytes);

struct Result {
  std::uint64_t index = 0;
  ga::Evaluation evaluation;
};
std::string encode(const Result& r);
Result decode_result(std::string_view bytes);

std::string encode_problem_id(std::uint32_t problem);  // drop
std::uint32_t decode_problem_id(std::string_view bytes);

}  // namespace pdw::mpi
