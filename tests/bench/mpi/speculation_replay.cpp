// ga_speculation_replay CONFIG [GENERATIONS=8] [THREADS...=2 4]: the GA's own schedule, timed apart
// from the machine's load.  The config's GA run (start_uniform, config.ga, config.seed) once on the
// calling thread, each evaluation timed; then the same run on ThreadEvaluators of THREADS threads,
// ga.speculate off and on, over a problem that returns each genome's recorded evaluation after
// sleeping its recorded time.  A sleep takes no CPU, so the wall time is the schedule's (breeding
// across generations or not, with the real evaluator's locking and the GA's own work between
// batches), not how busy the machine is.  Efficiency = recorded evaluation seconds / (threads ×
// wall seconds).  Every replayed run must end in the recorded run's population, bit for bit.
#include <bit>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>
#include <string>
#include <thread>

#include "evolve/walker_problem.hpp"
#include "ga/algorithm.hpp"
#include "ga/thread_evaluator.hpp"
#include "io/experiment_config_toml.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using Key = std::pair<std::size_t, std::vector<std::uint64_t>>;  // stage, genome bits

Key key_of(std::span<const double> genes, const pdw::ga::EvaluationContext& c) {
  Key k{c.stage, {}};
  for (double g : genes) k.second.push_back(std::bit_cast<std::uint64_t>(g));
  return k;
}

struct Recorded {
  pdw::ga::Evaluation evaluation;
  double seconds = 0.0;
};

// One job at a time on the calling thread, each timed and kept.
class Recorder final : public pdw::ga::Evaluator {
 public:
  Recorder(const pdw::ga::Problem& problem, std::map<Key, Recorded>& into) : Evaluator(problem), checked_(problem), into_(into) {
    problem.prepare_thread();
  }
  ~Recorder() override { problem().finish_thread(); }
  double seconds = 0.0;

 protected:
  void run(std::span<const std::vector<double>* const> genomes, const pdw::ga::EvaluationContext& context,
           std::span<pdw::ga::Evaluation> out, std::span<const std::size_t> order) override {
    for (std::size_t i : order) {
      const auto t0 = Clock::now();
      out[i] = checked_(*genomes[i], context);
      const double s = std::chrono::duration<double>(Clock::now() - t0).count();
      seconds += s;
      into_[key_of(*genomes[i], context)] = {out[i], s};
    }
  }

 private:
  pdw::ga::CheckedEvaluation checked_;
  std::map<Key, Recorded>& into_;
};

// The recorded evaluations, each after its recorded time asleep.
class Replayed final : public pdw::ga::Problem {
 public:
  Replayed(const pdw::ga::Problem& real, const std::map<Key, Recorded>& recorded) : real_(real), recorded_(recorded) {}
  std::size_t dimension() const override { return real_.dimension(); }
  pdw::ga::Bounds bounds() const override { return real_.bounds(); }
  std::vector<std::string> metric_names() const override { return real_.metric_names(); }
  std::vector<std::string> outcome_names() const override { return real_.outcome_names(); }
  double cost_hint(const pdw::ga::Evaluation& e) const override { return real_.cost_hint(e); }
  pdw::ga::Evaluation evaluate(std::span<const double> genes, const pdw::ga::EvaluationContext& c) const override {
    const auto it = recorded_.find(key_of(genes, c));
    if (it == recorded_.end()) throw std::runtime_error("replay: a genome the recorded run never evaluated");
    std::this_thread::sleep_for(std::chrono::duration<double>(it->second.seconds));
    return it->second.evaluation;
  }

 private:
  const pdw::ga::Problem& real_;
  const std::map<Key, Recorded>& recorded_;
};

bool same_population(const pdw::ga::GaState& a, const pdw::ga::GaState& b) {
  if (a.population.size() != b.population.size() || a.evaluations != b.evaluations) return false;
  for (std::size_t i = 0; i < a.population.size(); ++i) {
    const auto &x = a.population[i], &y = b.population[i];
    if (x.genes != y.genes || std::bit_cast<std::uint64_t>(x.evaluation.fitness) != std::bit_cast<std::uint64_t>(y.evaluation.fitness))
      return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: ga_speculation_replay CONFIG [GENERATIONS] [THREADS...]\n";
    return 2;
  }
  try {
    auto config = pdw::io::load_experiment_config(argv[1]);
    config.ga.generations = argc > 2 ? std::stoul(argv[2]) : 8;
    std::vector<std::size_t> thread_counts;
    for (int a = 3; a < argc; ++a) thread_counts.push_back(std::stoul(argv[a]));
    if (thread_counts.empty()) thread_counts = {2, 4};
    const pdw::evolve::WalkerProblem problem(config.problem);
    std::map<Key, Recorded> recorded;
    pdw::ga::GaState reference;
    double work = 0.0;
    {
      Recorder recorder(problem, recorded);
      reference = pdw::ga::run(problem, config.ga, config.seed, recorder);
      work = recorder.seconds;
    }
    std::printf("recorded: %llu evaluations, %.3f s of evaluation on one thread, %zu generations\n",
                static_cast<unsigned long long>(reference.evaluations), work, config.ga.generations);
    std::printf("%8s %10s %10s %12s %10s %18s\n", "threads", "speculate", "wall s", "efficiency", "speedup",
                "guesses run/used");
    const Replayed replayed(problem, recorded);
    for (std::size_t threads : thread_counts) {
      for (bool speculate : {false, true}) {
        auto s = config.ga;
        s.speculate = speculate;
        pdw::ga::ThreadEvaluator ev(replayed, threads);
        const auto t0 = Clock::now();
        const pdw::ga::GaState state = pdw::ga::run(replayed, s, config.seed, ev);
        const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
        if (!same_population(state, reference)) throw std::runtime_error("the replayed run differs from the recorded one");
        const auto counts = ev.speculation();
        std::printf("%8zu %10s %10.3f %11.1f%% %9.2fx %10llu/%llu\n", threads, speculate ? "on" : "off", wall,
                    100.0 * work / (double(threads) * wall), work / wall, static_cast<unsigned long long>(counts.evaluated),
                    static_cast<unsigned long long>(counts.used));
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "ga_speculation_replay: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
