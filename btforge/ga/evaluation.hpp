#pragma once
// Fitness evaluation behind an interface: the GA (and its cache) asks an Evaluator to run
// episodes for a batch of genomes; the local one runs them on oneTBB threads, an MPI one
// (btforge/ga/mpi/mpi_evaluator.hpp) can send the same batch to other ranks. Each episode's seed derives from the run
// seed, the canonical genome text and the episode index only, so results do not depend on which thread or rank ran it.
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "btforge/bt/tree.hpp"
#include "btforge/model/domain.hpp"
#include "btforge/ga/distance.hpp"
#include "btforge/sim/episode.hpp"
#include "btforge/sim/episode_batch.hpp"
#include "btforge/sim/episode_pool.hpp"

namespace btforge::ga {

// Hashes and seeds are btforge/sim/seed.hpp's: a genome's episode stream is keyed by
// sim::stable_hash(canonical text), episode k of it seeded sim::episode_seed(run seed, hash, k).

struct EpisodeSample {
  // The GA's fitness of the episode: run_cost plus the GA's terms (goal distance, a goal reached
  // without the root's Success; docs/ARCHITECTURE.md "GA: a tree that fails at the goal").
  double cost = 0.0;
  sim::Outcome outcome = sim::Outcome::Failure;
  std::uint64_t ticks = 0;
  bool goal_reached = false;  // no unmet goal literal at the end (the tree may still have failed)
  double run_cost = 0.0;      // the episode's cost as `btforge run` reports it (sim::episode_cost)
};

// What the fitness adds to an episode that ends with every goal literal holding without the
// root's Success (Failure, or Timeout ticking on): a robot's executive sees that tree fail, so it
// costs what one unmet goal literal costs, less what the domain's failure or timeout weight
// charged already. 0 for every other episode.
double at_goal_without_success(const sim::EpisodeResult& result, bool goal_reached, const model::CostWeights& weights);

// Episodes [first_episode, first_episode + episodes) of one genome.
struct EvaluationTask {
  std::string genome;  // canonical genome text (what a remote evaluator re-parses)
  bt::Tree tree;
  std::uint64_t first_episode = 0;
  std::uint32_t episodes = 1;
};

struct EvaluationBatch {
  std::uint64_t run_seed = 0;
  // Every task draws the same episodes (seeded as if its genome hash were 0): a fair comparison
  // of a few trees, as in the held-out re-evaluation.
  bool common_draws = false;
  // With common_draws: episode k is seeded sim::episode_seed(run_seed, k), as `btforge run --seed
  // run_seed` seeds its episode k, so the figures can be checked with that command.
  bool run_seeds = false;
  std::vector<EvaluationTask> tasks;
};

using sim::EpisodeRunner;  // btforge/sim/episode_batch.hpp
using sim::WorldFactory;   // btforge/sim/episode_pool.hpp

// The fitness episodes' settings: sim's, with the thesis's Until::Status unless the ga: section
// says otherwise. Only sim::run_episode runs on MPI ranks (run_episode is not sent).
struct EpisodeSettings : sim::EpisodeSettings {
  EpisodeSettings() { until = sim::Until::Status; }
  // The positional form the benchmarks and older tests use; new code sets the fields by name.
  EpisodeSettings(const model::CostWeights& cost, std::uint64_t ticks, sim::Until policy = sim::Until::Status,
                  EpisodeRunner runner = nullptr, double distance = 0.0, double pose = 1.0)
      : distance_weight(distance), pose_weight(pose) {
    weights = cost;
    max_ticks = ticks;
    until = policy;
    run_episode = std::move(runner);
  }
  // Times the evaluator's GoalDistance of each episode, added to the episode's cost
  // (GaConfig::distance_weight).
  double distance_weight = 0.0;
  // With a distance measure: the share of the pose error's weight an episode that misses the
  // goal pays (GaConfig::pose_weight).
  double pose_weight = 1.0;
};

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  // One vector of samples per task, in task order, each in episode order. May return early with
  // fewer results (an empty outer vector) when `cancel` says so; the GA then stops. `cancel` may
  // be empty, and may be called from several threads at once.
  virtual std::vector<std::vector<EpisodeSample>> evaluate(const EvaluationBatch& batch,
                                                           const std::function<bool()>& cancel) = 0;
};

// Runs the batch's episodes in parallel on at most `threads` oneTBB workers (0 = all), each with
// its own world from the factory (kept for later batches) and, when `distance` is given, its own
// goal distance measure (btforge/ga/distance.hpp).
class LocalEvaluator : public Evaluator {
 public:
  LocalEvaluator(WorldFactory factory, EpisodeSettings settings, int threads, DistanceFactory distance = {});
  ~LocalEvaluator() override;
  std::vector<std::vector<EpisodeSample>> evaluate(const EvaluationBatch& batch,
                                                   const std::function<bool()>& cancel) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Cost statistics of one genome over the episodes run so far. Samples are added in episode
// order, so sums are the same floating-point values whatever the thread count.
struct CostStats {
  std::uint64_t episodes = 0;
  std::uint64_t successes = 0;      // episodes where the tree returned Success
  std::uint64_t goals_reached = 0;  // episodes that ended with every goal literal holding
  // Episodes that ended at the tick limit: when most do, the figures measure the limit, not the
  // tree (a slow scene's working tree scores as a failure), which the reports say.
  std::uint64_t timeouts = 0;
  double sum = 0.0;
  double sum_squares = 0.0;
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
  // The generation whose evaluation last added episodes (EvaluationCache::prune's age).
  std::int64_t generation = 0;

  void add(const EpisodeSample& sample);
  double mean() const {
    return episodes ? sum / static_cast<double>(episodes) : std::numeric_limits<double>::infinity();
  }
  double stddev() const;
  double success_rate() const {
    return episodes ? static_cast<double>(successes) / static_cast<double>(episodes) : 0.0;
  }
  double goal_rate() const {
    return episodes ? static_cast<double>(goals_reached) / static_cast<double>(episodes) : 0.0;
  }
  // More than half of the episodes ended at the tick limit.
  bool mostly_timeouts() const { return episodes > 0 && 2 * timeouts > episodes; }
  bool operator==(const CostStats& o) const;
};

nlohmann::json to_json(const CostStats& s);
CostStats cost_stats_from_json(const nlohmann::json& j);

// Canonical genome text -> cost statistics: no tree is evaluated twice in a deterministic world;
// in a disturbed one re-evaluations add episodes up to a cap.
class EvaluationCache {
 public:
  const CostStats* find(const std::string& genome) const;
  // The entry to add samples to (created when new); remembered as changed for the checkpoint
  // journal.
  CostStats& entry(const std::string& genome);
  // Replaces an entry without marking it changed (loading a checkpoint).
  void restore(const std::string& genome, const CostStats& stats) { entries_[genome] = stats; }
  std::size_t size() const { return entries_.size(); }
  bool operator==(const EvaluationCache& o) const { return entries_ == o.entries_; }

  // The bound on memory: drops every entry last changed before `oldest_generation` whose genome
  // `keep` does not hold. A function of the entries alone, so a resumed run that replays its
  // journal and prunes alike holds the same entries as one never interrupted.
  template <typename Keep>
  void prune(std::int64_t oldest_generation, const Keep& keep) {
    for (auto it = entries_.begin(); it != entries_.end();) {
      if (it->second.generation < oldest_generation && !keep(it->first)) {
        changed_.erase(it->first);
        it = entries_.erase(it);
      } else {
        ++it;
      }
    }
  }

  // Genomes whose entries changed since the last call, sorted; clears the list.
  std::vector<std::string> take_changes();

  // Entries sorted by genome text.
  nlohmann::json to_json() const;
  static EvaluationCache from_json(const nlohmann::json& j);

 private:
  std::unordered_map<std::string, CostStats> entries_;
  std::unordered_set<std::string> changed_;
};

}  // namespace btforge::ga
