#pragma once
// The ga::Evaluator over MPI ranks, on rank 0 (the master).  Each batch's jobs go out longest first
// (the Evaluator's order), one to each rank and then a second to each, queued behind the first,
// and the next job goes to whichever rank returns a result first: greedy list scheduling, as the
// thread pool does, except that a rank never waits for rank 0 to answer before starting its next
// job.  The batch's last jobs (no more than there are ranks) are not queued, so they go to
// whichever rank is free first.  By default rank 0 evaluates too, on a thread of its own, while
// its main thread hands out work, so N ranks are N evaluators.
//
// Given a Lookahead, it speculates as ThreadEvaluator does (ga/guess_book.hpp): once the batch's
// jobs are all out, ranks are handed guesses of the next batch, and a guess still running when the
// batch ends goes on running while the GA breeds and saves; the next batch takes its evaluation,
// or waits for it.  Only rank 0's main thread calls MPI, so nothing is handed out between batches:
// what each rank holds then (a guess and one queued behind it) covers that gap.
// Results carry no problem, so two MpiEvaluators may take turns only once the first holds nothing:
// discard_speculation() (which the GA calls when it stops) and the destructor wait for the guesses
// ranks still hold.
//
// The workers build the problem from `problem_bytes` (their ProblemFactory, worker.hpp), so those
// bytes must describe the very problem given here; results are then bit-identical to any other
// Evaluator's, whatever the rank count.  A worker's failure becomes std::runtime_error naming the
// rank.  (A rank that dies is the MPI runtime's to report: Open MPI ends the whole job.)  A rank
// that is alive but does not answer (stopped, hung, swapped out) would keep rank 0 polling
// forever: one that holds a job, or owes its setup reply, for longer than Options::rank_timeout
// is RankTimeout, naming the rank, and the session ends by MPI_Abort (MPI_Finalize would wait
// for that rank too).

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "ga/evaluator.hpp"
#include "ga/guess_book.hpp"
#include "mpi/mpi_session.hpp"

namespace pdw::mpi {

class LocalEvaluation;

// How long a worker rank may take over one evaluation or its setup before the job is ended: far
// beyond any walker's evaluation (milliseconds; the slowest seen under load took seconds).
inline constexpr std::chrono::seconds default_rank_timeout{300};

struct RankTimeout : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class MpiEvaluator final : public ga::Evaluator {
 public:
  struct Options {
    bool master_evaluates = true;  // false: rank 0 only hands out work (a dedicated master)
    std::chrono::duration<double> rank_timeout = default_rank_timeout;
    std::string on_timeout;        // said after a RankTimeout's message (where the checkpoint is)
    static Options dedicated() {
      Options o;
      o.master_evaluates = false;
      return o;
    }
  };

  // Sends the problem to every worker rank and returns once each has built and prepared it;
  // throws std::runtime_error with the first rank's reason otherwise (or for a session of one rank
  // without master_evaluates: nothing would evaluate).
  MpiEvaluator(const ga::Problem& problem, std::string problem_bytes, const MpiSession& session, Options options);
  MpiEvaluator(const ga::Problem& problem, std::string problem_bytes, const MpiSession& session)
      : MpiEvaluator(problem, std::move(problem_bytes), session, Options{}) {}
  // Waits for the guesses ranks hold (at most the rank timeout); the workers drop the problem.
  ~MpiEvaluator() override;

  // Evaluations each rank has run so far (index = rank; batch jobs and guesses), for benchmarks
  // and tests.
  const std::vector<std::uint64_t>& evaluations_per_rank() const { return per_rank_; }
  // Drops the guesses not handed out and waits for those ranks hold (their results would reach the
  // next evaluator otherwise).
  void discard_speculation() override;
  ga::GuessBook::Counts speculation() const { return book_.counts(); }

 protected:
  void run(std::span<const std::vector<double>* const> genomes, const ga::EvaluationContext& context,
           std::span<ga::Evaluation> out, std::span<const std::size_t> order) override;
  void run_looking_ahead(std::span<const std::vector<double>* const> genomes, const ga::EvaluationContext& context,
                         std::span<ga::Evaluation> out, std::span<const std::size_t> order,
                         const ga::Lookahead& next) override;

 private:
  using Clock = std::chrono::steady_clock;
  // What a rank is evaluating (for rank 0: its own thread).
  struct Held {
    std::optional<std::size_t> job;  // a job of the current batch,
    ga::GuessTicket guess;           // or a guess,
    bool orphan = false;             // or a job of a batch an exception abandoned
    std::uint64_t index = 0;         // the index it was sent with
    Clock::time_point since;
    bool busy() const { return job || guess || orphan; }
  };

  void run_batch(std::span<const std::vector<double>* const> genomes, const ga::EvaluationContext& context,
                 std::span<ga::Evaluation> out, std::span<const std::size_t> order, const ga::Lookahead* next);
  void wait_for_held();
  void next_in_line(int rank);
  void start_on(int rank, std::uint64_t index, std::span<const double> genes, const ga::EvaluationContext& context);
  void drop_on_workers();
  void check_timeouts();
  bool worker_may_run_dry() const;
  // Throws RankTimeout for `rank`, which has not answered `what` in `waited`.
  [[noreturn]] void timed_out(int rank, const std::string& what, std::chrono::duration<double> waited);

  const MpiSession& session_;
  std::uint32_t id_;
  std::vector<std::uint64_t> per_rank_;
  Options options_;
  ga::GuessBook book_;
  std::vector<Held> held_;                   // per rank
  std::vector<std::optional<Held>> queued_;  // per rank: the job or guess queued behind the one it holds
  std::uint64_t guesses_sent_ = 0;
  bool timed_out_ = false;
  std::unique_ptr<LocalEvaluation> local_;  // null for a dedicated master; goes before held_
};

}  // namespace pdw::mpi
