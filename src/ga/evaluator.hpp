#pragma once
// How the GA gets a batch of genomes evaluated.  Evaluator is the interface the GA calls: it checks
// the batch, orders the jobs longest first by their cost hints and hands them to an implementation:
// ThreadEvaluator (thread_evaluator.hpp) on a pool of threads, or one over MPI ranks (src/mpi).
// Every result lands in its own slot and evaluate() is a pure function of its inputs, so the output
// never depends on the implementation, the number of workers or the timing.  A genome whose
// evaluate() throws or breaks the problem's contract becomes a failed Evaluation with the
// "exception" outcome; the batch always completes.
//
// A batch may come with a Lookahead: what the next batch will hold, as far as it is known before
// this one's results.  An Evaluator may evaluate those genomes early on idle workers and use the
// results when the next batch asks for them (ThreadEvaluator does); evaluate() being pure, the
// results are the same whether it does or not.

#include <cstddef>
#include <span>
#include <vector>

#include "ga/problem.hpp"

namespace pdw::ga {

// A genome the next batch will probably evaluate, and its cost hint.
struct Guess {
  std::vector<double> genes;
  double cost = 0.0;
};

// The next batch as known while this one runs: pieces, each waiting for some of this batch's
// results, each then naming genomes the next batch will evaluate under context().
class Lookahead {
 public:
  virtual ~Lookahead() = default;
  virtual EvaluationContext context() const = 0;
  virtual std::size_t pieces() const = 0;
  // Distinct indices into this batch's genomes.
  virtual const std::vector<std::size_t>& needs(std::size_t piece) const = 0;
  // Called at most once per piece, during this batch, once results[j] holds this batch's evaluation
  // of genome j for every j in needs(piece) (it reads no other slot).  May run on any thread,
  // concurrently with other pieces.
  virtual std::vector<Guess> guesses(std::size_t piece, std::span<const Evaluation> results) const = 0;
};

class Evaluator {
 public:
  explicit Evaluator(const Problem& problem) : problem_(problem) {}
  virtual ~Evaluator() = default;
  Evaluator(const Evaluator&) = delete;
  Evaluator& operator=(const Evaluator&) = delete;

  const Problem& problem() const { return problem_; }

  // Evaluates genomes[i] into out[i] for every i (sizes must match, else std::invalid_argument).
  // Jobs start in decreasing `cost` (longest processing time first; ties, NaN hints and an empty
  // span: index order); the results do not depend on the order.  `next` (may be null) need only
  // live during the call.  Not re-entrant.
  void evaluate(std::span<const std::vector<double>* const> genomes, const EvaluationContext& context,
                std::span<Evaluation> out, std::span<const double> cost = {}, const Lookahead* next = nullptr);

  // Forgets every early evaluation not yet asked for (the caller stops, or goes elsewhere); one
  // already running finishes unseen.  A no-op for an Evaluator that does not speculate.
  virtual void discard_speculation() {}

 protected:
  // Evaluates every job: out[j] = evaluation of *genomes[j], starting jobs in the order of `order`
  // (a permutation of 0 … n − 1, n ≥ 1).
  virtual void run(std::span<const std::vector<double>* const> genomes, const EvaluationContext& context,
                   std::span<Evaluation> out, std::span<const std::size_t> order) = 0;
  // The same, told what the next batch will hold; one that does not speculate ignores it.
  virtual void run_looking_ahead(std::span<const std::vector<double>* const> genomes, const EvaluationContext& context,
                                 std::span<Evaluation> out, std::span<const std::size_t> order, const Lookahead& next) {
    (void)next;
    run(genomes, context, out, order);
  }

 private:
  const Problem& problem_;
};

// The problem's evaluate() with its contract enforced: a throw, a wrong metric count or an outcome
// outside outcome_names() gives failed = true, outcome = outcome_names().size() ("exception") and
// NaN metrics.  What every Evaluator implementation runs for one job, wherever it runs it.
class CheckedEvaluation {
 public:
  explicit CheckedEvaluation(const Problem& problem);
  Evaluation operator()(std::span<const double> genes, const EvaluationContext& context) const;

 private:
  const Problem& problem_;
  std::size_t metric_count_;
  int outcome_count_;
};

}  // namespace pdw::ga
