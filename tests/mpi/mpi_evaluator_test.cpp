// The MPI evaluator, run under mpirun with 2 ranks (tests/mpi/CMakeLists.txt): rank 0 runs the
// tests, rank 1 serves them.  Results must be bit-identical to the thread pool's; both ranks must
// evaluate; a worker's failure must come back as an error naming it; guesses of the next batch are
// evaluated by the rank a batch leaves idle, taken by the next batch, and never left behind.
#include "mpi/mpi_evaluator.hpp"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cstdlib>
#include <stdexcept>
#include <thread>

#include "core/version.hpp"
#include "ga/algorithm.hpp"
#include "ga/rng.hpp"
#include "ga/state_fingerprint.hpp"
#include "ga/test_problems.hpp"
#include "ga/thread_evaluator.hpp"
#include "mpi/messages.hpp"
#include "mpi/worker.hpp"

namespace pdw::mpi {
namespace {

const MpiSession* session = nullptr;

int this_rank() { return std::atoi(std::getenv("OMPI_COMM_WORLD_RANK") ? std::getenv("OMPI_COMM_WORLD_RANK") : "0"); }

// Metric "rank": the rank that evaluated the genome (so the test sees who did the work).
class WhoEvaluates : public ga::Problem {
 public:
  std::size_t dimension() const override { return 1; }
  ga::Bounds bounds() const override { return {{0}, {1}}; }
  std::vector<std::string> metric_names() const override { return {"rank"}; }
  ga::Evaluation evaluate(std::span<const double> x, const ga::EvaluationContext&) const override {
    return {x[0], {double(this_rank())}, 0, false};
  }
};

// WhoEvaluates whose genome 1 takes 300 ms (a straggler) and whose fitness adds the stage.
class SlowOne : public WhoEvaluates {
 public:
  ga::Evaluation evaluate(std::span<const double> x, const ga::EvaluationContext& c) const override {
    if (x[0] == 1.0) std::this_thread::sleep_for(std::chrono::milliseconds(300));
    ga::Evaluation e = WhoEvaluates::evaluate(x, c);
    e.fitness += c.stage;  // so that a guess taken under another stage would show
    return e;
  }
};

// A sphere that takes 2 ms an evaluation, so that a stopped GA leaves guesses running.
class SleepySphere : public ga::testing::ShiftedSphere {
 public:
  SleepySphere() : ShiftedSphere(3) {}
  ga::Evaluation evaluate(std::span<const double> x, const ga::EvaluationContext& c) const override {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    return ShiftedSphere::evaluate(x, c);
  }
};

// WhoEvaluates that takes 50 ms, with metric "next": whether the rank's next job had reached it when
// this one ended (it had if rank 0 queued it behind this one rather than waiting for the result).
class SeesTheNextJob : public WhoEvaluates {
 public:
  std::vector<std::string> metric_names() const override { return {"rank", "next"}; }
  ga::Evaluation evaluate(std::span<const double> x, const ga::EvaluationContext& c) const override {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    // Open MPI's MPI_Iprobe makes progress when it finds nothing and says so: a message that has
    // arrived is seen by the next call.
    int waiting = 0;
    for (int tries = 0; tries < 10 && !waiting; ++tries) MPI_Iprobe(master_rank, MPI_ANY_TAG, MPI_COMM_WORLD, &waiting, MPI_STATUS_IGNORE);
    ga::Evaluation e = WhoEvaluates::evaluate(x, c);
    e.metrics.push_back(waiting);
    return e;
  }
};

class Unpreparable : public ga::testing::ShiftedSphere {
 public:
  Unpreparable() : ShiftedSphere(3) {}
  void prepare_thread() const override { throw std::runtime_error("no ODE for you"); }
};

// What the worker ranks build from the bytes the tests give the evaluator.
std::unique_ptr<ga::Problem> make_test_problem(std::string_view bytes) {
  if (bytes == "sphere3") return std::make_unique<ga::testing::ShiftedSphere>(3);
  if (bytes == "flaky") return std::make_unique<ga::testing::Flaky>();
  if (bytes == "who") return std::make_unique<WhoEvaluates>();
  if (bytes == "slow-one") return std::make_unique<SlowOne>();
  if (bytes == "sleepy-sphere3") return std::make_unique<SleepySphere>();
  if (bytes == "sees-the-next-job") return std::make_unique<SeesTheNextJob>();
  if (bytes == "unpreparable") return std::make_unique<Unpreparable>();
  throw std::runtime_error("unknown test problem '" + std::string(bytes) + "'");
}

std::vector<const std::vector<double>*> pointers(const std::vector<std::vector<double>>& v) {
  std::vector<const std::vector<double>*> p;
  for (const auto& x : v) p.push_back(&x);
  return p;
}

// Every bit of a batch's evaluations.
std::string bits(const std::vector<ga::Evaluation>& out) {
  std::string text;
  for (const auto& e : out) ga::testing::add(text, ga::Individual{{}, e});
  return text;
}

struct Batch {
  std::vector<std::vector<double>> genomes;
  std::vector<double> cost;
};

Batch random_batch(std::size_t n, std::size_t dimension, std::uint64_t seed) {
  ga::Rng rng(seed);
  Batch b;
  for (std::size_t i = 0; i < n; ++i) {
    b.genomes.emplace_back();
    for (std::size_t d = 0; d < dimension; ++d) b.genomes.back().push_back(rng.uniform(-5, 5));
    b.cost.push_back(rng.uniform01());
  }
  return b;
}

std::vector<ga::Evaluation> evaluate(ga::Evaluator& ev, const Batch& b, int parameter = 0) {
  std::vector<ga::Evaluation> out(b.genomes.size());
  ev.evaluate(pointers(b.genomes), {0, parameter}, out, b.cost);
  return out;
}

TEST(MpiEvaluator, GivesTheThreadPoolsResultsBitForBit) {
  ga::testing::ShiftedSphere problem(3);
  MpiEvaluator mpi(problem, "sphere3", *session);
  ga::ThreadEvaluator threads(problem, 2);
  for (int batch = 0; batch < 20; ++batch) {
    const Batch b = random_batch(1 + 7 * batch % 41, 3, batch);
    ASSERT_EQ(bits(evaluate(mpi, b, batch % 3)), bits(evaluate(threads, b, batch % 3))) << "batch " << batch;
  }
}

TEST(MpiEvaluator, ThrowsAndContractBreachesAreFailuresAsOnThreads) {
  ga::testing::Flaky problem;  // throws, reports failures and NaN in parts of the box
  MpiEvaluator mpi(problem, "flaky", *session);
  ga::ThreadEvaluator threads(problem, 1);
  const Batch b = random_batch(60, 3, 7);
  const auto out = evaluate(mpi, b);
  EXPECT_EQ(bits(out), bits(evaluate(threads, b)));
  int exceptions = 0;
  for (const auto& e : out) exceptions += e.outcome == 2;
  EXPECT_GT(exceptions, 0);
}

TEST(MpiEvaluator, BothRanksEvaluateAndEveryJobIsCounted) {
  WhoEvaluates problem;
  MpiEvaluator mpi(problem, "who", *session);
  const Batch b = random_batch(30, 1, 3);
  const auto out = evaluate(mpi, b);
  std::vector<int> by_metric(2, 0);
  for (const auto& e : out) ++by_metric.at(static_cast<std::size_t>(e.metrics[0]));
  EXPECT_GT(by_metric[0], 0);
  EXPECT_GT(by_metric[1], 0);
  ASSERT_EQ(mpi.evaluations_per_rank().size(), 2u);
  EXPECT_EQ(mpi.evaluations_per_rank()[0], std::uint64_t(by_metric[0]));
  EXPECT_EQ(mpi.evaluations_per_rank()[1], std::uint64_t(by_metric[1]));
}

TEST(MpiEvaluator, ADedicatedMasterLeavesEveryJobToTheOtherRanks) {
  WhoEvaluates problem;
  MpiEvaluator mpi(problem, "who", *session, MpiEvaluator::Options::dedicated());
  const auto out = evaluate(mpi, random_batch(12, 1, 4));
  for (const auto& e : out) EXPECT_EQ(e.metrics[0], 1.0);
  EXPECT_EQ(mpi.evaluations_per_rank()[0], 0u);
}

TEST(MpiEvaluator, ARankHasItsNextJobQueuedBehindTheOneItRunsExceptForTheBatchsLastJobs) {
  SeesTheNextJob problem;
  MpiEvaluator mpi(problem, "sees-the-next-job", *session, MpiEvaluator::Options::dedicated());
  const std::vector<std::vector<double>> genomes{{0.1}, {0.2}, {0.3}, {0.4}};
  std::vector<ga::Evaluation> out(4);
  mpi.evaluate(pointers(genomes), {0, 0}, out, std::vector<double>{4, 3, 2, 1});  // run in this order
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(out[i].fitness, genomes[i][0]);
  // Job 1 went out with job 0; job 1's own follower was sent when job 0's result came back, which
  // is likely but not certain to beat job 1's 50 ms, so it is not checked.  The last job (one
  // evaluating rank: the last one) waits for the rank to be free.
  EXPECT_EQ(out[0].metrics[1], 1.0) << "job 1 was not queued behind job 0";
  EXPECT_EQ(out[2].metrics[1], 0.0) << "the batch's last job was queued behind another";
  EXPECT_EQ(out[3].metrics[1], 0.0);
}

TEST(MpiEvaluator, AGaRunIsTheSameRunAsOnThreads) {
  ga::testing::ShiftedSphere problem(3);
  ga::GaSettings s;
  s.population = 24;
  s.generations = 15;
  s.stages = {{"near zero", 0, {"error", ga::Statistic::of_best, ga::Comparison::at_most, 0.5}, 0}, {"at two", 2, {}, 0}};
  MpiEvaluator mpi(problem, "sphere3", *session);
  ga::ThreadEvaluator threads(problem, 2);
  EXPECT_EQ(ga::testing::fingerprint(ga::run(problem, s, 11, mpi)), ga::testing::fingerprint(ga::run(problem, s, 11, threads)));
}

// A lookahead of one piece that needs nothing and guesses the given genomes.
class Guesses final : public ga::Lookahead {
 public:
  Guesses(std::vector<ga::Guess> guesses, ga::EvaluationContext context) : guesses_(std::move(guesses)), context_(context) {}
  ga::EvaluationContext context() const override { return context_; }
  std::size_t pieces() const override { return 1; }
  const std::vector<std::size_t>& needs(std::size_t) const override { return none_; }
  std::vector<ga::Guess> guesses(std::size_t, std::span<const ga::Evaluation>) const override { return guesses_; }

 private:
  std::vector<ga::Guess> guesses_;
  ga::EvaluationContext context_;
  std::vector<std::size_t> none_;
};

std::uint64_t evaluations(const MpiEvaluator& mpi) {
  return mpi.evaluations_per_rank()[0] + mpi.evaluations_per_rank()[1];
}

// Batch 1 evaluates `first` with a guess of `guess` under stage 0; batch 2 asks for `guess` under
// `asked`.  Returns batch 2's evaluation.
ga::Evaluation guess_then_ask(MpiEvaluator& mpi, double first, double guess, std::size_t asked) {
  const std::vector<double> a{first}, b{guess};
  const std::vector<const std::vector<double>*> batch1{&a}, batch2{&b};
  const Guesses next({{b, 1.0}}, {0, 0});
  std::vector<ga::Evaluation> out(1);
  mpi.evaluate(batch1, {0, 0}, out, {}, &next);
  EXPECT_EQ(out[0].fitness, first);
  mpi.evaluate(batch2, {asked, 0}, out);
  return out[0];
}

TEST(MpiSpeculation, TheRankABatchLeavesIdleEvaluatesTheGuessAndTheNextBatchTakesIt) {
  SlowOne problem;
  MpiEvaluator mpi(problem, "slow-one", *session);
  // Rank 0's thread takes the straggler, so rank 1 is idle and takes the guess.
  const ga::Evaluation e = guess_then_ask(mpi, 1.0, 0.25, 0);
  EXPECT_EQ(e.fitness, 0.25);
  EXPECT_EQ(e.metrics[0], 1.0) << "the guess was not evaluated by the idle rank";
  EXPECT_EQ(mpi.speculation().evaluated, 1u);
  EXPECT_EQ(mpi.speculation().used, 1u);
  EXPECT_EQ(evaluations(mpi), 2u) << "batch 2 evaluated the genome again";
}

TEST(MpiSpeculation, AGuessStillRunningWhenItsBatchEndsIsWaitedForNotRedone) {
  SlowOne problem;
  MpiEvaluator mpi(problem, "slow-one", *session, MpiEvaluator::Options::dedicated());
  // Batch 1 ends at once while the only worker rank runs the 300 ms guess; batch 2 waits for it.
  const auto t0 = std::chrono::steady_clock::now();
  const ga::Evaluation e = guess_then_ask(mpi, 0.5, 1.0, 0);
  EXPECT_EQ(e.fitness, 1.0);
  EXPECT_EQ(mpi.speculation().used, 1u);
  EXPECT_EQ(evaluations(mpi), 2u);
  EXPECT_GE(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(300));
}

TEST(MpiSpeculation, AtABatchsEndAWorkerGetsASecondGuessQueuedBehindTheOneItRuns) {
  SlowOne problem;
  MpiEvaluator mpi(problem, "slow-one", *session, MpiEvaluator::Options::dedicated());
  const std::vector<double> fast{0.5}, slow{1.0}, next_fast{0.25};
  const std::vector<const std::vector<double>*> batch1{&fast}, batch2{&slow, &next_fast};
  const Guesses next({{slow, 1.0}, {next_fast, 0.0}}, {0, 0});
  std::vector<ga::Evaluation> out(2);
  mpi.evaluate(batch1, {0, 0}, std::span(out).first(1), {}, &next);  // ends with the slow guess running
  mpi.evaluate(batch2, {0, 0}, out);
  EXPECT_EQ(out[0].fitness, 1.0);
  EXPECT_EQ(out[1].fitness, 0.25);
  EXPECT_EQ(mpi.speculation().used, 2u) << "the second guess was not queued on the worker";
  EXPECT_EQ(evaluations(mpi), 3u);
}

TEST(MpiSpeculation, AGuessIsUsedOnlyUnderItsOwnContext) {
  SlowOne problem;
  MpiEvaluator mpi(problem, "slow-one", *session);
  const ga::Evaluation e = guess_then_ask(mpi, 1.0, 0.25, 1);
  EXPECT_EQ(e.fitness, 1.25);  // evaluated again, under stage 1
  EXPECT_EQ(mpi.speculation().used, 0u);
  EXPECT_EQ(evaluations(mpi), 3u);
}

ga::GaState run_on(const ga::Problem& problem, ga::Evaluator& ev, ga::GaSettings s, bool speculate, std::size_t stop_after = 0) {
  s.speculate = speculate;
  return ga::run(problem, s, 21, ev, [&](const ga::GaState& st, const ga::GenerationStats&) { return stop_after == 0 || st.generation < stop_after; });
}

TEST(MpiSpeculation, SameRunWithAndWithoutAndAStoppedRunLeavesNothingForTheNextEvaluator) {
  SleepySphere problem;
  ga::GaSettings s;
  s.population = 20;
  s.generations = 10;
  s.stages = {{"a", 0, {"error", ga::Statistic::min, ga::Comparison::at_most, 2.0}, 0}, {"b", 1, {}, 0}};
  ga::ThreadEvaluator threads(problem, 2);
  const std::string off = ga::testing::fingerprint(run_on(problem, threads, s, false));
  const std::string stopped = ga::testing::fingerprint(run_on(problem, threads, s, false, 4));
  for (const bool dedicated : {false, true}) {
    const auto options = dedicated ? MpiEvaluator::Options::dedicated() : MpiEvaluator::Options{};
    {
      MpiEvaluator mpi(problem, "sleepy-sphere3", *session, options);
      EXPECT_EQ(ga::testing::fingerprint(run_on(problem, mpi, s, true)), off) << "dedicated " << dedicated;
      EXPECT_GT(mpi.speculation().used, 0u) << "dedicated " << dedicated;
    }
    // Stopped while guesses run; a new evaluator at once must not receive their results.
    MpiEvaluator mpi(problem, "sleepy-sphere3", *session, options);
    EXPECT_EQ(ga::testing::fingerprint(run_on(problem, mpi, s, true, 4)), stopped) << "dedicated " << dedicated;
    MpiEvaluator next(problem, "sleepy-sphere3", *session, options);
    EXPECT_EQ(bits(evaluate(next, random_batch(9, 3, 2))), bits(evaluate(threads, random_batch(9, 3, 2))));
  }
}

TEST(MpiEvaluator, AWorkerThatCannotPrepareIsAnErrorNamingTheRank) {
  ga::testing::ShiftedSphere problem(3);
  try {
    MpiEvaluator mpi(problem, "unpreparable", *session);
    FAIL() << "expected the constructor to throw";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "MPI rank 1 could not set up the problem: no ODE for you");
  }
  try {
    MpiEvaluator mpi(problem, "nonsense", *session);
    FAIL() << "expected the constructor to throw";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "MPI rank 1 could not set up the problem: unknown test problem 'nonsense'");
  }
  // The workers are still serving.
  MpiEvaluator mpi(problem, "sphere3", *session);
  EXPECT_EQ(evaluate(mpi, random_batch(5, 3, 1)).size(), 5u);
}

TEST(MpiWorker, RefusesAMasterOfAnotherVersion) {
  send(1, Tag::setup, encode(mpi::Setup{"0.0.0-other", 999, "sphere3"}));
  const Message m = receive(1);
  ASSERT_EQ(m.tag, Tag::setup_done);
  EXPECT_EQ(decode_setup_done(m.bytes).error, std::string("this rank runs pdw ") + pdw::version + ", rank 0 runs pdw 0.0.0-other");
}

TEST(MpiWorker, ReportsWhatGoesWrongNamingItsRank) {
  const std::vector<double> genes{1, 2, 3};
  send(1, Tag::job, encode_job(12345, 0, {}, genes));
  const Message m = receive(1);
  ASSERT_EQ(m.tag, Tag::failure);
  EXPECT_NE(m.bytes.find("MPI rank 1 ("), std::string::npos) << m.bytes;
  EXPECT_NE(m.bytes.find("a job for problem 12345, which this rank does not have"), std::string::npos) << m.bytes;
}

TEST(MpiMessages, ATruncatedMessageIsAnErrorNamingIt) {
  const std::string job = encode_job(1, 2, {3, 4}, std::vector<double>{5, 6});
  EXPECT_EQ(decode_job(job).genes, (std::vector<double>{5, 6}));
  try {
    decode_job(std::string_view(job).substr(0, job.size() - 1));
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("MPI job message: "), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pdw::mpi

// Rank 0 runs the tests; every other rank serves them until rank 0 is done.
int main(int argc, char** argv) {
  pdw::mpi::MpiSession session(argc, argv);
  if (session.rank() != pdw::mpi::master_rank) {
    pdw::mpi::serve_evaluations(session, pdw::mpi::make_test_problem);
    return 0;
  }
  if (session.size() != 2) {
    std::fprintf(stderr, "run with mpirun -n 2 (got %d ranks)\n", session.size());
    pdw::mpi::stop_workers(session);
    return 2;
  }
  ::testing::InitGoogleTest(&argc, argv);
  pdw::mpi::session = &session;
  const int failed = RUN_ALL_TESTS();
  pdw::mpi::stop_workers(session);
  return failed;
}
