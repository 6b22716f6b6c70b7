// Faults injected into a real evolution run (the walker problem, the thread pool, the run store):
// an ODE error inside some GA evaluations, an exception thrown on a worker thread, a checkpoint
// cut short at every byte.  Each is a failed evaluation or a clear error, never a crash or a run
// that silently carries on from something else.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "evolve/evolution_run.hpp"
#include "evolve/walker_problem.hpp"
#include "experiment_configs.hpp"
#include "ga/state_fingerprint.hpp"
#include "ga/thread_evaluator.hpp"
#include "io/ga_checkpoint.hpp"
#include "io/run_folder.hpp"
#include "memory_store.hpp"
#include "shared/file_text.hpp"
#include "shared/test_folder.hpp"

namespace pdw::evolve {
namespace {

namespace fs = std::filesystem;

enum class Fault { ode_error, exception };

// The walker problem, except that genomes with a small first gene (sphere_radius in the lower
// 40 % of its range) meet the fault: the same genome simulated at dt = 1e-200, where ODE's stepper
// fails its own assertion mid-step (a real OdeError on the worker thread), or a thrown exception.
class FaultyWalker final : public ga::Problem {
 public:
  FaultyWalker(const WalkerProblem& real, Fault fault) : real_(real), broken_(broken_settings(real)), fault_(fault) {}
  std::size_t dimension() const override { return real_.dimension(); }
  ga::Bounds bounds() const override { return real_.bounds(); }
  std::vector<std::string> metric_names() const override { return real_.metric_names(); }
  std::vector<std::string> outcome_names() const override { return real_.outcome_names(); }
  void prepare_thread() const override { real_.prepare_thread(); }
  double cost_hint(const ga::Evaluation& e) const override { return real_.cost_hint(e); }
  ga::Evaluation evaluate(std::span<const double> genes, const ga::EvaluationContext& c) const override {
    if (!hit(genes)) return real_.evaluate(genes, c);
    if (fault_ == Fault::exception) throw std::runtime_error("injected fault");
    return broken_.evaluate(genes, c);
  }
  bool hit(std::span<const double> genes) const {
    const auto b = real_.bounds();
    return genes[0] < b.lo[0] + 0.4 * (b.hi[0] - b.lo[0]);
  }

 private:
  static WalkerProblemSettings broken_settings(const WalkerProblem& real) {
    WalkerProblemSettings s = real.settings();
    s.sim.dt = 1e-200;
    return s;
  }
  const WalkerProblem& real_;
  WalkerProblem broken_;
  Fault fault_;
};

// An Evaluator of the real problem (the GA checks it was built for the problem it runs) that
// evaluates through FaultyWalker on a ThreadEvaluator.
class FaultyEvaluator final : public ga::Evaluator {
 public:
  FaultyEvaluator(const WalkerProblem& real, Fault fault, std::size_t threads)
      : Evaluator(real), faulty_(real, fault), pool_(faulty_, threads) {}

 protected:
  void run(std::span<const std::vector<double>* const> genomes, const ga::EvaluationContext& context,
           std::span<ga::Evaluation> out, std::span<const std::size_t>) override {
    pool_.evaluate(genomes, context, out);
  }

 private:
  FaultyWalker faulty_;
  ga::ThreadEvaluator pool_;
};

RunOptions with_fault(Fault fault) {
  RunOptions o;
  o.evaluator = [fault](const WalkerProblem& p, std::size_t threads) {
    return std::make_unique<FaultyEvaluator>(p, fault, threads);
  };
  return o;
}

ExperimentConfig config_of_threads(std::size_t threads) {
  auto c = pdw_test::tiny_config();
  c.ga.population = 8;
  c.ga.generations = 2;
  c.threads = threads;
  return c;
}

void expect_failed_evaluations_only(Fault fault, const std::string& outcome) {
  pdw_test::MemoryStore one, two;
  const EvolveOutcome a = run_evolution(config_of_threads(1), one, with_fault(fault));
  const EvolveOutcome b = run_evolution(config_of_threads(2), two, with_fault(fault));
  const ga::GaState& s = one.last("");
  const auto index = std::find(s.outcome_names.begin(), s.outcome_names.end(), outcome) - s.outcome_names.begin();
  ASSERT_LT(static_cast<std::size_t>(index), s.outcome_names.size());
  EXPECT_GT(s.outcome_totals[static_cast<std::size_t>(index)], 0u) << "no evaluation met the fault";
  EXPECT_EQ(s.failures, s.outcome_totals[static_cast<std::size_t>(index)]);  // every fault, and only they, failed
  for (const auto& ind : s.population) {
    EXPECT_EQ(ind.evaluation.failed, ind.evaluation.outcome == index);
    if (ind.evaluation.failed) {
      EXPECT_EQ(ind.evaluation.fitness, ga::GaSettings{}.worst_fitness);
    }
  }
  EXPECT_FALSE(ga::current_best(s).individual.evaluation.failed);
  // The faults change nothing about determinism: one thread or two, the same run.
  EXPECT_EQ(ga::testing::fingerprint(s), ga::testing::fingerprint(two.last("")));
  EXPECT_EQ(to_array(a.walker.genes), to_array(b.walker.genes));
}

TEST(FaultInjection, AnOdeErrorInsideGaEvaluationsIsAFailedEvaluation) {
  expect_failed_evaluations_only(Fault::ode_error, "ode_error");
}

TEST(FaultInjection, AnExceptionOnAWorkerThreadIsAFailedEvaluation) {
  expect_failed_evaluations_only(Fault::exception, ga::exception_outcome_name);
}

// A checkpoint cut at any byte either is refused with a message naming it, or is the whole JSON
// document (only the trailing newline cut), which resumes as the uninterrupted run.
TEST(FaultInjection, ACheckpointTruncatedAtEveryByteIsRefusedByName) {
  const pdw_test::TestFolder dir;
  auto config = pdw_test::tiny_config();
  config.ga.generations = 1;
  io::RunFolder folder(dir.path());
  run_evolution(config, folder);
  const fs::path checkpoint = dir / "checkpoint.json";
  const std::string whole = pdw_test::file_text(checkpoint);
  ASSERT_GT(whole.size(), 100u);
  const fs::path cut = dir / "cut.json";
  std::size_t accepted = 0;
  for (std::size_t n = 0; n < whole.size(); ++n) {
    std::ofstream(cut, std::ios::binary | std::ios::trunc) << whole.substr(0, n);
    try {
      const ga::GaState s = io::read_ga_checkpoint(cut);
      EXPECT_EQ(n, whole.size() - 1) << "a checkpoint cut to " << n << " of " << whole.size() << " bytes was read";
      EXPECT_EQ(io::ga_state_to_json(s), io::ga_state_to_json(io::read_ga_checkpoint(checkpoint)));
      ++accepted;
    } catch (const std::runtime_error& e) {
      ASSERT_NE(std::string(e.what()).find(cut.string()), std::string::npos) << e.what();
    }
  }
  EXPECT_LE(accepted, 1u);

  // Through --resume: the run stops with that message and leaves the folder's files as they were.
  const std::string evolution = pdw_test::file_text(dir / "evolution.csv");
  for (std::size_t n : {std::size_t{0}, std::size_t{1}, whole.size() / 2, whole.size() - 2}) {
    std::ofstream(checkpoint, std::ios::binary | std::ios::trunc) << whole.substr(0, n);
    RunOptions resume;
    resume.resume = true;
    config.ga.generations = 2;
    try {
      run_evolution(config, folder, resume);
      ADD_FAILURE() << "resumed from a checkpoint cut to " << n << " bytes";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()).rfind("GA checkpoint '" + checkpoint.string() + "': ", 0), 0u) << e.what();
    }
    EXPECT_EQ(pdw_test::file_text(dir / "evolution.csv"), evolution) << n;
  }
}

}  // namespace
}  // namespace pdw::evolve
