// The MPI evaluator, run under mpirun with 2 ranks (tests/mpi/CMakeLists.txt): rank 0 runs the
// tests, rank 1 serves them.  Results must be bit-identical to the thread pool's; both ranks must
// evaluate; a worker's failure must come back as an error naming it.
#include "mpi/mpi_evaluator.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>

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
