#pragma once
// A batch of seeded episodes of one tree: what `btforge run` and `btforge compare` execute, below
// the GA (whose evaluator runs its own batches of many genomes through the same EpisodePool and
// EpisodeSettings). Episode i is seeded episode_seed(seed, i) (btforge/sim/seed.hpp) and results
// are taken in episode order, so the summary is the same floating-point value for any thread count.
//
//   sim::BatchSettings batch;
//   batch.seed = 7;
//   batch.episodes = 100;
//   batch.episode.max_ticks = sim::task_max_ticks(tree, grounded);
//   const sim::BatchResult result = sim::run_batch(tree, pool, batch);   // result.summary
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "btforge/bt/tree.hpp"
#include "btforge/model/domain.hpp"
#include "btforge/sim/episode.hpp"
#include "btforge/sim/episode_pool.hpp"

namespace btforge::sim {

// Runs one episode as run_episode does, or otherwise (replanning: replan::episode_runner); may be
// called from several threads at once.
using EpisodeRunner =
    std::function<EpisodeResult(const bt::Tree&, EpisodeWorld&, const EpisodeOptions&, const model::CostWeights&)>;

// How every episode of a batch runs (its disturbances are the world's: the factory sets them).
struct EpisodeSettings {
  std::uint64_t max_ticks = 1000;
  Until until = Until::Goal;
  model::CostWeights weights;
  EpisodeRunner run_episode = nullptr;  // empty: sim::run_episode

  // The options of the episode seeded `seed`.
  EpisodeOptions options(std::uint64_t seed) const;
  // One episode with these settings.
  EpisodeResult run(const bt::Tree& tree, EpisodeWorld& world, const EpisodeOptions& options) const;
};

// Looks into chosen episodes of a batch (a trace, the viewer's recording). Called on the thread
// that runs the episode.
class EpisodeObserver {
 public:
  virtual ~EpisodeObserver() = default;
  virtual bool observes(std::size_t episode) const = 0;
  // Before an observed episode: may chain sinks into `options` (on_status_change, on_tree) and
  // point `world` at a world that passes every call through to it. A non-empty return stops the
  // batch with that error before the episode runs.
  virtual std::string before(std::size_t episode, EpisodeWorld*& world, EpisodeOptions& options) = 0;
  // After it; a non-empty return stops the batch with that error.
  virtual std::string after(std::size_t episode, const EpisodeResult& result, std::uint64_t seed) = 0;
};

struct BatchSettings {
  std::uint64_t seed = 1;    // the run seed: episode i is seeded episode_seed(seed, i)
  std::size_t episodes = 1;  // episodes 0 .. episodes-1
  EpisodeSettings episode;
  // Keep every EpisodeResult in BatchResult::results; off when the caller keeps what it needs
  // from on_result (a long run would grow without bound).
  bool keep_results = true;
  EpisodeObserver* observer = nullptr;  // may be null
};

// What a batch reports as it goes; every member may be empty.
struct BatchCallbacks {
  // Every result, in episode order (from the calling thread).
  std::function<void(std::size_t episode, std::uint64_t seed, const EpisodeResult& result)> on_result;
  // After each episode: how many are done and how many of them succeeded (from any thread).
  std::function<void(std::size_t done, std::size_t successes)> progress;
  // Polled before each episode starts (from any thread): true stops the batch; the summary then
  // covers the episodes 0 .. k-1 that are done, marked interrupted.
  std::function<bool()> stop;
};

// Sums over the episodes run. The rates and means of no episodes are 0 (JSON holds no NaN).
struct EpisodeSummary {
  std::size_t requested = 0;  // BatchSettings::episodes
  std::size_t episodes = 0;   // run: requested unless interrupted or stopped by an error
  bool interrupted = false;
  std::size_t successes = 0;      // the tree returned Success
  std::size_t goals_reached = 0;  // no unmet goal literal at the end, and no fault
  std::uint64_t failures_recovered = 0;
  double ticks = 0.0, cost = 0.0, sim_seconds = 0.0;

  void add(const EpisodeResult& result);
  double success_rate() const { return static_cast<double>(successes) / divisor(); }
  double goal_rate() const { return static_cast<double>(goals_reached) / divisor(); }
  double mean_ticks() const { return ticks / divisor(); }
  double mean_cost() const { return cost / divisor(); }

 private:
  double divisor() const { return episodes > 0 ? static_cast<double>(episodes) : 1.0; }
};

struct BatchResult {
  EpisodeSummary summary;
  std::vector<EpisodeResult> results;  // with keep_results: summary.episodes of them, in order
  std::string error;                   // an observer's; the summary covers the episodes before it
};

// Runs the batch on the pool's threads, each with its own world.
BatchResult run_batch(const bt::Tree& tree, EpisodePool& pool, const BatchSettings& settings,
                      const BatchCallbacks& callbacks = {});

}  // namespace btforge::sim
