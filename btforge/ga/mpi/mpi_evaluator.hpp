#pragma once
// Fitness evaluation over MPI. Rank 0 runs the GA and hands each batch to an
// MpiEvaluator, which cuts it into units of consecutive (genome, episode) jobs, sends units as
// genome text to the worker ranks (at most two in flight per worker, the next one to whoever
// answers first) and gathers the cost samples back in task order. The workers run
// `run_worker`, each with a world of its own from the factory, and evaluate a unit through a
// one-thread LocalEvaluator, so every episode runs the same code with the same seed as in a
// single-process run: results are identical whatever the number of ranks or who ran what.
//
// Failure handling: a worker that has not answered within `timeout_seconds` of being given work,
// or whose communication fails, is reported through `log`, never sent work again, and its units
// go back to the queue for the others. With no worker left, evaluate() returns early (the GA
// then stops at its last complete generation, checkpointed) and failure() says why. What Open
// MPI 4.1 itself lets survive is described in docs/user-guide.md ("Running on a cluster").
//
// Messages are genome text out and raw doubles/integers back: ranks must share the
// architecture (a homogeneous cluster).
#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <mpi.h>

#include "btforge/bt/vocabulary.hpp"
#include "btforge/ga/evaluation.hpp"

namespace btforge::ga::mpi {

struct MpiOptions {
  // A worker holding work that has been silent this long is given up on.
  double timeout_seconds = 120.0;
  // Largest number of episodes in one unit (smaller units balance better, larger ones cost
  // fewer messages).
  std::uint32_t max_unit_jobs = 8;
  // Reports of lost workers (one line each, no newline); may be empty.
  std::function<void(const std::string&)> log;
};

class MpiEvaluator : public Evaluator {
 public:
  // On rank 0 of `comm` (the communicator's error handler is set to MPI_ERRORS_RETURN).
  MpiEvaluator(MPI_Comm comm, MpiOptions options);
  // Calls shutdown().
  ~MpiEvaluator() override;
  MpiEvaluator(const MpiEvaluator&) = delete;
  MpiEvaluator& operator=(const MpiEvaluator&) = delete;

  // Cost weights and tick limit sent with every unit (the run's; set before the first batch).
  void set_settings(const EpisodeSettings& settings) { settings_ = settings; }

  std::vector<std::vector<EpisodeSample>> evaluate(const EvaluationBatch& batch,
                                                   const std::function<bool()>& cancel) override;

  // Tells every worker to stop and waits (at most timeout_seconds) for each live one to say
  // goodbye. Idempotent. true when every rank that was told answered, so MPI_Finalize will not
  // wait for a hung rank.
  bool shutdown();

  int workers() const { return static_cast<int>(workers_.size()); }
  int live_workers() const;
  std::vector<int> lost_ranks() const;
  // Why the last evaluate() returned early without being cancelled ("" otherwise).
  const std::string& failure() const { return failure_; }

 private:
  using Clock = std::chrono::steady_clock;
  struct Unit {
    std::uint64_t id = 0;
    std::size_t first_job = 0, jobs = 0;
    bool done = false;
  };
  struct Send {
    std::shared_ptr<std::string> buffer;
    MPI_Request request = MPI_REQUEST_NULL;
  };
  struct Worker {
    int rank = 0;
    bool lost = false;
    std::deque<std::size_t> in_flight;  // unit indices, oldest first
    Clock::time_point waiting_since;    // when the oldest in-flight unit started to be waited for
    std::vector<Send> sends;
  };

  void lose(Worker& w, const std::string& why, std::deque<std::size_t>& queue);
  bool send_unit(Worker& w, const std::string& text);
  void reap_sends(Worker& w, std::deque<std::size_t>& queue);
  void park(Worker& w);

  MPI_Comm comm_;
  MpiOptions options_;
  EpisodeSettings settings_;
  std::vector<Worker> workers_;
  std::vector<Unit> units_;
  std::uint64_t next_unit_id_ = 1;
  std::string failure_;
  bool shut_down_ = false;
  // Send buffers of lost workers: MPI may still read them, so they live as long as the program.
  static std::vector<std::shared_ptr<std::string>>& parked();
};

// Test-only failure injection for a worker, read from the environment by the CLI:
// BTFORGE_MPI_TEST_SILENT_RANK=R and BTFORGE_MPI_TEST_SILENT_AFTER=N make rank R stop answering
// after N units (it keeps receiving and still obeys the final stop); BTFORGE_MPI_TEST_EXIT_AFTER=N
// with the same rank makes it exit abruptly (no MPI_Finalize) after N units.
struct WorkerFaults {
  long silent_after_units = -1;
  long exit_after_units = -1;
  static WorkerFaults from_environment(int rank);
};

// The loop of a rank > 0: evaluates units from rank 0 until told to stop. `vocabulary` parses
// the genome text; `factory` builds this rank's world (once, lazily), `distance` its goal
// distance measure (as rank 0's Problem::distance). Returns 0 after a stop, 1 when rank 0 sent
// something unreadable or communication failed.
int run_worker(MPI_Comm comm, const bt::Vocabulary& vocabulary, WorldFactory factory, const WorkerFaults& faults = {},
               DistanceFactory distance = {});

}  // namespace btforge::ga::mpi
