#include "mpi/mpi_evaluator.hpp"

#include <atomic>
#include <chrono>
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
    : Evaluator(problem), session_(session), id_(next_problem_id++), per_rank_(static_cast<std::size_t>(session.size()), 0),
      options_(std::move(options)) {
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

void MpiEvaluator::timed_out(int rank, const std::string& what, std::chrono::duration<double> waited) const {
  session_.end_by_abort();
  throw RankTimeout("MPI rank " + std::to_string(rank) + " has not answered " + what + " in " + significant_text(waited.count(), 3) +
                    " s (the rank timeout is " + significant_text(options_.rank_timeout.count(), 6) +
                    " s): it is stopped, hung or far too slow, so the job ends" + options_.on_timeout);
}

MpiEvaluator::~MpiEvaluator() {
  try {
    drop_on_workers();
  } catch (...) {
    // The session is ending anyway.
  }
}

void MpiEvaluator::drop_on_workers() {
  const std::string id = encode_problem_id(id_);
  for (int r = 1; r < session_.size(); ++r) send(r, Tag::drop, id);
}

void MpiEvaluator::run(std::span<const std::vector<double>* const> genomes, const ga::EvaluationContext& context,
                       std::span<ga::Evaluation> out, std::span<const std::size_t> order) {
  std::size_t next = 0;            // position in `order` of the next job to hand out
  std::size_t outstanding = 0;     // jobs handed out whose results are not in
  // The job each worker rank holds (a rank holds at most one: work goes to ranks as they free up).
  std::vector<std::optional<std::size_t>> held(per_rank_.size());
  std::vector<Clock::time_point> since(per_rank_.size());  // when each rank was handed its job
  const auto hand_to_worker = [&](int rank) {
    const std::size_t j = order[next++];
    send(rank, Tag::job, encode_job(id_, j, context, *genomes[j]));
    held[static_cast<std::size_t>(rank)] = j;
    since[static_cast<std::size_t>(rank)] = Clock::now();
    ++outstanding;
  };
  const auto check_timeouts = [&] {
    const auto now = Clock::now();
    for (std::size_t r = 1; r < held.size(); ++r)
      if (held[r] && now - since[r] > options_.rank_timeout)
        timed_out(int(r), "job " + std::to_string(*held[r]) + " of its batch", now - since[r]);
  };
  const auto hand_to_self = [&] {
    const std::size_t j = order[next++];
    local_->start(j, *genomes[j], context);
    ++outstanding;
  };
  for (int r = 1; r < session_.size() && next < order.size(); ++r) hand_to_worker(r);
  if (local_ && next < order.size()) hand_to_self();

  Pacing pacing;
  while (outstanding > 0) {
    while (auto m = try_receive(any_source)) {
      if (m->tag == Tag::failure) worker_failed(*m);
      if (m->tag != Tag::result) unexpected(*m, "during a batch");
      Result r = decode_result(m->bytes);
      auto& h = held[static_cast<std::size_t>(m->source)];
      if (!h || *h != r.index)
        throw std::runtime_error("MPI rank " + std::to_string(m->source) + " returned job " + std::to_string(r.index) +
                                 ", which it was not given");
      out[r.index] = std::move(r.evaluation);
      h.reset();
      ++per_rank_[static_cast<std::size_t>(m->source)];
      --outstanding;
      pacing.something_happened();
      if (next < order.size()) hand_to_worker(m->source);
    }
    check_timeouts();
    const auto pause = pacing.pause();
    if (local_ && !local_->idle()) {
      // A pause here ends at once when the local job finishes.
      if (auto done = local_->finished(pause)) {
        out[done->first] = std::move(done->second);
        ++per_rank_[master_rank];
        --outstanding;
        pacing.something_happened();
        if (next < order.size()) hand_to_self();
      }
    } else if (pause.count() > 0) {
      std::this_thread::sleep_for(pause);
    }
  }
}

}  // namespace pdw::mpi
