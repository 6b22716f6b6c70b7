#include "ga/guess_book.hpp"

#include <bit>
#include <cassert>
#include <utility>

namespace pdw::ga {

GuessBook::Key GuessBook::key_of(const EvaluationContext& context, const std::vector<double>& genes) {
  Key k{context.stage, context.parameter, {}};
  k.bits.reserve(genes.size());
  for (double g : genes) k.bits.push_back(std::bit_cast<std::uint64_t>(g));
  return k;
}

std::deque<std::size_t> GuessBook::begin(std::span<const std::vector<double>* const> genomes,
                                         const EvaluationContext& context, std::span<Evaluation> out,
                                         std::span<const std::size_t> order, const Lookahead* next) {
  end();
  out_ = out;
  next_ = next;
  remaining_ = genomes.size();
  std::deque<std::size_t> to_evaluate;
  std::vector<std::size_t> found;
  for (std::size_t j : order) {
    const auto it = guesses_.find(key_of(context, *genomes[j]));
    if (it == guesses_.end() || it->second.status == Entry::Status::queued) {
      to_evaluate.push_back(j);
    } else if (it->second.status == Entry::Status::done) {
      out[j] = it->second.evaluation;
      ++counts_.used;
      found.push_back(j);
    } else {
      it->second.waiting.push_back(j);  // guess_done hands its evaluation over
    }
  }
  // Keep only what this batch waits for: at most one batch of guesses is ever kept.
  std::erase_if(guesses_, [](const auto& kv) { return kv.second.waiting.empty(); });
  if (next) {
    pieces_needing_.assign(genomes.size(), {});
    missing_.assign(next->pieces(), 0);
    for (std::size_t p = 0; p < next->pieces(); ++p) {
      missing_[p] = next->needs(p).size();
      for (std::size_t j : next->needs(p)) pieces_needing_.at(j).push_back(p);
    }
    for (std::size_t p = 0; p < next->pieces(); ++p)
      if (missing_[p] == 0) queue_guesses(p);
  }
  for (std::size_t j : found) job_done(j);
  return to_evaluate;
}

void GuessBook::job_done(std::size_t job) {
  assert(remaining_ > 0);
  if (next_)
    for (std::size_t p : pieces_needing_[job])
      if (--missing_[p] == 0) queue_guesses(p);
  --remaining_;
}

// Speculation is only ever a help: a piece that cannot say what it guesses guesses nothing.
void GuessBook::queue_guesses(std::size_t piece) {
  std::vector<Guess> guesses;
  try {
    guesses = next_->guesses(piece, out_);
  } catch (...) {
    return;
  }
  const EvaluationContext context = next_->context();
  for (Guess& g : guesses) {
    Key key = key_of(context, g.genes);
    if (guesses_.contains(key)) continue;
    Entry e;
    e.job = std::make_shared<const GuessJob>(GuessJob{std::move(g.genes), context, g.cost});
    guesses_.emplace(std::move(key), std::move(e));
  }
}

GuessTicket GuessBook::take_guess() {
  Entry* best = nullptr;
  for (auto& [key, e] : guesses_)
    if (e.status == Entry::Status::queued && (!best || e.job->cost > best->job->cost)) best = &e;
  if (!best) return nullptr;
  best->status = Entry::Status::running;
  return best->job;
}

bool GuessBook::has_queued_guess() const {
  for (const auto& [key, e] : guesses_)
    if (e.status == Entry::Status::queued) return true;
  return false;
}

std::vector<std::size_t> GuessBook::guess_done(const GuessTicket& ticket, std::optional<Evaluation> evaluation) {
  ++counts_.evaluated;
  const auto it = guesses_.find(key_of(ticket->context, ticket->genes));
  if (it == guesses_.end() || it->second.job != ticket) return {};  // dropped since it was handed out
  Entry& e = it->second;
  std::vector<std::size_t> waiting = std::move(e.waiting);
  e.waiting.clear();
  if (!evaluation) {
    // Left to the batch that asks for this genome, which evaluates it itself and reports the error.
    guesses_.erase(it);
    return waiting;
  }
  e.evaluation = std::move(*evaluation);
  e.status = Entry::Status::done;
  for (std::size_t j : waiting) settle(j, e.evaluation);
  return {};
}

void GuessBook::settle(std::size_t job, const Evaluation& evaluation) {
  out_[job] = evaluation;
  ++counts_.used;
  job_done(job);
}

void GuessBook::end() {
  out_ = {};
  next_ = nullptr;
  remaining_ = 0;
  pieces_needing_.clear();
  missing_.clear();
  for (auto& [key, e] : guesses_) e.waiting.clear();
}

}  // namespace pdw::ga
