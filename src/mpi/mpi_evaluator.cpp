#include "mpi/mpi_evaluator.hpp"

#include <atomic>
#include <chrono>
#include <deque>
#include <optional>
#include <stdexcept>
#include <thread>

#include "core/number_text.hpp"
#include "core/version.hpp"
#include "mpi/local_evaluation.hpp"
#include "mpi/messages.hpp"

namespace pdw::mpi {
namespace {

using Clock = std::chrono::steady_clock;

// A guess goes out with an index no batch job has, so its result cannot be taken for one.
constexpr std::uint64_t guess_index = std::uint64_t{1} << 63;

std::atomic<std::uint32_t> next_problem_id{1};

[[noreturn]] void worker_failed(const Message& m) {
  throw std::runtime_error(m.bytes);  // the worker's own message names its rank
}

[[noreturn]] void unexpected(const Message& m, const char* while_doing) {
  throw std::runtime_error("MPI rank " + std::to_string(m.source) + " sent an unexpected message (tag " +
                           std::to_string(static_cast<int>(m.tag)) + ") " + while_doing);
}

}  // namespace

MpiEvaluator::MpiEvaluator(const ga::Problem& problem, std::string problem_bytes, const MpiSession& session, Options options)
    : Evaluator(problem),
      session_(session),
      id_(next_problem_id++),
      per_rank_(static_cast<std::size_t>(session.size()), 0),
      options_(std::move(options)),
      held_(static_cast<std::size_t>(session.size())),
      queued_(static_cast<std::size_t>(session.size())) {
  if (session.rank() != master_rank) throw std::logic_error("MpiEvaluator: only rank 0 hands out evaluations");
  if (!options.master_evaluates && session.size() < 2)
    throw std::runtime_error("MPI: a dedicated master needs at least one more rank to evaluate (mpirun -n 2 or more)");
  const std::string setup = encode(Setup{pdw::version, id_, std::move(problem_bytes)});
  for (int r = 1; r < session.size(); ++r) send(r, Tag::setup, setup);
  std::string first_error;
  std::vector<bool> replied(static_cast<std::size_t>(session.size()), false);
  const auto asked = Clock::now();
  for (int replies = 1; replies < session.size(); ++replies) {
    Message m;
    for (const Pacing pacing;;) {
      if (auto reply = try_receive(any_source)) {
        m = std::move(*reply);
        break;
      }
      if (Clock::now() - asked > options_.rank_timeout)
        for (int r = 1; r < session.size(); ++r)
          if (!replied[static_cast<std::size_t>(r)]) timed_out(r, "the setup of a problem", Clock::now() - asked);
      if (const auto pause = pacing.pause(); pause.count() > 0) std::this_thread::sleep_for(pause);
    }
    replied[static_cast<std::size_t>(m.source)] = true;
    if (m.tag == Tag::failure) {
      if (first_error.empty()) first_error = m.bytes;
      continue;
    }
    if (m.tag != Tag::setup_done) unexpected(m, "while setting up a problem");
    const SetupDone d = decode_setup_done(m.bytes);
    if (!d.error.empty() && first_error.empty())
      first_error = "MPI rank " + std::to_string(m.source) + " could not set up the problem: " + d.error;
  }
  try {
    if (first_error.empty() && options.master_evaluates) local_ = std::make_unique<LocalEvaluation>(problem);
  } catch (const std::exception& e) {
    first_error = e.what();
  }
  if (!first_error.empty()) {
    drop_on_workers();
    throw std::runtime_error(first_error);
  }
}

void MpiEvaluator::timed_out(int rank, const std::string& what, std::chrono::duration<double> waited) {
  timed_out_ = true;
  session_.end_by_abort();
  throw RankTimeout("MPI rank " + std::to_string(rank) + " has not answered " + what + " in " + significant_text(waited.count(), 3) +
                    " s (the rank timeout is " + significant_text(options_.rank_timeout.count(), 6) +
                    " s): it is stopped, hung or far too slow, so the job ends" + options_.on_timeout);
}

MpiEvaluator::~MpiEvaluator() {
  try {
    wait_for_held();
    local_.reset();
    drop_on_workers();
  } catch (...) {
    // The session is ending anyway.
  }
}

void MpiEvaluator::discard_speculation() {
  book_.discard();
  wait_for_held();
}

// A result left unreceived would reach the next evaluator (the final step's, say), so what ranks
// hold is waited for, and its results thrown away.  A rank that does not answer within the rank
// timeout is given up on: the job is ending then.
void MpiEvaluator::wait_for_held() {
  if (timed_out_) return;
  Pacing pacing;
  for (;;) {
    while (auto m = try_receive(any_source)) {  // a result or a failure: either way its job is over
      next_in_line(m->source);
      ++per_rank_[static_cast<std::size_t>(m->source)];
      pacing.something_happened();
    }
    const auto pause = pacing.pause();
    const bool local_busy = local_ && !local_->idle();
    if (local_busy && local_->finished(pause)) {  // the wait ends at once when the local job does
      next_in_line(master_rank);
      ++per_rank_[master_rank];
      pacing.something_happened();
    }
    bool waiting = false;
    for (const Held& h : held_)
      if (h.busy() && Clock::now() - h.since < options_.rank_timeout) waiting = true;
    if (!waiting) return;
    if (!local_busy && pause.count() > 0) std::this_thread::sleep_for(pause);
  }
}

// The rank has answered for what it held: it goes on to the work queued behind, if any.
void MpiEvaluator::next_in_line(int rank) {
  const auto r = static_cast<std::size_t>(rank);
  held_.at(r) = queued_.at(r).value_or(Held{});
  queued_[r].reset();
  held_[r].since = Clock::now();
}

// Rank 0's own thread, or a message to the worker rank.
void MpiEvaluator::start_on(int rank, std::uint64_t index, std::span<const double> genes, const ga::EvaluationContext& context) {
  if (rank == master_rank)
    local_->start(index, genes, context);
  else
    send(rank, Tag::job, encode_job(id_, index, context, genes));
}

void MpiEvaluator::drop_on_workers() {
  const std::string id = encode_problem_id(id_);
  for (int r = 1; r < session_.size(); ++r) send(r, Tag::drop, id);
}

// A worker rank running its last piece of work waits for rank 0 once it returns it.  (Rank 0's own
// thread does not: a wait for it ends the moment it finishes.)
bool MpiEvaluator::worker_may_run_dry() const {
  for (std::size_t r = 1; r < held_.size(); ++r)
    if (held_[r].busy() && !queued_[r]) return true;
  return false;
}

void MpiEvaluator::check_timeouts() {
  const auto now = Clock::now();
  for (std::size_t r = 1; r < held_.size(); ++r) {
    const Held& h = held_[r];
    if (!h.busy() || now - h.since <= options_.rank_timeout) continue;
    timed_out(int(r), h.job ? "job " + std::to_string(*h.job) + " of its batch" : std::string("a guess of the next batch it was given"), now - h.since);
  }
}

void MpiEvaluator::run(std::span<const std::vector<double>* const> genomes, const ga::EvaluationContext& context,
                       std::span<ga::Evaluation> out, std::span<const std::size_t> order) {
  run_batch(genomes, context, out, order, nullptr);
}

void MpiEvaluator::run_looking_ahead(std::span<const std::vector<double>* const> genomes,
                                     const ga::EvaluationContext& context, std::span<ga::Evaluation> out,
                                     std::span<const std::size_t> order, const ga::Lookahead& next) {
  run_batch(genomes, context, out, order, &next);
}

void MpiEvaluator::run_batch(std::span<const std::vector<double>* const> genomes, const ga::EvaluationContext& context,
                             std::span<ga::Evaluation> out, std::span<const std::size_t> order, const ga::Lookahead* next) {
  std::deque<std::size_t> queue = book_.begin(genomes, context, out, order, next);
  // However the batch ends, its slots are forgotten; a job still out (an exception ended the batch)
  // settles nothing when it returns.
  struct EndOfBatch {
    MpiEvaluator& e;
    ~EndOfBatch() {
      e.book_.end();
      const auto orphan = [](Held& h) {
        if (!h.job) return;
        h.job.reset();
        h.orphan = true;
      };
      for (Held& h : e.held_) orphan(h);
      for (auto& q : e.queued_)
        if (q) orphan(*q);
    }
  } end_of_batch{*this};

  const int first = local_ ? master_rank : 1;  // the ranks that evaluate: first … size − 1
  const auto evaluators = static_cast<std::size_t>(session_.size() - first);
  // The batch's own jobs first (longest first), then the costliest guess.  A rank that runs one
  // gets a second queued behind it, and goes on to it without waiting for rank 0 to notice its
  // result and answer (a worker waited 0.6 ms for each job of 8 ms that way, docs/mpi.md); only
  // the batch's last jobs wait for whichever rank is free first, as greedy list scheduling would.
  const auto hand_out = [&](int rank) {
    const auto i = static_cast<std::size_t>(rank);
    const bool behind = held_[i].busy();
    if (behind && (queued_[i] || (!queue.empty() && queue.size() <= evaluators))) return;
    Held h;
    std::span<const double> genes;
    ga::EvaluationContext c;
    if (!queue.empty()) {
      h.job = queue.front();
      queue.pop_front();
      h.index = *h.job;
      genes = *genomes[*h.job];
      c = context;
    } else if ((h.guess = book_.take_guess())) {
      h.index = guess_index | guesses_sent_++;
      genes = h.guess->genes;
      c = h.guess->context;
    } else {
      return;
    }
    h.since = Clock::now();  // for a queued one, next_in_line sets it again when its rank starts it
    start_on(rank, h.index, genes, c);
    if (behind)
      queued_[i] = std::move(h);
    else
      held_[i] = std::move(h);
  };
  // Every idle rank gets work before any rank gets a second piece.
  const auto keep_ranks_busy = [&] {
    for (const bool second : {false, true})
      for (int r = first; r < session_.size(); ++r)
        if (held_[static_cast<std::size_t>(r)].busy() == second) hand_out(r);
  };
  const auto received = [&](int rank, std::uint64_t index, ga::Evaluation e) {
    Held& h = held_[static_cast<std::size_t>(rank)];
    if (!h.busy() || h.index != index)
      throw std::runtime_error("MPI rank " + std::to_string(rank) + " returned job " + std::to_string(index) +
                               ", which it was not given");
    ++per_rank_[static_cast<std::size_t>(rank)];
    if (h.job) {
      out[*h.job] = std::move(e);
      book_.job_done(*h.job);
    } else if (h.guess) {
      const std::vector<std::size_t> mine = book_.guess_done(h.guess, std::move(e));
      queue.insert(queue.end(), mine.begin(), mine.end());
    }
    next_in_line(rank);
  };

  keep_ranks_busy();
  Pacing pacing;
  while (book_.remaining() > 0) {
    while (auto m = try_receive(any_source)) {
      if (m->tag == Tag::failure) {
        next_in_line(m->source);  // it sent this in place of a result
        worker_failed(*m);
      }
      if (m->tag != Tag::result) unexpected(*m, "during a batch");
      Result r = decode_result(m->bytes);
      received(m->source, r.index, std::move(r.evaluation));
      pacing.something_happened();
      keep_ranks_busy();
    }
    check_timeouts();
    const auto pause = worker_may_run_dry() ? pacing.pause() : Pacing::unhurried;
    if (local_ && !local_->idle()) {
      // A pause here ends at once when the local job finishes.
      if (auto done = local_->finished(pause)) {
        received(master_rank, done->first, std::move(done->second));
        pacing.something_happened();
        keep_ranks_busy();
      }
    } else if (pause.count() > 0) {
      std::this_thread::sleep_for(pause);
    }
  }
}

}  // namespace pdw::mpi
