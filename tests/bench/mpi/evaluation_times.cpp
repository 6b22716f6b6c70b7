// mpi_evaluation_times CONFIG OUT [GENERATIONS]: runs `pdw evolve` on CONFIG into folder OUT, but
// evaluates every batch on one thread, job after job in the order every Evaluator starts them
// (longest first by cost hint), timing each.  Writes OUT/evaluation_times.csv (batch,position,
// seconds) and OUT/serial.csv: the generations' wall time (timing.csv of every phase), the time
// spent evaluating, and the difference, the part of a generation no rank count shortens (breeding,
// checkpoints).  mpi_scaling_model schedules these batches on P ranks.
// Also OUT/dependencies.csv (batch,position,needs): for each evaluation of a main-phase generation,
// the start positions in the batch before it of the evaluations its tournament contestants had
// ("all" where it needs the whole batch before: generation 0, a stage's re-evaluation, another
// phase), so the model can replay breeding across generations (breeding_dependencies.hpp).
#include <chrono>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <fstream>
#include <iostream>
#include <string>

#include "breeding_dependencies.hpp"
#include "evolve/evolution_run.hpp"
#include "evolve/walker_problem.hpp"
#include "io/experiment_config_toml.hpp"
#include "io/run_folder.hpp"

namespace {

using Clock = std::chrono::steady_clock;

struct Job {
  std::size_t batch = 0, position = 0;
  double seconds = 0.0;
};

// Each batch's genomes (in the batch's index order) and each index's start position.
struct Batch {
  std::vector<std::vector<double>> genomes;
  std::vector<std::size_t> position;
};

// One job at a time on the calling thread, in the Evaluator's order, each timed.
class TimedEvaluator final : public pdw::ga::Evaluator {
 public:
  TimedEvaluator(const pdw::ga::Problem& problem, std::vector<Job>& jobs, std::vector<Batch>& batches)
      : Evaluator(problem), checked_(problem), jobs_(jobs), batches_(batches) {
    problem.prepare_thread();
  }
  ~TimedEvaluator() override { problem().finish_thread(); }

 protected:
  void run(std::span<const std::vector<double>* const> genomes, const pdw::ga::EvaluationContext& context,
           std::span<pdw::ga::Evaluation> out, std::span<const std::size_t> order) override {
    const std::size_t batch = batches_.size();
    Batch& b = batches_.emplace_back();
    b.position.resize(order.size());
    for (const auto* g : genomes) b.genomes.push_back(*g);
    for (std::size_t k = 0; k < order.size(); ++k) {
      b.position[order[k]] = k;
      const auto t0 = Clock::now();
      out[order[k]] = checked_(*genomes[order[k]], context);
      jobs_.push_back({batch, k, std::chrono::duration<double>(Clock::now() - t0).count()});
    }
  }

 private:
  pdw::ga::CheckedEvaluation checked_;
  std::vector<Job>& jobs_;
  std::vector<Batch>& batches_;
};

// The run folder, keeping besides each main-phase state saved and how many batches preceded it.
class SnapshotStore final : public pdw::evolve::RunStore {
 public:
  struct Snapshot {
    pdw::ga::GaState state;
    std::size_t batches_before = 0;
  };
  SnapshotStore(pdw::io::RunFolder& folder, const std::vector<Batch>& batches) : folder_(folder), batches_(batches) {}
  std::vector<Snapshot> snapshots;

  void save_config(const pdw::evolve::ExperimentConfig& c) override { folder_.save_config(c); }
  std::optional<pdw::evolve::SavedConfig> load_config() override { return folder_.load_config(); }
  std::string config_name() const override { return folder_.config_name(); }
  std::optional<pdw::ga::GaState> load_checkpoint(const std::string& phase) override { return folder_.load_checkpoint(phase); }
  void save_generation(const std::string& phase, const pdw::ga::GaState& state, std::optional<double> wall) override {
    if (phase.empty()) snapshots.push_back({state, batches_.size()});
    folder_.save_generation(phase, state, wall);
  }
  void save_winner(const std::string& phase, const pdw::evolve::Winner& w, const pdw::ga::GaState& state,
                   const pdw::evolve::ExperimentConfig& c) override {
    folder_.save_winner(phase, w, state, c);
  }
  void save_curriculum(const std::vector<pdw::evolve::CurriculumStep>& steps) override { folder_.save_curriculum(steps); }
  void promote_winner(const std::string& phase) override { folder_.promote_winner(phase); }
  std::string checkpoint_name(const std::string& phase) const override { return folder_.checkpoint_name(phase); }
  std::string winner_name(const std::string& phase) const override { return folder_.winner_name(phase); }

 private:
  pdw::io::RunFolder& folder_;
  const std::vector<Batch>& batches_;
};

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// needs[batch][position]: the start positions in batch − 1 it waits for, or none (the whole batch).
using Needs = std::vector<std::vector<std::optional<std::vector<std::size_t>>>>;

Needs breeding_needs(const std::vector<Batch>& batches, const std::vector<SnapshotStore::Snapshot>& snapshots,
                     const pdw::ga::GaSettings& settings, const pdw::ga::Bounds& bounds) {
  Needs needs(batches.size());
  for (std::size_t b = 0; b < batches.size(); ++b) needs[b].resize(batches[b].genomes.size());
  for (std::size_t k = 0; k + 1 < snapshots.size(); ++k) {
    const auto& g = snapshots[k];
    const std::size_t next = g.batches_before;  // generation g + 1's batch, if it evaluated anything
    if (snapshots[k + 1].state.generation != g.state.generation + 1 || next == 0 ||
        next >= snapshots[k + 1].batches_before)
      continue;
    const Batch& before = batches[next - 1];
    const Batch& batch = batches[next];
    const auto children = pdw::bench::evaluated_children(g.state, settings, bounds);
    if (children.size() != batch.genomes.size())
      throw std::runtime_error("breeding replay of generation " + std::to_string(g.state.generation + 1) + " gives " +
                               std::to_string(children.size()) + " evaluations, the run made " +
                               std::to_string(batch.genomes.size()));
    for (std::size_t i = 0; i < children.size(); ++i) {
      if (!same_bits(children[i].genes, batch.genomes[i]))
        throw std::runtime_error("breeding replay of generation " + std::to_string(g.state.generation + 1) +
                                 ": child " + std::to_string(i) + " differs from the run's");
      std::vector<std::size_t> waits;
      for (std::size_t slot : children[i].contestants)
        for (std::size_t j = 0; j < before.genomes.size(); ++j)
          if (same_bits(g.state.population[slot].genes, before.genomes[j])) {
            waits.push_back(before.position[j]);
            break;
          }
      needs[next][batch.position[i]] = waits;
    }
  }
  return needs;
}

// The generations' wall seconds: every timing.csv under `dir` (one per phase), header skipped.
double generation_seconds(const std::filesystem::path& dir) {
  double total = 0.0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    if (entry.path().filename() != "timing.csv") continue;
    std::ifstream in(entry.path());
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) total += std::stod(line.substr(line.find(',') + 1));
  }
  return total;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4) {
    std::cerr << "usage: mpi_evaluation_times CONFIG OUT [GENERATIONS]\n";
    return 2;
  }
  try {
    auto config = pdw::io::load_experiment_config(argv[1]);
    if (argc == 4) config.ga.generations = std::stoul(argv[3]);
    const std::filesystem::path out = argv[2];
    std::vector<Job> jobs;
    std::vector<Batch> batch_list;
    pdw::io::RunFolder folder(out);
    SnapshotStore store(folder, batch_list);
    std::optional<pdw::ga::Bounds> bounds;  // of the main phase's problem, the first one built
    pdw::evolve::RunOptions options;
    options.evaluator = [&](const pdw::evolve::WalkerProblem& p, std::size_t) -> std::unique_ptr<pdw::ga::Evaluator> {
      if (!bounds) bounds = p.bounds();
      return std::make_unique<TimedEvaluator>(p, jobs, batch_list);
    };
    pdw::evolve::run_evolution(config, store, options);
    const std::size_t batches = batch_list.size();
    const Needs needs = breeding_needs(batch_list, store.snapshots, config.ga, *bounds);
    std::ofstream deps(out / "dependencies.csv");
    deps << "batch,position,needs\n";
    for (std::size_t b = 0; b < needs.size(); ++b)
      for (std::size_t k = 0; k < needs[b].size(); ++k) {
        deps << b << "," << k << ",";
        if (!needs[b][k]) {
          deps << "all";
        } else {
          for (std::size_t w = 0; w < needs[b][k]->size(); ++w) deps << (w ? " " : "") << (*needs[b][k])[w];
        }
        deps << "\n";
      }

    std::ofstream csv(out / "evaluation_times.csv");
    csv << "batch,position,seconds\n";
    double evaluating = 0.0;
    for (const auto& j : jobs) {
      csv << j.batch << "," << j.position << "," << j.seconds << "\n";
      evaluating += j.seconds;
    }
    const double wall = generation_seconds(out);
    std::ofstream serial(out / "serial.csv");
    serial << "generation_seconds,evaluation_seconds,serial_seconds,population\n"
           << wall << "," << evaluating << "," << wall - evaluating << "," << config.ga.population << "\n";
    std::cout << "mpi_evaluation_times: " << jobs.size() << " evaluations in " << batches << " batches, "
              << evaluating << " s evaluating of " << wall << " s of generations -> " << out.string() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "mpi_evaluation_times: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
