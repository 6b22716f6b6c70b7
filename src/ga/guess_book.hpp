#pragma once
// The bookkeeping of speculation, shared by the Evaluators that speculate (ThreadEvaluator, the MPI
// evaluator): the guesses of the next batch, known by their context and their genes' bits, and what
// a batch takes from them.  It decides nothing about where or when a guess runs, and it is not
// thread-safe: its owner serialises every call (under a mutex, or from one thread).
//
// A batch's life: begin() writes into the batch's slots the evaluations finished guesses hold,
// makes each job whose guess is still running wait for it, drops every other guess and returns the
// jobs left to evaluate.  The owner evaluates those, calling job_done() after each, which queues
// the guesses of every Lookahead piece the job completes; take_guess() hands out the costliest
// queued guess, guess_done() settles it (writing its evaluation into the slots of the jobs that
// waited for it).  The batch is complete when remaining() is 0; end() then forgets its slots and
// keeps its guesses for the next begin().  No result depends on whether, when or where a guess
// ran: evaluate() is pure (problem.hpp).

#include <compare>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "ga/evaluator.hpp"

namespace pdw::ga {

// One guess to evaluate.  Whoever evaluates it holds it, so it lives on even once the book has
// dropped it (the stage moved on, say); its evaluation then settles nothing.
struct GuessJob {
  std::vector<double> genes;
  EvaluationContext context;
  double cost = 0.0;
};
using GuessTicket = std::shared_ptr<const GuessJob>;

class GuessBook {
 public:
  // Starts a batch: out[j] will hold the evaluation of *genomes[j]; `order` is the start order; a
  // null `next` guesses nothing.  Returns the jobs the owner must evaluate, in start order.  The
  // spans and `next` must live until end().
  std::deque<std::size_t> begin(std::span<const std::vector<double>* const> genomes, const EvaluationContext& context,
                                std::span<Evaluation> out, std::span<const std::size_t> order, const Lookahead* next);
  // The owner has written out[job] (a job begin() returned).
  void job_done(std::size_t job);
  // The costliest guess not yet handed out (now counted as running), or null if none is.
  GuessTicket take_guess();
  bool has_queued_guess() const;
  // The evaluation of a ticket take_guess() gave (none: it could not be evaluated).  Returns the
  // jobs of the current batch that waited for it and that the owner must now evaluate itself
  // (only when it could not be evaluated).
  std::vector<std::size_t> guess_done(const GuessTicket& ticket, std::optional<Evaluation> evaluation);
  // Jobs of the current batch whose evaluation is not in their slot yet.
  std::size_t remaining() const { return remaining_; }
  // The batch is over (complete, or abandoned by an exception).
  void end();
  // Forgets every guess (running ones settle nothing when they finish).
  void discard() { guesses_.clear(); }

  // Guesses evaluated so far, and how many batch jobs took their evaluation from one.
  struct Counts {
    std::uint64_t evaluated = 0;
    std::uint64_t used = 0;
  };
  Counts counts() const { return counts_; }

 private:
  struct Key {
    std::size_t stage = 0;
    int parameter = 0;
    std::vector<std::uint64_t> bits;
    auto operator<=>(const Key&) const = default;
  };
  struct Entry {
    GuessTicket job;
    enum class Status { queued, running, done } status = Status::queued;
    Evaluation evaluation;
    std::vector<std::size_t> waiting;  // jobs of the current batch that take its evaluation
  };
  static Key key_of(const EvaluationContext& context, const std::vector<double>& genes);
  void queue_guesses(std::size_t piece);
  void settle(std::size_t job, const Evaluation& evaluation);

  std::map<Key, Entry> guesses_;  // this batch's guesses (or the last one's)
  Counts counts_;
  // The current batch.
  std::span<Evaluation> out_;
  const Lookahead* next_ = nullptr;
  std::size_t remaining_ = 0;
  std::vector<std::vector<std::size_t>> pieces_needing_;  // per job
  std::vector<std::size_t> missing_;                      // per piece: needs not evaluated yet
};

}  // namespace pdw::ga
