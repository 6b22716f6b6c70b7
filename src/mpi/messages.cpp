#include "mpi/messages.hpp"

#include <mpi.h>

#include <chrono>
#include <concepts>
#include <tuple>
#include <type_traits>
#include <thread>

#include "core/bytes.hpp"
#include "mpi/mpi_session.hpp"

namespace pdw::mpi {

void send(int rank, Tag tag, std::string_view bytes) {
  check(MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, rank, static_cast<int>(tag), MPI_COMM_WORLD),
        "MPI_Send to rank " + std::to_string(rank));
}

std::optional<Message> try_receive(int source) {
  const int from = source == any_source ? MPI_ANY_SOURCE : source;
  int waiting = 0;
  MPI_Status status;
  check(MPI_Iprobe(from, MPI_ANY_TAG, MPI_COMM_WORLD, &waiting, &status), "MPI_Iprobe");
  // Open MPI's MPI_Iprobe, finding nothing, makes progress and returns: a message that progress
  // has just brought in is seen only by the next call.  Probing once per pause would notice each
  // message a pause late (a worker's probe missed every job waiting for it, docs/mpi.md).
  if (!waiting) check(MPI_Iprobe(from, MPI_ANY_TAG, MPI_COMM_WORLD, &waiting, &status), "MPI_Iprobe");
  if (!waiting) return std::nullopt;
  int size = 0;
  check(MPI_Get_count(&status, MPI_BYTE, &size), "MPI_Get_count");
  Message m{status.MPI_SOURCE, static_cast<Tag>(status.MPI_TAG), std::string(static_cast<std::size_t>(size), '\0')};
  check(MPI_Recv(m.bytes.data(), size, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
        "MPI_Recv from rank " + std::to_string(status.MPI_SOURCE));
  return m;
}

Message receive(int source) {
  const Pacing pacing;
  for (;;) {
    if (auto m = try_receive(source)) return std::move(*m);
    if (const auto pause = pacing.pause(); pause.count() > 0) std::this_thread::sleep_for(pause);
  }
}

namespace {

// Each message's fields in the order they travel.
template <class S> auto fields(S& s) requires std::same_as<std::remove_const_t<S>, Setup> {
  return std::tie(s.version, s.problem, s.problem_bytes);
}
template <class S> auto fields(S& s) requires std::same_as<std::remove_const_t<S>, SetupDone> {
  return std::tie(s.problem, s.error);
}
template <class S> auto fields(S& s) requires std::same_as<std::remove_const_t<S>, Job> {
  return std::tie(s.problem, s.index, s.context.stage, s.context.parameter, s.genes);
}
template <class S> auto fields(S& s) requires std::same_as<std::remove_const_t<S>, Result> {
  return std::tie(s.index, s.evaluation.fitness, s.evaluation.failed, s.evaluation.outcome, s.evaluation.metrics);
}

template <class M>
std::string encode_fields(const M& m) {
  ByteWriter w;
  std::apply([&](const auto&... f) { (w.put(f), ...); }, fields(m));
  return w.take();
}

template <class M>
M decode_fields(std::string_view bytes, const char* what) {
  M m;
  ByteReader r(bytes, what);
  std::apply([&](auto&... f) { (r.get(f), ...); }, fields(m));
  r.expect_end();
  return m;
}

}  // namespace

std::string encode(const Setup& s) { return encode_fields(s); }
Setup decode_setup(std::string_view bytes) { return decode_fields<Setup>(bytes, "MPI setup message"); }

std::string encode(const SetupDone& s) { return encode_fields(s); }
SetupDone decode_setup_done(std::string_view bytes) { return decode_fields<SetupDone>(bytes, "MPI setup reply"); }

std::string encode_job(std::uint32_t problem, std::uint64_t index, const ga::EvaluationContext& context,
                       std::span<const double> genes) {
  return encode_fields(Job{problem, index, context, {genes.begin(), genes.end()}});
}
Job decode_job(std::string_view bytes) { return decode_fields<Job>(bytes, "MPI job message"); }

std::string encode(const Result& r) { return encode_fields(r); }
Result decode_result(std::string_view bytes) { return decode_fields<Result>(bytes, "MPI result message"); }

std::string encode_problem_id(std::uint32_t problem) { return ByteWriter().put(problem).take(); }
std::uint32_t decode_problem_id(std::string_view bytes) {
  ByteReader r(bytes, "MPI drop message");
  const auto id = r.get<std::uint32_t>();
  r.expect_end();
  return id;
}

}  // namespace pdw::mpi
