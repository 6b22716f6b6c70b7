// mpi_overhead, under mpirun -n 2: what a job costs beyond its evaluation.
//  - bare MPI: blocking send/receive round trips of a job-sized and a result-sized message (the
//    transport's latency);
//  - MpiEvaluator: batches of jobs that take no time, rank 0 a dedicated master so every job makes
//    the round trip to rank 1 (the latency a job really sees: transport, polling, encoding);
//  - rank 0's own work per job: receiving a result that is already there, decoding it, encoding and
//    sending the next job (what limits how many jobs per second one master can hand out).
// Prints `latency_us=… master_us=…` for mpi_scaling_model beside the figures.
#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "mpi/messages.hpp"
#include "mpi/mpi_evaluator.hpp"
#include "mpi/worker.hpp"

namespace {

using Clock = std::chrono::steady_clock;

class Instant final : public pdw::ga::Problem {
 public:
  std::size_t dimension() const override { return 12; }
  pdw::ga::Bounds bounds() const override { return {std::vector<double>(12, 0.0), std::vector<double>(12, 1.0)}; }
  std::vector<std::string> metric_names() const override { return {"steps", "distance", "sim_time"}; }
  pdw::ga::Evaluation evaluate(std::span<const double> x, const pdw::ga::EvaluationContext&) const override {
    return {x[0], {1, 2, 3}, 0, false};
  }
};

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Rank 0 sends `out` bytes, rank 1 answers with `back` bytes, `n` times; seconds per round trip.
double ping_pong(int rank, int n, int out, int back) {
  std::vector<char> a(static_cast<std::size_t>(out)), b(static_cast<std::size_t>(back));
  MPI_Barrier(MPI_COMM_WORLD);
  const auto t0 = Clock::now();
  for (int i = 0; i < n; ++i) {
    if (rank == 0) {
      MPI_Send(a.data(), out, MPI_BYTE, 1, 99, MPI_COMM_WORLD);
      MPI_Recv(b.data(), back, MPI_BYTE, 1, 99, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    } else {
      MPI_Recv(a.data(), out, MPI_BYTE, 0, 99, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      MPI_Send(b.data(), back, MPI_BYTE, 0, 99, MPI_COMM_WORLD);
    }
  }
  return seconds_since(t0) / n;
}

// Rank 1 queues `n` results; then rank 0, timed, takes each and answers it with a job, as its
// MpiEvaluator loop does.  Seconds per job on rank 0.
double master_work(int rank, int n, const std::vector<double>& genes) {
  namespace m = pdw::mpi;
  if (rank == 1) {
    const std::string result = m::encode(m::Result{0, {0.5, {1, 2, 3}, 0, false}});
    std::vector<MPI_Request> sent(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
      MPI_Isend(result.data(), static_cast<int>(result.size()), MPI_BYTE, 0, static_cast<int>(m::Tag::result), MPI_COMM_WORLD,
                &sent[static_cast<std::size_t>(i)]);
    MPI_Waitall(n, sent.data(), MPI_STATUSES_IGNORE);
    MPI_Barrier(MPI_COMM_WORLD);
    for (int i = 0; i < n; ++i) m::receive(0);  // the jobs rank 0 sent back
    MPI_Barrier(MPI_COMM_WORLD);
    return 0.0;
  }
  MPI_Barrier(MPI_COMM_WORLD);  // every result is queued
  const auto t0 = Clock::now();
  for (int i = 0; i < n; ++i) {
    std::optional<m::Message> r;
    while (!(r = m::try_receive(1))) {
    }
    const m::Result res = m::decode_result(r->bytes);
    m::send(1, m::Tag::job, m::encode_job(1, res.index + 1, {}, genes));
  }
  const double per_job = seconds_since(t0) / n;
  MPI_Barrier(MPI_COMM_WORLD);
  return per_job;
}

}  // namespace

int main(int argc, char** argv) {
  pdw::mpi::MpiSession session(argc, argv);
  if (session.size() != 2) {
    if (session.rank() == 0) std::fprintf(stderr, "mpi_overhead: run with mpirun -n 2\n");
    return 2;
  }
  const std::vector<double> genes(12, 0.5);
  const int job_bytes = static_cast<int>(pdw::mpi::encode_job(1, 0, {}, genes).size());
  const int result_bytes = static_cast<int>(pdw::mpi::encode(pdw::mpi::Result{0, {0.5, {1, 2, 3}, 0, false}}).size());
  const double bare = ping_pong(session.rank(), 20000, job_bytes, result_bytes);
  const double master = master_work(session.rank(), 20000, genes);
  if (session.rank() == 1) {
    pdw::mpi::serve_evaluations(session, [](std::string_view) { return std::make_unique<Instant>(); });
    return 0;
  }
  Instant problem;
  const int batches = 20, per_batch = 500;
  double per_job = 0.0;
  {
    pdw::mpi::MpiEvaluator evaluator(problem, "instant", session, pdw::mpi::MpiEvaluator::Options::dedicated());
    std::vector<const std::vector<double>*> pointers(per_batch, &genes);
    std::vector<pdw::ga::Evaluation> out(per_batch);
    const auto t0 = Clock::now();
    for (int b = 0; b < batches; ++b) evaluator.evaluate(pointers, {}, out);
    per_job = seconds_since(t0) / (batches * per_batch);
  }
  pdw::mpi::stop_workers(session);
  std::printf("bare MPI round trip (%d B out, %d B back, blocking):   %7.1f us\n", job_bytes, result_bytes, 1e6 * bare);
  std::printf("MpiEvaluator round trip per job (dedicated master):  %7.1f us\n", 1e6 * per_job);
  std::printf("rank 0's work per job (take a result, send a job):   %7.1f us\n", 1e6 * master);
  std::printf("latency_us=%.1f master_us=%.1f\n", 1e6 * per_job, 1e6 * master);
  return 0;
}
