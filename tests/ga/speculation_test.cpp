// Breeding across generations (ga/breeding_lookahead.hpp, ThreadEvaluator's speculation): the plan
// is the breeding whatever the fitness, the run is the same bit for bit with speculation on and off,
// the next generation's children really are evaluated while a straggler runs, and a stopped run
// leaves no evaluation running.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <map>
#include <mutex>

#include "ga/algorithm.hpp"
#include "ga/breeding_lookahead.hpp"
#include "ga/thread_evaluator.hpp"
#include "state_fingerprint.hpp"
#include "test_problems.hpp"

namespace pdw::ga {
namespace {

using testing::fingerprint;

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

std::vector<std::vector<double>> random_genomes(std::size_t n, std::size_t d, Rng& rng) {
  std::vector<std::vector<double>> g(n, std::vector<double>(d));
  for (auto& x : g)
    for (double& v : x) v = rng.uniform(-5, 5);
  return g;
}

// The claim the lookahead rests on: breed_pair draws the same numbers and picks the same
// contestants whatever the fitness, and reads no fitness but its contestants'.
TEST(Speculation, ThePlanIsTheBreedingWhateverTheFitness) {
  const Bounds b{std::vector<double>(4, -5.0), std::vector<double>(4, 5.0)};
  Rng setup(5);
  for (int variant = 0; variant < 4; ++variant) {
    GaSettings s;
    s.population = 13;  // odd: the last pair keeps one child
    s.elitism = variant % 2 ? 2 : 1;
    s.crossover_probability = variant < 2 ? 0.3 : 1.0;
    s.mutation_scale = variant == 1 ? MutationScale::value : MutationScale::range;
    s.mutation_step = variant == 3 ? MutationStep::fixed : MutationStep::uniform;
    s.individual_mutation_probability = variant == 2 ? 0.2 : 1.0;
    const auto genomes = random_genomes(s.population, 4, setup);
    const RngState start = Rng(100 + variant).state();
    const auto plan = plan_pairs(genomes, b, s, start);
    ASSERT_EQ(plan.size(), pairs_bred(s));
    std::size_t kept = 0;
    for (std::size_t k = 0; k < plan.size(); ++k) kept += children_kept(s, k);
    EXPECT_EQ(kept + s.elitism, s.population);
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<double> fitness(s.population);
      for (double& f : fitness) f = trial % 3 == 0 ? std::floor(setup.uniform(0, 3)) : setup.uniform(-1, 1);  // ties too
      if (trial == 1) fitness[3] = -std::numeric_limits<double>::infinity();
      Rng rng = Rng::from_state(start);
      for (const auto& pair : plan) {
        ASSERT_EQ(rng.state(), pair.start);
        // Only the contestants' fitness is known: the rest NaN, which breed_pair must not read.
        std::vector<double> partial(s.population, std::nan(""));
        for (std::size_t c : pair.contestants) partial[c] = fitness[c];
        Rng twin = rng;
        const Offspring o = breed_pair(genomes, fitness, b, s, rng);
        const Offspring p = breed_pair(genomes, partial, b, s, twin);
        EXPECT_EQ(o.contestants, pair.contestants);
        EXPECT_EQ(o.parent_a, p.parent_a);
        EXPECT_EQ(o.parent_b, p.parent_b);
        EXPECT_TRUE(same_bits(o.a, p.a) && same_bits(o.b, p.b));
        EXPECT_EQ(rng.state(), twin.state());
      }
    }
  }
}

GaState run_with(const Problem& p, GaSettings s, bool speculate, std::size_t threads, std::size_t stop_after = 0) {
  s.speculate = speculate;
  ThreadEvaluator ev(p, threads);
  return run(p, s, 21, ev, [&](const GaState& st, const GenerationStats&) { return stop_after == 0 || st.generation < stop_after; });
}

TEST(Speculation, SameRunWithAndWithoutOnOneTwoAndThreeThreads) {
  GaSettings s;
  s.population = 30;
  s.generations = 16;
  // Stages advancing on a metric (failures and throws included) and on a generation count.
  testing::Flaky flaky;
  s.stages = {{"a", 0, {"x0", Statistic::mean, Comparison::at_least, 0.5}, 0}, {"b", 1, {}, 0}};
  const std::string flaky_off = fingerprint(run_with(flaky, s, false, 1));
  testing::ShiftedSphere sphere(4);
  GaSettings t = s;
  t.stages = {{"a", 0, {}, 4}, {"b", 2, {}, 5}, {"c", -1, {}, 0}};
  const std::string sphere_off = fingerprint(run_with(sphere, t, false, 1));
  const std::string stopped_off = fingerprint(run_with(sphere, t, false, 2, 6));
  // A metric advance on a problem whose score depends on the stage: guesses made under stage a are
  // for genomes the next batch evaluates under b.
  GaSettings u = s;
  u.stages = {{"a", 0, {"error", Statistic::min, Comparison::at_most, 2.0}, 0}, {"b", 1, {}, 0}};
  const GaState advanced = run_with(sphere, u, false, 1);
  ASSERT_TRUE(std::any_of(advanced.history.begin(), advanced.history.end(), [](const auto& h) { return h.advanced; }));
  const std::string advanced_off = fingerprint(advanced);
  for (std::size_t threads : {1, 2, 3}) {
    EXPECT_EQ(advanced_off, fingerprint(run_with(sphere, u, true, threads))) << threads << " threads";
    EXPECT_EQ(flaky_off, fingerprint(run_with(flaky, s, true, threads))) << threads << " threads";
    EXPECT_EQ(sphere_off, fingerprint(run_with(sphere, t, true, threads))) << threads << " threads";
    EXPECT_EQ(stopped_off, fingerprint(run_with(sphere, t, true, threads, 6))) << threads << " threads, stopped";
  }
  EXPECT_NE(stopped_off, sphere_off);
}

// A sphere one genome of which (the straggler) waits in evaluate() until one of `wanted` has been
// evaluated by another thread (or 10 s have passed), recording every evaluation and the threads.
class Straggler : public Problem {
 public:
  std::vector<double> straggler;
  std::vector<std::vector<double>> wanted;

  std::size_t dimension() const override { return 3; }
  Bounds bounds() const override { return {std::vector<double>(3, -5.0), std::vector<double>(3, 5.0)}; }
  std::vector<std::string> metric_names() const override { return {"r2"}; }
  double cost_hint(const Evaluation& e) const override { return e.metrics.empty() ? 0.0 : e.metrics[0]; }
  void finish_thread() const override {
    std::lock_guard lock(m_);
    ++finished_threads;
  }
  Evaluation evaluate(std::span<const double> x, const EvaluationContext& c) const override {
    const std::vector<double> genes(x.begin(), x.end());
    std::unique_lock lock(m_);
    ++running;
    if (!straggler.empty() && same_bits(genes, straggler) && !waited) {
      waited = true;
      released = changed_.wait_for(lock, std::chrono::seconds(10), [&] { return wanted_seen > 0; });
    }
    double r2 = 0;
    for (double v : x) r2 += (v - c.parameter) * (v - c.parameter);
    ++calls[genes];
    for (const auto& w : wanted) wanted_seen += same_bits(w, genes);
    --running;
    changed_.notify_all();
    return {-r2, {r2}, 0, false};
  }

  mutable std::map<std::vector<double>, int> calls;
  mutable bool waited = false, released = false;
  mutable int wanted_seen = 0, running = 0, finished_threads = 0;

 private:
  mutable std::mutex m_;
  mutable std::condition_variable changed_;
};

GaSettings straggler_settings() {
  GaSettings s;
  s.population = 20;
  s.generations = 4;
  s.gene_mutation_probability = 1.0;  // every child differs from its parents: all are evaluated
  return s;
}

TEST(Speculation, TheNextGenerationIsEvaluatedWhileTheStragglerRuns) {
  const GaSettings s = straggler_settings();
  // The run without speculation, generation by generation: the straggler is a child of
  // generation 1, the wanted genomes the children of generation 2.
  Straggler plain;
  std::vector<GaState> states;
  {
    GaSettings off = s;
    off.speculate = false;
    ThreadEvaluator ev(plain, 2);
    states.push_back(start_uniform(plain, off, 3, ev));
    while (!finished(off, states.back())) {
      states.push_back(states.back());
      next_generation(plain, off, states.back(), ev);
    }
  }
  Straggler p;
  p.straggler = states[1].population[1].genes;
  for (std::size_t i = s.elitism; i < s.population; ++i) p.wanted.push_back(states[2].population[i].genes);

  ThreadEvaluator ev(p, 2);
  const GaState state = run(p, s, 3, ev);
  EXPECT_TRUE(p.waited);
  EXPECT_TRUE(p.released) << "no child of generation 2 was evaluated while generation 1's straggler ran";
  EXPECT_EQ(fingerprint(state), fingerprint(states.back()));
  EXPECT_GT(ev.speculation().used, 0u);
  EXPECT_LE(ev.speculation().used, ev.speculation().evaluated);
  // Each child of generation 2 evaluated once: the batch took the early evaluations, it did not redo them.
  for (const auto& w : p.wanted) EXPECT_EQ(p.calls[w], 1) << "a child of generation 2";
}

TEST(Speculation, AStoppedRunLeavesNoEvaluationRunning) {
  Straggler p;
  GaSettings s = straggler_settings();
  s.population = 40;
  s.generations = 10;
  {
    ThreadEvaluator ev(p, 3);
    // Stopped after generation 2: generation 3's children were guessed and are queued or running.
    run(p, s, 4, ev, [](const GaState& st, const GenerationStats&) { return st.generation < 2; });
  }
  EXPECT_EQ(p.running, 0);
  EXPECT_EQ(p.finished_threads, 3);
}

// A lookahead of one piece that needs nothing and guesses one genome.
class OneGuess final : public Lookahead {
 public:
  OneGuess(std::vector<double> genes, EvaluationContext context) : genes_(std::move(genes)), context_(context) {}
  EvaluationContext context() const override { return context_; }
  std::size_t pieces() const override { return 1; }
  const std::vector<std::size_t>& needs(std::size_t) const override { return none_; }
  std::vector<Guess> guesses(std::size_t, std::span<const Evaluation>) const override { return {{genes_, 1.0}}; }

 private:
  std::vector<double> genes_;
  EvaluationContext context_;
  std::vector<std::size_t> none_;
};

// The guess is evaluated while batch 1's one job waits for it; batch 2 then asks for its genome
// under `asked`.  Returns batch 2's result, the problem's calls of the genome and the guesses used.
struct Asked {
  Evaluation result;
  int calls = 0;
  std::uint64_t used = 0;
};
Asked ask_for_guess(const EvaluationContext& guessed, const EvaluationContext& asked) {
  const std::vector<double> first{1, 1, 1}, guess{2, 2, 2};
  Straggler p;
  p.straggler = first;
  p.wanted = {guess};
  ThreadEvaluator ev(p, 2);
  const OneGuess next(guess, guessed);
  std::vector<Evaluation> out(1);
  const std::vector<const std::vector<double>*> batch1{&first}, batch2{&guess};
  ev.evaluate(batch1, guessed, out, {}, &next);
  EXPECT_TRUE(p.released) << "the guess was not evaluated while batch 1 ran";
  ev.evaluate(batch2, asked, out);
  return {out[0], p.calls[guess], ev.speculation().used};
}

TEST(Speculation, AGuessIsUsedOnlyUnderItsOwnContext) {
  const Asked same = ask_for_guess({0, 0}, {0, 0});
  EXPECT_EQ(same.result.fitness, -12.0);  // -|(2, 2, 2) - (0, 0, 0)|^2
  EXPECT_EQ(same.calls, 1);
  EXPECT_EQ(same.used, 1u);
  const Asked other = ask_for_guess({0, 0}, {1, 1});
  EXPECT_EQ(other.result.fitness, -3.0);  // -|(2, 2, 2) - (1, 1, 1)|^2: evaluated again, under stage 1
  EXPECT_EQ(other.calls, 2);
  EXPECT_EQ(other.used, 0u);
}

// One job at a time on the calling thread; keeps, for each batch, whether it came with a lookahead
// and, if so, every genome the lookahead guessed (asked once the batch is done).
class Recording final : public Evaluator {
 public:
  explicit Recording(const Problem& p) : Evaluator(p), checked_(p) {}
  std::vector<bool> ahead;
  std::vector<std::vector<std::vector<double>>> batches, guessed;

 protected:
  void run(std::span<const std::vector<double>* const> genomes, const EvaluationContext& context,
           std::span<Evaluation> out, std::span<const std::size_t> order) override {
    batches.emplace_back();
    for (const auto* g : genomes) batches.back().push_back(*g);
    for (std::size_t i : order) out[i] = checked_(*genomes[i], context);
    ahead.push_back(false);
    guessed.emplace_back();
  }
  void run_looking_ahead(std::span<const std::vector<double>* const> genomes, const EvaluationContext& context,
                         std::span<Evaluation> out, std::span<const std::size_t> order, const Lookahead& next) override {
    run(genomes, context, out, order);
    ahead.back() = true;
    EXPECT_EQ(next.context().stage, context.stage);
    for (std::size_t p = 0; p < next.pieces(); ++p)
      for (auto& g : next.guesses(p, out)) guessed.back().push_back(std::move(g.genes));
  }

 private:
  CheckedEvaluation checked_;
};

TEST(Speculation, TheLookaheadGuessesTheNextBatchExactlyAndIsSkippedWhereNoBreedingFollows) {
  testing::ShiftedSphere p(3);
  GaSettings s;
  s.population = 16;  // 15 children: the last pair keeps one
  s.generations = 5;
  s.stages = {{"a", 0, {}, 2}, {"b", 1, {}, 0}};  // advances after generation 2: a re-evaluation
  Recording ev(p);
  const GaState state = run(p, s, 8, ev);
  // Batches: generations 0, 1, 2 (stage a), the re-evaluation, generations 3, 4, 5.  Generation 2's
  // batch is followed by the re-evaluation, generation 5's by nothing: those two look not ahead.
  ASSERT_EQ(ev.ahead, (std::vector<bool>{true, true, false, true, true, true, false}));
  for (std::size_t b : {1, 2, 4, 5, 6}) {
    ASSERT_EQ(ev.guessed[b - 1].size(), ev.batches[b].size()) << "batch " << b;
    for (std::size_t k = 0; k < ev.batches[b].size(); ++k)
      EXPECT_TRUE(same_bits(ev.guessed[b - 1][k], ev.batches[b][k])) << "batch " << b << ", job " << k;
  }
  EXPECT_LT(ev.batches[4].size(), s.population - s.elitism) << "no child kept its parent's evaluation: reuse untested";
  s.speculate = false;
  Recording off(p);
  EXPECT_EQ(fingerprint(run(p, s, 8, off)), fingerprint(state));
  EXPECT_EQ(off.ahead, std::vector<bool>(7, false));
}

}  // namespace
}  // namespace pdw::ga
