// GuessBook, the bookkeeping both speculating evaluators share: what a batch takes from finished
// guesses, waits for and evaluates itself; a guess that could not be evaluated hands its waiting
// jobs back; a dropped guess settles nothing; guesses are keyed by their context.
#include "ga/guess_book.hpp"

#include <gtest/gtest.h>

namespace pdw::ga {
namespace {

// A lookahead of one piece needing batch job `need` that guesses `genes` under stage 0.
class Guesses final : public Lookahead {
 public:
  Guesses(std::vector<std::vector<double>> genes, std::vector<std::size_t> need) : genes_(std::move(genes)), need_(std::move(need)) {}
  EvaluationContext context() const override { return {0, 0}; }
  std::size_t pieces() const override { return 1; }
  const std::vector<std::size_t>& needs(std::size_t) const override { return need_; }
  std::vector<Guess> guesses(std::size_t, std::span<const Evaluation>) const override {
    std::vector<Guess> out;
    for (std::size_t i = 0; i < genes_.size(); ++i) out.push_back({genes_[i], double(i)});
    return out;
  }

 private:
  std::vector<std::vector<double>> genes_;
  std::vector<std::size_t> need_;
};

Evaluation scored(double f) { return {f, {}, 0, false}; }

// A batch of one-gene genomes, started in index order.
struct Batch {
  std::vector<std::vector<double>> genomes;
  std::vector<const std::vector<double>*> pointers;
  std::vector<Evaluation> out;
  std::vector<std::size_t> order;
  Batch(std::initializer_list<double> genes) : out(genes.size()) {
    for (double g : genes) genomes.push_back({g});
    for (std::size_t i = 0; i < genomes.size(); ++i) {
      pointers.push_back(&genomes[i]);
      order.push_back(i);
    }
  }
};

TEST(GuessBook, ABatchTakesFinishedGuessesWaitsForRunningOnesAndEvaluatesTheRest) {
  GuessBook book;
  Batch first{9};
  const Guesses next({{1}, {2}, {3}}, {0});
  EXPECT_EQ(book.begin(first.pointers, {0, 0}, first.out, first.order, &next), std::deque<std::size_t>{0});
  EXPECT_FALSE(book.has_queued_guess()) << "a piece guessed before its needs were evaluated";
  first.out[0] = scored(9);
  book.job_done(0);
  ASSERT_TRUE(book.has_queued_guess());
  EXPECT_EQ(book.remaining(), 0u);
  const GuessTicket three = book.take_guess();  // the costliest first
  const GuessTicket two = book.take_guess();
  ASSERT_TRUE(three && two);
  EXPECT_EQ(three->genes, std::vector<double>{3});
  EXPECT_EQ(two->genes, std::vector<double>{2});
  book.end();
  EXPECT_TRUE(book.guess_done(three, scored(3)).empty());

  Batch second{2, 3, 1, 4};  // 2 running, 3 done, 1 queued, 4 never guessed
  EXPECT_EQ(book.begin(second.pointers, {0, 0}, second.out, second.order, nullptr), (std::deque<std::size_t>{2, 3}));
  EXPECT_EQ(second.out[1].fitness, 3.0);
  EXPECT_EQ(book.remaining(), 3u);
  EXPECT_FALSE(book.has_queued_guess()) << "guess {1} was not dropped";
  EXPECT_TRUE(book.guess_done(two, scored(2)).empty());
  EXPECT_EQ(second.out[0].fitness, 2.0);
  EXPECT_EQ(book.remaining(), 2u);
  EXPECT_EQ(book.counts().used, 2u);
  EXPECT_EQ(book.counts().evaluated, 2u);
}

TEST(GuessBook, AGuessThatCouldNotBeEvaluatedHandsItsWaitingJobsBack) {
  GuessBook book;
  Batch first{9};
  const Guesses next({{1}}, {});
  book.begin(first.pointers, {0, 0}, first.out, first.order, &next);
  const GuessTicket one = book.take_guess();
  first.out[0] = scored(9);
  book.job_done(0);
  book.end();
  Batch second{5, 1, 1};
  EXPECT_EQ(book.begin(second.pointers, {0, 0}, second.out, second.order, nullptr), std::deque<std::size_t>{0});
  EXPECT_EQ(book.guess_done(one, std::nullopt), (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(book.remaining(), 3u);
  EXPECT_EQ(book.counts().used, 0u);
}

TEST(GuessBook, ADroppedGuessSettlesNothingAndAGuessIsKeyedByItsContext) {
  GuessBook book;
  Batch first{9};
  const Guesses next({{1}, {2}}, {});
  book.begin(first.pointers, {0, 0}, first.out, first.order, &next);
  const GuessTicket two = book.take_guess();
  const GuessTicket one = book.take_guess();
  first.out[0] = scored(9);
  book.job_done(0);
  book.end();
  EXPECT_TRUE(book.guess_done(one, scored(1)).empty());
  book.discard();
  Batch other_stage{1};
  EXPECT_EQ(book.begin(other_stage.pointers, {1, 0}, other_stage.out, other_stage.order, nullptr), std::deque<std::size_t>{0});
  EXPECT_TRUE(book.guess_done(two, scored(2)).empty());
  EXPECT_EQ(book.remaining(), 1u);
  EXPECT_EQ(book.counts().used, 0u);
}

}  // namespace
}  // namespace pdw::ga
