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
//
// With DIR/dependencies.csv (mpi_evaluation_times writes it) the same table gains the pipelined
// schedule: breeding across generations, each child of generation g + 1 free to start on an idle
// worker once its tournament contestants in g are evaluated (one generation ahead, readiest
// by hint first), g + 1's batch otherwise as today.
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

// needs[b][k]: the start positions in batch b − 1 that job k of batch b waits for; none: all of them.
using Needs = std::vector<std::vector<std::optional<std::vector<std::size_t>>>>;

struct Measured {
  std::vector<std::vector<double>> batches;  // seconds of each job, in start order
  double serial = 0.0;                       // seconds of the generations not spent evaluating
  double population = 0.0;
  std::optional<Needs> needs;                // when dependencies.csv exists
};

Needs read_needs(std::ifstream& in, const std::vector<std::vector<double>>& batches) {
  Needs needs(batches.size());
  for (std::size_t b = 0; b < batches.size(); ++b) needs[b].resize(batches[b].size());
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::string batch, position, waits;
    std::getline(s, batch, ',');
    std::getline(s, position, ',');
    std::getline(s, waits);
    const auto b = std::stoul(batch), k = std::stoul(position);
    if (b >= needs.size() || k >= needs[b].size()) throw std::runtime_error("dependencies.csv: no job " + line);
    if (waits == "all") continue;
    std::vector<std::size_t> v;
    std::stringstream w(waits);
    for (std::size_t p; w >> p;) {
      if (b == 0 || p >= batches[b - 1].size()) throw std::runtime_error("dependencies.csv: bad need " + line);
      v.push_back(p);
    }
    needs[b][k] = v;
  }
  return needs;
}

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
  std::ifstream deps(dir + "/dependencies.csv");
  if (deps) m.needs = read_needs(deps, m.batches);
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

// Wall seconds of all batches on `workers` workers when generation b + 1's children may start as
// soon as their contestants in b are evaluated: a free worker takes the current batch's next job
// (hinted order); when none is left, a ready job of the next batch (lowest position, i.e. highest
// hint, first), else it waits for the next job to become ready or the current batch to end.  The
// next batch becomes current when every job of the current one has finished.
double pipelined_wall(const Measured& m, std::size_t workers) {
  const auto& jobs = m.batches;
  const Needs& needs = *m.needs;
  std::vector<std::vector<double>> finish(jobs.size());
  std::vector<std::vector<bool>> started(jobs.size());
  for (std::size_t b = 0; b < jobs.size(); ++b) {
    finish[b].assign(jobs[b].size(), 0.0);
    started[b].assign(jobs[b].size(), false);
  }
  std::vector<std::size_t> left(jobs.size());  // jobs not yet started, per batch
  for (std::size_t b = 0; b < jobs.size(); ++b) left[b] = jobs[b].size();
  std::priority_queue<double, std::vector<double>, std::greater<>> free_at;
  for (std::size_t w = 0; w < workers; ++w) free_at.push(0.0);
  std::size_t current = 0;
  double current_start = 0.0;  // when the current batch became current (its plan known from then)
  const auto batch_end = [&](std::size_t b) { return *std::max_element(finish[b].begin(), finish[b].end()); };
  const auto start = [&](std::size_t b, std::size_t k, double t) {
    started[b][k] = true;
    --left[b];
    finish[b][k] = t + jobs[b][k];
  };
  while (current < jobs.size()) {
    const double t = free_at.top();
    free_at.pop();
    while (current < jobs.size() && left[current] == 0 && (jobs[current].empty() || batch_end(current) <= t)) {
      current_start = jobs[current].empty() ? current_start : batch_end(current);
      ++current;
    }
    if (current == jobs.size()) break;
    if (left[current] > 0) {
      std::size_t k = 0;
      while (started[current][k]) ++k;
      start(current, k, t);
      free_at.push(finish[current][k]);
      continue;
    }
    // Every job of the current batch runs: speculate on the next one.
    double wake = batch_end(current);
    const std::size_t next = current + 1;
    if (next < jobs.size()) {
      for (std::size_t k = 0; k < jobs[next].size(); ++k) {
        if (started[next][k] || !needs[next][k]) continue;
        double ready = current_start;
        for (std::size_t p : *needs[next][k]) ready = std::max(ready, finish[current][p]);
        if (ready <= t) {
          start(next, k, t);
          wake = finish[next][k];
          break;
        }
        wake = std::min(wake, ready);
      }
    }
    free_at.push(std::max(wake, t));
  }
  double end = 0.0;
  for (const auto& f : finish)
    for (double x : f) end = std::max(end, x);
  return end;
}

// Batches whose longest job waits, through its contestants, for the longest job of the batch before.
int straggler_descends(const Measured& m) {
  int count = 0;
  const auto longest = [&](std::size_t b) {
    return std::size_t(std::max_element(m.batches[b].begin(), m.batches[b].end()) - m.batches[b].begin());
  };
  for (std::size_t b = 1; b < m.batches.size(); ++b) {
    const auto& need = (*m.needs)[b][longest(b)];
    if (need && std::find(need->begin(), need->end(), longest(b - 1)) != need->end()) ++count;
  }
  return count;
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
    if (m.needs) {
      std::printf("\nbreeding across generations (a child of g + 1 starts on an idle worker once its contestants in g are\n"
                  "evaluated, one generation ahead): efficiency of the whole run, against the per-generation bound\n");
      std::printf("%6s %10s %10s %10s\n", "ranks", "hinted", "bound", "pipelined");
      for (std::size_t ranks : {2, 4, 8}) {
        const OrderPoint o = order_point(m, ranks);
        std::printf("%6zu %9.1f%% %9.1f%% %9.1f%%\n", ranks, 100 * o.hinted, 100 * o.bound,
                    100 * sum / (double(ranks) * pipelined_wall(m, ranks)));
      }
      std::printf("batches whose longest evaluation descends from the longest of the batch before: %d of %zu\n",
                  straggler_descends(m), m.batches.size() - 1);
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
