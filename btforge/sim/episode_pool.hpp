#pragma once
// The one parallel loop that runs trees over seeded episodes: the batches of one tree
// (btforge/sim/episode_batch.hpp: `run`, `compare`) and the GA's evaluator
// (btforge/ga/evaluation.hpp) both go through it. Jobs are numbered; the caller stores each job's
// result at its number, so results do not depend on the thread count or on which thread ran a job.
#include <cstddef>
#include <functional>
#include <memory>

#include "btforge/sim/episode.hpp"

namespace btforge::sim {

// Builds a fresh world; each worker thread calls it once for a world of its own. Calls are
// serialised by the pool, so the factory need not be thread-safe.
using WorldFactory = std::function<std::unique_ptr<EpisodeWorld>()>;

class EpisodePool {
 public:
  // `threads` oneTBB worker threads; 0: oneTBB's default (one per core); 1: no pool, every job
  // on the caller's thread in order.
  EpisodePool(WorldFactory factory, int threads);
  ~EpisodePool();
  EpisodePool(const EpisodePool&) = delete;
  EpisodePool& operator=(const EpisodePool&) = delete;

  // Calls job(i, world) for every i in [0, jobs), each with the world of the thread it runs on
  // (worlds are kept for later calls: a physics scene is built once per thread). Stops starting
  // jobs once `cancel` returns true; returns false then.
  bool run(std::size_t jobs, const std::function<void(std::size_t, EpisodeWorld&)>& job,
           const std::function<bool()>& cancel = nullptr);

  // How many jobs run at once at most (1 without a pool).
  int concurrency() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace btforge::sim
