// The loop of a worker rank of `btforge evolve --mpi` (messages: btforge/ga/mpi/wire.hpp).
#include <cstdlib>
#include <string>
#include <thread>

#include "btforge/ga/mpi/mpi_evaluator.hpp"
#include "btforge/ga/mpi/wire.hpp"

namespace btforge::ga::mpi {

WorkerFaults WorkerFaults::from_environment(int rank) {
  WorkerFaults f;
  const char* who = std::getenv("BTFORGE_MPI_TEST_SILENT_RANK");
  if (!who || std::atoi(who) != rank) return f;
  if (const char* n = std::getenv("BTFORGE_MPI_TEST_SILENT_AFTER")) f.silent_after_units = std::atol(n);
  if (const char* n = std::getenv("BTFORGE_MPI_TEST_EXIT_AFTER")) f.exit_after_units = std::atol(n);
  return f;
}

int run_worker(MPI_Comm comm, const bt::Vocabulary& vocabulary, WorldFactory factory, const WorkerFaults& faults,
               DistanceFactory distance) {
  MPI_Comm_set_errhandler(comm, MPI_ERRORS_RETURN);
  std::unique_ptr<LocalEvaluator> evaluator;
  EpisodeSettings current;
  long units = 0;
  std::string text;
  for (;;) {
    // Polled with a sleep, not MPI_Probe: Open MPI's blocking calls spin a core, which an idle
    // worker would take from the ranks that compute when ranks outnumber cores.
    MPI_Status status;
    int flag = 0;
    for (auto idle = std::chrono::microseconds(20); !flag;) {
      if (MPI_Iprobe(0, MPI_ANY_TAG, comm, &flag, &status) != MPI_SUCCESS) return 1;
      if (!flag) {
        std::this_thread::sleep_for(idle);
        idle = std::min<std::chrono::microseconds>(idle * 2, std::chrono::microseconds(1000));
      }
    }
    int bytes = 0;
    MPI_Get_count(&status, MPI_CHAR, &bytes);
    text.assign(static_cast<std::size_t>(bytes), '\0');
    if (MPI_Recv(text.data(), bytes, MPI_CHAR, 0, status.MPI_TAG, comm, MPI_STATUS_IGNORE) != MPI_SUCCESS) return 1;
    if (status.MPI_TAG == kStop) return MPI_Send(nullptr, 0, MPI_CHAR, 0, kBye, comm) == MPI_SUCCESS ? 0 : 1;
    if (status.MPI_TAG != kWork) continue;

    if (faults.exit_after_units >= 0 && units >= faults.exit_after_units)
      std::_Exit(3);  // a crash, as abrupt as it gets
    if (faults.silent_after_units >= 0 && units >= faults.silent_after_units) {
      ++units;
      continue;  // a hung rank: takes work, never answers
    }
    std::uint64_t id = 0;
    EvaluationBatch batch;
    EpisodeSettings settings;
    if (std::string error = decode_unit(text, vocabulary, id, batch, settings); !error.empty()) {
      MPI_Send(error.data(), static_cast<int>(error.size()), MPI_CHAR, 0, kError, comm);
      return 1;
    }
    if (!evaluator || !same_settings(settings, current)) {
      // One thread: one rank per core is how the work spreads.
      evaluator = std::make_unique<LocalEvaluator>(factory, settings, 1, distance);
      current = settings;
    }
    const auto results = evaluator->evaluate(batch, {});
    const std::string reply = encode_results(id, results);
    if (MPI_Send(reply.data(), static_cast<int>(reply.size()), MPI_CHAR, 0, kResult, comm) != MPI_SUCCESS) return 1;
    ++units;
  }
}

}  // namespace btforge::ga::mpi
