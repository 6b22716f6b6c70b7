// mpi_scaling_model DIR LATENCY_US MASTER_US: how `mpirun -n P pdw evolve` would scale, from one
// measured run (DIR from mpi_evaluation_times: evaluation_times.csv, serial.csv) and the measured
// cost of a job beyond its evaluation (mpi_overhead).  Each batch is scheduled as MpiEvaluator
// schedules it: jobs in the measured start order (longest first by cost hint), each to the rank
// that frees up first (greedy list scheduling; rank 0 evaluates too), a job occupying its rank for
// its evaluation + LATENCY_US, and rank 0 handing out at most one job per MASTER_US.  The batch
// ends with its last job (the straggler effect); the serial part of a generation (breeding,
// checkpoints) runs on rank 0 alone.
//
// A larger population is modelled by drawing each batch's jobs from its measured ones (with
// replacement, batch size × N / N0, kept in start order), 10 draws per point.  Efficiency =
// evaluation seconds / (P × wall).
//
// The order table compares, at the measured population, the batches' efficiency in the measured
// start order (the cost hints) with the order of the measured times themselves (a perfect
// prediction) and with the bound no order passes: a batch lasts at least its longest job and at
// least its work / P.  Where the bound is below 100 % one evaluation outlasts the rest of its batch
// on the other ranks: only splitting it or overlapping generations lifts it (docs/mpi.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <optional>
#include <queue>
#include <sstream>
#include <string>
#include <vector>

#include "ga/rng.hpp"

namespace {

struct Measured {
  std::vector<std::vector<double>> batches;  // seconds of each job, in start order
  double serial = 0.0;                       // seconds of the generations not spent evaluating
  double population = 0.0;
};

Measured read(const std::string& dir) {
  Measured m;
  std::ifstream times(dir + "/evaluation_times.csv");
  std::string line;
  if (!std::getline(times, line)) throw std::runtime_error("no " + dir + "/evaluation_times.csv");
  while (std::getline(times, line)) {
    std::stringstream s(line);
    std::string batch, position, seconds;
    std::getline(s, batch, ',');
    std::getline(s, position, ',');
    std::getline(s, seconds, ',');
    const auto b = std::stoul(batch);
    if (m.batches.size() <= b) m.batches.resize(b + 1);
    m.batches[b].push_back(std::stod(seconds));
  }
  std::ifstream serial(dir + "/serial.csv");
  std::getline(serial, line);
  std::getline(serial, line);
  std::stringstream s(line);
  std::string field;
  std::vector<double> v;
  while (std::getline(s, field, ',')) v.push_back(std::stod(field));
  if (v.size() != 4) throw std::runtime_error("bad " + dir + "/serial.csv");
  m.serial = v[2];
  m.population = v[3];
  return m;
}

struct Model {
  double latency = 0.0;  // seconds a job occupies its rank beyond its evaluation
  double master = 0.0;   // seconds rank 0 spends handing out one job
};

// Wall seconds of one batch on `ranks` ranks.
double makespan(const std::vector<double>& jobs, std::size_t ranks, const Model& model) {
  std::priority_queue<double, std::vector<double>, std::greater<>> free_at;
  for (std::size_t r = 0; r < ranks; ++r) free_at.push(0.0);
  double master_free = 0.0, end = 0.0;
  for (double t : jobs) {
    const double start = std::max(free_at.top(), master_free);
    free_at.pop();
    master_free = start + model.master;
    const double finish = start + model.latency + t;
    free_at.push(finish);
    end = std::max(end, finish);
  }
  return end;
}

struct OrderPoint {
  double hinted = 0.0, perfect = 0.0, bound = 0.0;  // efficiencies of the batches alone
  int bound_by_longest = 0;                          // batches whose longest job exceeds work / P
};

// The batches on `ranks` ranks without per-job costs: in the measured order, longest measured
// first, and the bound max(longest, work / ranks).
OrderPoint order_point(const Measured& m, std::size_t ranks) {
  OrderPoint o;
  double work = 0.0, hinted = 0.0, perfect = 0.0, bound = 0.0;
  for (const auto& batch : m.batches) {
    double w = 0.0, longest = 0.0;
    for (double t : batch) w += t, longest = std::max(longest, t);
    std::vector<double> sorted = batch;
    std::sort(sorted.begin(), sorted.end(), std::greater<>());
    work += w;
    hinted += makespan(batch, ranks, {});
    perfect += makespan(sorted, ranks, {});
    bound += std::max(longest, w / double(ranks));
    if (longest > w / double(ranks)) ++o.bound_by_longest;
  }
  const double r = double(ranks);
  o.hinted = work / (r * hinted);
  o.perfect = work / (r * perfect);
  o.bound = work / (r * bound);
  return o;
}

struct Point {
  double efficiency = 0.0;       // with the serial part
  double eval_efficiency = 0.0;  // batches alone
  double speedup = 0.0;
};

Point evaluate(const Measured& m, std::size_t ranks, double population, const Model& model) {
  const double scale = population / m.population;
  const int draws = scale == 1.0 ? 1 : 10;
  pdw::ga::Rng rng(12345);
  double work = 0.0, batches_wall = 0.0;
  for (int d = 0; d < draws; ++d) {
    for (const auto& batch : m.batches) {
      std::vector<double> jobs;
      if (scale == 1.0) {
        jobs = batch;
      } else {
        const auto n = static_cast<std::size_t>(std::max(1.0, std::round(double(batch.size()) * scale)));
        std::vector<std::size_t> pick(n);
        for (auto& p : pick) p = rng.below(batch.size());
        std::sort(pick.begin(), pick.end());  // keep the start order
        for (auto p : pick) jobs.push_back(batch[p]);
      }
      for (double t : jobs) work += t;
      batches_wall += makespan(jobs, ranks, model);
    }
  }
  work /= draws;
  batches_wall /= draws;
  const double serial = m.serial * scale;
  const double wall = batches_wall + serial;
  return {work / (double(ranks) * wall), work / (double(ranks) * batches_wall), (work + serial) / wall};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: mpi_scaling_model DIR LATENCY_US MASTER_US\n";
    return 2;
  }
  try {
    const Measured m = read(argv[1]);
    const Model model{std::stod(argv[2]) * 1e-6, std::stod(argv[3]) * 1e-6};
    std::vector<double> all;
    for (const auto& b : m.batches) all.insert(all.end(), b.begin(), b.end());
    std::sort(all.begin(), all.end());
    double sum = 0.0;
    for (double t : all) sum += t;
    const auto q = [&](double f) { return all[static_cast<std::size_t>(f * double(all.size() - 1))]; };
    std::printf("measured: %zu evaluations in %zu batches, population %.0f; evaluation seconds mean %.4f, "
                "median %.4f, p90 %.4f, p99 %.4f, max %.4f; serial %.3f s (%.1f %% of the generations)\n",
                all.size(), m.batches.size(), m.population, sum / double(all.size()), q(0.5), q(0.9), q(0.99),
                all.back(), m.serial, 100.0 * m.serial / (m.serial + sum));
    std::printf("model: %.1f us per job on its rank, %.1f us of rank 0 per job handed out\n", 1e6 * model.latency,
                1e6 * model.master);
    std::printf("\nthe order, batches alone (no per-job costs): efficiency in the hinted order, in the order of the measured\n"
                "times (a perfect prediction), and the bound max(longest job, work / ranks) no order passes\n");
    std::printf("%6s %8s %10s %10s %10s %s\n", "ranks", "pop", "hinted", "perfect", "bound", "  batches bound by one job");
    for (std::size_t ranks : {2, 4, 8}) {
      const OrderPoint o = order_point(m, ranks);
      std::printf("%6zu %8.0f %9.1f%% %9.1f%% %9.1f%%   %d of %zu\n", ranks, m.population, 100 * o.hinted, 100 * o.perfect,
                  100 * o.bound, o.bound_by_longest, m.batches.size());
    }
    std::printf("\n%6s %8s %11s %11s %9s\n", "ranks", "pop", "efficiency", "batches", "speedup");
    for (std::size_t ranks : {1, 2, 4, 8}) {
      const Point p = evaluate(m, ranks, m.population, model);
      std::printf("%6zu %8.0f %10.1f%% %10.1f%% %8.2fx\n", ranks, m.population, 100 * p.efficiency, 100 * p.eval_efficiency,
                  p.speedup);
    }
    for (std::size_t ranks : {64, 1024}) {
      std::printf("\n");
      std::optional<double> first_total, first_batches;
      for (double k : {1, 2, 4, 8, 12, 16, 24, 32, 48, 64, 96, 128}) {
        const double population = k * double(ranks);
        const Point p = evaluate(m, ranks, population, model);
        std::printf("%6zu %8.0f %10.1f%% %10.1f%% %8.1fx\n", ranks, population, 100 * p.efficiency, 100 * p.eval_efficiency,
                    p.speedup);
        if (!first_total && p.efficiency >= 0.8) first_total = population;
        if (!first_batches && p.eval_efficiency >= 0.8) first_batches = population;
      }
      const auto show = [](const std::optional<double>& v) { return v ? std::to_string(static_cast<long>(*v)) : std::string("none tried"); };
      std::printf("%zu ranks: efficiency >= 80 %% from population %s (batches alone: %s)\n", ranks,
                  show(first_total).c_str(), show(first_batches).c_str());
    }
  } catch (const std::exception& e) {
    std::cerr << "mpi_scaling_model: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
